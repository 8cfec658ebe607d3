# Studies (docs/architecture in README.md "Layout"): running a case, the steady average of a DEM
# mixture run, comparison with reference data, fits. Above the solvers and the DEM calibration;
# nothing below depends on it.
# Sweeps run their points on threads.
find_package(Threads REQUIRED)
add_library(segrheo_study
  case_runner.cpp
  least_squares.cpp
  steady_average.cpp
  profile_comparison.cpp
  case_parameters.cpp
  profile_fit.cpp
  comparison_files.cpp
  reference_agreement.cpp
  run_ensemble.cpp
  compare_case.cpp
  uncertainty_band.cpp
  sweep_files.cpp
  sweep.cpp
)
add_library(segrheo::study ALIAS segrheo_study)
target_include_directories(segrheo_study PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(segrheo_study PUBLIC segrheo_calibrate segrheo_lib PRIVATE yaml-cpp Threads::Threads segrheo_warnings)
