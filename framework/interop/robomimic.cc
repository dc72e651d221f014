#include "framework/interop/robomimic.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "framework/core/error.h"
#include "framework/core/random.h"
#include "framework/interop/hdf5_file.h"
#include "framework/trace/trace_io.h"

namespace rpd::interop {

namespace fs = std::filesystem;

namespace {

constexpr int kActionSize = 7;  // bowl_x .. bowl_rz, grip

const char* kEefPos = "robot0_eef_pos";
const char* kEefQuat = "robot0_eef_quat";
const char* kGripperQpos = "robot0_gripper_qpos";
const char* kJointPos = "robot0_joint_pos";
const char* kObject = "object";

std::string TraceLabel(const RobomimicTrace& t, std::size_t index) {
  return t.name.empty() ? fmt::format("trace {}", index) : t.name;
}

// every trace is a full trace with state columns and the same joints, objects and rates
void CheckTraces(const std::vector<RobomimicTrace>& traces) {
  if (traces.empty()) throw DataError("robomimic export: no traces");
  const trace::Trace& first = traces.front().trace;
  for (std::size_t i = 0; i < traces.size(); ++i) {
    const trace::Trace& t = traces[i].trace;
    const std::string label = TraceLabel(traces[i], i);
    if (t.form != trace::TraceForm::kFull || !t.HasState() || t.joint_names.empty()) {
      throw DataError(fmt::format(
          "{}: expected a full trace with state columns (q_JOINT, obj_OBJECT_*), as `rpd "
          "generate` writes them; got a {} trace {}",
          label, t.form == trace::TraceForm::kFull ? "full" : "minimal",
          t.HasState() ? "without joint columns" : "without state columns"));
    }
    if (t.samples.empty()) throw DataError(fmt::format("{}: the trace has no samples", label));
    if (t.joint_names != first.joint_names || t.object_names != first.object_names) {
      throw DataError(fmt::format(
          "{}: its joints [{}] and objects [{}] differ from those of {} ([{}], [{}]); one file "
          "holds demonstrations of one robot and scenario",
          label, fmt::join(t.joint_names, ", "), fmt::join(t.object_names, ", "),
          TraceLabel(traces.front(), 0), fmt::join(first.joint_names, ", "),
          fmt::join(first.object_names, ", ")));
    }
    if (t.metadata.sample_rate_hz != first.metadata.sample_rate_hz) {
      throw DataError(fmt::format("{}: sample rate {} Hz differs from the {} Hz of {}", label,
                                  t.metadata.sample_rate_hz, first.metadata.sample_rate_hz,
                                  TraceLabel(traces.front(), 0)));
    }
    for (std::size_t k = 0; k < t.samples.size(); ++k) {
      const double b = t.samples[k].bowl_grip;
      if (b != 0.0 && b != 1.0) {
        throw DataError(fmt::format(
            "{}: sample {}: bowl_grip is {}; expected 0 or 1 (the gripper button), the action's "
            "grip entry",
            label, k, b));
      }
    }
  }
}

// the observations of sample k, key by key (RobomimicObservationKeys order)
struct Observations {
  std::vector<std::vector<double>> values;  // per key: n x width, row-major
  std::vector<std::uint64_t> widths;
};

Observations MakeObservations(const trace::Trace& t) {
  const std::size_t n = t.samples.size();
  const std::size_t joints = t.joint_names.size();
  const std::size_t objects = t.object_names.size();
  Observations o;
  o.widths = {3, 4, 2, joints, 7 * objects};
  o.values.resize(o.widths.size());
  for (std::size_t k = 0; k < o.widths.size(); ++k) o.values[k].reserve(n * o.widths[k]);
  for (const trace::TraceSample& s : t.samples) {
    o.values[0].insert(o.values[0].end(), {s.p_WT.x(), s.p_WT.y(), s.p_WT.z()});
    o.values[1].insert(o.values[1].end(), {s.q_WT[1], s.q_WT[2], s.q_WT[3], s.q_WT[0]});
    o.values[2].insert(o.values[2].end(), {0.5 * s.grip_width, -(0.5 * s.grip_width)});
    o.values[3].insert(o.values[3].end(), s.joint_positions.begin(), s.joint_positions.end());
    for (std::size_t m = 0; m < objects; ++m) {
      const double* p = s.object_poses.data() + 7 * m;  // x y z qw qx qy qz
      o.values[4].insert(o.values[4].end(), {p[0], p[1], p[2], p[4], p[5], p[6], p[3]});
    }
  }
  return o;
}

void WriteDemo(const hdf5::Group& data, int index, const RobomimicTrace& rt, double full_scale) {
  const trace::Trace& t = rt.trace;
  const std::size_t n = t.samples.size();
  const hdf5::Group demo = data.CreateGroup(fmt::format("demo_{}", index));
  demo.WriteAttribute("num_samples", static_cast<std::int64_t>(n));
  demo.WriteAttribute("rpd_source", rt.name);
  demo.WriteAttribute("rpd_sidecar", trace::FormatTraceSidecar(t.metadata));

  std::vector<double> actions, states, rewards(n, 0.0);
  std::vector<std::int64_t> dones(n, 0);
  actions.reserve(n * kActionSize);
  const std::size_t state_width = t.joint_names.size() + 1 + 7 * t.object_names.size();
  states.reserve(n * state_width);
  for (const trace::TraceSample& s : t.samples) {
    for (int k = 0; k < 6; ++k) actions.push_back(s.bowl[k] / full_scale);
    actions.push_back(s.bowl_grip == 1.0 ? 1.0 : -1.0);
    states.insert(states.end(), s.joint_positions.begin(), s.joint_positions.end());
    states.push_back(s.grip_width);
    states.insert(states.end(), s.object_poses.begin(), s.object_poses.end());
  }
  rewards.back() = 1.0;
  dones.back() = 1;
  demo.WriteDoubles("actions", actions, n, kActionSize);
  demo.WriteDoubles("states", states, n, state_width);
  demo.WriteDoubles("rewards", rewards, n);
  demo.WriteIntegers("dones", dones, 64);

  const std::vector<std::string> keys = RobomimicObservationKeys();
  const Observations o = MakeObservations(t);
  const hdf5::Group obs = demo.CreateGroup("obs");
  const hdf5::Group next = demo.CreateGroup("next_obs");
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const std::uint64_t w = o.widths[k];
    obs.WriteDoubles(keys[k], o.values[k], n, w);
    // one sample later; the last one repeated
    std::vector<double> shifted(o.values[k].begin() + static_cast<std::ptrdiff_t>(n > 1 ? w : 0),
                                o.values[k].end());
    if (n > 1)
      shifted.insert(shifted.end(), o.values[k].end() - static_cast<std::ptrdiff_t>(w),
                     o.values[k].end());
    next.WriteDoubles(keys[k], shifted, n, w);
  }

