#include "framework/core/error.h"

#include <cstdio>
#include <cstdlib>

namespace rpd {

std::string FormatLocation(std::string_view file, int line, int column) {
  std::string out(file);
  if (line > 0) {
    out += fmt::format(":{}", line);
    if (column > 0) out += fmt::format(":{}", column);
  }
  return out;
}

namespace internal {
void DemandFailed(const char* condition, const char* file, int line, const std::string& message) {
  std::fprintf(stderr, "rpd: internal error at %s:%d: %s (failed: %s)\n", file, line,
               message.c_str(), condition);
  std::fflush(stderr);
  std::abort();
}
}  // namespace internal

}  // namespace rpd
