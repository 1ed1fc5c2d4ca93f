# The description: plain data and its validation (no Simbody), shared by every layer below.
add_library(ankle_description validate.cpp parameter_spec.cpp)
target_include_directories(ankle_description PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/ankle_prestrain>)
target_link_libraries(ankle_description PUBLIC Eigen3::Eigen)
