// libFuzzer target for the JSON form of planning-language documents (rpd plan check FILE.json):
// a rejection is an rpd::ParseError "FILE: ..." (or with LINE:COL), never another exception or a
// crash; an accepted document prints to JSON that reads back to the same text form.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "framework/language/json_format.h"
#include "framework/language/text_format.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rpd;
  if (size > 1 << 16) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  language::Document doc;
  if (!fuzz::Accepts([&] { doc = language::ParseJson(text, "fuzz.json"); }, "fuzz.json", text,
                     fuzz::Position::kKey)) {
    return 0;
  }
  const std::string printed = language::FormatDocument(doc);
  const std::string json = language::FormatJson(doc);
  try {
    const std::string again = language::FormatDocument(language::ParseJson(json, "written.json"));
    if (again != printed) fuzz::Finding("the JSON round trip changes the document", printed, again);
  } catch (const Error& e) {
    fuzz::Finding("written JSON does not read back", json, e.what());
  }
  return 0;
}
