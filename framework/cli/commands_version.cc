// rpd version: the provenance of this build, one "name: value" a line.

#include <cstdio>

#include "framework/cli/command_registry.h"
#include "framework/cli/library_versions.h"

namespace rpd::cli {
namespace {

void AddVersionCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "version", "print the framework version, git revision, build and library versions");
  cmd->callback([] {
    for (const auto& [name, value] : FullProvenance()) {
      std::printf("%s: %s\n", name.c_str(), value.c_str());
    }
  });
}
RPD_REGISTER_COMMANDS(AddVersionCommand);

}  // namespace
}  // namespace rpd::cli
