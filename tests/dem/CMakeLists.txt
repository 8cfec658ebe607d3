# DEM engine tests, label "dem". Each is CI-sized: together well under a minute.
# OMP_WAIT_POLICY=PASSIVE: idle OpenMP threads sleep instead of spinning. The machines have two
# cores shared with other work; a spinning thread that waits for a descheduled one made the
# two-thread tests ten times slower under load.
function(segrheo_dem_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE segrheo_dem GTest::gtest_main segrheo_warnings)
  gtest_discover_tests(${name} PROPERTIES LABELS dem ENVIRONMENT OMP_WAIT_POLICY=PASSIVE
                       DISCOVERY_TIMEOUT 60)
endfunction()

segrheo_dem_test(test_dem_contact_law test_contact_law.cpp)
segrheo_dem_test(test_dem_collisions test_collisions.cpp)
segrheo_dem_test(test_dem_energy test_energy.cpp)
segrheo_dem_test(test_dem_periodic test_periodic.cpp)
segrheo_dem_test(test_dem_neighbour_list test_neighbour_list.cpp)
segrheo_dem_test(test_dem_chute test_chute.cpp)
segrheo_dem_test(test_dem_checkpoint test_checkpoint.cpp)
segrheo_dem_test(test_dem_openmp test_openmp.cpp)
segrheo_dem_test(test_dem_spatial_order test_spatial_order.cpp)
segrheo_dem_test(test_dem_thread_sync test_thread_sync.cpp)
segrheo_dem_test(test_dem_step_seam test_step_seam.cpp)
segrheo_dem_test(test_dem_contact_split test_contact_split.cpp)
segrheo_dem_test(test_dem_lammps_reference test_lammps_reference.cpp)
segrheo_dem_test(test_dem_bumpy_base test_bumpy_base.cpp)
segrheo_dem_test(test_dem_chute_scene test_chute_scene.cpp)
segrheo_dem_test(test_dem_depth_profiles test_depth_profiles.cpp)
segrheo_dem_test(test_dem_diffusivity test_diffusivity.cpp)
segrheo_dem_test(test_dem_neutral_mass_fit test_neutral_mass_fit.cpp)
segrheo_dem_test(test_dem_intruder_protocol test_intruder_protocol.cpp)
segrheo_dem_test(test_dem_lammps_dump test_lammps_dump.cpp)
segrheo_dem_test(test_dem_lammps_export test_lammps_export.cpp)
segrheo_dem_test(test_dem_rheology_fit test_rheology_fit.cpp)
segrheo_dem_test(test_dem_rheology_sweep test_rheology_sweep.cpp)
