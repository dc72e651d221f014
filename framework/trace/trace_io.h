#pragma once

// Trace files: NAME.csv (a header line, then one line per sample) plus the JSON sidecar NAME.json.
//
// CSV: comma separated, no quoting, '\n' line ends (a trailing '\r' is accepted on reading),
// spaces and tabs around a field are ignored on reading. Columns are exactly those of
// TraceColumns(form), in that order. Numbers are written in the shortest decimal form that reads
// back to the same double (std::to_chars), so writing, reading and writing again gives the same
// bytes and every value reads back exactly; `label` is a BO name or empty; `group` an integer or
// empty.
//
// Sidecar: a JSON object, keys sorted, 2-space indent, with "format": "rpd-trace",
// "format_version": 1, the typed fields of TraceMetadata (scenario, seed, profile, robot,
// sample_rate_hz, setpoint_rate_hz, versions) and every field of `extra` at the top level. A CSV
// without a sidecar (a recorded trace) reads with default metadata.
//
// Reading is strict. Every error throws ParseError (syntax) or DataError (values that parse but
// are not allowed: NaN, infinity, time not strictly increasing), with the message
// "FILE:LINE: ..." naming the column; see trace_io_test.cc for every message.

#include <string>
#include <string_view>

#include "framework/trace/trace.h"

namespace rpd::trace {

/// The sidecar path of a trace file: "dir/NAME.json" for "dir/NAME.csv" (any other name gets
/// ".json" appended).
std::string SidecarPath(const std::string& csv_path);

/// The CSV text of `trace` (header + one line per sample, in trace.form's columns).
/// Throws DataError when a value that the form writes is NaN or infinite (naming sample and
/// column).
std::string FormatTraceCsv(const Trace& trace);

/// The sidecar JSON text of `metadata` (ends with '\n'). Throws DataError when `extra` is not an
/// object or uses a reserved key (format, format_version, or a typed field's name).
std::string FormatTraceSidecar(const TraceMetadata& metadata);

/// Parses CSV text; `file_name` is used in messages. Returns form and samples (metadata left at
/// its defaults). Throws ParseError / DataError "FILE:LINE: ...".
Trace ParseTraceCsv(std::string_view text, const std::string& file_name);

/// Parses sidecar text; `file_name` is used in messages. Throws ParseError for invalid JSON, a
/// missing or wrong format/format_version, or a typed field of the wrong type.
TraceMetadata ParseTraceSidecar(std::string_view text, const std::string& file_name);

/// Reads `csv_path` and, if it exists, its sidecar. Throws IoError when the CSV cannot be read,
/// and the errors of ParseTraceCsv / ParseTraceSidecar.
Trace ReadTrace(const std::string& csv_path);

/// Writes `csv_path` and its sidecar, each atomically (temporary file + rename). Throws IoError and
/// the errors of FormatTraceCsv / FormatTraceSidecar (in which case nothing is written).
void WriteTrace(const Trace& trace, const std::string& csv_path);

/// The shortest decimal text that reads back to exactly `value` (std::to_chars); "-0" for -0.0.
/// Requires a finite value.
std::string FormatNumber(double value);

}  // namespace rpd::trace
