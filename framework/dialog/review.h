#pragma once

// The segmentation review as a person does it on the seed's Figure 9 (the trace plot with the BO
// boundaries drawn in): the proposed BO sequence is compared with the true one by the order and
// kinds of its BOs and by the position of each boundary, within a tolerance, and corrected with
// the fewest edits. An edit is one of
//  - relabel BO i (give it another kind),
//  - delete BO i (its samples go to the BO before it; the first BO's to the one after it),
//  - insert a BO of a kind over a span of samples before BO i (the BOs beside it are cut or
//    stretched to meet it),
//  - move boundary b (b < n: the first sample of BO b, and the last sample of the BO before it
//    with it; b = n: the last sample of the last BO).
// A sequence of n BOs has n + 1 boundaries: the first sample of each BO and the last sample of the
// last one. Boundaries within the tolerance of the true ones are accepted as proposed.
//
// Edits refer to the proposal's BOs and boundaries (0-based in memory, shown 1-based) and form a
// set: ApplyEdits gives the same result whatever their order (inserts at one position keep theirs).

#include <array>
#include <string>
#include <vector>

#include "framework/core/yaml_archive.h"
#include "framework/dialog/question.h"

namespace rpd::dialog {

/// "relabel", "insert", "delete", "move" (the names in files and metrics).
std::string_view EditKindName(EditKind kind);

/// The edit as a person reads it, 1-based: "relabel 3 grip", "delete 2", "insert 4 approach 10
/// 20", "move 5 123" (the start of BO 5 to sample 123), "move end 400".
std::string FormatEdit(const SegmentationEdit& edit, int proposal_size);

/// The proposal `items` after `edits`. The result tiles like the proposal: a BO ends where the
/// next begins, except where the proposal's own gap between two BOs is left untouched. Throws
/// rpd::DataError naming the edit ("segmentation edit 2 (move 3 40): ...") for an index out of
/// range, a BO edited twice the same way, an edit of a deleted BO, an insert with an empty span,
/// and a result that is not in order (a BO left empty or overlapping the next).
std::vector<ReviewItem> ApplyEdits(const std::vector<ReviewItem>& items,
                                   const std::vector<SegmentationEdit>& edits);

/// The boundary tolerance in samples: floor(tolerance_s * rate_hz); 0 when the rate is unknown
/// (<= 0).
int ToleranceSamples(double tolerance_s, double rate_hz);

/// The fewest edits that make `proposal` acceptable against `truth` (the same kinds in the same
/// order, every boundary within `tolerance` samples of the true one); empty when it already is.
/// A person sees a boundary where the movement changes: a proposed BO may start anywhere in the
/// gap after the previous proposed BO (samples no BO covers are the standstills the filter
/// dropped), the first anywhere from sample 0, and the sequence's end anywhere from the last BO's
/// last sample to the end of the trace (the truth's end); the boundary is accepted when any of
/// those samples is within the tolerance, and stays where proposed.
/// Each relabel, insert, delete and move costs one. Boundaries are accepted only where they keep
/// the result in order (strictly after the previous true BO's start, not after the true BO's
/// last sample); inserts and moves put boundaries on the true samples. Exact (an alignment of the
/// two sequences by dynamic programming in a diagonal band that is widened until it provably
/// holds the optimum, the widened run keeping only cells whose cost plus a lower bound of the
/// rest is within the first run's cost): O((n + m) * d) for d edits. An empty truth accepts
/// anything.
std::vector<SegmentationEdit> ReviewEdits(const std::vector<ReviewItem>& proposal,
                                          const std::vector<ReviewItem>& truth, int tolerance);

namespace internal {
/// ReviewEdits over the whole (n + 1) x (m + 1) table, without the band and without pruning:
/// the reference its fast path must match edit for edit (tests only; O(n * m)).
std::vector<SegmentationEdit> ReviewEditsFullTable(const std::vector<ReviewItem>& proposal,
                                                   const std::vector<ReviewItem>& truth,
                                                   int tolerance);
}  // namespace internal

/// Edits by kind, indexed by EditKind.
using EditCounts = std::array<int, kEditKinds>;
EditCounts CountEdits(const std::vector<SegmentationEdit>& edits);

/// The time a person spends on a review, by the keystroke-level model (Card, Moran and Newell
/// 1983: M = 1.35 s mental preparation, P = 1.1 s pointing, B = 0.1 s a button press or
/// release, K = 0.28 s a key): checking one BO on the plot is one M; relabelling is M + P + BB
/// (click the BO) + P + BB (pick the kind from a menu); deleting M + P + BB + K; moving a
/// boundary M + P + B (grab) + P + B (drop); inserting M + P + B + P + B (drag out the span) + P
/// + BB (pick the kind).
struct ReviewCost {
  double check_s = 1.35;
  double relabel_s = 3.95;
  double insert_s = 5.05;
  double delete_s = 2.93;
  double move_s = 3.75;
  template <class Archive>
  void Serialize(Archive* a) {
    const core::Range r{0.0, 3600.0};
    a->Visit("check_s", &check_s, r, core::Doc{"seconds to check one proposed BO on the plot"});
    a->Visit("relabel_s", &relabel_s, r, core::Doc{"seconds per relabel"});
    a->Visit("insert_s", &insert_s, r, core::Doc{"seconds per inserted BO"});
    a->Visit("delete_s", &delete_s, r, core::Doc{"seconds per deleted BO"});
    a->Visit("move_s", &move_s, r, core::Doc{"seconds per moved boundary"});
  }
};

/// check_s per proposed BO plus each edit's time.
double ReviewTimeSeconds(const ReviewCost& cost, int proposal_size, const EditCounts& edits);

/// The review's settings in an experiment config (`review:`).
struct ReviewOptions {
  /// Seconds of the trace within which a proposed boundary is accepted. Default 0.3 s (3 samples
  /// at the default 10 Hz): the seed's Figure 9 plots a whole demonstration (tens of seconds) on
  /// one plot, where 0.3 s is under 1 % of its width, closer than a person places a boundary by
  /// eye; it also spans the still samples the filter removes around a gripper event, so a boundary
  /// the segmenter put on the next moving sample is not a correction.
  double boundary_tolerance = 0.3;
  ReviewCost cost;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("boundary_tolerance", &boundary_tolerance, core::Range{0.0, 60.0},
             core::Doc{"seconds of the trace within which a proposed BO boundary is accepted"});
    a->Visit("cost", &cost, core::Doc{"seconds a person spends per review step (KLM)"});
  }
};

}  // namespace rpd::dialog
