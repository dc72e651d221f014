#include "framework/core/logging.h"

#include <memory>

#include <fmt/format.h>
#include <spdlog/sinks/stdout_sinks.h>

#include "framework/core/error.h"

namespace rpd::core {

spdlog::logger& Logger() {
  static const std::shared_ptr<spdlog::logger> logger = [] {
    auto sink = std::make_shared<spdlog::sinks::stderr_sink_mt>();
    auto l = std::make_shared<spdlog::logger>("rpd", sink);
    l->set_pattern("[%l] %v");
    l->set_level(spdlog::level::warn);
    return l;
  }();
  return *logger;
}

void SetLogLevel(std::string_view level) {
  static constexpr spdlog::level::level_enum kEnums[] = {spdlog::level::trace, spdlog::level::debug,
                                                         spdlog::level::info,  spdlog::level::warn,
                                                         spdlog::level::err,   spdlog::level::off};
  for (std::size_t i = 0; i < std::size(kLogLevels); ++i) {
    if (kLogLevels[i] == level) {
      Logger().set_level(kEnums[i]);
      return;
    }
  }
  throw ConfigError(fmt::format("--log-level: expected one of [{}]; got '{}'",
                                fmt::join(kLogLevels, ", "), level));
}

}  // namespace rpd::core
