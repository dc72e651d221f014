#include "framework/experiment/model_cache.h"

#include <filesystem>

#include <fmt/format.h>

#include "framework/analysis/filter.h"
#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/core/random.h"
#include "framework/core/yaml_archive.h"
#include "framework/trace/trace_io.h"

namespace rpd::experiment {

std::uint64_t ModelCacheKey(const analysis::SegmenterConfig& config,
                            const std::vector<trace::Trace>& training) {
  std::uint64_t h = core::Fnv1a64(core::SaveYamlString(config));
  for (const trace::Trace& t : training) {
    h = core::Fnv1a64("\ntrace\n", h);
    h = core::Fnv1a64(trace::FormatTraceCsv(t), h);
  }
  return h;
}

std::string ModelCachePath(const std::string& dir, const analysis::SegmenterConfig& config,
                           std::uint64_t key) {
  return (std::filesystem::path(dir) / fmt::format("{}-{:016x}.json", config.kind, key)).string();
}

analysis::SegmenterModel LoadOrTrainModel(
    const std::string& dir, const analysis::SegmenterConfig& config,
    const std::vector<trace::Trace>& training,
    const std::function<analysis::SegmenterModel(
        const analysis::SegmenterConfig&, const std::vector<analysis::FilteredTrace>&)>& train) {
  const auto filtered = [&] {
    std::vector<analysis::FilteredTrace> out;
    for (const trace::Trace& t : training) out.push_back(analysis::FilterTrace(t, config.filter));
    return out;
  };
  if (dir.empty()) return train(config, filtered());
  const std::string path = ModelCachePath(dir, config, ModelCacheKey(config, training));
  if (std::filesystem::exists(path)) {
    analysis::SegmenterModel model = analysis::ParseSegmenterModel(core::ReadFile(path), path);
    if (core::SaveYamlString(model.config) != core::SaveYamlString(config)) {
      throw ParseError(fmt::format("{}: a cached model of another segmenter config", path));
    }
    return model;
  }
  analysis::SegmenterModel model = train(config, filtered());
  std::filesystem::create_directories(dir);
  core::WriteFileAtomically(path, analysis::FormatSegmenterModel(model));
  return model;
}

}  // namespace rpd::experiment
