#pragma once

// Provenance: what produced a result (DESIGN.md section 3). Every result records these entries.

#include <string>
#include <utility>
#include <vector>

namespace rpd::core {

/// Ordered (name, value) pairs, such as ("rpd", "0.1.0") or ("git", "1a2b3c4-dirty").
using Provenance = std::vector<std::pair<std::string, std::string>>;

/// What core itself knows: rpd version, git revision (with -dirty), compiler, build type, C++
/// standard, host, and the versions of Eigen, yaml-cpp, spdlog and fmt.
Provenance CoreProvenance();

/// The framework's version, "MAJOR.MINOR.PATCH".
std::string FrameworkVersion();

/// The git revision the build came from: `git describe --always --dirty` at build time, or
/// "unknown" outside a git checkout.
std::string GitRevision();

}  // namespace rpd::core
