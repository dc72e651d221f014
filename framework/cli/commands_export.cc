// rpd export --format robomimic DIR -o demos.hdf5: a folder of traces as a robomimic dataset.
// rpd import demos.hdf5 -o DIR: such a file back to trace files.

#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

#include <fmt/format.h>

#include "framework/analysis/evaluation.h"
#include "framework/cli/command_registry.h"
#include "framework/core/error.h"
#include "framework/core/logging.h"
#include "framework/demo/demonstrator.h"
#include "framework/interop/robomimic.h"
#include "framework/trace/trace_io.h"

namespace rpd::cli {
namespace {

namespace fs = std::filesystem;

// a trace file name from a file (only its last component, a plain NAME.csv)
bool PlainTraceName(const std::string& name) {
  if (name.size() < 5 || name.compare(name.size() - 4, 4, ".csv") != 0) return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return name.front() != '.';
}

void AddExportCommands(CLI::App& app) {
  struct ExportArgs {
    std::string format = "robomimic";
    std::string dir;
    std::string out;
    interop::RobomimicExportOptions options;
    double full_scale = 0.0;
  };
  auto args = std::make_shared<ExportArgs>();
  auto* exp = app.add_subcommand(
      "export",
      "write a folder of traces (rpd generate) as a robomimic HDF5 dataset: actions, states, "
      "obs/next_obs, rewards, dones, mask/train|valid, plus the BO labels and groups");
  exp->add_option("--format", args->format, "robomimic (the only format)")
      ->check(CLI::IsMember({"robomimic"}))
      ->capture_default_str();
  exp->add_option("dir", args->dir, "folder of trace files (*.csv with state columns)")->required();
  exp->add_option("-o,--output", args->out, "the HDF5 file to write (demos.hdf5)")->required();
  exp->add_option("--valid-fraction", args->options.valid_fraction,
                  "fraction of the demonstrations in mask/valid (rounded down)")
      ->capture_default_str();
  exp->add_option("--split-seed", args->options.split_seed,
                  "seed of the train/valid split (DeriveStream(seed, robomimic, split))")
      ->capture_default_str();
  exp->add_option("--bowl-full-scale", args->full_scale,
                  "teach-bowl counts at full deflection (actions = counts / this; default: "
                  "teach_bowl.full_scale_counts of DIR/demonstrator.yaml, else 500)");
  exp->callback([args] {
    interop::RobomimicExportOptions options = args->options;
    const std::string config = (fs::path(args->dir) / "demonstrator.yaml").string();
    if (args->full_scale > 0.0) {
      options.bowl_full_scale_counts = args->full_scale;
    } else if (fs::exists(config)) {
      options.bowl_full_scale_counts =
          core::LoadYamlFile<demo::DemonstratorConfig>(config).teach_bowl.full_scale_counts;
    } else {
      options.bowl_full_scale_counts = demo::TeachBowlConfig{}.full_scale_counts;
      core::Logger().info("{}: no demonstrator.yaml; teach-bowl full scale {} counts", args->dir,
                          options.bowl_full_scale_counts);
    }
    std::vector<interop::RobomimicTrace> traces;
    for (auto& t : analysis::ReadTraceDirectory(args->dir)) {
      traces.push_back({fs::path(t.path).filename().string(), std::move(t.trace)});
    }
    interop::WriteRobomimic(traces, args->out, options);
    std::printf("wrote %zu demonstrations to %s\n", traces.size(), args->out.c_str());
  });

  auto import_args = std::make_shared<std::pair<std::string, std::string>>();
  auto* imp = app.add_subcommand(
      "import", "read a robomimic HDF5 dataset written by rpd export back to trace files");
  imp->add_option("file", import_args->first, "the HDF5 file (demos.hdf5)")->required();
  imp->add_option("-o,--output", import_args->second, "folder to write the traces to (created)")
      ->required();
  imp->callback([import_args] {
    const auto traces = interop::ReadRobomimic(import_args->first);
    // every file name first, so that a clash writes nothing
    std::vector<std::string> names;
    std::set<std::string> seen;
    for (std::size_t i = 0; i < traces.size(); ++i) {
      std::string name = traces[i].name;
      if (!PlainTraceName(name)) name = fmt::format("demo_{}.csv", i);
      if (!seen.insert(name).second) {
        throw DataError(
            fmt::format("{}: two demonstrations are named {}", import_args->first, name));
      }
      names.push_back(name);
    }
    fs::create_directories(import_args->second);
    for (std::size_t i = 0; i < traces.size(); ++i) {
      trace::WriteTrace(traces[i].trace, (fs::path(import_args->second) / names[i]).string());
    }
    std::printf("wrote %zu traces to %s\n", traces.size(), import_args->second.c_str());
  });
}
RPD_REGISTER_COMMANDS(AddExportCommands);

}  // namespace
}  // namespace rpd::cli
