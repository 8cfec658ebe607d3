# The Python module `segrheo` (pybind11), built when Debian's pybind11-dev is installed
# (scripts/setup.sh installs it). Built against Debian's /usr/bin/python3, whose numpy, pytest
# and matplotlib the tests and the example use.
if(NOT SEGRHEO_BUILD_PYTHON)
  return()
endif()
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "pybind11 not found: no Python module (apt-get install pybind11-dev python3-dev)")
  return()
endif()

# NO_EXTRAS: no LTO (a link-time copy of the whole library for a module that only calls it).
pybind11_add_module(segrheo_python NO_EXTRAS segrheo_module.cpp)
set_target_properties(segrheo_python PROPERTIES OUTPUT_NAME segrheo)
target_link_libraries(segrheo_python PRIVATE segrheo::study yaml-cpp segrheo_warnings)

# Debian's place for modules of its python3 under a prefix (PYTHONPATH=<prefix>/lib/python3/dist-packages).
install(TARGETS segrheo_python LIBRARY DESTINATION lib/python3/dist-packages)

if(SEGRHEO_BUILD_TESTS AND NOT SEGRHEO_SANITIZE)
  add_test(NAME python_module
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_module PROPERTIES LABELS python TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:segrheo_python>;SEGRHEO_SOURCE_DIR=${PROJECT_SOURCE_DIR};SEGRHEO_CLI=$<TARGET_FILE:segrheo>;MPLBACKEND=Agg")
endif()
