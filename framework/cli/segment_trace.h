#pragma once

// The one way rpd's commands segment a trace file: `rpd segment` (which prints and writes the BO
// sequence) and `rpd induce --trace T --model M` (its shorthand for segment-then-induce) both call
// SegmentTraceFile, so `rpd segment -o BOS` + `rpd induce --bos BOS` and `rpd induce --trace
// --model` induce from the same BO sequence.

#include <cstdio>
#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "framework/analysis/evaluation.h"
#include "framework/analysis/filter.h"
#include "framework/analysis/segmenter.h"
#include "framework/cli/command_registry.h"
#include "framework/core/atomic_file.h"
#include "framework/core/random.h"
#include "framework/trace/bo_sequence.h"
#include "framework/trace/trace.h"
#include "framework/trace/trace_io.h"

namespace rpd::cli {

/// A trace file and the BO sequence a segmenter found in it.
struct SegmentedTrace {
  trace::Trace trace;
  trace::BoSequence sequence;
};

/// Reads the model file `model_path`, then the trace file `trace_path`, and segments it: the BO
/// sequence with its origin (the trace file as given, the trace's scenario and rate) and the
/// source "segmenter KIND (MODEL_FILE_NAME, fnv1a64 HASH)" (the hash of the model file's bytes). A
/// trace the segmenter refuses prints "rpd COMMAND: TRACE: not segmentable: REASON" and ends rpd
/// with exit code 1. Throws what reading and parsing the model and the trace throw.
inline SegmentedTrace SegmentTraceFile(const std::string& model_path, const std::string& trace_path,
                                       const std::string& command) {
  const std::string model_text = core::ReadFile(model_path);
  const analysis::SegmenterModel model = analysis::ParseSegmenterModel(model_text, model_path);
  SegmentedTrace out{trace::ReadTrace(trace_path), {}};
  const analysis::FilteredTrace filtered = analysis::FilterTrace(out.trace, model.config.filter);
  const analysis::SegmentationResult result =
      analysis::Segment(model, filtered, analysis::ContextOf(out.trace));
  if (!result.ok) {
    std::fprintf(stderr, "rpd %s: %s: not segmentable: %s\n", command.c_str(), trace_path.c_str(),
                 result.reason.c_str());
    throw ExitCode{1};
  }
  out.sequence = result.bos;
  out.sequence.source = trace::SegmenterSource(
      model.config.kind,
      fmt::format("{}, fnv1a64 {:016x}", std::filesystem::path(model_path).filename().string(),
                  core::Fnv1a64(model_text)));
  trace::SetTraceOrigin(out.trace, trace_path, &out.sequence);
  return out;
}

}  // namespace rpd::cli
