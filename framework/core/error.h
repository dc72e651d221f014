#pragma once

// Errors and the three checking tiers (STYLE.md, after Drake):
//   RPD_ASSERT(cond)          debug-only check of an internal invariant (compiled out with NDEBUG);
//   RPD_DEMAND(cond, message) always-on invariant check: prints where and why, then aborts;
//   throw ConfigError/ParseError/DataError/IoError   bad user input, config or data.
// Expected outcomes (plan not applicable, IK unreachable, ...) are return values, never exceptions.

#include <stdexcept>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace rpd {

/// Base of every exception rpd throws for bad input. The message is complete and user-facing: it
/// names the file, line and column where known, the key or field, what was expected and what was
/// found.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// A config file or command-line value is wrong (unknown key, wrong type, out of range, missing).
class ConfigError : public Error {
 public:
  using Error::Error;
};

/// A file does not follow its format's syntax.
class ParseError : public Error {
 public:
  using Error::Error;
};

/// Data that parse but make no sense (NaN, time not increasing, inconsistent sizes, ...).
class DataError : public Error {
 public:
  using Error::Error;
};

/// A file cannot be opened, read or written.
class IoError : public Error {
 public:
  using Error::Error;
};

/// "FILE:LINE:COL" (1-based line and column; a zero line or column is left out).
std::string FormatLocation(std::string_view file, int line = 0, int column = 0);

namespace internal {
[[noreturn]] void DemandFailed(const char* condition, const char* file, int line,
                               const std::string& message);
}  // namespace internal

}  // namespace rpd

/// Always-on check of an internal invariant; aborts with the condition, the place and `message`.
#define RPD_DEMAND(condition, message)                                          \
  do {                                                                          \
    if (!(condition)) {                                                         \
      ::rpd::internal::DemandFailed(#condition, __FILE__, __LINE__, (message)); \
    }                                                                           \
  } while (false)

#ifdef NDEBUG
#define RPD_ASSERT(condition) \
  do {                        \
  } while (false)
#else
#define RPD_ASSERT(condition) RPD_DEMAND(condition, "debug assertion")
#endif
