#pragma once

// Where a byte offset of a text lies, for error messages (core::FormatLocation).

#include <algorithm>
#include <cstddef>
#include <string_view>
#include <utility>

namespace rpd::core {

/// 1-based line and byte column of byte `offset` of `text` (offset text.size(): just past its
/// last character; larger offsets are clamped to that).
inline std::pair<int, int> LineColumnAt(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return {line, static_cast<int>(offset - line_start) + 1};
}

}  // namespace rpd::core
