#pragma once

// Subcommands register themselves: each framework/cli/commands_*.cc file defines a function that
// adds its subcommands to the CLI11 app and registers it with RPD_REGISTER_COMMANDS. The files are
// compiled into the rpd executable itself (not a static library), so registration always runs.

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace rpd::cli {

/// Thrown by a subcommand callback to end rpd with `code` (its message, if any, already printed).
struct ExitCode {
  int code = 0;
};

/// An option check for numbers > 0 whose message says so ("expected a number > 0; got '0'");
/// CLI::PositiveNumber's reads "not in range 0 to 1.79e308".
inline CLI::Validator PositiveNumber() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        double number = 0.0;
        if (!CLI::detail::lexical_cast(value, number) || !(number > 0.0)) {
          return "expected a number > 0; got '" + value + "'";
        }
        return {};
      },
      "POSITIVE");
}

using CommandAdder = void (*)(CLI::App& app);

/// Every registered adder, in registration order.
std::vector<CommandAdder>& CommandAdders();

struct CommandRegistrar {
  explicit CommandRegistrar(CommandAdder adder) { CommandAdders().push_back(adder); }
};

}  // namespace rpd::cli

#define RPD_CLI_CONCAT_INNER(a, b) a##b
#define RPD_CLI_CONCAT(a, b) RPD_CLI_CONCAT_INNER(a, b)
/// Registers `adder` (a void(CLI::App&) function) with rpd's main.
#define RPD_REGISTER_COMMANDS(adder) \
  static const ::rpd::cli::CommandRegistrar RPD_CLI_CONCAT(rpd_cli_registrar_, __LINE__) { adder }
