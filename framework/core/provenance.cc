#include "framework/core/provenance.h"

#include <unistd.h>

#include <fmt/format.h>
#include <spdlog/version.h>
#include <Eigen/Core>

#include "framework/core/build_info.h"

namespace rpd::core {

std::string FrameworkVersion() { return RPD_VERSION; }

std::string GitRevision() { return internal::kGitRevision; }

Provenance CoreProvenance() {
  char host[256] = {0};
  if (gethostname(host, sizeof(host) - 1) != 0) host[0] = '\0';
  Provenance p;
  p.emplace_back("rpd", FrameworkVersion());
  p.emplace_back("git", GitRevision());
  p.emplace_back("build_type", RPD_BUILD_TYPE);
  p.emplace_back("compiler", RPD_COMPILER);
  p.emplace_back("cxx_standard", fmt::format("{}", __cplusplus));
  p.emplace_back("host", host[0] ? host : "unknown");
  p.emplace_back("eigen", fmt::format("{}.{}.{}", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION,
                                      EIGEN_MINOR_VERSION));
  p.emplace_back("yaml-cpp", RPD_YAMLCPP_VERSION);
  p.emplace_back("spdlog",
                 fmt::format("{}.{}.{}", SPDLOG_VER_MAJOR, SPDLOG_VER_MINOR, SPDLOG_VER_PATCH));
  p.emplace_back("fmt", fmt::format("{}.{}.{}", FMT_VERSION / 10000, FMT_VERSION / 100 % 100,
                                    FMT_VERSION % 100));
  return p;
}

}  // namespace rpd::core
