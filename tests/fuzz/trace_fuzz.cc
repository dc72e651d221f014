// libFuzzer target for trace files: the CSV reader and the JSON sidecar reader on the same bytes.
//
// Checked on every input (tests/fuzz/fuzz_check.h): a rejection is an rpd::Error "FILE:LINE: ..."
// (CSV) or "FILE: ..." naming the field (sidecar), never another exception or a crash; what reads
// writes back to text that reads again and writes identically (trace_io.h promises that writing,
// reading and writing again gives the same bytes).

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "framework/trace/trace_io.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rpd;
  if (size > 1 << 16) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  trace::Trace t;
  if (fuzz::Accepts([&] { t = trace::ParseTraceCsv(text, "fuzz.csv"); }, "fuzz.csv", text,
                    fuzz::Position::kLine)) {
    const std::string written = trace::FormatTraceCsv(t);
    trace::Trace again;
    try {
      again = trace::ParseTraceCsv(written, "written.csv");
    } catch (const Error& e) {
      fuzz::Finding("a written trace does not read back", written, e.what());
    }
    if (trace::FormatTraceCsv(again) != written) {
      fuzz::Finding("write, read, write changes the CSV", written, trace::FormatTraceCsv(again));
    }
  }
  trace::TraceMetadata m;
  if (fuzz::Accepts([&] { m = trace::ParseTraceSidecar(text, "fuzz.json"); }, "fuzz.json", text,
                    fuzz::Position::kKey)) {
    std::string written;
    try {
      written = trace::FormatTraceSidecar(m);
    } catch (const Error& e) {
      fuzz::Finding("an accepted sidecar cannot be written", std::string(text), e.what());
    }
    try {
      const std::string again = trace::FormatTraceSidecar(trace::ParseTraceSidecar(written, "w"));
      if (again != written) fuzz::Finding("write, read, write changes the sidecar", written, again);
    } catch (const Error& e) {
      fuzz::Finding("a written sidecar does not read back", written, e.what());
    }
  }
  return 0;
}
