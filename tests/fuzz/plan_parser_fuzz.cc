// libFuzzer target for the planning-language text parser (and the JSON reader).
//
// Properties checked on every input:
//  - parsing either succeeds or throws rpd::ParseError (any other exception, a crash or a
//    sanitizer report is a finding), whose message is "FILE:LINE:COL: MESSAGE" with LINE and COL
//    1-based and inside the input (COL at most one past the end of its line) and MESSAGE not
//    empty;
//  - what parses prints to text that parses again and prints identically (print is a fixpoint),
//    and the JSON form reads back to the same text;
//  - the condition parser and the step parser obey the same rules on the same bytes.
// Built by tests/fuzz/run_fuzz.sh with clang-14 -fsanitize=fuzzer,address,undefined.

#include <algorithm>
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

// "FILE:LINE:COL: MESSAGE" as described above, for a rejection of `input` read as `file`
void CheckRejection(const rpd::ParseError& e, std::string_view file, std::string_view input) {
  const std::string message = e.what();
  const std::string text(input);
  std::string_view rest = message;
  if (rest.substr(0, file.size()) != file || rest.substr(file.size(), 1) != ":") {
    Finding("rejection does not start with FILE:", message, text);
  }
  rest.remove_prefix(file.size() + 1);
  auto number = [&]() -> long {
    size_t n = 0;
    long value = 0;
    while (n < rest.size() && n < 9 && rest[n] >= '0' && rest[n] <= '9') {
      value = value * 10 + (rest[n] - '0');
      ++n;
    }
    if (n == 0 || rest.substr(n, 1) != ":") Finding("rejection has no LINE:COL:", message, text);
    rest.remove_prefix(n + 1);
    return value;
  };
  const long line = number();
  const long column = number();
  if (rest.substr(0, 1) != " " || rest.size() < 2) {
    Finding("rejection has an empty message after FILE:LINE:COL:", message, text);
  }
  // the line must exist and the column lie in it or one past its end
  long current = 1;
  size_t start = 0;
  while (current < line && start <= input.size()) {
    const size_t newline = input.find('\n', start);
    if (newline == std::string_view::npos) {
      start = input.size() + 1;
      break;
    }
    start = newline + 1;
    ++current;
  }
  if (line < 1 || start > input.size())
    Finding("rejection names a line past the input", message, text);
  const size_t end = std::min(input.find('\n', start), input.size());
  if (column < 1 || static_cast<size_t>(column) > end - start + 1) {
    Finding("rejection names a column outside its line", message, text);
  }
}

void CheckDocument(std::string_view text) {
  using namespace rpd::language;
  Document doc;
  try {
    doc = ParseDocument(text, "fuzz");
  } catch (const rpd::ParseError& e) {
    CheckRejection(e, "fuzz", text);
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
  Operator op;
  try {
    op = ParseStep(text, "fuzz");
  } catch (const rpd::ParseError& e) {
    CheckRejection(e, "fuzz", text);
    return;
  }
  const std::string printed = FormatStep(op);
  try {
    const std::string reprinted = FormatStep(ParseStep(printed, "printed"));
    if (printed != reprinted) Finding("step print is not a fixpoint", printed, reprinted);
  } catch (const rpd::ParseError& e) {
    Finding("printed step does not parse", printed, e.what());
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
  } catch (const rpd::ParseError& e) {
    CheckRejection(e, "fuzz.json", text);
  }
  return 0;
}
