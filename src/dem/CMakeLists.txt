# The embedded DEM engine: particles, contact law, neighbour search, integrator,
# checkpoints. Its own library so that the continuum code does not depend on it.
find_package(OpenMP)

add_library(segrheo_dem
  particle_store.cpp
  box.cpp
  spring_dashpot.cpp
  hooke_history.cpp
  cell_list.cpp
  neighbour_list.cpp
  contact_history.cpp
  contact_forces.cpp
  force_blocks.cpp
  spin_barrier.cpp
  work_claims.cpp
  spatial_order.cpp
  gravity.cpp
  velocity_verlet.cpp
  step_seam.cpp
  threaded_run.cpp
  blow_up_error.cpp
  simulation.cpp
  checkpoint.cpp
  bumpy_base.cpp
  chute_scene.cpp
  depth_profiles.cpp
  least_squares_slope.cpp
  trajectory_recorder.cpp
  diffusivity.cpp
  intruder_hold.cpp
  intruder_protocol.cpp
  rise_velocity.cpp
  neutral_mass_fit.cpp
  calibration_analysis.cpp
  rheology_fit.cpp
  steady_flow.cpp
  rheology_sweep.cpp
  mixture_run.cpp
  lammps_dump.cpp
  lammps_export.cpp
)
add_library(segrheo::dem ALIAS segrheo_dem)
target_include_directories(segrheo_dem PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(segrheo_dem PRIVATE segrheo_warnings Eigen3::Eigen)
if(OpenMP_CXX_FOUND)
  target_link_libraries(segrheo_dem PUBLIC OpenMP::OpenMP_CXX)
  set_property(GLOBAL PROPERTY SEGRHEO_WITH_OPENMP TRUE)  # for segrheoConfig.cmake
else()
  message(WARNING "OpenMP not found: the DEM force loop runs on one thread")
endif()
