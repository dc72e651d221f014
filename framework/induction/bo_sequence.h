#pragma once

// The input of the induction is a trace::BoSequence (framework/trace/bo_sequence.h: one
// trace::DemoBo per instantiated basic operation, seed Figure 8), made by a segmenter
// (analysis::Segment) or here, without one:
//  - from a scenario's demonstration script (GroundTruthFromScenario): each manipulation becomes
//    transfer -> approach -> grip -> depart -> transfer -> approach -> ungrip -> depart, with
//    frames from the object's and the target's positions, the tool pointing down;
//  - from a trace's ground-truth labels (GroundTruthFromTrace): runs of equal (label, group);
//  - from a trace and corrected spans (SequenceFromSpans: after a segmentation review).
// ReviewItems is what the segmentation review shows of a sequence.

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "framework/dialog/question.h"
#include "framework/trace/bo_sequence.h"
#include "framework/trace/trace.h"
#include "framework/world/scenario.h"

namespace rpd::induction {

/// The gripper encoder's linear map between jaw width (metres) and counts. Defaults: the seed's
/// readings, ~4939 counts open at 80 mm and 2692 closed on its 18 mm cylinder.
struct GripperEncoder {
  double open_width = 0.08;
  double open_counts = 4939.0;
  double closed_width = 0.018;
  double closed_counts = 2692.0;
  double Counts(double width) const;
  double Width(double counts) const;
};

struct GroundTruthOptions {
  /// TCP height above the object's base at the grip, as a fraction of the object's height.
  double grasp_height_fraction = 0.5;
  /// Length of approaches and departs (vertical, metres; the seed's Figure 8: ~27 mm).
  double approach_distance = 0.03;
  GripperEncoder encoder;
};

/// The ground-truth BO sequence of a scenario's script (source "script", the scenario's name),
/// applied to a copy of its initial world (world::PickAndPlace moves each object to
/// ManipulationTarget). Throws rpd::DataError when a manipulation cannot be carried out on the
/// world model (its reason in the message).
trace::BoSequence GroundTruthFromScenario(const world::Scenario& scenario,
                                          const GroundTruthOptions& options = {});

/// The ground-truth BO sequence of a labelled trace (source "ground_truth", the trace's scenario
/// and rate; no trace file: the caller's to set): one BO per run of samples with equal (label,
/// group), instantiated as SequenceFromSpans does, with the run's group. Throws rpd::DataError
/// when a sample has no label.
trace::BoSequence GroundTruthFromTrace(const trace::Trace& trace);

/// The BOs of given kinds and spans of samples of `trace` (used after a segmentation review
/// corrected the spans): start = the TCP where the previous BO ended (the span's first sample for
/// the first BO), end = the TCP at the span's last sample, yaw (trace::ToolYaw), grip counts and
/// width at the span's last sample; no vector span, no group. Throws rpd::DataError when a span is
/// empty, out of range or does not follow the previous one.
std::vector<trace::DemoBo> SequenceFromSpans(const trace::Trace& trace,
                                             const std::vector<trace::BoKind>& kinds,
                                             const std::vector<std::pair<int, int>>& spans);

/// The BOs as the segmentation review shows them: kind and raw sample span.
std::vector<dialog::ReviewItem> ReviewItems(const std::vector<trace::DemoBo>& bos);

}  // namespace rpd::induction