  const hdf5::Group extra = demo.CreateGroup("rpd");
  std::vector<double> times, counts;
  std::vector<std::int64_t> labels, groups;
  for (const trace::TraceSample& s : t.samples) {
    times.push_back(s.t);
    counts.push_back(s.grip_counts);
    labels.push_back(s.label ? trace::BoIndex(*s.label) : -1);
    groups.push_back(s.group ? *s.group : -1);
  }
  extra.WriteDoubles("t", times, n);
  extra.WriteDoubles("grip_counts", counts, n);
  extra.WriteIntegers("bo_label", labels, 8);
  extra.WriteIntegers("group", groups, 32);
}

nlohmann::json EnvArgs(const std::vector<RobomimicTrace>& traces, double full_scale,
                       bool integer_counts) {
  const trace::Trace& first = traces.front().trace;
  const trace::TraceMetadata& m = first.metadata;
  nlohmann::json kwargs = {
      {"scenario", m.scenario},
      {"robot", m.robot},
      {"sample_rate_hz", m.sample_rate_hz},
      {"setpoint_rate_hz", m.setpoint_rate_hz},
      {"joints", first.joint_names},
      {"objects", first.object_names},
      {"bowl_full_scale_counts", full_scale},
      {"bowl_counts_integer", integer_counts},
      {"actions",
       "teach-bowl deflection bowl_x, bowl_y, bowl_z, bowl_rx, bowl_ry, bowl_rz divided by "
       "bowl_full_scale_counts, then the grip button: -1 open, +1 closed"},
      {"states",
       "joint positions (joints), jaw width (m), then per object x, y, z, qw, qx, qy, qz"},
      {"quaternions", "observations: x, y, z, w (robosuite); states: w, x, y, z"},
      {"rpd_version", m.versions.contains("rpd") ? m.versions.at("rpd") : std::string()},
  };
  std::string name = m.scenario.empty() ? "unknown" : m.scenario;
  return {{"env_name", "rpd/" + name}, {"type", 0}, {"env_kwargs", kwargs}};
}

}  // namespace

