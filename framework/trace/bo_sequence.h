#pragma once

// The demonstrated BO sequence (DESIGN.md sections 1, 8 and 10): the value the analysis hands to
// the induction, and the seed's Figure 8 text of it. One DemoBo per instantiated basic operation
// of a demonstration, with everything the induction needs (kind, TCP frames, tool yaw, gripper)
// and where it lies in the trace; a BoSequence adds where the BOs came from. Files:
// bo_sequence_io.h (Serialize below is their schema).
//
// Made by analysis::Segment (a segmenter), induction::GroundTruthFromTrace (a trace's labels),
// induction::GroundTruthFromScenario (a scenario's script) and induction::SequenceFromSpans (after
// a segmentation review); taken by induction::Induce and execution's direct repetition.

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "framework/core/yaml_archive.h"
#include "framework/trace/bo_kind.h"
#include "framework/trace/trace.h"

namespace rpd::trace {

/// One instantiated basic operation of a demonstration (seed Figure 8).
struct DemoBo {
  BoKind kind = BoKind::kTransfer;
  /// TCP position at the start and at the end of the BO (metres, world frame). The start is where
  /// the previous BO ended (for the first BO: the TCP at its own first sample).
  Eigen::Vector3d p_start_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_end_W = Eigen::Vector3d::Zero();
  /// Tool yaw about world z at the end (radians, [-pi, pi]; the tool points down). 0 when the
  /// trace has no orientation (the minimal recorded form).
  double yaw = 0.0;
  /// Jaw width (metres) and gripper encoder (counts) at the end; NaN when unknown.
  double grip_width = std::numeric_limits<double>::quiet_NaN();
  double grip_counts = std::numeric_limits<double>::quiet_NaN();
  /// Span in raw trace samples (inclusive); -1 when the BO did not come from a trace.
  int first_sample = -1;
  int last_sample = -1;
  /// Span in filtered vectors (inclusive, the "start vector in filtered trace" of Figure 8); -1
  /// when the BO did not come from a segmenter.
  int first_vector = -1;
  int last_vector = -1;
  /// Ground-truth object group (0-based); -1 when unknown.
  int group = -1;

  /// Field by field; NaN equals NaN.
  bool operator==(const DemoBo& other) const;

  /// The BO file's entry (bo_sequence_io.h): unknown values (NaN, -1) are absent keys.
  template <class Archive>
  void Serialize(Archive* a);
};

/// The sources a BoSequence names (`source`), besides "segmenter KIND (MODEL)".
inline constexpr const char* kGroundTruthSource = "ground_truth";
inline constexpr const char* kScriptSource = "script";
inline constexpr const char* kReviewSource = "review";

/// "segmenter KIND (MODEL)": the source of a segmenter's sequence; `model` names the model (its
/// file and hash, say), empty: "segmenter KIND".
std::string SegmenterSource(std::string_view kind, std::string_view model = {});

/// True for "ground_truth", "script", "review" and "segmenter KIND..." (KIND non-empty).
bool IsValidBoSource(std::string_view source);

/// A demonstration's BO sequence and where it came from.
struct BoSequence {
  std::vector<DemoBo> bos;
  /// How the BOs were obtained: "segmenter KIND (MODEL)", "ground_truth" (a trace's labels),
  /// "script" (a scenario's demonstration script) or "review" (corrected in the segmentation
  /// review).
  std::string source;
  /// The trace file the BOs lie in (empty: none). In memory a path usable from the current
  /// directory; in a BO file relative to the file's folder (ReadBoSequence / WriteBoSequence
  /// convert).
  std::string trace;
  /// The demonstration's scenario (its name; empty when unknown).
  std::string scenario;
  /// Sampling rate of the trace, Hz; nullopt when unknown.
  std::optional<double> sample_rate_hz;

  /// True when `source` is a segmenter's (the induction then starts with the segmentation
  /// review).
  bool FromSegmenter() const;

  bool operator==(const BoSequence& other) const = default;

