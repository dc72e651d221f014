#include "framework/interop/robomimic.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "framework/core/error.h"
#include "framework/core/random.h"
#include "framework/interop/hdf5_file.h"
#include "framework/trace/trace_io.h"

namespace rpd::interop {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::uint64_t TestSeed() {
  const char* env = std::getenv("RPD_TEST_SEED");
  const std::uint64_t seed = env ? std::stoull(env) : 20240618;
  std::printf("robomimic_test seed %llu (set RPD_TEST_SEED to change)\n",
              static_cast<unsigned long long>(seed));
  return seed;
}

// a full trace with state columns: random but valid values (integer bowl counts within the full
// scale, unit quaternions, labels and groups with some gaps)
trace::Trace MakeTrace(std::uint64_t seed, int samples) {
  core::RandomGenerator rng = core::DeriveStream(seed, "trace", "robomimic_test");
  trace::Trace t;
  t.form = trace::TraceForm::kFull;
  t.joint_names = {"joint1", "joint2", "joint3", "joint4", "joint5", "joint6"};
  t.object_names = {"cyl1", "cub1"};
  for (int k = 0; k < samples; ++k) {
    trace::TraceSample s;
    s.t = 0.1 * k + 0.013 * core::Uniform01(rng);
    for (int a = 0; a < 6; ++a) s.bowl[a] = static_cast<double>(core::UniformInt(rng, -500, 500));
    if (k == 1) s.bowl[2] = -0.0;
    s.bowl_grip = core::Bernoulli(rng, 0.5) ? 1.0 : 0.0;
    s.p_WT = Eigen::Vector3d(core::Uniform(rng, -0.3, 0.3), core::Uniform(rng, 0.1, 0.3),
                             core::Uniform(rng, 0.4, 0.6));
    Eigen::Vector4d q(core::Normal(rng, 0, 1), core::Normal(rng, 0, 1), core::Normal(rng, 0, 1),
                      core::Normal(rng, 0, 1));
    s.q_WT = q.normalized();
    s.grip_width = core::Uniform(rng, 0.0, 0.08);
    s.grip_counts = std::round(445 + 56175 * s.grip_width);
    if (k % 5 != 3) s.label = trace::BoFromIndex(static_cast<int>(core::UniformInt(rng, 0, 4)));
    if (k % 7 != 2) s.group = static_cast<int>(core::UniformInt(rng, 0, 3));
    for (int j = 0; j < 6; ++j) s.joint_positions.push_back(core::Uniform(rng, -3, 3));
    for (int o = 0; o < 2; ++o) {
      Eigen::Vector4d r(core::Normal(rng, 0, 1), 0, 0, core::Normal(rng, 0, 1));
      r.normalize();
      for (double v : {core::Uniform(rng, -0.3, 0.3), core::Uniform(rng, 0.1, 0.3),
                       core::Uniform(rng, 0.4, 0.6), r[0], r[1], r[2], r[3]}) {
        s.object_poses.push_back(v);
      }
    }
    t.samples.push_back(s);
  }
  t.metadata.scenario = "paper_case";
  t.metadata.seed = seed;
  t.metadata.profile = "novice";
  t.metadata.robot = "puma260";
  t.metadata.sample_rate_hz = 10;
  t.metadata.setpoint_rate_hz = 100;
  t.metadata.versions = {{"rpd", "0.1.0"}};
  t.metadata.extra["batch"] = {{"seed", 3}, {"index", 0}};
  return t;
}

std::vector<RobomimicTrace> MakeTraces(int count, int samples = 12) {
  const std::uint64_t seed = TestSeed();
  std::vector<RobomimicTrace> out;
  for (int i = 0; i < count; ++i) {
    out.push_back({fmt::format("paper_case_{:04d}.csv", i), MakeTrace(seed + i, samples + i)});
  }
  return out;
}

std::string TempPath(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) /
                       fmt::format("rpd_robomimic_test_{}_{}", getpid(),
                                   testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::create_directories(dir);
  return (dir / name).string();
}

TEST(RobomimicTest, RoundTripGivesTheSameTraces) {
  const auto traces = MakeTraces(3);
  const std::string path = TempPath("demos.hdf5");
  WriteRobomimic(traces, path);
  const auto back = ReadRobomimic(path);
  ASSERT_EQ(back.size(), traces.size());
  for (std::size_t i = 0; i < traces.size(); ++i) {
    EXPECT_EQ(back[i].name, traces[i].name);
    EXPECT_TRUE(back[i].trace == traces[i].trace) << traces[i].name;
    // the files are byte-identical too
    EXPECT_EQ(trace::FormatTraceCsv(back[i].trace), trace::FormatTraceCsv(traces[i].trace));
    EXPECT_EQ(trace::FormatTraceSidecar(back[i].trace.metadata),
              trace::FormatTraceSidecar(traces[i].trace.metadata));
  }
  // -0 counts keep their sign
  EXPECT_TRUE(std::signbit(back[0].trace.samples[1].bowl[2]));
  // no temporary file is left
  for (const auto& e : fs::directory_iterator(fs::path(path).parent_path())) {
    EXPECT_EQ(e.path().filename(), "demos.hdf5");
  }
}

TEST(RobomimicTest, LayoutIsRobomimics) {
  const auto traces = MakeTraces(10);
  const std::string path = TempPath("demos.hdf5");
  WriteRobomimic(traces, path);
  const hdf5::File file = hdf5::File::Open(path);
  const hdf5::Group data = file.root().OpenGroup("data");
  std::int64_t total = 0;
  for (const auto& t : traces) total += static_cast<std::int64_t>(t.trace.samples.size());
  EXPECT_EQ(data.ReadIntegerAttribute("total"), total);
  const auto env = nlohmann::json::parse(data.ReadStringAttribute("env_args"));
  EXPECT_EQ(env["env_name"], "rpd/paper_case");
  EXPECT_EQ(env["env_kwargs"]["robot"], "puma260");
  EXPECT_EQ(env["env_kwargs"]["sample_rate_hz"], 10.0);
  EXPECT_EQ(env["env_kwargs"]["bowl_full_scale_counts"], 500.0);
  EXPECT_EQ(env["env_kwargs"]["bowl_counts_integer"], true);
  EXPECT_EQ(data.Children().size(), 10u);
  for (int i = 0; i < 10; ++i) {
    const hdf5::Group demo = data.OpenGroup(fmt::format("demo_{}", i));
    const trace::Trace& t = traces[static_cast<std::size_t>(i)].trace;
    const std::uint64_t n = t.samples.size();
    EXPECT_EQ(demo.ReadIntegerAttribute("num_samples"), static_cast<std::int64_t>(n));
    const auto actions = demo.ReadDoubles("actions", {n, 7});
    for (std::uint64_t k = 0; k < n; ++k) {
      for (int a = 0; a < 7; ++a) {
        EXPECT_LE(std::abs(actions[k * 7 + a]), 1.0);
      }
      EXPECT_EQ(actions[k * 7 + 6], t.samples[k].bowl_grip == 1.0 ? 1.0 : -1.0);
      EXPECT_EQ(actions[k * 7], t.samples[k].bowl[0] / 500.0);
    }
    EXPECT_EQ(demo.DatasetShape("states"), (hdf5::Shape{n, 6 + 1 + 14}));
    const auto rewards = demo.ReadDoubles("rewards", {n});
    EXPECT_EQ(rewards.back(), 1.0);
    EXPECT_EQ(rewards.front(), 0.0);
    const auto dones = demo.ReadIntegers("dones", {n});
    EXPECT_EQ(dones.back(), 1);
    for (const char* group : {"obs", "next_obs"}) {
      const hdf5::Group obs = demo.OpenGroup(group);
      const auto keys = RobomimicObservationKeys();
      EXPECT_EQ(obs.Children().size(), keys.size());
      for (const auto& key : keys) EXPECT_TRUE(obs.Has(key)) << key;
      const auto quat = obs.ReadDoubles("robot0_eef_quat", {n, 4});
      const std::uint64_t k = std::string(group) == "obs" ? 0 : 1;
      EXPECT_EQ(quat[0], t.samples[k].q_WT[1]);  // x first
      EXPECT_EQ(quat[3], t.samples[k].q_WT[0]);  // w last
      EXPECT_EQ(obs.DatasetShape("robot0_joint_pos"), (hdf5::Shape{n, 6}));
      const auto objects = obs.ReadDoubles("object", {n, 14});
      // cub1 (the second object): x first, qw last
      EXPECT_EQ(objects[7], t.samples[k].object_poses[7]);
      EXPECT_EQ(objects[13], t.samples[k].object_poses[10]);
      const auto qpos = obs.ReadDoubles("robot0_gripper_qpos", {n, 2});
      EXPECT_EQ(qpos[0] - qpos[1], t.samples[k].grip_width);
    }
    // next_obs: one sample later, the last one repeated
    const auto pos = demo.OpenGroup("obs").ReadDoubles("robot0_eef_pos", {n, 3});
    const auto next = demo.OpenGroup("next_obs").ReadDoubles("robot0_eef_pos", {n, 3});
    EXPECT_EQ(next[0], pos[3]);
    EXPECT_EQ(next[3 * (n - 1)], pos[3 * (n - 1)]);
    const hdf5::Group extra = demo.OpenGroup("rpd");
    EXPECT_EQ(extra.DatasetKind("bo_label"), hdf5::ElementKind::kInteger);
    EXPECT_EQ(extra.DatasetShape("group"), (hdf5::Shape{n}));
  }
  const hdf5::Group mask = file.root().OpenGroup("mask");
  const auto train = mask.ReadStrings("train");
  const auto valid = mask.ReadStrings("valid");
  EXPECT_EQ(valid.size(), 1u);  // int(0.1 * 10)
  EXPECT_EQ(train.size(), 9u);
  std::set<std::string> all(train.begin(), train.end());
  all.insert(valid.begin(), valid.end());
  EXPECT_EQ(all.size(), 10u);
  EXPECT_TRUE(all.contains("demo_0") && all.contains("demo_9"));
}

TEST(RobomimicTest, SplitDependsOnItsSeedOnly) {
  const auto traces = MakeTraces(10, 3);
  std::vector<std::string> valid;
  for (std::uint64_t seed : {0, 0, 1}) {
    RobomimicExportOptions o;
    o.split_seed = seed;
    o.valid_fraction = 0.3;
    const std::string path = TempPath(fmt::format("split{}.hdf5", valid.size()));
    WriteRobomimic(traces, path, o);
    const auto v = hdf5::File::Open(path).root().OpenGroup("mask").ReadStrings("valid");
    EXPECT_EQ(v.size(), 3u);
    valid.push_back(fmt::format("{}", fmt::join(v, ",")));
  }
  EXPECT_EQ(valid[0], valid[1]);
  EXPECT_NE(valid[0], valid[2]);
}

TEST(RobomimicTest, ExportRefusesTracesWithoutState) {
  auto traces = MakeTraces(2, 3);
  const std::string path = TempPath("x.hdf5");
  auto bare = traces;
  bare[1].trace.joint_names.clear();
  bare[1].trace.object_names.clear();
  for (auto& s : bare[1].trace.samples) {
    s.joint_positions.clear();
    s.object_poses.clear();
  }
  try {
    WriteRobomimic(bare, path);
    FAIL();
  } catch (const DataError& e) {
    EXPECT_THAT(e.what(), HasSubstr("paper_case_0001.csv: expected a full trace with state "
                                    "columns (q_JOINT, obj_OBJECT_*), as `rpd generate` writes "
                                    "them; got a full trace without state columns"));
  }
  auto other = traces;
  other[1].trace.object_names = {"cyl1", "cub2"};
  try {
    WriteRobomimic(other, path);
    FAIL();
  } catch (const DataError& e) {
    EXPECT_THAT(e.what(), HasSubstr("paper_case_0001.csv: its joints"));
    EXPECT_THAT(e.what(), HasSubstr("one file holds demonstrations of one robot and scenario"));
  }
  auto grip = traces;
  grip[0].trace.samples[2].bowl_grip = 0.5;
  EXPECT_THROW(WriteRobomimic(grip, path), DataError);
  auto big = traces;
  big[0].trace.samples[0].bowl[0] = 501;
  try {
    WriteRobomimic(big, path);
    FAIL();
  } catch (const DataError& e) {
    EXPECT_THAT(e.what(), HasSubstr("bowl reading 501 exceeds the full-scale count 500"));
  }
  RobomimicExportOptions o;
  o.valid_fraction = 1.5;
  EXPECT_THROW(WriteRobomimic(traces, path, o), ConfigError);
  EXPECT_FALSE(fs::exists(path));
}

// ----- malformed files: a valid export, then one thing broken with the HDF5 API

class Mutable {
 public:
  explicit Mutable(const std::string& path) : path_(path) {
    file_ = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    EXPECT_GE(file_, 0);
  }
  ~Mutable() { H5Fclose(file_); }
  void Delete(const std::string& object) {
    EXPECT_GE(H5Ldelete(file_, object.c_str(), H5P_DEFAULT), 0);
  }
  hdf5::Group Open(const std::string& group) {
    return hdf5::Group(hdf5::Handle(H5Gopen2(file_, group.c_str(), H5P_DEFAULT), H5Gclose), path_,
                       group);
  }

