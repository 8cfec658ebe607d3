# `segrheo help`: docs/case-format.md compiled in (regenerated when the file changes).
set(SEGRHEO_HELP_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/help_text.cpp)
add_custom_command(
  OUTPUT ${SEGRHEO_HELP_CPP}
  COMMAND ${CMAKE_COMMAND} -DDOC=${PROJECT_SOURCE_DIR}/docs/case-format.md -DOUT=${SEGRHEO_HELP_CPP}
          -P ${PROJECT_SOURCE_DIR}/cmake/write_help.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/docs/case-format.md ${PROJECT_SOURCE_DIR}/cmake/write_help.cmake
  COMMENT "segrheo help text from docs/case-format.md")

add_executable(segrheo segrheo_main.cpp ${SEGRHEO_HELP_CPP})
target_include_directories(segrheo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(segrheo PRIVATE segrheo::segrheo segrheo_study segrheo_calibrate CLI11::CLI11 segrheo_warnings)
