#pragma once

// The rule every rpd fuzz target checks (tests/fuzz/README.md): a reader either accepts its input
// or throws an rpd::Error whose message is positional, never anything else (another exception, a
// crash, a sanitizer report, a hang). A finding aborts with both texts, so libFuzzer saves the
// input. Shared by the libFuzzer build (tests/fuzz/clang) and the CTest replay (fuzz_replay.cc).

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

#include "framework/core/error.h"

namespace rpd::fuzz {

[[noreturn]] inline void Finding(const char* what, const std::string& a, const std::string& b) {
  std::fprintf(stderr, "FINDING: %s\n--- first\n%s\n--- second\n%s\n", what, a.c_str(), b.c_str());
  std::abort();
}

/// What a rejection must name besides the file.
enum class Position {
  kLineColumn,  // FILE:LINE:COL: MESSAGE
  kLine,        // FILE:LINE: MESSAGE or FILE:LINE:COL: MESSAGE
  kKey,         // FILE: MESSAGE (JSON readers name the key path), or with LINE[:COL]
};

namespace internal {

// parses a 1-based number and the ':' after it; -1 when absent
inline long Number(std::string_view* rest) {
  std::size_t n = 0;
  long value = 0;
  while (n < rest->size() && n < 9 && (*rest)[n] >= '0' && (*rest)[n] <= '9') {
    value = value * 10 + ((*rest)[n] - '0');
    ++n;
  }
  if (n == 0 || rest->substr(n, 1) != ":") return -1;
  rest->remove_prefix(n + 1);
  return value;
}

}  // namespace internal

/// Checks the message of a rejection of `input` read as `file` (see Position). A message about
/// another file (an experiment naming a malformed scenario) must name that file, which exists,
/// with a line.
inline void CheckMessage(const std::string& message, std::string_view file, std::string_view input,
                         Position position) {
  const std::string text(input);
  std::string_view rest = message;
  const bool own = rest.substr(0, file.size()) == file && rest.substr(file.size(), 1) == ":";
  // a text embedded in a field names its own positions: "FILE FIELD:LINE:COL: ..." (a segmenter
  // model's YAML config)
  if (!own && position == Position::kKey && rest.substr(0, file.size()) == file &&
      rest.substr(file.size(), 1) == " " && message.find(": ", file.size()) != std::string::npos) {
    return;
  }
  if (!own) {
    // "OTHER:LINE..." where OTHER is an existing file
    const auto colon = message.find(':');
    if (colon == std::string::npos || colon == 0 ||
        !std::filesystem::exists(message.substr(0, colon))) {
      Finding("rejection does not start with the file name", message, text);
    }
    std::string_view after = std::string_view(message).substr(colon + 1);
    if (internal::Number(&after) < 1)
      Finding("rejection of another file has no line", message, text);
    return;
  }
  rest.remove_prefix(file.size() + 1);
  std::string_view probe = rest;
  const long line = internal::Number(&probe);
  long column = -1;
  if (line >= 0) {
    std::string_view after_line = probe;
    column = internal::Number(&after_line);
    if (column >= 0) probe = after_line;
    rest = probe;
  }
  // a document without content (empty, blank or comments only) has no position to name
  const auto contentless = [&] {
    std::size_t at = 0;
    while (at < input.size()) {
      const std::size_t end = std::min(input.find('\n', at), input.size());
      const std::string_view line = input.substr(at, end - at);
      const std::size_t first = line.find_first_not_of(" \t\r");
      if (first != std::string_view::npos && line[first] != '#') return false;
      at = end + 1;
    }
    return true;
  };
  if (position == Position::kLineColumn && column < 0 && !(line < 0 && contentless())) {
    Finding("rejection has no LINE:COL", message, text);
  }
  if (position == Position::kLine && line < 0) Finding("rejection has no LINE", message, text);
  if (rest.substr(0, 1) != " " || rest.size() < 2) {
    Finding("rejection has an empty message after its position", message, text);
  }
  if (line < 0) return;
  // the line must exist (or be the one just past a final newline) and the column lie in it or
  // one past its end
  long current = 1;
  std::size_t start = 0;
  while (current < line) {
    const std::size_t newline = input.find('\n', start);
    if (newline == std::string_view::npos) {
      Finding("rejection names a line past the input", message, text);
    }
    start = newline + 1;
    ++current;
  }
  if (line < 1) Finding("rejection names line 0", message, text);
  if (column < 0) return;
  const std::size_t end = std::min(input.find('\n', start), input.size());
  if (column < 1 || static_cast<std::size_t>(column) > end - start + 1) {
    Finding("rejection names a column outside its line", message, text);
  }
}

/// Runs `read`; an rpd::Error is checked with CheckMessage, anything else thrown is a finding.
/// Returns whether `read` accepted the input.
template <typename Read>
bool Accepts(Read read, std::string_view file, std::string_view input, Position position) {
  try {
    read();
    return true;
  } catch (const rpd::Error& e) {
    CheckMessage(e.what(), file, input, position);
  } catch (const std::exception& e) {
    Finding("an exception that is not an rpd::Error", e.what(), std::string(input));
  } catch (...) {
    Finding("a non-standard exception", "", std::string(input));
  }
  return false;
}

}  // namespace rpd::fuzz
