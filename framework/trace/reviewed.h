#pragma once

// Reviewed demonstrations as training data (issue 15 item 4, learning from corrections): a BO
// sequence that lies in a trace (the BO file a segmentation review or `rpd segment -o` writes,
// bo_sequence_io.h) gives that trace's samples their labels, in place of the trace's own ground
// truth, so the trace can train a segmenter on what the reviewer accepted or corrected.
//
// Labelling: every sample inside a BO's span [first_sample, last_sample] gets the BO's kind (and
// its group, none when the BO has no group); a sample between two BOs (a standstill the filter
// dropped, which the next kept vector moves across) gets the next BO's kind and group; samples
// before the first BO get the first BO's, samples after the last BO the last BO's. So a
// ground-truth sequence of a trace (induction::GroundTruthFromTrace) labels it exactly as before.
//
// A BO file and a trace belong together when (FindBoTraceMismatch): the file has BOs, every BO has
// a sample span, the spans lie in the trace, the scenario and sample rate agree where both are
// known, and every BO's end point is the trace's TCP at the BO's last sample within
// kBoTraceEndTolerance (the BO files of review and ground truth hold exactly those points, a
// segmenter's too unless it smoothed the trace; another demonstration of the same scenario differs
// by centimetres at some boundary).

#include <optional>
#include <string>
#include <string_view>

#include "framework/trace/bo_sequence.h"
#include "framework/trace/trace.h"

namespace rpd::trace {

/// How far a BO's end point may lie from the trace's TCP at its last sample, metres (1 cm).
inline constexpr double kBoTraceEndTolerance = 0.01;

/// The first way a BO sequence does not lie in a trace.
struct BoTraceMismatch {
  /// The BO (0-based) or -1 for a key of the file's top level.
  int bo = -1;
  /// The key (of the BO, or of the top level); empty: the BO itself.
  std::string key;
  /// What was expected and what was found, naming the trace as `trace_name`.
  std::string message;
};

/// nullopt when `bos` lies in `trace` (see the file comment); `trace_name` names the trace in the
/// message.
std::optional<BoTraceMismatch> FindBoTraceMismatch(const BoSequence& bos, const Trace& trace,
                                                   std::string_view trace_name);

/// `trace` with every sample's label and group taken from `bos` (see the file comment); its
/// samples, form and metadata unchanged. Throws rpd::DataError with FindBoTraceMismatch's message
/// ("BO 3: last_sample: ...") when `bos` does not lie in `trace`.
Trace LabelTraceFromBos(const Trace& trace, const BoSequence& bos);

/// A demonstration whose labels come from a BO file.
struct ReviewedTrace {
  std::string bos_file;
  /// The trace file read (the BO file's `trace`, joined to its folder).
  std::string trace_file;
  BoSequence bos;
  /// The trace, labelled from `bos` (LabelTraceFromBos).
  Trace trace;
};

/// Reads the BO file `bos_path` (ReadBoSequence) and the trace its `trace` key names, checks that
/// they belong together and labels the trace with the BOs. Throws what ReadBoSequence and
/// ReadTrace throw, and rpd::DataError "BOS:LINE:COL: KEY: expected ...; got ..." located at the
/// BO file's key (`trace` when the file names no trace, `bos[3].last_sample` for a span past the
/// trace's end, `bos[2].end` for an end point that is not the trace's, `scenario`,
/// `sample_rate_hz`), the message naming the trace file.
ReviewedTrace ReadReviewedTrace(const std::string& bos_path);

}  // namespace rpd::trace
