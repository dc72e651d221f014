#include "framework/trace/trace.h"

#include <algorithm>
#include <cmath>

namespace rpd::trace {
namespace {

// NaN-aware equality: two absent (NaN) values compare equal.
bool SameValue(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

}  // namespace

bool TraceSample::operator==(const TraceSample& other) const {
  if (!SameValue(t, other.t) || !SameValue(bowl_grip, other.bowl_grip) ||
      !SameValue(grip_width, other.grip_width) || !SameValue(grip_counts, other.grip_counts)) {
    return false;
  }
  for (int i = 0; i < 6; ++i) {
    if (!SameValue(bowl[i], other.bowl[i])) return false;
  }
  for (int i = 0; i < 3; ++i) {
    if (!SameValue(p_WT[i], other.p_WT[i])) return false;
  }
  for (int i = 0; i < 4; ++i) {
    if (!SameValue(q_WT[i], other.q_WT[i])) return false;
  }
  return label == other.label && group == other.group && joint_positions == other.joint_positions &&
         object_poses == other.object_poses;
}

bool TraceMetadata::operator==(const TraceMetadata& other) const {
  return scenario == other.scenario && seed == other.seed && profile == other.profile &&
         robot == other.robot && sample_rate_hz == other.sample_rate_hz &&
         setpoint_rate_hz == other.setpoint_rate_hz && versions == other.versions &&
         extra == other.extra;
}

bool Trace::HasLabels() const {
  if (samples.empty()) return false;
  for (const TraceSample& s : samples) {
    if (!s.label) return false;
  }
  return true;
}

bool Trace::operator==(const Trace& other) const {
  return form == other.form && samples == other.samples && metadata == other.metadata &&
         joint_names == other.joint_names && object_names == other.object_names;
}

const std::vector<std::string>& TraceColumns(TraceForm form, bool bowl_grip) {
  static const std::vector<std::string> kFull = {
      "t",         "bowl_x",     "bowl_y",      "bowl_z", "bowl_rx", "bowl_ry", "bowl_rz",
      "bowl_grip", "tcp_x",      "tcp_y",       "tcp_z",  "tcp_qw",  "tcp_qx",  "tcp_qy",
      "tcp_qz",    "grip_width", "grip_counts", "label",  "group"};
  static const std::vector<std::string> kMinimal = {"t",       "bowl_x",  "bowl_y",     "bowl_z",
                                                    "bowl_rx", "bowl_ry", "bowl_rz",    "tcp_x",
                                                    "tcp_y",   "tcp_z",   "grip_counts"};
  static const std::vector<std::string> kMinimalBowlGrip = {
      "t",       "bowl_x",    "bowl_y", "bowl_z", "bowl_rx", "bowl_ry",
      "bowl_rz", "bowl_grip", "tcp_x",  "tcp_y",  "tcp_z",   "grip_counts"};
  if (form == TraceForm::kFull) return kFull;
  return bowl_grip ? kMinimalBowlGrip : kMinimal;
}

bool HasBowlGrip(const Trace& trace) {
  if (trace.form == TraceForm::kFull) return true;
  if (trace.samples.empty()) return false;
  return std::all_of(trace.samples.begin(), trace.samples.end(),
                     [](const TraceSample& s) { return std::isfinite(s.bowl_grip); });
}

const std::vector<std::string>& ObjectPoseSuffixes() {
  static const std::vector<std::string> kSuffixes = {"x", "y", "z", "qw", "qx", "qy", "qz"};
  return kSuffixes;
}

std::vector<std::string> TraceColumnsOf(const Trace& trace) {
  std::vector<std::string> columns = TraceColumns(trace.form, HasBowlGrip(trace));
  for (const std::string& j : trace.joint_names) columns.push_back("q_" + j);
  for (const std::string& o : trace.object_names) {
    for (const std::string& s : ObjectPoseSuffixes()) columns.push_back("obj_" + o + "_" + s);
  }
  return columns;
}

}  // namespace rpd::trace
