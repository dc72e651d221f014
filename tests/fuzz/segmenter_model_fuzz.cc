// libFuzzer target for segmenter model files (rpd train -o MODEL; JSON): a rejection is an
// rpd::Error "FILE: ..." naming the field (or the JSON syntax error's line and column), never
// another exception, a crash or an allocation the file's sizes cannot justify; an accepted model
// writes to text that reads back and writes identically.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "framework/analysis/segmenter.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rpd;
  if (size > 1 << 20) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  analysis::SegmenterModel model;
  if (!fuzz::Accepts([&] { model = analysis::ParseSegmenterModel(text, "fuzz.json"); }, "fuzz.json",
                     text, fuzz::Position::kKey)) {
    return 0;
  }
  const std::string written = analysis::FormatSegmenterModel(model);
  try {
    const std::string again =
        analysis::FormatSegmenterModel(analysis::ParseSegmenterModel(written, "written"));
    if (again != written) fuzz::Finding("write, read, write changes the model", written, again);
  } catch (const Error& e) {
    fuzz::Finding("a written model does not read back", written, e.what());
  }
  return 0;
}