std::vector<std::string> RobomimicObservationKeys() {
  return {kEefPos, kEefQuat, kGripperQpos, kJointPos, kObject};
}

void WriteRobomimic(const std::vector<RobomimicTrace>& traces, const std::string& path,
                    const RobomimicExportOptions& options) {
  if (!(options.valid_fraction >= 0.0 && options.valid_fraction <= 1.0)) {
    throw ConfigError(fmt::format("--valid-fraction: expected a number in [0, 1]; got {}",
                                  options.valid_fraction));
  }
  if (!(options.bowl_full_scale_counts > 0.0) || !std::isfinite(options.bowl_full_scale_counts)) {
    throw ConfigError(fmt::format("--bowl-full-scale: expected a positive number of counts; got {}",
                                  options.bowl_full_scale_counts));
  }
  CheckTraces(traces);
  const double full_scale = options.bowl_full_scale_counts;
  bool integer_counts = true;
  for (const auto& rt : traces) {
    for (const auto& s : rt.trace.samples) {
      for (double b : s.bowl) {
        integer_counts = integer_counts && std::floor(b) == b;
        if (std::abs(b) > full_scale) {
          throw DataError(
              fmt::format("{}: bowl reading {} exceeds the full-scale count {} (--bowl-full-scale)",
                          rt.name.empty() ? "a trace" : rt.name, b, full_scale));
        }
      }
    }
  }

  // the split: a seeded shuffle, robomimic's count int(fraction * demos)
  std::vector<int> order(traces.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  core::RandomGenerator rng = core::DeriveStream(options.split_seed, "robomimic", "split");
  core::Shuffle(rng, order);
  const auto valid_count =
      static_cast<std::size_t>(options.valid_fraction * static_cast<double>(traces.size()));
  std::set<int> valid(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(valid_count));
  std::vector<std::string> train_names, valid_names;
  for (std::size_t i = 0; i < traces.size(); ++i) {
    (valid.contains(static_cast<int>(i)) ? valid_names : train_names)
        .push_back(fmt::format("demo_{}", i));
  }

  // written to a temporary file beside the target, renamed when complete
  const fs::path target(path);
  const fs::path tmp =
      target.parent_path() / fmt::format(".{}.tmp-{}", target.filename().string(), ::getpid());
  try {
    hdf5::File file = hdf5::File::Create(tmp.string());
    {
      const hdf5::Group data = file.root().CreateGroup("data");
      std::int64_t total = 0;
      for (const auto& rt : traces) total += static_cast<std::int64_t>(rt.trace.samples.size());
      data.WriteAttribute("total", total);
      data.WriteAttribute("env_args", EnvArgs(traces, full_scale, integer_counts).dump());
      for (std::size_t i = 0; i < traces.size(); ++i) {
        WriteDemo(data, static_cast<int>(i), traces[i], full_scale);
      }
      const hdf5::Group mask = file.root().CreateGroup("mask");
      mask.WriteByteStrings("train", train_names);
      mask.WriteByteStrings("valid", valid_names);
    }
    file.Close();
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) throw IoError(fmt::format("{}: cannot write: {}", path, ec.message()));
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

namespace {

std::vector<std::string> StringList(const nlohmann::json& j, const std::string& where,
                                    const char* key) {
  if (!j.contains(key) || !j[key].is_array()) {
    throw DataError(fmt::format("{}: env_kwargs.{}: expected a list of names", where, key));
  }
  std::vector<std::string> out;
  for (const auto& v : j[key]) {
    if (!v.is_string()) {
      throw DataError(fmt::format("{}: env_kwargs.{}: expected a list of names; got {}", where, key,
                                  j[key].dump()));
    }
    out.push_back(v.get<std::string>());
  }
  return out;
}

// demo_N -> N, or -1 for another name
long DemoIndex(const std::string& name) {
  if (name.rfind("demo_", 0) != 0 || name.size() == 5) return -1;
  long value = 0;
  for (std::size_t i = 5; i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9' || value > 100000000) return -1;
    value = value * 10 + (name[i] - '0');
  }
  return value;
}

RobomimicTrace ReadDemo(const hdf5::Group& demo, const std::vector<std::string>& joints,
                        const std::vector<std::string>& objects, double full_scale,
                        bool integer_counts, const nlohmann::json& kwargs) {
  const std::int64_t num = demo.ReadIntegerAttribute("num_samples");
  if (num < 1) {
    throw DataError(
        fmt::format("{}: attribute 'num_samples': expected at least 1; got {}", demo.Where(), num));
  }
  const auto n = static_cast<std::uint64_t>(num);
  RobomimicTrace out;
  trace::Trace& t = out.trace;
  t.form = trace::TraceForm::kFull;
  t.joint_names = joints;
  t.object_names = objects;
  if (demo.HasAttribute("rpd_sidecar")) {
    t.metadata = trace::ParseTraceSidecar(demo.ReadStringAttribute("rpd_sidecar"),
                                          demo.Where() + " attribute rpd_sidecar");
  } else {
    t.metadata.scenario = kwargs.value("scenario", "");
    t.metadata.robot = kwargs.value("robot", "");
    t.metadata.sample_rate_hz = kwargs.value("sample_rate_hz", 0.0);
    t.metadata.setpoint_rate_hz = kwargs.value("setpoint_rate_hz", 0.0);
  }
  if (demo.HasAttribute("rpd_source")) out.name = demo.ReadStringAttribute("rpd_source");

  const std::vector<double> actions = demo.ReadDoubles("actions", {n, kActionSize});
  const hdf5::Group obs = demo.OpenGroup("obs");
  const std::vector<double> pos = obs.ReadDoubles(kEefPos, {n, 3});
  const std::vector<double> quat = obs.ReadDoubles(kEefQuat, {n, 4});
  const std::vector<double> qpos = obs.ReadDoubles(kGripperQpos, {n, 2});
  const std::vector<double> q = obs.ReadDoubles(kJointPos, {n, joints.size()});
  const std::vector<double> poses = obs.ReadDoubles(kObject, {n, 7 * objects.size()});
  const hdf5::Group extra = demo.OpenGroup("rpd");
  const std::vector<double> times = extra.ReadDoubles("t", {n});
  const std::vector<double> counts = extra.ReadDoubles("grip_counts", {n});
  const std::vector<std::int64_t> labels = extra.ReadIntegers("bo_label", {n});
  const std::vector<std::int64_t> groups = extra.ReadIntegers("group", {n});

  t.samples.resize(n);
  for (std::uint64_t k = 0; k < n; ++k) {
    trace::TraceSample& s = t.samples[k];
    s.t = times[k];
    if (!std::isfinite(s.t) || (k > 0 && !(s.t > times[k - 1]))) {
      throw DataError(fmt::format("{}: sample {}: time {} is not finite and increasing",
                                  extra.Where("t"), k, s.t));
    }
    for (int a = 0; a < 6; ++a) {
      const double c = actions[k * kActionSize + a] * full_scale;
      s.bowl[a] = integer_counts ? std::round(c) : c;
    }
    s.bowl_grip = actions[k * kActionSize + 6] > 0.0 ? 1.0 : 0.0;
    s.p_WT = Eigen::Vector3d(pos[3 * k], pos[3 * k + 1], pos[3 * k + 2]);
    s.q_WT = Eigen::Vector4d(quat[4 * k + 3], quat[4 * k], quat[4 * k + 1], quat[4 * k + 2]);
    s.grip_width = qpos[2 * k] - qpos[2 * k + 1];
    s.grip_counts = counts[k];
    if (labels[k] < -1 || labels[k] > 4) {
      throw DataError(fmt::format("{}: sample {}: expected a BO index in [-1, 4]; got {}",
                                  extra.Where("bo_label"), k, labels[k]));
    }
    if (labels[k] >= 0) s.label = trace::BoFromIndex(static_cast<int>(labels[k]));
    if (groups[k] < -1 || groups[k] > 1000000) {
      throw DataError(fmt::format("{}: sample {}: expected a group index >= -1; got {}",
                                  extra.Where("group"), k, groups[k]));
    }
    if (groups[k] >= 0) s.group = static_cast<int>(groups[k]);
    s.joint_positions.assign(q.begin() + static_cast<std::ptrdiff_t>(k * joints.size()),
                             q.begin() + static_cast<std::ptrdiff_t>((k + 1) * joints.size()));
    s.object_poses.reserve(7 * objects.size());
    for (std::size_t m = 0; m < objects.size(); ++m) {
      const double* p = poses.data() + 7 * (k * objects.size() + m);  // x y z qx qy qz qw
      for (double v : {p[0], p[1], p[2], p[6], p[3], p[4], p[5]}) s.object_poses.push_back(v);
    }
  }
  return out;
}

}  // namespace

std::vector<RobomimicTrace> ReadRobomimic(const std::string& path) {
  const hdf5::File file = hdf5::File::Open(path);
  const hdf5::Group data = file.root().OpenGroup("data");
  const std::int64_t total = data.ReadIntegerAttribute("total");
  nlohmann::json env;
  try {
    env = nlohmann::json::parse(data.ReadStringAttribute("env_args"));
  } catch (const nlohmann::json::exception& e) {
    throw DataError(
        fmt::format("{}: attribute 'env_args': invalid JSON: {}", data.Where(), e.what()));
  }
  const std::string where = data.Where() + " attribute env_args";
  if (!env.is_object() || !env.contains("env_kwargs") || !env["env_kwargs"].is_object()) {
    throw DataError(fmt::format("{}: expected an object with env_kwargs", where));
  }
  const nlohmann::json& kwargs = env["env_kwargs"];
  const std::vector<std::string> joints = StringList(kwargs, where, "joints");
  const std::vector<std::string> objects = StringList(kwargs, where, "objects");
  if (!kwargs.contains("bowl_full_scale_counts") || !kwargs["bowl_full_scale_counts"].is_number() ||
      !(kwargs["bowl_full_scale_counts"].get<double>() > 0.0)) {
    throw DataError(
        fmt::format("{}: env_kwargs.bowl_full_scale_counts: expected a positive number", where));
  }
  const double full_scale = kwargs["bowl_full_scale_counts"].get<double>();
  const bool integer_counts = kwargs.value("bowl_counts_integer", false);

  std::vector<std::pair<long, std::string>> demos;
  for (const std::string& name : data.Children()) {
    const long index = DemoIndex(name);
    if (index < 0) {
      throw DataError(fmt::format(
          "{}: expected only groups demo_N in /data (robomimic reads every key of /data as a "
          "demo); got '{}'",
          data.Where(name), name));
    }
    demos.emplace_back(index, name);
  }
  if (demos.empty()) throw DataError(fmt::format("{}: no demo_N groups", data.Where()));
  std::sort(demos.begin(), demos.end());
  std::vector<RobomimicTrace> out;
  std::int64_t samples = 0;
  for (const auto& [index, name] : demos) {
    out.push_back(
        ReadDemo(data.OpenGroup(name), joints, objects, full_scale, integer_counts, kwargs));
    samples += static_cast<std::int64_t>(out.back().trace.samples.size());
  }
  if (samples != total) {
    throw DataError(fmt::format("{}: attribute 'total' is {}; the demos hold {} samples",
                                data.Where(), total, samples));
  }
  return out;
}

}  // namespace rpd::interop
