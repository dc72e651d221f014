// libFuzzer target for experiment configs (experiments/*.yaml): ParseExperiment expands the sweep
// and checks the files every cell names. A rejection is an rpd::Error "FILE:LINE:COL: ..." (or,
// for a named file that is itself malformed, a positional message about that file), never
// another exception or a crash. Accepted names are plain names (never a path).

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "framework/core/safe_path.h"
#include "framework/experiment/experiment_config.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rpd;
  if (size > 1 << 14) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  experiment::Experiment e;
  if (fuzz::Accepts([&] { e = experiment::ParseExperiment(std::string(text), "fuzz.yaml"); },
                    "fuzz.yaml", text, fuzz::Position::kLineColumn)) {
    if (!core::IsPlainName(e.base.name)) {
      fuzz::Finding("an accepted experiment name is not a plain name", e.base.name,
                    std::string(text));
    }
  }
  return 0;
}
