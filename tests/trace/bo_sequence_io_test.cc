// BO-sequence files: golden files, exact round trips through files, and every malformed input the
// reader rejects, with its message.

#include "framework/trace/bo_sequence_io.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <utility>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"

namespace rpd::trace {
namespace {

const std::string kData = std::string(RPD_SOURCE_DIR) + "/tests/data/trace/";

DemoBo Bo(BoKind kind, Eigen::Vector3d start, Eigen::Vector3d end, double width, double counts) {
  DemoBo bo;
  bo.kind = kind;
  bo.p_start_W = std::move(start);
  bo.p_end_W = std::move(end);
  bo.grip_width = width;
  bo.grip_counts = counts;
  return bo;
}

// the first object group of the seed's Figure 8 as a segmenter reports it (millimetres there,
// metres here), with spans, a tool yaw, and a depart whose width is unknown
BoSequence Figure8Sequence() {
  BoSequence s;
  s.source = "segmenter tdnn (model.json)";
  s.scenario = "paper_case";
  s.trace = "paper_case_0000.csv";
  s.sample_rate_hz = 10;
  const Eigen::Vector3d a(0.22, 0.092, 0.378), b(0.22, 0.223, 0.402), c(0.22, 0.223, 0.429),
      d(0.202, 0.255, 0.32);
  s.bos = {Bo(BoKind::kTransfer, a, b, 0.08, 4939), Bo(BoKind::kApproach, b, c, 0.08, 4939),
           Bo(BoKind::kGrip, c, c, 0.018, 2692),
           Bo(BoKind::kDepart, c, d, std::numeric_limits<double>::quiet_NaN(), 2692)};
  const int samples[4][2] = {{0, 8}, {9, 14}, {15, 18}, {21, 26}};
  for (int i = 0; i < 4; ++i) {
    s.bos[i].yaw = i < 2 ? 0.0125 : -0.1 + 0.2 * i;
    s.bos[i].first_sample = samples[i][0];
    s.bos[i].last_sample = samples[i][1];
    s.bos[i].first_vector = 2 * i + (i > 0);
    s.bos[i].last_vector = 2 * i + 2;
    s.bos[i].group = i < 3 ? 0 : -1;
  }
  return s;
}

// a scenario script's BOs: no trace, no spans, no rate
BoSequence ScriptSequence() {
  BoSequence s;
  s.source = kScriptSource;
  s.scenario = "paper_case";
  s.bos = {Bo(BoKind::kTransfer, {0.2, 0, 0.55}, {0.22, 0.225, 0.5}, 0.08, 4939),
           Bo(BoKind::kApproach, {0.22, 0.225, 0.5}, {0.22, 0.225, 0.47}, 0.08, 4939)};
  for (auto& bo : s.bos) bo.group = 0;
  return s;
}

std::string TempDir() {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("rpd_bo_sequence_io_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir / "bos");
  return dir.string();
}

// `text` equals the golden file NAME (RPD_UPDATE_GOLDEN=1 rewrites it)
void ExpectGolden(const std::string& text, const std::string& name) {
  if (std::getenv("RPD_UPDATE_GOLDEN")) core::WriteFileAtomically(kData + name, text);
  EXPECT_EQ(text, core::ReadFile(kData + name));
}

TEST(BoSequenceFileTest, WritesTheGoldenFiles) {
  ExpectGolden(FormatBoSequenceFile(Figure8Sequence()), "figure8.bos.yaml");
  ExpectGolden(FormatBoSequenceFile(ScriptSequence()), "script.bos.yaml");
}

TEST(BoSequenceFileTest, GoldenFilesReadBackToTheirValues) {
  const BoSequence figure8 =
      ParseBoSequenceFile(core::ReadFile(kData + "figure8.bos.yaml"), "figure8.bos.yaml");
  EXPECT_EQ(figure8, Figure8Sequence());
  EXPECT_TRUE(std::isnan(figure8.bos[3].grip_width));
  EXPECT_EQ(figure8.bos[3].group, -1);
  EXPECT_TRUE(figure8.FromSegmenter());
  const BoSequence script =
      ParseBoSequenceFile(core::ReadFile(kData + "script.bos.yaml"), "script.bos.yaml");
  EXPECT_EQ(script, ScriptSequence());
  EXPECT_EQ(script.bos[0].first_sample, -1);
  EXPECT_EQ(script.bos[0].first_vector, -1);
  EXPECT_FALSE(script.sample_rate_hz.has_value());
  EXPECT_FALSE(script.FromSegmenter());
}

TEST(BoSequenceFileTest, WriteReadWriteIsByteIdenticalAndExact) {
  BoSequence s = Figure8Sequence();
  // doubles that a fixed number of digits would round
  s.bos[0].p_end_W = Eigen::Vector3d(0.1 + 0.2, -1e-300, 1.0 / 3.0);
  s.bos[1].yaw = -std::numbers::pi;
  s.bos[2].grip_counts = 2691.9999999999995;
  const std::string dir = TempDir();
  // in memory the trace is a path from the current directory; the file has it relative to its
  // own folder
  s.trace = std::filesystem::path(dir + "/traces/../demo.csv")
                .lexically_proximate(std::filesystem::current_path())
                .string();
  ASSERT_TRUE(std::filesystem::path(s.trace).is_relative()) << s.trace;
  const std::string path = dir + "/bos/a.yaml";
  WriteBoSequence(s, path);
  const std::string first = core::ReadFile(path);
  EXPECT_NE(first.find("\ntrace: ../demo.csv\n"), std::string::npos) << first;
  const BoSequence back = ReadBoSequence(path);
  EXPECT_EQ(back.trace, dir + "/demo.csv");  // joined to the BO file's folder (given absolute)
  BoSequence expected = s;
  expected.trace = back.trace;
  EXPECT_EQ(back, expected);
  WriteBoSequence(back, path);
  EXPECT_EQ(core::ReadFile(path), first);
  // an absolute trace path is written relative too, and read back to the same file
  s.trace = "/data/traces/demo.csv";
  WriteBoSequence(s, path);
  EXPECT_EQ(ReadBoSequence(path).trace, "/data/traces/demo.csv");
  EXPECT_EQ(core::ReadFile(path).find("\ntrace: /"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// the message of the error that reading `text` as "bad.yaml" throws
std::string ErrorOf(const std::string& text) {
  try {
    ParseBoSequenceFile(text, "bad.yaml");
  } catch (const rpd::Error& e) {
    return e.what();
  }
  return "no error";
}

const std::string kHead = "format: rpd-bo-sequence\nformat_version: 1\nsource: script\n";
// one BO: line 5 is its first line, keys at column 5
std::string OneBo(const std::string& extra = "", const std::string& kind = "transfer") {
  return kHead + "bos:\n  - kind: " + kind + "\n    start: [0, 0, 0.5]\n    end: [0.1, 0, 0.5]\n" +
         extra;
}

TEST(BoSequenceFileTest, RejectsMalformedFilesWithTheirPlace) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"",
       "bad.yaml:1:1: expected a BO-sequence file (format: rpd-bo-sequence); got an empty file"},
      {" \n\n",
       "bad.yaml:1:1: expected a BO-sequence file (format: rpd-bo-sequence); got an "
       "empty file"},
      {"- 1\n", "bad.yaml:1:1: expected a map; got a sequence"},
      {"format: rpd-trace\n",
       "bad.yaml:1:9: format: expected one of [rpd-bo-sequence]; got 'rpd-trace'"},
      {"format: rpd-bo-sequence\nformat_version: 2\n",
       "bad.yaml:2:17: format_version: expected 1; got 2"},
      {"format: rpd-bo-sequence\nformat_version: one\n",
       "bad.yaml:2:17: format_version: expected an integer; got 'one'"},
      {kHead, "bad.yaml:1:1: bos: required key is missing"},
      {"format: rpd-bo-sequence\nformat_version: 1\nsource: guessed\nbos: []\n",
       "bad.yaml:3:9: source: expected 'segmenter KIND ...', ground_truth, script or review; got "
       "'guessed'"},
      {kHead + "bos: []\ncolour: red\n",
       "bad.yaml:5:1: colour: unknown key; expected one of [format, format_version, source, "
       "scenario, trace, sample_rate_hz, bos]"},
      {kHead + "bos: {kind: grip}\n", "bad.yaml:4:6: bos: expected a sequence; got a map"},
      {OneBo("", "tranfer"),
       "bad.yaml:5:11: bos[0].kind: expected one of [transfer, approach, depart, grip, ungrip]; "
       "got 'tranfer'"},
      {OneBo("    speed: 3\n"),
       "bad.yaml:8:5: bos[0].speed: unknown key; expected one of [kind, start, end, yaw, "
       "grip_width, grip_counts, first_sample, last_sample, first_vector, last_vector, group]"},
      {OneBo("    first_sample: x\n    last_sample: 3\n"),
       "bad.yaml:8:19: bos[0].first_sample: expected an integer; got 'x'"},
      {OneBo("    first_sample: 2.5\n    last_sample: 3\n"),
       "bad.yaml:8:19: bos[0].first_sample: expected an integer; got '2.5'"},
      {OneBo("    group: -2\n"),
       "bad.yaml:8:12: bos[0].group: expected a value in [0, 2147483647]; got -2"},
      {OneBo("    yaw: 4\n"),
       "bad.yaml:8:10: bos[0].yaw: expected a value in [-3.141592653589793, 3.141592653589793]; "
       "got 4"},
      {OneBo("    grip_width: .inf\n"),
       "bad.yaml:8:17: bos[0].grip_width: expected a value in [0, 10]; got inf"},
      {kHead + "bos:\n  - kind: grip\n    start: [0, 0]\n    end: [0, 0, 0]\n",
       "bad.yaml:6:12: bos[0].start: expected 3 numbers; got 2"},
      {kHead + "bos:\n  - kind: grip\n    start: [0, 0, .nan]\n    end: [0, 0, 0]\n",
       "bad.yaml:6:19: bos[0].start[2]: expected a number; got '.nan'"},
      {kHead + "bos:\n  - kind: grip\n    end: [0, 0, 0]\n",
       "bad.yaml:5:5: bos[0].start: required key is missing"},
      {OneBo("    first_sample: 4\n"),
       "bad.yaml:5:5: bos[0].last_sample: required key is missing (given first_sample)"},
      {OneBo("    first_vector: 4\n    last_vector: 3\n"),
       "bad.yaml:9:18: bos[0].last_vector: expected a vector >= first_vector 4; got 3"},
      // two BOs: the second's span starts inside the first's
      {OneBo("    first_sample: 0\n    last_sample: 9\n") +
           "  - kind: approach\n    start: [0.1, 0, 0.5]\n    end: [0.1, 0, 0.4]\n"
           "    first_sample: 9\n    last_sample: 12\n",
       "bad.yaml:13:19: bos[1].first_sample: expected a sample after the previous BO's last (9); "
       "got 9"},
      {OneBo("    first_sample: 0\n    last_sample: 9\n") +
           "  - kind: approach\n    start: [0.1, 0, 0.5]\n    end: [0.1, 0, 0.4]\n",
       "bad.yaml:10:5: bos[1]: expected a sample span, as bos[0] has one"},
      {OneBo() + "  - kind: approach\n    start: [0.1, 0, 0.5]\n    end: [0.1, 0, 0.4]\n"
                 "    first_vector: 3\n    last_vector: 4\n",
       "bad.yaml:11:19: bos[1].first_vector: expected no vector span, as bos[0] has none"},
      // truncated files: in a flow sequence (a syntax error), and before a BO's end key
      {OneBo().substr(0, OneBo().size() - 8),
       "bad.yaml:7:1: YAML syntax error: end of sequence flow not found"},
      {OneBo().substr(0, OneBo().find("    end:")),
       "bad.yaml:5:5: bos[0].end: required key is missing"},
  };
  for (const auto& [text, message] : cases) EXPECT_EQ(ErrorOf(text), message) << text;
}

TEST(BoSequenceFileTest, ErrorClassesSayWhatWentWrong) {
  EXPECT_THROW(ParseBoSequenceFile("bos: [", "x.yaml"), ParseError);
  EXPECT_THROW(ParseBoSequenceFile(OneBo("", "grab"), "x.yaml"), ConfigError);
  const std::string overlap = OneBo("    first_sample: 0\n    last_sample: 9\n") +
                              "  - kind: approach\n    start: [0, 0, 0]\n    end: [0, 0, 0]\n"
                              "    first_sample: 3\n    last_sample: 12\n";
  EXPECT_THROW(ParseBoSequenceFile(overlap, "x.yaml"), DataError);
  EXPECT_THROW(ReadBoSequence("/nonexistent/none.yaml"), IoError);
}

}  // namespace
}  // namespace rpd::trace
