#include "framework/trace/reviewed.h"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/trace/bo_sequence_io.h"
#include "framework/trace/trace_io.h"

namespace rpd::trace {
namespace {

std::string Point(const Eigen::Vector3d& p) {
  return fmt::format("({}, {}, {})", FormatNumber(p.x()), FormatNumber(p.y()), FormatNumber(p.z()));
}

std::string PathOf(const BoTraceMismatch& m) {
  if (m.bo < 0) return m.key;
  return m.key.empty() ? fmt::format("bos[{}]", m.bo) : fmt::format("bos[{}].{}", m.bo, m.key);
}

}  // namespace

std::optional<BoTraceMismatch> FindBoTraceMismatch(const BoSequence& bos, const Trace& trace,
                                                   std::string_view trace_name) {
  const int n = static_cast<int>(trace.samples.size());
  if (bos.bos.empty()) return BoTraceMismatch{-1, "bos", "expected at least one BO; got none"};
  if (n == 0) {
    return BoTraceMismatch{-1, "trace",
                           fmt::format("expected a trace with samples; {} has none", trace_name)};
  }
  const std::string& scenario = trace.metadata.scenario;
  if (!bos.scenario.empty() && !scenario.empty() && bos.scenario != scenario) {
    return BoTraceMismatch{-1, "scenario",
                           fmt::format("expected '{}' (the scenario of {}); got '{}'", scenario,
                                       trace_name, bos.scenario)};
  }
  const double rate = trace.metadata.sample_rate_hz;
  if (bos.sample_rate_hz && rate > 0 && std::abs(*bos.sample_rate_hz - rate) > 1e-9 * rate) {
    return BoTraceMismatch{
        -1, "sample_rate_hz",
        fmt::format("expected {} (the sample rate of {}); got {}", FormatNumber(rate), trace_name,
                    FormatNumber(*bos.sample_rate_hz))};
  }
  for (size_t k = 0; k < bos.bos.size(); ++k) {
    const DemoBo& bo = bos.bos[k];
    const int i = static_cast<int>(k);
    if (bo.first_sample < 0) {
      return BoTraceMismatch{
          i, "",
          fmt::format("expected a sample span (first_sample, last_sample) in {}; got none",
                      trace_name)};
    }
    if (bo.last_sample >= n) {
      return BoTraceMismatch{i, "last_sample",
                             fmt::format("expected a sample of {} (0 to {}); got {}", trace_name,
                                         n - 1, bo.last_sample)};
    }
    const Eigen::Vector3d& p = trace.samples[bo.last_sample].p_WT;
    const double d = (bo.p_end_W - p).norm();
    if (!(d <= kBoTraceEndTolerance)) {
      return BoTraceMismatch{
          i, "end",
          fmt::format("expected the TCP of {} at sample {}, {}, within {} m; got {}, {} m away "
                      "(not the same demonstration?)",
                      trace_name, bo.last_sample, Point(p), FormatNumber(kBoTraceEndTolerance),
                      Point(bo.p_end_W), FormatNumber(std::round(d * 1e4) / 1e4))};
    }
  }
  return std::nullopt;
}

Trace LabelTraceFromBos(const Trace& trace, const BoSequence& bos) {
  if (const auto m = FindBoTraceMismatch(bos, trace, "the trace")) {
    throw DataError(fmt::format("{}: {}", PathOf(*m), m->message));
  }
  Trace out = trace;
  const auto group_of = [](const DemoBo& bo) {
    return bo.group >= 0 ? std::optional<int>(bo.group) : std::nullopt;
  };
  int i = 0;
  const int n = static_cast<int>(out.samples.size());
  for (const DemoBo& bo : bos.bos) {
    // the gap before the BO (and its own span) take its kind
    for (; i <= bo.last_sample; ++i) {
      out.samples[i].label = bo.kind;
      out.samples[i].group = group_of(bo);
    }
  }
  for (; i < n; ++i) {
    out.samples[i].label = bos.bos.back().kind;
    out.samples[i].group = group_of(bos.bos.back());
  }
  return out;
}

ReviewedTrace ReadReviewedTrace(const std::string& bos_path) {
  const std::string text = core::ReadFile(bos_path);
  ReviewedTrace r;
  r.bos_file = bos_path;
  r.bos = ParseBoSequenceFile(text, bos_path);
  const auto fail = [&](const BoTraceMismatch& m) {
    // located through the nodes of a second parse (the text parsed once already)
    const YAML::Node root = YAML::Load(text);
    YAML::Node at = root;
    if (m.bo >= 0) {
      at = root["bos"][m.bo];
      if (!m.key.empty() && at[m.key]) at = at[m.key];
    } else if (root[m.key]) {
      at = root[m.key];
    }
    const YAML::Mark mark = at.Mark();
    throw DataError(fmt::format("{}: {}: {}",
                                FormatLocation(bos_path, mark.line + 1, mark.column + 1), PathOf(m),
                                m.message));
  };
  if (r.bos.trace.empty()) {
    fail({-1, "trace", "expected the trace file the BOs lie in (to label it with them); got none"});
  }
  const std::filesystem::path trace(r.bos.trace);
  r.trace_file =
      trace.is_relative()
          ? (std::filesystem::path(bos_path).parent_path() / trace).lexically_normal().string()
          : r.bos.trace;
  r.bos.trace = r.trace_file;
  if (!std::filesystem::is_regular_file(r.trace_file)) {
    fail({-1, "trace", fmt::format("expected a trace file; {} is none", r.trace_file)});
  }
  const Trace raw = ReadTrace(r.trace_file);
  if (const auto m = FindBoTraceMismatch(r.bos, raw, r.trace_file)) fail(*m);
  r.trace = LabelTraceFromBos(raw, r.bos);
  return r;
}

}  // namespace rpd::trace
