// libFuzzer target for robot descriptions (URDF with rpd's <rpd:tool>/<rpd:gripper>): a rejection
// is an rpd::Error "FILE:LINE[:COL]: ..." or "FILE: ..." naming the element, never another
// exception or a crash.

#include <cstddef>
#include <cstdint>
#include <string>

#include "framework/robot/robot_model.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rpd;
  if (size > 1 << 16) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::Accepts([&] { robot::ParseRobotModel(text, "fuzz.urdf"); }, "fuzz.urdf", text,
                fuzz::Position::kKey);
  return 0;
}
