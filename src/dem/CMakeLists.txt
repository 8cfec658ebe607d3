# The embedded DEM engine: particles, contact law, neighbour search, integrator,
# checkpoints. Its own library so that the continuum code does not depend on it.
find_package(OpenMP)

add_library(segrheo_dem
  engine/particle_store.cpp
  engine/box.cpp
  engine/spring_dashpot.cpp
  engine/hooke_history.cpp
  engine/cell_list.cpp
  engine/neighbour_list.cpp
  engine/contact_history.cpp
  engine/contact_forces.cpp
  engine/force_blocks.cpp
  engine/spin_barrier.cpp
  engine/work_claims.cpp
  engine/spatial_order.cpp
  engine/gravity.cpp
  engine/velocity_verlet.cpp
  engine/step_seam.cpp
  engine/threaded_run.cpp
  engine/blow_up_error.cpp
  engine/simulation.cpp
  io/checkpoint.cpp
  scene/bumpy_base.cpp
  scene/chute_scene.cpp
  measure/depth_profiles.cpp
  measure/least_squares_slope.cpp
  measure/trajectory_recorder.cpp
  measure/diffusivity.cpp
  protocol/intruder_hold.cpp
  protocol/intruder_protocol.cpp
  protocol/rise_velocity.cpp
  protocol/neutral_mass_fit.cpp
  protocol/calibration_analysis.cpp
  protocol/rheology_fit.cpp
  measure/steady_flow.cpp
  protocol/rheology_sweep.cpp
  protocol/mixture_run.cpp
  io/lammps_dump.cpp
  io/lammps_export.cpp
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
