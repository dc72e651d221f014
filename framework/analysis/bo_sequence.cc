#include "framework/analysis/bo_sequence.h"

#include <cmath>
#include <limits>

#include "framework/core/error.h"

namespace rpd::analysis {
namespace {

using trace::BoKind;

bool IsGripperOp(BoKind k) { return k == BoKind::kGrip || k == BoKind::kUngrip; }

bool HasEvent(const BoSegment& s, const std::vector<int>& events) {
  for (int i = s.first; i <= s.last; ++i) {
    if (events[i] != 0) return true;
  }
  return false;
}

std::vector<BoSegment> Merge(const std::vector<BoSegment>& segments) {
  std::vector<BoSegment> out;
  for (const BoSegment& s : segments) {
    if (s.length() <= 0) continue;
    if (!out.empty() && out.back().kind == s.kind) {
      out.back().last = s.last;
    } else {
      out.push_back(s);
    }
  }
  return out;
}

}  // namespace

std::vector<BoSegment> SegmentsFromLabels(const std::vector<BoKind>& labels) {
  std::vector<BoSegment> out;
  for (int i = 0; i < static_cast<int>(labels.size()); ++i) {
    if (!out.empty() && out.back().kind == labels[i]) {
      out.back().last = i;
    } else {
      out.push_back({labels[i], i, i});
    }
  }
  return out;
}

std::vector<BoKind> LabelsFromSegments(const std::vector<BoSegment>& segments, int n) {
  std::vector<BoKind> labels;
  labels.reserve(n);
  for (const BoSegment& s : segments) {
    RPD_DEMAND(s.first == static_cast<int>(labels.size()) && s.last >= s.first,
               "segments do not tile the trace");
    for (int i = s.first; i <= s.last; ++i) labels.push_back(s.kind);
  }
  RPD_DEMAND(static_cast<int>(labels.size()) == n, "segments do not cover the trace");
  return labels;
}

std::vector<trace::DemoBo> InstantiateSegments(const FilteredTrace& filtered,
                                               const std::vector<BoSegment>& segments) {
  LabelsFromSegments(segments, static_cast<int>(filtered.vectors.size()));  // they tile it
  std::vector<trace::DemoBo> bos;
  for (const BoSegment& s : segments) {
    const FilteredVector& first = filtered.vectors[s.first];
    const FilteredVector& last = filtered.vectors[s.last];
    trace::DemoBo bo;
    bo.kind = s.kind;
    bo.p_start_W = s.first > 0 ? filtered.vectors[s.first - 1].p_WT : filtered.p_origin_W;
    bo.p_end_W = last.p_WT;
    bo.yaw = trace::ToolYaw(last.q_WT);
    bo.grip_width = last.grip_width;
    bo.grip_counts = last.grip_counts;
    bo.first_sample = first.sample;
    bo.last_sample = last.sample;
    bo.first_vector = s.first;
    bo.last_vector = s.last;
    bos.push_back(bo);
  }
  return bos;
}

std::vector<BoSegment> PostProcessLabels(const std::vector<BoKind>& labels,
                                         const std::vector<int>& grip_events, int min_run) {
  RPD_DEMAND(labels.size() == grip_events.size(), "PostProcessLabels: sizes differ");
  std::vector<BoSegment> segs = SegmentsFromLabels(labels);

  // 1. short runs between two runs of the same kind; gripper runs without an event
  bool changed = true;
  while (changed) {
    changed = false;
    for (size_t i = 0; i < segs.size(); ++i) {
      BoSegment& s = segs[i];
      const bool keep_op = IsGripperOp(s.kind) && HasEvent(s, grip_events);
      if (IsGripperOp(s.kind) && !keep_op && segs.size() > 1) {
        s.kind = i > 0 ? segs[i - 1].kind : segs[i + 1].kind;
        changed = true;
      } else if (i > 0 && i + 1 < segs.size() && s.length() < min_run && !keep_op &&
                 segs[i - 1].kind == segs[i + 1].kind) {
        s.kind = segs[i - 1].kind;
        changed = true;
      }
      if (changed) break;
    }
    segs = Merge(segs);
  }

  // 2-4. walk the BO graph with the gripper state
  std::vector<BoSegment> out;
  bool holding = false;
  for (BoSegment s : segs) {
    if (IsGripperOp(s.kind)) {
      s.kind = holding ? BoKind::kUngrip : BoKind::kGrip;
      if (!out.empty() && out.back().kind == BoKind::kTransfer && out.back().length() >= 2) {
        const int v = out.back().last;
        out.back().last = v - 1;
        out.push_back({BoKind::kApproach, v, v});
      }
      out.push_back(s);
      holding = !holding;
      continue;
    }
    if (s.kind == BoKind::kDepart && !out.empty() && out.back().kind == BoKind::kApproach) {
      BoSegment& a = out.back();
      // gripper-event vectors at the junction
      int start = a.last + 1;
      while (start - 1 >= a.first && grip_events[start - 1] != 0) --start;
      int end = a.last;
      while (end + 1 <= s.last && grip_events[end + 1] != 0) ++end;
      const bool found = end >= start;
      if (found || !holding) {
        const BoKind op = holding ? BoKind::kUngrip : BoKind::kGrip;
        if (!found) {
          if (a.length() >= 2) {
            start = end = a.last;
          } else if (s.length() >= 2) {
            start = end = s.first;
          } else {
            start = end = a.last;
          }
        }
        a.last = start - 1;
        if (a.length() <= 0) out.pop_back();
        out.push_back({op, start, end});
        holding = !holding;
        s.first = end + 1;
        if (s.length() <= 0) continue;
      }
    }
    out.push_back(s);
  }
  return Merge(out);
}

std::vector<BoSegment> ViterbiDecode(const Eigen::MatrixXd& log_scores, double switch_penalty) {
  RPD_DEMAND(log_scores.cols() == trace::kNumBoKinds, "ViterbiDecode needs 5 score columns");
  RPD_DEMAND(switch_penalty >= 0, "ViterbiDecode needs switch_penalty >= 0");
  const int n = static_cast<int>(log_scores.rows());
  if (n == 0) return {};
  constexpr int kStates = 8;
  const BoKind kind_of[kStates] = {BoKind::kTransfer, BoKind::kApproach, BoKind::kGrip,
                                   BoKind::kDepart,   BoKind::kTransfer, BoKind::kApproach,
                                   BoKind::kUngrip,   BoKind::kDepart};
  // predecessors of each state along the graph's edges
  const std::vector<std::vector<int>> from = {{7}, {0}, {1}, {2, 5}, {3}, {4}, {5}, {6}};
  const double kNone = -std::numeric_limits<double>::infinity();
  Eigen::MatrixXd best = Eigen::MatrixXd::Constant(n, kStates, kNone);
  Eigen::MatrixXi back = Eigen::MatrixXi::Constant(n, kStates, -1);
  best(0, 0) = log_scores(0, trace::BoIndex(kind_of[0]));
  best(0, 1) = log_scores(0, trace::BoIndex(kind_of[1]));
  for (int t = 1; t < n; ++t) {
    for (int s = 0; s < kStates; ++s) {
      double b = best(t - 1, s);
      int arg = s;
      for (int p : from[s]) {
        const double v = best(t - 1, p) - switch_penalty;
        if (v > b) {
          b = v;
          arg = p;
        }
      }
      if (b == kNone) continue;
      best(t, s) = b + log_scores(t, trace::BoIndex(kind_of[s]));
      back(t, s) = arg;
    }
  }
  int state = -1;
  for (int s : {7, 0}) {
    if (best(n - 1, s) > kNone && (state < 0 || best(n - 1, s) > best(n - 1, state))) state = s;
  }
  if (state < 0) best.row(n - 1).maxCoeff(&state);
  std::vector<BoKind> labels(n);
  for (int t = n - 1; t >= 0; --t) {
    labels[t] = kind_of[state];
    if (t > 0) state = back(t, state);
  }
  return SegmentsFromLabels(labels);
}

}  // namespace rpd::analysis
