#pragma once

// Whole-file reading and atomic writing: a writer that fails (or is killed) leaves either the old
// file or none, never a partial file that looks complete.

#include <string>
#include <string_view>

namespace rpd::core {

/// The whole contents of `path`. Throws IoError naming the path and the system's reason.
std::string ReadFile(const std::string& path);

/// Writes `contents` to `path` through a temporary file in the same folder, flushed and renamed
/// over `path`. Creates no folders. Throws IoError naming the path; the temporary is removed.
void WriteFileAtomically(const std::string& path, std::string_view contents);

/// WriteFileAtomically unless `path` already holds exactly `contents` (then the file is not
/// touched: no temporary, no rename, no flush). Returns whether it wrote. For files a command
/// rewrites on every start with the same text (`rpd run`'s config.yaml and cells/*.yaml): a resumed
/// run killed at start-up then cannot leave a temporary behind.
bool WriteFileIfChanged(const std::string& path, std::string_view contents);

}  // namespace rpd::core
