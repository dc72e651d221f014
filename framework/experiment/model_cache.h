#pragma once

// Trained segmenter models cached on disk by the hash of their training data and config, so that
// the trials and cells of an experiment that train the same model share it and a resumed run does
// not retrain (DESIGN.md section 8). The key is core::Fnv1a64 over the segmenter config's YAML
// text and every training trace's CSV text (trace::FormatTraceCsv: the samples and their
// ground-truth labels, byte for byte), in order; the file is DIR/KIND-KEY.json (the model file
// format of analysis::FormatSegmenterModel), written atomically.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "framework/analysis/segmenter.h"
#include "framework/trace/trace.h"

namespace rpd::experiment {

/// The cache key of a model trained with `config` on `training` (see the file comment).
std::uint64_t ModelCacheKey(const analysis::SegmenterConfig& config,
                            const std::vector<trace::Trace>& training);

/// DIR/KIND-KEY.json, KEY in 16 hexadecimal digits.
std::string ModelCachePath(const std::string& dir, const analysis::SegmenterConfig& config,
                           std::uint64_t key);

/// The model of `config` on `training`: read from `dir` when the cache holds it, else
/// train(config, filtered training traces) and stored there (`dir` is created). An empty `dir`
/// always trains. Throws what train throws, rpd::IoError when the file cannot be written, and
/// rpd::ParseError naming the file when a cached file is not a model of `config` (corrupt, or
/// written for another config under a colliding key).
analysis::SegmenterModel LoadOrTrainModel(
    const std::string& dir, const analysis::SegmenterConfig& config,
    const std::vector<trace::Trace>& training,
    const std::function<analysis::SegmenterModel(
        const analysis::SegmenterConfig&, const std::vector<analysis::FilteredTrace>&)>& train =
        [](const analysis::SegmenterConfig& c, const std::vector<analysis::FilteredTrace>& t) {
          return analysis::TrainSegmenter(c, t);
        });

}  // namespace rpd::experiment
