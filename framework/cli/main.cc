// rpd: the command-line front end. Subcommands live in commands_*.cc and register themselves.
// Exit codes: 0 success; 2 bad input, config or usage (the message names file, line and key);
// other codes are documented by the subcommand that returns them.

#include <algorithm>
#include <cstdio>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "framework/cli/command_registry.h"
#include "framework/core/error.h"
#include "framework/core/logging.h"

namespace rpd::cli {

std::vector<CommandAdder>& CommandAdders() {
  static std::vector<CommandAdder> adders;
  return adders;
}

namespace {

// `rpd --help` lists the commands in the order of the pipeline, grouped by stage. `plot` appears
// twice: it draws a trace (`rpd plot trace`) and an experiment's figures (`rpd plot RESULTS`).
struct HelpEntry {
  const char* group;
  const char* name;
  const char* description;  // nullptr: the command's own description
};
constexpr HelpEntry kHelpOrder[] = {
    {"Robot and world", "robot", nullptr},
    {"Robot and world", "world", nullptr},
    {"Demonstrations", "generate", nullptr},
    {"Demonstrations", "plot",
     "plot trace TRACE.csv: a trace's tool position, gripper and BO "
     "spans (the seed's Figure 9)"},
    {"Demonstrations", "export", nullptr},
    {"Demonstrations", "import", nullptr},
    {"Demonstrations", "synthesize-traces", nullptr},
    {"Segmentation", "filter", nullptr},
    {"Segmentation", "train", nullptr},
    {"Segmentation", "segment", nullptr},
    {"Segmentation", "evaluate-segmenter", nullptr},
    {"Induction and execution", "induce", nullptr},
    {"Induction and execution", "plan", nullptr},
    {"Induction and execution", "worlds", nullptr},
    {"Induction and execution", "execute", nullptr},
    {"Induction and execution", "valii", nullptr},
    {"Experiments", "run", nullptr},
    {"Experiments", "table", nullptr},
    {"Experiments", "plot",
     "plot RESULTS: an experiment's figures (headline metrics; --all "
     "for every metric)"},
    {"Experiments", "report", nullptr},
    {"Experiments", "merge", nullptr},
    {"Experiments", "list", nullptr},
    {"About", "version", nullptr},
};

// "  name    description" with the description wrapped at 100 columns
void FormatEntry(std::ostream& out, const std::string& name, const std::string& description,
                 std::size_t width) {
  std::string line = "  " + name;
  const std::size_t indent = std::max(width, line.size() + 2);
  line.resize(indent, ' ');
  std::istringstream words(description);
  std::string word;
  bool first = true;
  while (words >> word) {
    if (!first && line.size() + 1 + word.size() > 100) {
      out << line << "\n";
      line = std::string(indent, ' ');
      first = true;
    }
    if (!first) line += ' ';
    line += word;
    first = false;
  }
  out << line << "\n";
}

class PipelineFormatter : public CLI::Formatter {
 public:
  std::string make_subcommands(const CLI::App* app, CLI::AppFormatMode mode) const override {
    if (app->get_parent() != nullptr || mode == CLI::AppFormatMode::All) {
      return CLI::Formatter::make_subcommands(app, mode);
    }
    const std::vector<const CLI::App*> commands = app->get_subcommands({});
    const auto find = [&](const std::string& name) -> const CLI::App* {
      for (const CLI::App* c : commands) {
        if (c->get_name() == name) return c;
      }
      return nullptr;
    };
    std::ostringstream out;
    std::string group;
    for (const HelpEntry& e : kHelpOrder) {
      const CLI::App* c = find(e.name);
      if (c == nullptr) continue;
      if (group != e.group) {
        group = e.group;
        out << "\n" << group << ":\n";
      }
      FormatEntry(out, c->get_name(), e.description ? e.description : c->get_description(),
                  get_column_width());
    }
    // a command missing from the order above is still listed
    bool other = false;
    for (const CLI::App* c : commands) {
      const bool listed = std::any_of(std::begin(kHelpOrder), std::end(kHelpOrder),
                                      [&](const HelpEntry& e) { return c->get_name() == e.name; });
      if (listed || c->get_name().empty()) continue;
      if (!other) out << "\nOther commands:\n";
      other = true;
      FormatEntry(out, c->get_name(), c->get_description(), get_column_width());
    }
    return out.str();
  }
};

// the CLI11 group of every command: its stage (the first entry of kHelpOrder naming it)
void SetHelpGroups(CLI::App& app) {
  for (CLI::App* c : app.get_subcommands([](CLI::App*) { return true; })) {
    const auto* e = std::find_if(std::begin(kHelpOrder), std::end(kHelpOrder),
                                 [&](const HelpEntry& h) { return c->get_name() == h.name; });
    c->group(e == std::end(kHelpOrder) ? "Other commands" : e->group);
  }
}

}  // namespace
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
  rpd::cli::SetHelpGroups(app);
  auto formatter = std::make_shared<rpd::cli::PipelineFormatter>();
  formatter->column_width(24);
  app.formatter(formatter);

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
