# Fuzzing the case-file loader (see case_loader_fuzzer.cpp for the contract it checks).
#
# Two targets:
#   case_loader_replay  plain program (any compiler) that runs saved inputs through the fuzz
#                       entry point; ctest `fuzz_regressions` replays fuzz/regressions/ (every
#                       input that ever crashed the fuzzer) and fuzz/corpus/ (the seeds).
#   case_loader_fuzzer  the libFuzzer binary (clang only), built when SEGRHEO_BUILD_FUZZ is ON.
#                       ctest `fuzz_regressions` then runs the saved inputs through it instead.
#
# With SEGRHEO_BUILD_FUZZ ON the library is instrumented for coverage (-fsanitize=fuzzer-no-link)
# and, unless SEGRHEO_SANITIZE already says otherwise, compiled with address,undefined so that
# the fuzzer catches memory errors inside the library, not only in this file. Typical use:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DSEGRHEO_BUILD_FUZZ=ON \
#         -DSEGRHEO_SANITIZE=address,undefined -DSEGRHEO_BUILD_TESTS=OFF
#   cmake --build build-fuzz -j2 --target case_loader_fuzzer
# or simply: scripts/gates.sh fuzz [seconds]

set(SEGRHEO_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})

if(SEGRHEO_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SEGRHEO_BUILD_FUZZ needs clang++ (libFuzzer), e.g. "
                        "-DCMAKE_CXX_COMPILER=clang++-14; got ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # Sanitizers for the library: SEGRHEO_SANITIZE (through segrheo_warnings) when given, else
  # address,undefined here. Coverage instrumentation for libFuzzer's guidance either way.
  set(_segrheo_fuzz_sanitize "address,undefined")
  if(SEGRHEO_SANITIZE)
    set(_segrheo_fuzz_sanitize "${SEGRHEO_SANITIZE}")
  else()
    target_compile_options(segrheo_lib PRIVATE -fsanitize=address,undefined
                                               -fno-omit-frame-pointer -fno-sanitize-recover=all)
    # Whatever links the instrumented library needs the sanitizer runtimes.
    target_link_options(segrheo_lib INTERFACE -fsanitize=address,undefined)
  endif()
  target_compile_options(segrheo_lib PRIVATE -fsanitize=fuzzer-no-link)

  add_executable(case_loader_fuzzer case_loader_fuzzer.cpp)
  target_link_libraries(case_loader_fuzzer PRIVATE segrheo::segrheo segrheo_warnings)
  target_compile_options(case_loader_fuzzer PRIVATE -fsanitize=fuzzer,${_segrheo_fuzz_sanitize}
                                                    -fno-omit-frame-pointer
                                                    -fno-sanitize-recover=all)
  target_link_options(case_loader_fuzzer PRIVATE -fsanitize=fuzzer,${_segrheo_fuzz_sanitize})

  # Here too when the top level has no tests (SEGRHEO_BUILD_TESTS=OFF):
  #   ctest --test-dir build-fuzz/fuzz
  enable_testing()
  # libFuzzer given files (not directories) runs each once and fails on the first bad one.
  file(GLOB _segrheo_fuzz_inputs CONFIGURE_DEPENDS ${SEGRHEO_FUZZ_DIR}/regressions/*
                                                   ${SEGRHEO_FUZZ_DIR}/corpus/*)
  list(FILTER _segrheo_fuzz_inputs EXCLUDE REGEX "/README[^/]*$")
  add_test(NAME fuzz_regressions COMMAND case_loader_fuzzer -timeout=10 -rss_limit_mb=2048
                                         ${_segrheo_fuzz_inputs})
else()
  add_executable(case_loader_replay case_loader_fuzzer.cpp replay_main.cpp)
  target_link_libraries(case_loader_replay PRIVATE segrheo::segrheo segrheo_warnings)
  add_test(NAME fuzz_regressions COMMAND case_loader_replay ${SEGRHEO_FUZZ_DIR}/regressions
                                         ${SEGRHEO_FUZZ_DIR}/corpus)
endif()
set_tests_properties(fuzz_regressions PROPERTIES LABELS fuzz TIMEOUT 300)
