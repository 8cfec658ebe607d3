# DEM calibration: case files for DEM scenes, the cycle loop with checkpoints,
# and the calibration file that continuum cases read. Links the DEM engine and the I/O helpers of
# the main library; neither of those depends on it.
add_library(segrheo_calibrate
  dem_case_loader.cpp
  cycle_record_io.cpp
  calibration_tables.cpp
  calibration_run.cpp
  lammps_case_export.cpp
  lammps_calibration.cpp
  mixture_run_reader.cpp
)
add_library(segrheo::calibrate ALIAS segrheo_calibrate)
target_include_directories(segrheo_calibrate PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(segrheo_calibrate PUBLIC segrheo_dem segrheo_lib PRIVATE yaml-cpp segrheo_warnings)
