# tests of rpd::robot (framework/robot)
rpd_add_test(robot_kinematics_test SOURCES kinematics_test.cc DEPS rpd::robot)
rpd_add_test(robot_robot_model_test SOURCES robot_model_test.cc DEPS rpd::robot)
rpd_add_test(robot_inverse_kinematics_test SOURCES inverse_kinematics_test.cc DEPS rpd::robot)
rpd_add_test(robot_simulated_robot_test SOURCES simulated_robot_test.cc DEPS rpd::robot)
rpd_add_test(robot_workspace_test SOURCES puma260_workspace_test.cc DEPS rpd::robot)
# the NDEBUG trap: a Force with a discrete state variable, in whatever build type this is
rpd_add_test(robot_discrete_variable_test SOURCES discrete_variable_test.cc
             DEPS SimTKsimbody SimTKmath SimTKcommon)
rpd_simbody_sources(discrete_variable_test.cc)
set_property(SOURCE discrete_variable_test.cc APPEND PROPERTY COMPILE_OPTIONS -std=c++17)
