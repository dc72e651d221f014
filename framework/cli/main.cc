// rpd: the command-line front end. Subcommands live in commands_*.cc and register themselves.
// Exit codes: 0 success; 2 bad input, config or usage (the message names file, line and key);
// other codes are documented by the subcommand that returns them.

#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "framework/cli/command_registry.h"
#include "framework/core/error.h"
#include "framework/core/logging.h"

namespace rpd::cli {

std::vector<CommandAdder>& CommandAdders() {
  static std::vector<CommandAdder> adders;
  return adders;
}

}  // namespace rpd::cli

int main(int argc, char** argv) {
  CLI::App app{"rpd: Robot Programming by Demonstration research framework", "rpd"};
  app.require_subcommand(1);
  std::string log_level = "warn";
  app.add_option("--log-level", log_level,
                 "log verbosity: trace, debug, info, warn, error or off (default warn)")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  app.parse_complete_callback([&] {
    rpd::core::SetLogLevel(log_level);
    std::string command_line = argv[0];
    for (int i = 1; i < argc; ++i) command_line += std::string(" ") + argv[i];
    rpd::core::Logger().debug("command line: {}", command_line);
  });
  for (auto adder : rpd::cli::CommandAdders()) adder(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const rpd::cli::ExitCode& e) {
    return e.code;
  } catch (const rpd::Error& e) {
    std::fprintf(stderr, "rpd: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rpd: unexpected error: %s\n", e.what());
    return 3;
  }
  return 0;
}