 private:
  std::string path_;
  hid_t file_ = -1;
};

std::string ExportForBreaking() {
  const std::string path = TempPath("broken.hdf5");
  WriteRobomimic(MakeTraces(2, 5), path);
  return path;
}

void ExpectImportError(const std::string& path, const std::string& message) {
  try {
    ReadRobomimic(path);
    FAIL() << "no error; expected " << message;
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr(message));
  }
}

TEST(RobomimicImportTest, MissingGroup) {
  const std::string path = ExportForBreaking();
  Mutable(path).Delete("/data/demo_1/obs");
  ExpectImportError(path, path + ": /data/demo_1/obs: missing group");
  const std::string none = ExportForBreaking();
  Mutable(none).Delete("/data");
  ExpectImportError(none, none + ": /data: missing group");
}

TEST(RobomimicImportTest, MissingDatasetAndAttribute) {
  const std::string path = ExportForBreaking();
  Mutable(path).Delete("/data/demo_0/rpd/t");
  ExpectImportError(path, path + ": /data/demo_0/rpd/t: missing dataset");
  const std::string attr = ExportForBreaking();
  {
    Mutable m(attr);
    hdf5::Group demo = m.Open("/data/demo_0");
    EXPECT_GE(H5Adelete(demo.id(), "num_samples"), 0);
  }
  ExpectImportError(attr, attr + ": /data/demo_0: missing attribute 'num_samples'");
}

