# rpd::robot: URDF loading, kinematics, IK, the Simbody model, controllers, gripper (README.md).
find_library(RPD_TINYXML_LIBRARY NAMES tinyxml REQUIRED)

# the sources that include Simbody: compiled without NDEBUG (Debian's Simbody is built without it)
set(_rpd_robot_simbody_sources library_versions.cc simulated_robot.cc)
rpd_add_library(robot
  SOURCES kinematic_chain.cc robot_model.cc robot_info.cc inverse_kinematics.cc
          ${_rpd_robot_simbody_sources}
  PUBLIC_DEPS rpd::core Eigen3::Eigen
  PRIVATE_DEPS urdfdom::urdfdom_model ${RPD_TINYXML_LIBRARY} SimTKsimbody SimTKmath SimTKcommon
               NLopt::nlopt fmt::fmt)
rpd_simbody_sources(${_rpd_robot_simbody_sources})
# Simbody 3.7's headers do not compile as C++20 (ambiguous rewritten operator== on its index
# types, GCC 12): the translation units that include them are compiled as C++17 (the last -std wins).
set_property(SOURCE ${_rpd_robot_simbody_sources} APPEND PROPERTY COMPILE_OPTIONS -std=c++17)
target_compile_definitions(rpd_robot PRIVATE RPD_URDFDOM_VERSION="${RPD_URDFDOM_VERSION}")
