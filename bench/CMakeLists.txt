# Benchmarks (not part of CI): configure with -DSEGRHEO_BUILD_BENCH=ON; bench/run.sh runs them
# all and regenerates bench/results/.
add_library(segrheo_bench_common STATIC bench_common.cpp)
target_link_libraries(segrheo_bench_common PUBLIC segrheo::segrheo segrheo_study PRIVATE yaml-cpp
                                                  segrheo_warnings)
target_compile_definitions(segrheo_bench_common PUBLIC SEGRHEO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_work_precision work_precision.cpp)
target_link_libraries(bench_work_precision PRIVATE segrheo_bench_common yaml-cpp segrheo_warnings)

add_executable(bench_stability stability.cpp)
target_link_libraries(bench_stability PRIVATE segrheo_bench_common yaml-cpp segrheo_warnings)

add_executable(bench_sweep_overhead sweep_overhead.cpp)
target_link_libraries(bench_sweep_overhead PRIVATE segrheo_bench_common segrheo_warnings)

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_transient transient_microbench.cpp)
  target_link_libraries(bench_transient PRIVATE segrheo_bench_common benchmark::benchmark
                                                segrheo_warnings)
else()
  message(STATUS "Google Benchmark not found: bench_transient is not built")
endif()

# DEM throughput against LAMMPS; bench/dem_lammps/run.sh runs both codes.
if(TARGET segrheo_dem)
  add_executable(bench_dem_throughput dem_throughput.cpp)
  target_link_libraries(bench_dem_throughput PRIVATE segrheo_dem segrheo_bench_common
                                                     segrheo_warnings)
endif()

# What the machine takes from each processor (gaps in a spinning thread), for the two-thread ratio.
find_package(Threads REQUIRED)
add_executable(bench_machine_jitter machine_jitter.cpp)
target_link_libraries(bench_machine_jitter PRIVATE segrheo_bench_common Threads::Threads
                                                   segrheo_warnings)

add_executable(bench_methods_work_precision methods_work_precision.cpp)
target_link_libraries(bench_methods_work_precision PRIVATE segrheo_bench_common segrheo_warnings)

add_executable(bench_steady_stability steady_stability.cpp)
target_link_libraries(bench_steady_stability PRIVATE segrheo_bench_common segrheo_warnings)
