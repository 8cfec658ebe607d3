# The version and source commit, rewritten at every build when they change.
set(SEGRHEO_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp)
add_custom_target(segrheo_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${SEGRHEO_VERSION_CPP} -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${SEGRHEO_VERSION_CPP}
  COMMENT "segrheo version and source commit")

add_library(segrheo_lib
  ${SEGRHEO_VERSION_CPP}
  errors.cpp
  format.cpp
  closures/parameters.cpp
  closures/composition.cpp
  closures/alpha_profile.cpp
  closures/force_based_flux.cpp
  closures/pairwise_force_based_flux.cpp
  closures/pairwise_gray_thornton_flux.cpp
  closures/percolation_flux.cpp
  closures/gray_thornton_flux.cpp
  closures/two_term_flux.cpp
  closures/constant_diffusivity.cpp
  closures/shear_scaled_diffusivity.cpp
  closures/mixture_mu_i.cpp
  closures/registry.cpp
  closures/regularised_friction.cpp
  model/case.cpp
  model/case_validation.cpp
  model/case_override.cpp
  model/sweep_plan.cpp
  model/reference_profile.cpp
  model/profile.cpp
  analytic/quadrature.cpp
  analytic/steady_concentration.cpp
  analytic/shear_free_profile.cpp
  analytic/steady_velocity.cpp
  analytic/closed_forms.cpp
  analytic/closed_form_solver.cpp
  analytic/solver_choice.cpp
  io/yaml_reader.cpp
  io/case_loader.cpp
  io/species_reader.cpp
  io/case_overrides.cpp
  io/case_paths.cpp
  io/output_lock.cpp
  io/staged_output.cpp
  io/result_writer.cpp
  io/summary_reader.cpp
  io/gnuplot_plot.cpp
  io/profile_reader.cpp
  io/reference_reader.cpp
  io/text_file.cpp
  fv/grid.cpp
  fv/face_flux.cpp
  fv/pair_exchange_flux.cpp
  dae/segregation_dae.cpp
  dae/multicomponent_dae.cpp
  dae/multicomponent_solver.cpp
  dae/dilatant_jacobian.cpp
  dae/ida_stepper.cpp
  dae/transient_solver.cpp
  dae/explicit_stepper.cpp
  dae/steady_solver.cpp
  dae/rosenbrock_stepper.cpp
  dae/rate_jacobian.cpp
)
add_dependencies(segrheo_lib segrheo_version)
add_library(segrheo::segrheo ALIAS segrheo_lib)
set_target_properties(segrheo_lib PROPERTIES OUTPUT_NAME segrheo)
target_include_directories(segrheo_lib PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(segrheo_lib
  PUBLIC Eigen3::Eigen
  PRIVATE yaml-cpp SUNDIALS::ida_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsolband_shared
          segrheo_warnings)

# The embedded DEM module (its own library; src/dem/CMakeLists.txt lists its files).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dem/CMakeLists.txt)
  add_subdirectory(dem)
endif()
add_subdirectory(calibrate)
# Studies above the solvers: running a case, comparing it with reference data, fitting it.
add_subdirectory(study)
