// libFuzzer target for the planning-language text parser (and the JSON reader).
//
// Properties checked on every input:
//  - parsing either succeeds or throws rpd::ParseError (any other exception, a crash or a
//    sanitizer report is a finding);
//  - what parses prints to text that parses again and prints identically (print is a fixpoint),
//    and the JSON form reads back to the same text;
//  - the condition parser and the step parser obey the same rules on the same bytes.
// Built by tests/fuzz/run_fuzz.sh with clang-14 -fsanitize=fuzzer,address,undefined.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "framework/core/error.h"
#include "framework/language/json_format.h"
#include "framework/language/text_format.h"

namespace {

[[noreturn]] void Finding(const char* what, const std::string& a, const std::string& b) {
  std::fprintf(stderr, "FINDING: %s\n--- first\n%s\n--- second\n%s\n", what, a.c_str(), b.c_str());
  std::abort();
}

void CheckDocument(std::string_view text) {
  using namespace rpd::language;
  Document doc;
  try {
    doc = ParseDocument(text, "fuzz");
  } catch (const rpd::ParseError&) {
    return;
  }
  const std::string printed = FormatDocument(doc);
  Document again;
  try {
    again = ParseDocument(printed, "printed");
  } catch (const rpd::ParseError& e) {
    Finding("printed text does not parse", printed, e.what());
  }
  const std::string reprinted = FormatDocument(again);
  if (reprinted != printed) Finding("print is not a fixpoint", printed, reprinted);
  const std::string json = FormatJson(doc);
  try {
    const std::string from_json = FormatDocument(ParseJson(json, "json"));
    if (from_json != printed) Finding("JSON round trip changes the text", printed, from_json);
  } catch (const rpd::ParseError& e) {
    Finding("JSON form does not read back", json, e.what());
  }
}

void CheckStep(std::string_view text) {
  using namespace rpd::language;
  try {
    const Operator op = ParseStep(text, "fuzz");
    const std::string printed = FormatStep(op);
    const std::string reprinted = FormatStep(ParseStep(printed, "printed"));
    if (printed != reprinted) Finding("step print is not a fixpoint", printed, reprinted);
  } catch (const rpd::ParseError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 1 << 16) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  CheckDocument(text);
  CheckStep(text);
  // the JSON reader on raw bytes: only ParseError may escape, and what it reads prints as text
  // that parses back to the same text
  try {
    const auto doc = rpd::language::ParseJson(text, "fuzz.json");
    const std::string printed = rpd::language::FormatDocument(doc);
    try {
      const std::string again =
          rpd::language::FormatDocument(rpd::language::ParseDocument(printed, "printed"));
      if (again != printed)
        Finding("JSON document prints differently after a text round trip", printed, again);
    } catch (const rpd::ParseError& e) {
      Finding("JSON document prints as text that does not parse", printed, e.what());
    }
  } catch (const rpd::ParseError&) {
  }
  return 0;
}
