#pragma once

// Logging through spdlog: one logger named "rpd" writing to stderr.

#include <string>
#include <string_view>

#include <spdlog/spdlog.h>

namespace rpd::core {

/// The process-wide rpd logger (stderr, "[level] message"). Thread-safe.
spdlog::logger& Logger();

/// The accepted level names, in increasing severity.
inline constexpr std::string_view kLogLevels[] = {"trace", "debug", "info", "warn", "error", "off"};

/// Sets the level by name (one of kLogLevels). Throws ConfigError naming the valid choices.
void SetLogLevel(std::string_view level);

}  // namespace rpd::core
