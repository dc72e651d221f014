#pragma once

// Versions of the libraries behind rpd::robot, for provenance records (`rpd version`).

#include <string>
#include <utility>
#include <vector>

namespace rpd::robot {

/// {name, version} pairs: "simbody" (SimTK_version_simbody(), queried at run time), "urdfdom"
/// (the Debian package version recorded at configure time) and "nlopt" (nlopt::version()).
/// Never throws.
std::vector<std::pair<std::string, std::string>> LibraryVersions();

}  // namespace rpd::robot
