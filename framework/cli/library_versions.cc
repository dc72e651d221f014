#include "framework/cli/library_versions.h"

#include <SuiteSparse_config.h>
#include <cholmod.h>
#include <sqlite3.h>
#include <sundials/sundials_config.h>

#include <algorithm>

#include <fmt/format.h>
#include <CLI/Version.hpp>
#include <nlohmann/json.hpp>
#include <nlopt.hpp>

#ifdef RPD_HAVE_ROBOT
#include "framework/robot/library_versions.h"
#endif

namespace rpd::cli {

namespace {
void Put(core::Provenance& p, const std::string& name, const std::string& value) {
  const auto it =
      std::find_if(p.begin(), p.end(), [&](const auto& entry) { return entry.first == name; });
  if (it == p.end()) p.emplace_back(name, value);
}
}  // namespace

core::Provenance FullProvenance() {
  core::Provenance p = core::CoreProvenance();
#ifdef RPD_HAVE_ROBOT
  for (const auto& [name, value] : robot::LibraryVersions()) Put(p, name, value);
#endif
  // without the robot library, Simbody's version comes from its CMake package at configure time
  Put(p, "simbody", RPD_SIMBODY_CONFIG_VERSION);
  Put(p, "sundials", SUNDIALS_VERSION);
  Put(p, "suitesparse",
      fmt::format("{}.{}.{} (cholmod {}.{}.{})", SUITESPARSE_MAIN_VERSION, SUITESPARSE_SUB_VERSION,
                  SUITESPARSE_SUBSUB_VERSION, CHOLMOD_MAIN_VERSION, CHOLMOD_SUB_VERSION,
                  CHOLMOD_SUBSUB_VERSION));
  int major = 0, minor = 0, bugfix = 0;
  nlopt::version(major, minor, bugfix);
  Put(p, "nlopt", fmt::format("{}.{}.{}", major, minor, bugfix));
  Put(p, "urdfdom", RPD_URDFDOM_VERSION);
  Put(p, "sqlite", sqlite3_libversion());
  Put(p, "cli11", CLI11_VERSION);
  Put(p, "nlohmann_json",
      fmt::format("{}.{}.{}", NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
                  NLOHMANN_JSON_VERSION_PATCH));
  return p;
}

}  // namespace rpd::cli
