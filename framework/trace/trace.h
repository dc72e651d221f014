#pragma once

// A demonstration trace (DESIGN.md section 7): one sample per recording period with the teach
// bowl, the tool centre point (TCP) pose, the gripper and, for generated demonstrations, the
// ground-truth BO label and object-group index. Files: see trace_io.h.

#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "framework/trace/bo_kind.h"

namespace rpd::trace {

/// Which columns a trace carries. kFull has all 19 columns of DESIGN.md section 7; kMinimal has
/// only what the seed's hardware records: t, bowl_x..bowl_rz, tcp_x..tcp_z, grip_counts, and
/// optionally bowl_grip after bowl_rz (the teach bowl's gripper button, the seed's Figure 7).
enum class TraceForm { kFull, kMinimal };

/// One sample. In a kMinimal trace the columns it lacks are absent in memory as follows:
/// bowl_grip, grip_width = NaN; q_WT = NaN in all four components; label, group = nullopt.
struct TraceSample {
  /// Time since the start of the recording, seconds.
  double t = 0.0;
  /// Teach-bowl deflection in device counts: x, y, z, rx, ry, rz (columns bowl_x .. bowl_rz).
  std::array<double, 6> bowl{};
  /// Teach-bowl gripper button/command in device units (column bowl_grip).
  double bowl_grip = std::numeric_limits<double>::quiet_NaN();
  /// TCP position in the world (robot base) frame, metres (tcp_x, tcp_y, tcp_z).
  Eigen::Vector3d p_WT = Eigen::Vector3d::Zero();
  /// TCP orientation as a unit quaternion (w, x, y, z) (tcp_qw .. tcp_qz).
  Eigen::Vector4d q_WT = Eigen::Vector4d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// Jaw width, metres (grip_width).
  double grip_width = std::numeric_limits<double>::quiet_NaN();
  /// Gripper encoder reading in encoder counts (grip_counts; ~4939 open, ~2692 closed on the
  /// seed's cylinder).
  double grip_counts = 0.0;
  /// Ground-truth BO of this sample (empty in a trace without ground truth).
  std::optional<BoKind> label;
  /// Ground-truth object-group index (empty in a trace without ground truth).
  std::optional<int> group;
  /// The simulator's state at this sample (optional state columns, see Trace::joint_names):
  /// joint positions in radians (metres for prismatic joints), one per Trace::joint_names.
  std::vector<double> joint_positions;
  /// Poses of the movable objects, seven numbers per Trace::object_names: the reference point
  /// (base centre) x, y, z in metres in the world frame, then the orientation qw, qx, qy, qz.
  std::vector<double> object_poses;

  bool operator==(const TraceSample& other) const;
};

/// The JSON sidecar of a trace file. Known fields are typed; every other field of the sidecar is
/// kept, unchanged, in `extra` (an object) and written back.
struct TraceMetadata {
  std::string scenario;
  std::uint64_t seed = 0;
  std::string profile;
  std::string robot;
  /// Trace sampling rate, Hz (10 by default in the demonstrator).
  double sample_rate_hz = 0.0;
  /// Set-point (control) rate of the recording, Hz; 0 when unknown.
  double setpoint_rate_hz = 0.0;
  /// Software and library versions, name -> version text.
  std::map<std::string, std::string> versions;
  /// Every further sidecar field (always a JSON object; empty by default).
  nlohmann::json extra = nlohmann::json::object();

  bool operator==(const TraceMetadata& other) const;
};

/// A whole trace: samples in increasing time plus the sidecar.
struct Trace {
  TraceForm form = TraceForm::kFull;
  std::vector<TraceSample> samples;
  TraceMetadata metadata;
  /// The optional state columns of a full trace (written by `rpd generate`): the robot's joints,
  /// columns q_NAME, and the movable objects, columns obj_NAME_x .. obj_NAME_qz. Every sample then
  /// holds joint_names.size() joint positions and 7 * object_names.size() pose numbers. Both empty:
  /// a trace without state (recorded traces, older files).
  std::vector<std::string> joint_names;
  std::vector<std::string> object_names;

  /// True when every sample has a label (and the trace has at least one sample).
  bool HasLabels() const;
  /// True when the trace carries state columns.
  bool HasState() const { return !joint_names.empty() || !object_names.empty(); }

  bool operator==(const Trace& other) const;
};

/// The column names of `form`, in file order (without state columns); `bowl_grip`: the minimal
/// form with its optional bowl_grip column (the full form always has it).
const std::vector<std::string>& TraceColumns(TraceForm form, bool bowl_grip = false);

/// True when `trace` carries the bowl_grip column: the full form, or a minimal trace with samples
/// whose bowl_grip is finite in every one.
bool HasBowlGrip(const Trace& trace);

/// The suffixes of an object's seven state columns, in order: x, y, z, qw, qx, qy, qz.
const std::vector<std::string>& ObjectPoseSuffixes();

/// Every column of `trace`: TraceColumns(trace.form, HasBowlGrip(trace)), then q_JOINT per joint
/// name, then obj_OBJECT_x .. obj_OBJECT_qz per object name.
std::vector<std::string> TraceColumnsOf(const Trace& trace);

}  // namespace rpd::trace
