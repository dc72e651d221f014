#include "framework/robot/library_versions.h"

#include <Simbody.h>
#include <nlopt.hpp>

#include <fmt/format.h>

#ifndef RPD_URDFDOM_VERSION
#define RPD_URDFDOM_VERSION "unknown"
#endif

namespace rpd::robot {

std::vector<std::pair<std::string, std::string>> LibraryVersions() {
  int major = 0, minor = 0, build = 0;
  SimTK_version_simbody(&major, &minor, &build);
  int n_major = 0, n_minor = 0, n_bugfix = 0;
  nlopt::version(n_major, n_minor, n_bugfix);
  return {{"simbody", fmt::format("{}.{}.{}", major, minor, build)},
          {"urdfdom", RPD_URDFDOM_VERSION},
          {"nlopt", fmt::format("{}.{}.{}", n_major, n_minor, n_bugfix)}};
}

}  // namespace rpd::robot