TEST(RobomimicImportTest, WrongShape) {
  const std::string path = ExportForBreaking();
  {
    Mutable m(path);
    m.Delete("/data/demo_0/actions");
    m.Open("/data/demo_0").WriteDoubles("actions", std::vector<double>(30, 0.0), 5, 6);
  }
  ExpectImportError(path, path + ": /data/demo_0/actions: expected shape (5, 7); got (5, 6)");
  const std::string rows = ExportForBreaking();
  {
    Mutable m(rows);
    m.Delete("/data/demo_1/obs/object");
    m.Open("/data/demo_1/obs").WriteDoubles("object", std::vector<double>(42, 0.0), 3, 14);
  }
  ExpectImportError(rows, rows + ": /data/demo_1/obs/object: expected shape (6, 14); got (3, 14)");
}

TEST(RobomimicImportTest, WrongType) {
  const std::string path = ExportForBreaking();
  {
    Mutable m(path);
    m.Delete("/data/demo_0/obs/robot0_joint_pos");
    m.Open("/data/demo_0/obs").WriteIntegers("robot0_joint_pos", std::vector<std::int64_t>(30, 1));
  }
  ExpectImportError(path, path +
                              ": /data/demo_0/obs/robot0_joint_pos: expected shape (5, 6); "
                              "got (30,)");
  const std::string ints = ExportForBreaking();
  {
    Mutable m(ints);
    m.Delete("/data/demo_0/rpd/t");
    m.Open("/data/demo_0/rpd").WriteIntegers("t", std::vector<std::int64_t>(5, 1));
  }
  ExpectImportError(ints, ints +
                              ": /data/demo_0/rpd/t: expected a dataset of floating-point "
                              "numbers; got integer elements");
  const std::string labels = ExportForBreaking();
  {
    Mutable m(labels);
    m.Delete("/data/demo_0/rpd/bo_label");
    m.Open("/data/demo_0/rpd").WriteDoubles("bo_label", std::vector<double>(5, 1.0), 5);
  }
  ExpectImportError(labels, labels +
                                ": /data/demo_0/rpd/bo_label: expected a dataset of integer "
                                "numbers; got floating-point elements");
  const std::string group = ExportForBreaking();
  {
    Mutable m(group);
    m.Delete("/data/demo_0/obs");
    m.Open("/data/demo_0").WriteDoubles("obs", {1.0}, 1);
  }
  ExpectImportError(group, group + ": /data/demo_0/obs: expected a group; got a dataset");
}

