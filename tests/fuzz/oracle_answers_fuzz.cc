// libFuzzer target for the scripted oracle's answers files (oracles/scripted_oracle.h): a
// rejection is an rpd::Error "FILE:LINE:COL: key.path: ...", never another exception or a crash.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "oracles/scripted_oracle.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rpd;
  if (size > 1 << 16) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  fuzz::Accepts([&] { oracles::ScriptedOracle oracle(text, "fuzz.yaml"); }, "fuzz.yaml", text,
                fuzz::Position::kLineColumn);
  return 0;
}
