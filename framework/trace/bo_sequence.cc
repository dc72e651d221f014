#include "framework/trace/bo_sequence.h"

#include <cmath>

#include <fmt/format.h>
#include <Eigen/Geometry>

namespace rpd::trace {
namespace {

bool SameDouble(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

long Mm(double metres) { return std::lround(metres * 1000.0); }

std::string FormatPoint(const Eigen::Vector3d& p) {
  return fmt::format("({},{},{})", Mm(p.x()), Mm(p.y()), Mm(p.z()));
}

}  // namespace

bool DemoBo::operator==(const DemoBo& o) const {
  return kind == o.kind && p_start_W == o.p_start_W && p_end_W == o.p_end_W &&
         SameDouble(yaw, o.yaw) && SameDouble(grip_width, o.grip_width) &&
         SameDouble(grip_counts, o.grip_counts) && first_sample == o.first_sample &&
         last_sample == o.last_sample && first_vector == o.first_vector &&
         last_vector == o.last_vector && group == o.group;
}

std::string SegmenterSource(std::string_view kind, std::string_view model) {
  if (model.empty()) return fmt::format("segmenter {}", kind);
  return fmt::format("segmenter {} ({})", kind, model);
}

bool IsValidBoSource(std::string_view source) {
  if (source == kGroundTruthSource || source == kScriptSource || source == kReviewSource) {
    return true;
  }
  constexpr std::string_view kPrefix = "segmenter ";
  return source.substr(0, kPrefix.size()) == kPrefix && source.size() > kPrefix.size() &&
         source[kPrefix.size()] != ' ';
}

bool BoSequence::FromSegmenter() const { return source.rfind("segmenter ", 0) == 0; }

void SetTraceOrigin(const Trace& trace, const std::string& trace_file, BoSequence* sequence) {
  sequence->trace = trace_file;
  sequence->scenario = trace.metadata.scenario;
  if (trace.metadata.sample_rate_hz > 0) {
    sequence->sample_rate_hz = trace.metadata.sample_rate_hz;
  } else {
    sequence->sample_rate_hz.reset();
  }
}

double ToolYaw(const Eigen::Vector4d& q_WT) {
  if (!q_WT.allFinite()) return 0.0;
  // the tool points down: turned back by pi about its x axis it is a pure rotation about world
  // z, whose angle is the heading of its x axis
  const Eigen::Quaterniond q(q_WT[0], q_WT[1], q_WT[2], q_WT[3]);
  const Eigen::Quaterniond upright =
      q.normalized() * Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX());
  const Eigen::Vector3d x = upright * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

std::string FormatBo(const DemoBo& bo) {
  if (bo.kind == BoKind::kGrip || bo.kind == BoKind::kUngrip) {
    const double counts = std::isfinite(bo.grip_counts) ? bo.grip_counts : 0.0;
    return fmt::format("{}({},({}))", BoName(bo.kind), FormatPoint(bo.p_end_W),
                       std::lround(counts));
  }
  return fmt::format("{}({},{})", BoName(bo.kind), FormatPoint(bo.p_start_W),
                     FormatPoint(bo.p_end_W));
}

std::string FormatBoSequence(const std::vector<DemoBo>& bos) {
  std::string out;
  for (size_t i = 0; i < bos.size(); ++i) {
    const DemoBo& bo = bos[i];
    const long start = bo.first_vector >= 0   ? bo.first_vector
                       : bo.first_sample >= 0 ? bo.first_sample
                                              : static_cast<long>(i);
    out += fmt::format("({} {}) {}\n", BoIndex(bo.kind), start, FormatBo(bo));
  }
  return out;
}

}  // namespace rpd::trace