TEST(RobomimicImportTest, InconsistentContents) {
  const std::string extra = ExportForBreaking();
  Mutable(extra).Open("/data").CreateGroup("notes");
  ExpectImportError(extra, extra + ": /data/notes: expected only groups demo_N in /data");
  const std::string total = ExportForBreaking();
  {
    Mutable m(total);
    hdf5::Group data = m.Open("/data");
    EXPECT_GE(H5Adelete(data.id(), "total"), 0);
    data.WriteAttribute("total", std::int64_t{3});
  }
  ExpectImportError(total, total + ": /data: attribute 'total' is 3; the demos hold 11 samples");
  const std::string env = ExportForBreaking();
  {
    Mutable m(env);
    hdf5::Group data = m.Open("/data");
    EXPECT_GE(H5Adelete(data.id(), "env_args"), 0);
    data.WriteAttribute("env_args", std::string("{\"env_kwargs\": {}}"));
  }
  ExpectImportError(env, env +
                             ": /data attribute env_args: env_kwargs.joints: expected a list "
                             "of names");
  const std::string label = ExportForBreaking();
  {
    Mutable m(label);
    m.Delete("/data/demo_0/rpd/bo_label");
    m.Open("/data/demo_0/rpd").WriteIntegers("bo_label", {0, 1, 7, 2, 3}, 8);
  }
  ExpectImportError(label, label +
                               ": /data/demo_0/rpd/bo_label: sample 2: expected a BO index in "
                               "[-1, 4]; got 7");
}

TEST(RobomimicImportTest, NotAnHdf5File) {
  const std::string path = TempPath("demos.csv");
  { std::ofstream(path) << "t,bowl_x\n"; }
  ExpectImportError(path, path + ": not an HDF5 file");
  ExpectImportError(TempPath("absent.hdf5"), "absent.hdf5: no such file");
}

}  // namespace
}  // namespace rpd::interop
