#pragma once

// A robot description loaded from a URDF file: the serial kinematic chain, the gripper's parameters
// and the inverse-kinematics solver the chain supports.
//
// URDF handling (README.md has the details): urdfdom reads the model; TinyXML (urdfdom's own
// parser) pre-checks the file so that errors name the file, line, column and element. Fixed joints
// are folded into their neighbours; the jaws of the gripper (the prismatic joints listed in
// <rpd:gripper jaw_joints="...">) are kept out of the chain: their links' masses are folded into
// the body that carries them and the jaw width is simulated kinematically
// (robot/simulated_robot.h). rpd-specific data live in three optional elements directly under
// <robot>:
//   <rpd:tool link="tcp"/>          the tool frame (default: the last link of the chain)
//   <rpd:gripper jaw_joints="a b" max_width="0.08" min_width="0" speed="0.1"
//                counts_offset="445" counts_per_metre="56175" closing_axis="0 1 0"
//                finger_length="0.03" finger_depth="0.02"/>
//   <rpd:ik solver="auto|closed_form|numeric"/>   (default auto: closed form when the structure
//                                                  allows it, see inverse_kinematics.h)
//   <rpd:home q="0.8 0.5 -1.8 0 1.3 0"/>  the home configuration (one value per chain joint, rad or
//                                        m, within the limits; default: zeros clamped into them):
//                                        where IK searches start from rest (execution's start pose)

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/robot/kinematic_chain.h"

namespace rpd::robot {

/// A parallel-jaw gripper: jaw width in metres, encoder reading in device counts (a linear map).
struct GripperParams {
  std::vector<std::string> jaw_joints;  ///< URDF names of the jaw joints (kept out of the chain)
  double max_width = 0.08;              ///< m, fully open
  double min_width = 0.0;               ///< m, fully closed
  double speed = 0.1;                   ///< m/s, rate of change of the jaw width
  double counts_offset = 445.0;         ///< encoder counts at width 0
  double counts_per_metre = 56175.0;    ///< encoder counts per metre of width
  Eigen::Vector3d closing_axis_T = Eigen::Vector3d::UnitY();  ///< jaw motion direction, tool frame
  double finger_length =
      0.03;                    ///< m, extent of the grasp zone along the tool z axis (centred at T)
  double finger_depth = 0.02;  ///< m, extent of the pads along the axis normal to both

  /// The encoder reading (device counts, rounded to an integer value) for a jaw width in metres.
  double CountsFromWidth(double width) const;
  /// The jaw width in metres for an encoder reading.
  double WidthFromCounts(double counts) const;
};

enum class IkSolverKind {
  kNumeric,                  ///< NLopt, any chain
  kClosedFormSphericalWrist  ///< 6R, axes 1-2 intersecting, spherical wrist (the PUMA)
};

/// A loaded robot description. Immutable once built.
struct RobotModel {
  std::string name;    ///< <robot name="...">
  std::string source;  ///< file the model was read from (or the label given)
  KinematicChain chain;
  std::optional<GripperParams> gripper;
  IkSolverKind ik_solver = IkSolverKind::kNumeric;
  /// The home configuration (<rpd:home q="...">; absent: zeros clamped into the joint limits), one
  /// value per chain joint (rad or m): the seed of IK searches that start from rest.
  Eigen::VectorXd home;
  std::vector<std::string>
      warnings;  ///< non-fatal findings (e.g. a link without <inertial> welded)
};

/// Reads a URDF file. Throws rpd::IoError (unreadable), rpd::ParseError (malformed XML, missing or
/// unknown elements: the message reads "arm.urdf:12:3: joint 'j3': missing <limit>") or
/// rpd::DataError (a tree that is not a serial chain, reversed limits, non-physical inertia, ...).
RobotModel LoadRobotModel(const std::string& path);

/// Same, from URDF text; `file_label` names the source in messages.
RobotModel ParseRobotModel(const std::string& urdf_xml, const std::string& file_label);

}  // namespace rpd::robot
