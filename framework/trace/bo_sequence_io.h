#pragma once

// BO-sequence files (`rpd segment -o BOS`, `rpd induce --bos BOS`): YAML through core's strict
// archive, the schema being BoSequence::Serialize and DemoBo::Serialize (bo_sequence.h):
//
//   format: rpd-bo-sequence
//   format_version: 1
//   source: segmenter tdnn (model.json, fnv1a64 9f0c...)
//   scenario: paper_case
//   trace: traces/paper_case_0000.csv
//   sample_rate_hz: 10
//   bos:
//     - kind: transfer
//       start: [0.2, 0, 0.55]
//       end: [0.2213, 0.2231, 0.4932]
//       yaw: 0.0012
//       grip_width: 0.08
//       grip_counts: 4939
//       first_sample: 0
//       last_sample: 41
//       first_vector: 0
//       last_vector: 17
//
// Numbers are written in the shortest form that reads back exactly, so write -> read -> write
// gives the same bytes and read values equal written ones. Unknown values are absent keys (grip
// width and counts: NaN in memory; spans and group: -1). Reading is strict; every error names
// FILE:LINE:COL and the key path (`bos[3].kind: expected one of [transfer, ...]; got 'tranfer'`):
// YAML syntax (ParseError), unknown, duplicate or missing keys, wrong types, values out of range,
// a wrong format or version, a span given by one end only or ending before it starts
// (ConfigError), and a span that does not follow the previous BO's, or a sequence where some BOs
// have a span and others not (DataError). Exact messages: tests/trace/bo_sequence_io_test.cc.

#include <string>
#include <string_view>

#include "framework/trace/bo_sequence.h"

namespace rpd::trace {

/// The YAML text of `sequence` (its `trace` written as it is).
std::string FormatBoSequenceFile(const BoSequence& sequence);

/// Parses the YAML text of a BO file; `file_name` names it in messages (its `trace` is returned
/// as written). Throws ParseError, ConfigError or DataError "FILE:LINE:COL: KEY: ..." (see the
/// file comment).
BoSequence ParseBoSequenceFile(std::string_view text, const std::string& file_name);

/// Reads a BO file. A relative `trace` is taken relative to the file's folder (returned joined
/// to it). Throws IoError when the file cannot be read, and what ParseBoSequenceFile throws.
BoSequence ReadBoSequence(const std::string& path);

/// Writes a BO file atomically (temporary + rename), its `trace` (relative to the current
/// directory or absolute) relative to the file's folder, so that ReadBoSequence gives it back and
/// writing that again gives the same bytes. Throws IoError.
void WriteBoSequence(const BoSequence& sequence, const std::string& path);

}  // namespace rpd::trace
