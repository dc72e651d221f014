#include "framework/induction/bo_sequence.h"

#include <cmath>

#include <fmt/format.h>

#include "framework/core/error.h"
#include "framework/world/manipulation.h"
#include "framework/world/relations.h"

namespace rpd::induction {
namespace {

using trace::BoKind;
using trace::DemoBo;

DemoBo Motion(BoKind kind, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double yaw,
              double counts, double width, int group) {
  DemoBo bo;
  bo.kind = kind;
  bo.p_start_W = a;
  bo.p_end_W = b;
  bo.yaw = yaw;
  bo.grip_counts = counts;
  bo.grip_width = width;
  bo.group = group;
  return bo;
}

}  // namespace

double GripperEncoder::Counts(double width) const {
  const double slope = (open_counts - closed_counts) / (open_width - closed_width);
  return closed_counts + slope * (width - closed_width);
}

double GripperEncoder::Width(double counts) const {
  const double slope = (open_width - closed_width) / (open_counts - closed_counts);
  return closed_width + slope * (counts - closed_counts);
}

trace::BoSequence GroundTruthFromScenario(const world::Scenario& scenario,
                                          const GroundTruthOptions& options) {
  world::World w = scenario.world;
  trace::BoSequence sequence;
  sequence.source = trace::kScriptSource;
  sequence.scenario = scenario.name();
  std::vector<DemoBo>& out = sequence.bos;
  Eigen::Vector3d tcp = w.manipulator().X_WT.position;
  const double open = w.manipulator().max_opening;
  const double open_counts = options.encoder.Counts(open);
  const Eigen::Vector3d up(0, 0, options.approach_distance);
  for (size_t k = 0; k < scenario.script().size(); ++k) {
    const auto& m = scenario.script()[k];
    const int g = static_cast<int>(k);
    const world::Object& obj = w.GetObject(m.object);
    const double h = obj.shape.Height();
    const double yaw = world::YawOf(obj.X_WO);
    const Eigen::Vector3d lift(0, 0, options.grasp_height_fraction * h);
    const Eigen::Vector3d grasp = obj.X_WO.position + lift;
    const world::Pose target = world::ManipulationTarget(w, m);
    const double target_yaw = world::YawOf(target);
    const Eigen::Vector3d place = target.position + lift;
    const Eigen::Quaterniond q_tool = world::Pose::ToolDown(grasp, yaw).rotation;
    const double width = world::WidthAlong(obj.shape, obj.X_WO, q_tool * Eigen::Vector3d::UnitY());
    const double counts = options.encoder.Counts(width);
    out.push_back(Motion(BoKind::kTransfer, tcp, grasp + up, yaw, open_counts, open, g));
    out.push_back(Motion(BoKind::kApproach, grasp + up, grasp, yaw, open_counts, open, g));
    out.push_back(Motion(BoKind::kGrip, grasp, grasp, yaw, counts, width, g));
    out.push_back(Motion(BoKind::kDepart, grasp, grasp + up, yaw, counts, width, g));
    out.push_back(Motion(BoKind::kTransfer, grasp + up, place + up, target_yaw, counts, width, g));
    out.push_back(Motion(BoKind::kApproach, place + up, place, target_yaw, counts, width, g));
    out.push_back(Motion(BoKind::kUngrip, place, place, target_yaw, open_counts, open, g));
    out.push_back(Motion(BoKind::kDepart, place, place + up, target_yaw, open_counts, open, g));
    tcp = place + up;
    world::PickAndPlaceOptions pp;
    pp.grasp_height_fraction = options.grasp_height_fraction;
    const auto result = world::PickAndPlace(w, m.object, target, pp);
    if (!result.ok) {
      throw DataError(fmt::format("scenario {}: manipulation {} ({}): {}", scenario.name(), k + 1,
                                  m.object, result.reason));
    }
  }
  return sequence;
}

trace::BoSequence GroundTruthFromTrace(const trace::Trace& trace) {
  // runs of equal (label, group)
  std::vector<BoKind> kinds;
  std::vector<std::pair<int, int>> spans;
  std::vector<int> groups;
  const auto& s = trace.samples;
  size_t i = 0;
  while (i < s.size()) {
    if (!s[i].label) {
      throw DataError(
          fmt::format("trace sample {} (t = {} s): expected a ground-truth label; got "
                      "none",
                      i, s[i].t));
    }
    size_t j = i;
    while (j + 1 < s.size() && s[j + 1].label == s[i].label && s[j + 1].group == s[i].group) ++j;
    kinds.push_back(*s[i].label);
    spans.emplace_back(static_cast<int>(i), static_cast<int>(j));
    groups.push_back(s[i].group.value_or(-1));
    i = j + 1;
  }
  trace::BoSequence sequence;
  sequence.source = trace::kGroundTruthSource;
  trace::SetTraceOrigin(trace, "", &sequence);
  sequence.bos = SequenceFromSpans(trace, kinds, spans);
  for (size_t k = 0; k < groups.size(); ++k) sequence.bos[k].group = groups[k];
  return sequence;
}

std::vector<DemoBo> SequenceFromSpans(const trace::Trace& trace, const std::vector<BoKind>& kinds,
                                      const std::vector<std::pair<int, int>>& spans) {
  RPD_DEMAND(kinds.size() == spans.size(), "kinds and spans differ in size");
  std::vector<DemoBo> out;
  const int n = static_cast<int>(trace.samples.size());
  int previous_last = -1;
  for (size_t k = 0; k < kinds.size(); ++k) {
    const auto [first, last] = spans[k];
    if (first < 0 || last < first || last >= n || first <= previous_last) {
      throw DataError(
          fmt::format("BO {}: expected a span of samples in [{}, {}] after the "
                      "previous one; got [{}, {}]",
                      k + 1, previous_last + 1, n - 1, first, last));
    }
    const auto& a = trace.samples[first];
    const auto& b = trace.samples[last];
    DemoBo bo;
    bo.kind = kinds[k];
    bo.p_start_W = out.empty() ? a.p_WT : out.back().p_end_W;
    bo.p_end_W = b.p_WT;
    bo.yaw = trace::ToolYaw(b.q_WT);
    bo.grip_counts = b.grip_counts;
    bo.grip_width = b.grip_width;
    bo.first_sample = first;
    bo.last_sample = last;
    out.push_back(bo);
    previous_last = last;
  }
  return out;
}

std::vector<dialog::ReviewItem> ReviewItems(const std::vector<DemoBo>& bos) {
  std::vector<dialog::ReviewItem> out;
  for (const DemoBo& bo : bos) out.push_back({bo.kind, bo.first_sample, bo.last_sample});
  return out;
}

}  // namespace rpd::induction
