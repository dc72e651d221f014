// libFuzzer target for world files (datasets/README.md; rpd world check): a rejection is an
// rpd::Error "FILE:LINE:COL: key.path: ..."; an accepted world writes (SaveWorldString) to text
// that reads back and writes identically.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "framework/world/world_file.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rpd;
  if (size > 1 << 16) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  world::World w;
  if (!fuzz::Accepts([&] { w = world::LoadWorldString(text, "fuzz.yaml"); }, "fuzz.yaml", text,
                     fuzz::Position::kLineColumn)) {
    return 0;
  }
  const std::string written = world::SaveWorldString(w);
  try {
    const std::string again = world::SaveWorldString(world::LoadWorldString(written, "written"));
    if (again != written) fuzz::Finding("write, read, write changes the world", written, again);
  } catch (const Error& e) {
    fuzz::Finding("a written world does not read back", written, e.what());
  }
  return 0;
}
