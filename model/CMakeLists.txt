# The model: force laws, the Simbody system, statics.
add_library(ankle_model
  force_laws.cpp
  joint_forces.cpp
  generalized_loads.cpp
  force_elements.cpp
  ankle_system.cpp
  tree_kinematics.cpp
  multibody_forces.cpp
  multibody_system.cpp
  multibody_statics.cpp
  energy_goal.cpp
  ipopt_application.cpp
  ipopt_dense_nlp.cpp
  ipopt_statics.cpp
  statics.cpp
  load_sweep.cpp
  zone_coordinates.cpp
  unloaded_pose.cpp
  distance_derivatives.cpp
  zone_barrier.cpp
  neutral_zone.cpp
  rest_location.cpp
  rest_strain.cpp
  tree_rest_strain.cpp
  calibration_parameters.cpp
  calibration_curve_model.cpp
  calibration_nlp.cpp
  calibration_statistics.cpp
  calibration.cpp
  calibration_global.cpp
  library_versions.cpp
  plausibility.cpp
)
target_include_directories(ankle_model PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/ankle_prestrain> ${Simbody_INCLUDE_DIR})
target_link_libraries(ankle_model PUBLIC ankle_description ${Simbody_LIBRARIES} Eigen3::Eigen PkgConfig::IPOPT)