  /// The BO file (bo_sequence_io.h).
  template <class Archive>
  void Serialize(Archive* a);
};

/// The scenario and sample rate of `trace` (its sidecar; a rate of 0 is unknown) and
/// `trace_file` as the origin of `sequence`.
void SetTraceOrigin(const Trace& trace, const std::string& trace_file, BoSequence* sequence);

/// The tool yaw about world z (radians, (-pi, pi]) of a tool-down orientation q_WT (w, x, y, z):
/// the heading of the tool's x axis. 0 when q_WT is not finite (a minimal trace).
double ToolYaw(const Eigen::Vector4d& q_WT);

/// The seed's Figure 8 text of one BO, millimetres and counts rounded to integers (half away
/// from zero): "transfer((220,92,378),(220,223,402))", "grip((220,223,429),(2692))"; unknown
/// counts print as 0.
std::string FormatBo(const DemoBo& bo);

/// The whole sequence, one BO a line, each prefixed "(ID START) " as in Figure 8: ID = BoIndex
/// (the seed's BO identifier), START = the first filtered vector (else the first raw sample, else
/// the BO's 0-based position in the sequence): "(0 2) transfer((220,92,378),(220,223,402))\n".
std::string FormatBoSequence(const std::vector<DemoBo>& bos);

/// The BO file's format name and version.
inline constexpr const char* kBoSequenceFormat = "rpd-bo-sequence";
inline constexpr int kBoSequenceFormatVersion = 1;

// ---- the file schema (bo_sequence_io.h)

namespace internal {
inline constexpr double kMaxCoordinate = 1e3;  // metres: a bound that rejects infinity
template <class Archive, typename T>
void VisitKnown(Archive* a, std::string_view key, T* value, T unknown, const core::Range& range,
                const core::Doc& doc) {
  std::optional<T> v;
  if (!a->reading() && !(*value == unknown || (std::is_floating_point_v<T> && *value != *value))) {
    v = *value;
  }
  a->Visit(key, &v, range, doc);
  if (a->reading()) *value = v.value_or(unknown);
}
}  // namespace internal

template <class Archive>
void DemoBo::Serialize(Archive* a) {
  using core::Doc;
  using core::Range;
  using core::Required;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  constexpr int kMaxIndex = std::numeric_limits<int>::max();
  std::string name(BoName(kind));
  a->Visit("kind", &name, Required{}, core::OneOf{BoNames()}, Doc{"the BO"});
  if (a->reading()) kind = *ParseBoKind(name);
  const Range coordinate{-internal::kMaxCoordinate, internal::kMaxCoordinate};
  a->Visit("start", &p_start_W, Required{}, coordinate,
           Doc{"TCP position at the start, metres (world frame): where the previous BO ended"});
  a->Visit("end", &p_end_W, Required{}, coordinate, Doc{"TCP position at the end, metres"});
  a->Visit("yaw", &yaw, Range{-std::numbers::pi, std::numbers::pi},
           Doc{"tool yaw about world z at the end, radians (tool down)"});
  internal::VisitKnown(a, "grip_width", &grip_width, kNaN, Range{0.0, 10.0},
                       Doc{"jaw width at the end, metres; absent: unknown"});
  internal::VisitKnown(a, "grip_counts", &grip_counts, kNaN, Range{-1e9, 1e9},
                       Doc{"gripper encoder at the end, counts; absent: unknown"});
  const Range index{0, static_cast<double>(kMaxIndex)};
  internal::VisitKnown(a, "first_sample", &first_sample, -1, index,
                       Doc{"first raw trace sample (0-based); absent: not from a trace"});
  internal::VisitKnown(a, "last_sample", &last_sample, -1, index,
                       Doc{"last raw trace sample (inclusive)"});
  internal::VisitKnown(a, "first_vector", &first_vector, -1, index,
                       Doc{"first filtered vector (0-based); absent: not from a segmenter"});
  internal::VisitKnown(a, "last_vector", &last_vector, -1, index,
                       Doc{"last filtered vector (inclusive)"});
  internal::VisitKnown(a, "group", &group, -1, index,
                       Doc{"ground-truth object group (0-based); absent: unknown"});
  if (!a->reading()) return;
  // each span complete and in order
  for (const auto& [first, last, what] : {std::tuple{first_sample, last_sample, "sample"},
                                          std::tuple{first_vector, last_vector, "vector"}}) {
    const std::string first_key = std::string("first_") + what;
    const std::string last_key = std::string("last_") + what;
    if ((first < 0) != (last < 0)) {
      a->Fail(first < 0 ? first_key : last_key,
              fmt::format("required key is missing (given {})", first < 0 ? last_key : first_key));
    }
    if (last < first) {
      a->Fail(last_key,
              fmt::format("expected a {} >= {} {}; got {}", what, first_key, first, last));
    }
  }
}

template <class Archive>
void BoSequence::Serialize(Archive* a) {
  using core::Doc;
  using core::Required;
  std::string format = kBoSequenceFormat;
  int version = kBoSequenceFormatVersion;
  a->Visit("format", &format, Required{}, core::OneOf{{kBoSequenceFormat}},
           Doc{"file format name"});
  a->Visit("format_version", &version, Required{}, Doc{"file format version"});
  if (a->reading() && version != kBoSequenceFormatVersion) {
    a->Fail("format_version",
            fmt::format("expected {}; got {}", kBoSequenceFormatVersion, version));
  }
  a->Visit("source", &source, Required{},
           Doc{"segmenter KIND (MODEL), ground_truth, script or review"});
  if (a->reading() && !IsValidBoSource(source)) {
    a->Fail("source", fmt::format("expected 'segmenter KIND ...', ground_truth, script or review; "
                                  "got '{}'",
                                  source));
  }
  std::optional<std::string> scenario_name, trace_file;
  if (!scenario.empty()) scenario_name = scenario;
  if (!trace.empty()) trace_file = trace;
  a->Visit("scenario", &scenario_name, Doc{"the demonstration's scenario"});
  a->Visit("trace", &trace_file,
           Doc{"the trace file the BOs lie in, relative to this file's folder"});
  if (a->reading()) {
    scenario = scenario_name.value_or("");
    trace = trace_file.value_or("");
  }
  a->Visit("sample_rate_hz", &sample_rate_hz, core::Range{1e-9, 1e9},
           Doc{"sampling rate of the trace, Hz"});
  a->Visit("bos", &bos, Required{}, Doc{"the BOs in demonstration order"});
}

}  // namespace rpd::trace
