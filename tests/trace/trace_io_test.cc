#include "framework/trace/trace_io.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"

namespace rpd::trace {
namespace {

using ::testing::HasSubstr;

const char* kFullHeader =
    "t,bowl_x,bowl_y,bowl_z,bowl_rx,bowl_ry,bowl_rz,bowl_grip,tcp_x,tcp_y,tcp_z,tcp_qw,tcp_qx,"
    "tcp_qy,tcp_qz,grip_width,grip_counts,label,group\n";
const char* kMinimalHeader =
    "t,bowl_x,bowl_y,bowl_z,bowl_rx,bowl_ry,bowl_rz,tcp_x,tcp_y,tcp_z,grip_counts\n";

// three samples of a grip: the gripper closes while the tool stands still, then it departs
Trace MakeGripTrace() {
  Trace trace;
  trace.form = TraceForm::kFull;
  const double counts[3] = {4939, 3810, 2692};
  const double widths[3] = {0.0800118, 0.061722, 0.0436104};
  for (int i = 0; i < 3; ++i) {
    TraceSample s;
    s.t = i == 0 ? 0.0 : (i == 1 ? 0.1 : 0.2);
    s.bowl = {0, 0, i == 2 ? 35.0 : 0.0, 0, 0, -1};
    s.bowl_grip = 1;
    s.p_WT = Eigen::Vector3d(0.22, 0.223, i == 2 ? 0.433 : 0.429);
    s.q_WT = Eigen::Vector4d(0, 1, 0, 0);
    s.grip_width = widths[i];
    s.grip_counts = counts[i];
    s.label = i < 2 ? BoKind::kGrip : BoKind::kDepart;
    s.group = 0;
    trace.samples.push_back(s);
  }
  trace.metadata.scenario = "paper_case";
  trace.metadata.seed = 7;
  trace.metadata.profile = "novice";
  trace.metadata.robot = "puma260";
  trace.metadata.sample_rate_hz = 10;
  trace.metadata.setpoint_rate_hz = 100;
  trace.metadata.versions = {{"rpd", "0.1.0"}};
  trace.metadata.extra["object_positions"] = {{0.22, 0.223, 0.429}};
  return trace;
}

std::string TempPath(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("rpd_trace_io_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// the message of the error that parsing `text` as "f.csv" throws
std::string ParseErrorOf(const std::string& text) {
  try {
    ParseTraceCsv(text, "f.csv");
  } catch (const rpd::Error& e) {
    return e.what();
  }
  return "no error";
}

std::string FullRow(const std::string& t, const std::string& tcp_x = "0.1",
                    const std::string& label = "transfer", const std::string& group = "0") {
  return t + ",0,0,0,0,0,0,0," + tcp_x + ",0.2,0.3,0,1,0,0,0.08,4939," + label + "," + group + "\n";
}

TEST(TraceIoTest, CsvMatchesGoldenFile) {
  const std::string golden =
      rpd::core::ReadFile(std::string(RPD_SOURCE_DIR) + "/tests/data/trace/grip_full.csv");
  EXPECT_EQ(FormatTraceCsv(MakeGripTrace()), golden);
  const std::string golden_sidecar =
      rpd::core::ReadFile(std::string(RPD_SOURCE_DIR) + "/tests/data/trace/grip_full.json");
  EXPECT_EQ(FormatTraceSidecar(MakeGripTrace().metadata), golden_sidecar);
}

TEST(TraceIoTest, FileRoundTripIsExactAndByteIdentical) {
  const Trace trace = MakeGripTrace();
  const std::string path = TempPath("round_trip.csv");
  WriteTrace(trace, path);
  const Trace back = ReadTrace(path);
  EXPECT_EQ(back, trace);
  EXPECT_EQ(back.metadata.extra["object_positions"][0][1].get<double>(), 0.223);
  const std::string first = rpd::core::ReadFile(path);
  WriteTrace(back, path);
  EXPECT_EQ(rpd::core::ReadFile(path), first);
  EXPECT_TRUE(std::filesystem::exists(TempPath("round_trip.json")));
}

TEST(TraceIoTest, AwkwardDoublesRoundTripExactly) {
  Trace trace = MakeGripTrace();
  trace.samples[0].p_WT = Eigen::Vector3d(0.1 + 0.2, -1e-300, 123456789.123456789);
  trace.samples[1].bowl[3] = -0.0;
  const Trace back = ParseTraceCsv(FormatTraceCsv(trace), "x.csv");
  EXPECT_EQ(back.samples, trace.samples);
  EXPECT_TRUE(std::signbit(back.samples[1].bowl[3]));
}

TEST(TraceIoTest, MinimalRecordedFormReadsWithAbsentColumns) {
  const std::string text = std::string(kMinimalHeader) +
                           "0,1,2,3,4,5,6,0.22,0.092,0.378,4939\n"
                           "0.1,1,2,3,4,5,6,0.22,0.095,0.379,4939\r\n";
  const Trace trace = ParseTraceCsv(text, "rec.csv");
  EXPECT_EQ(trace.form, TraceForm::kMinimal);
  ASSERT_EQ(trace.samples.size(), 2u);
  const TraceSample& s = trace.samples[1];
  EXPECT_DOUBLE_EQ(s.t, 0.1);
  EXPECT_DOUBLE_EQ(s.bowl[5], 6);
  EXPECT_DOUBLE_EQ(s.p_WT.y(), 0.095);
  EXPECT_DOUBLE_EQ(s.grip_counts, 4939);
  EXPECT_TRUE(std::isnan(s.bowl_grip));
  EXPECT_TRUE(std::isnan(s.grip_width));
  EXPECT_TRUE(s.q_WT.array().isNaN().all());
  EXPECT_FALSE(s.label.has_value());
  EXPECT_FALSE(s.group.has_value());
  EXPECT_FALSE(trace.HasLabels());
  // and it writes back in its own form
  EXPECT_EQ(FormatTraceCsv(trace), std::string(kMinimalHeader) +
                                       "0,1,2,3,4,5,6,0.22,0.092,0.378,4939\n"
                                       "0.1,1,2,3,4,5,6,0.22,0.095,0.379,4939\n");
}

// the seed's recorded trace has the teach bowl's gripper button (Figure 7): a minimal trace with
// bowl_grip reads it and writes it back; without it the column stays absent
TEST(TraceIoTest, MinimalRecordedFormWithBowlGrip) {
  const std::string header =
      "t,bowl_x,bowl_y,bowl_z,bowl_rx,bowl_ry,bowl_rz,bowl_grip,tcp_x,tcp_y,tcp_z,grip_counts\n";
  const std::string body =
      "0,1,2,3,4,5,6,0,0.22,0.092,0.378,4939\n"
      "0.1,1,2,3,4,5,6,1,0.22,0.095,0.379,2692\n";
  const Trace trace = ParseTraceCsv(header + body, "rec.csv");
  EXPECT_EQ(trace.form, TraceForm::kMinimal);
  EXPECT_TRUE(HasBowlGrip(trace));
  ASSERT_EQ(trace.samples.size(), 2u);
  EXPECT_DOUBLE_EQ(trace.samples[0].bowl_grip, 0);
  EXPECT_DOUBLE_EQ(trace.samples[1].bowl_grip, 1);
  EXPECT_DOUBLE_EQ(trace.samples[1].p_WT.y(), 0.095);
  EXPECT_DOUBLE_EQ(trace.samples[1].grip_counts, 2692);
  EXPECT_TRUE(std::isnan(trace.samples[1].grip_width));
  EXPECT_EQ(FormatTraceCsv(trace), header + body);
  // without it: no column, NaN in memory, and not written
  const Trace plain = ParseTraceCsv(
      std::string(kMinimalHeader) + "0,1,2,3,4,5,6,0.22,0.092,0.378,4939\n", "rec.csv");
  EXPECT_FALSE(HasBowlGrip(plain));
  EXPECT_EQ(FormatTraceCsv(plain).substr(0, std::string(kMinimalHeader).size()), kMinimalHeader);
  // bowl_grip out of its place, a field short, and some samples without a value are errors
  EXPECT_EQ(ParseErrorOf("t,bowl_x,bowl_y,bowl_z,bowl_rx,bowl_ry,bowl_rz,tcp_x,bowl_grip,tcp_y,"
                         "tcp_z,grip_counts\n"),
            "f.csv:1: column 8 is 'tcp_x'; expected 'bowl_grip' (columns in the order "
            "t,bowl_x,bowl_y,bowl_z,bowl_rx,bowl_ry,bowl_rz,bowl_grip,tcp_x,tcp_y,tcp_z,"
            "grip_counts)");
  EXPECT_EQ(ParseErrorOf(header + "0,1,2,3,4,5,6,0.22,0.092,0.378,4939\n"),
            "f.csv:2: expected 12 fields; got 11");
  Trace mixed = trace;
  mixed.samples[1].bowl_grip = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(
      {
        try {
          FormatTraceCsv(mixed);
        } catch (const DataError& e) {
          EXPECT_THAT(e.what(), HasSubstr("sample 0 of a minimal trace has a bowl_grip value"));
          throw;
        }
      },
      DataError);
}

// the grip trace with state columns: two joints and one object
Trace MakeStateTrace() {
  Trace trace = MakeGripTrace();
  trace.joint_names = {"joint1", "joint2"};
  trace.object_names = {"cyl1"};
  for (size_t i = 0; i < trace.samples.size(); ++i) {
    trace.samples[i].joint_positions = {0.1 * static_cast<double>(i), -1.5707963267948966};
    trace.samples[i].object_poses = {0.22, 0.223, 0.41 + 0.004 * static_cast<double>(i), 1, 0,
                                     0,    0};
  }
  return trace;
}

const char* kStateColumns =
    ",q_joint1,q_joint2,obj_cyl1_x,obj_cyl1_y,obj_cyl1_z,obj_cyl1_qw,obj_cyl1_qx,obj_cyl1_qy,"
    "obj_cyl1_qz";

TEST(TraceIoTest, StateColumnsRoundTripExactly) {
  const Trace trace = MakeStateTrace();
  EXPECT_TRUE(trace.HasState());
  const std::string text = FormatTraceCsv(trace);
  std::string header = kFullHeader;
  header.pop_back();
  EXPECT_EQ(text.substr(0, text.find('\n')), header + kStateColumns);
  EXPECT_NE(text.find(",grip,0,0.1,-1.5707963267948966,0.22,0.223,0.414,1,0,0,0\n"),
            std::string::npos)
      << text;
  const Trace back = ParseTraceCsv(text, "s.csv");
  EXPECT_EQ(back.joint_names, trace.joint_names);
  EXPECT_EQ(back.object_names, trace.object_names);
  EXPECT_EQ(back.samples, trace.samples);
  EXPECT_EQ(FormatTraceCsv(back), text);
  // a header without a line end and without samples
  EXPECT_EQ(ParseTraceCsv(header + kStateColumns, "h.csv").samples.size(), 0u);
  // a trace without them reads without them
  EXPECT_FALSE(ParseTraceCsv(FormatTraceCsv(MakeGripTrace()), "g.csv").HasState());
}

TEST(TraceIoTest, RejectsMalformedStateColumns) {
  std::string full = kFullHeader;
  full.pop_back();
  std::string minimal = kMinimalHeader;
  minimal.pop_back();
  EXPECT_EQ(ParseErrorOf(minimal + ",q_joint1\n"),
            "f.csv:1: column 12 is 'q_joint1'; state columns need the full form (a minimal trace "
            "has none)");
  EXPECT_EQ(ParseErrorOf("t,q_joint1,bowl_x\n"),
            "f.csv:1: column 3 is 'bowl_x'; the state columns (q_JOINT, obj_OBJECT_*) follow the "
            "columns of the full form");
  EXPECT_EQ(ParseErrorOf(full + ",q_\n"),
            "f.csv:1: column 20 is 'q_'; expected q_JOINT (a joint's name)");
  EXPECT_EQ(ParseErrorOf(full + ",obj_cyl1_x,obj_cyl1_y,obj_cyl1_z,obj_cyl1_qw,q_joint1\n"),
            "f.csv:1: column 24 is 'q_joint1'; expected 'obj_cyl1_qx' (an object's seven columns "
            "obj_OBJECT_x, _y, _z, _qw, _qx, _qy, _qz)");
  EXPECT_EQ(ParseErrorOf(full + ",obj_cyl1_y\n"),
            "f.csv:1: column 20 is 'obj_cyl1_y'; expected obj_OBJECT_x, the first of an object's "
            "seven columns obj_OBJECT_x, _y, _z, _qw, _qx, _qy, _qz");
  EXPECT_EQ(ParseErrorOf(full + ",obj_cyl1_x,obj_cyl1_y\n"),
            "f.csv:1: column 22 is 'nothing'; expected 'obj_cyl1_z' (an object's seven columns "
            "obj_OBJECT_x, _y, _z, _qw, _qx, _qy, _qz)");
  EXPECT_EQ(ParseErrorOf(full + ",q_joint1,q_joint1\n"), "f.csv:1: duplicate column 'q_joint1'");
  // a state value is a number like any other
  const std::string text = FormatTraceCsv(MakeStateTrace());
  std::string bad = text;
  bad.replace(bad.find(",-1.5707963267948966,"), 21, ",x,");
  EXPECT_EQ(ParseErrorOf(bad), "f.csv:2: column 'q_joint2': expected a number; got 'x'");
  // writing checks the sizes
  Trace t = MakeStateTrace();
  t.samples[1].object_poses.pop_back();
  try {
    FormatTraceCsv(t);
    FAIL();
  } catch (const rpd::DataError& e) {
    EXPECT_STREQ(e.what(),
                 "cannot write trace: sample 1 has 2 joint positions and 6 object pose numbers; "
                 "the trace names 2 joints and 1 objects (7 numbers each)");
  }
}

TEST(TraceIoTest, MissingSidecarGivesDefaultMetadata) {
  const std::string path = TempPath("no_sidecar.csv");
  std::filesystem::remove(TempPath("no_sidecar.json"));
  rpd::core::WriteFileAtomically(path, std::string(kMinimalHeader) + "0,0,0,0,0,0,0,0,0,0,0\n");
  const Trace trace = ReadTrace(path);
  EXPECT_EQ(trace.metadata, TraceMetadata{});
}

TEST(TraceIoTest, EmptyLabelsAndGroupsAreAllowed) {
  const Trace trace =
      ParseTraceCsv(std::string(kFullHeader) + FullRow("0", "0.1", "", "") + FullRow("1"), "f.csv");
  EXPECT_FALSE(trace.samples[0].label.has_value());
  EXPECT_FALSE(trace.samples[0].group.has_value());
  EXPECT_EQ(trace.samples[1].label, BoKind::kTransfer);
  EXPECT_FALSE(trace.HasLabels());
}

TEST(TraceIoTest, RejectsEmptyFile) {
  EXPECT_EQ(ParseErrorOf(""), "f.csv:1: empty file; expected a header line");
}

TEST(TraceIoTest, RejectsUnknownColumn) {
  EXPECT_THAT(ParseErrorOf("t,bowl_x,speed\n"),
              HasSubstr("f.csv:1: unknown column 'speed'; expected the columns t,bowl_x,"));
}

TEST(TraceIoTest, RejectsDuplicateColumn) {
  EXPECT_EQ(ParseErrorOf("t,bowl_x,bowl_x\n"), "f.csv:1: duplicate column 'bowl_x'");
}

TEST(TraceIoTest, RejectsMissingColumn) {
  EXPECT_EQ(
      ParseErrorOf("t,bowl_x,bowl_y,bowl_z,bowl_rx,bowl_ry,bowl_rz,tcp_x,tcp_y,grip_counts\n"),
      "f.csv:1: missing column 'tcp_z' (minimal trace)");
  std::string full_without_group(kFullHeader);
  full_without_group.replace(full_without_group.find(",group"), 6, "");
  EXPECT_EQ(ParseErrorOf(full_without_group), "f.csv:1: missing column 'group' (full trace)");
}

TEST(TraceIoTest, RejectsColumnsOutOfOrder) {
  EXPECT_THAT(
      ParseErrorOf(
          "bowl_x,t,bowl_y,bowl_z,bowl_rx,bowl_ry,bowl_rz,tcp_x,tcp_y,tcp_z,grip_counts\n"),
      HasSubstr("f.csv:1: column 1 is 'bowl_x'; expected 't' (columns in the order t,bowl_x,"));
}

TEST(TraceIoTest, RejectsWrongFieldCount) {
  EXPECT_EQ(ParseErrorOf(std::string(kMinimalHeader) + "0,0,0,0,0,0,0,0,0,0\n"),
            "f.csv:2: expected 11 fields; got 10");
  EXPECT_EQ(ParseErrorOf(std::string(kMinimalHeader) + "0,0,0,0,0,0,0,0,0,0,0,0\n"),
            "f.csv:2: expected 11 fields; got 12");
}

TEST(TraceIoTest, RejectsEmptyLine) {
  EXPECT_EQ(ParseErrorOf(std::string(kMinimalHeader) + "\n0,0,0,0,0,0,0,0,0,0,0\n"),
            "f.csv:2: empty line; expected 11 fields");
}

TEST(TraceIoTest, RejectsNonNumbers) {
  EXPECT_EQ(ParseErrorOf(std::string(kFullHeader) + FullRow("0") + FullRow("0.1", "abc")),
            "f.csv:3: column 'tcp_x': expected a number; got 'abc'");
  EXPECT_EQ(ParseErrorOf(std::string(kFullHeader) + FullRow("0", "0.1x")),
            "f.csv:2: column 'tcp_x': expected a number; got '0.1x'");
  EXPECT_EQ(ParseErrorOf(std::string(kFullHeader) + FullRow("0", "")),
            "f.csv:2: column 'tcp_x': expected a number; got ''");
}

TEST(TraceIoTest, RejectsNanAndInfinity) {
  EXPECT_EQ(ParseErrorOf(std::string(kFullHeader) + FullRow("0", "nan")),
            "f.csv:2: column 'tcp_x': NaN is not allowed; got 'nan'");
  EXPECT_EQ(ParseErrorOf(std::string(kFullHeader) + FullRow("0", "NaN")),
            "f.csv:2: column 'tcp_x': NaN is not allowed; got 'NaN'");
  EXPECT_EQ(ParseErrorOf(std::string(kFullHeader) + FullRow("0", "-inf")),
            "f.csv:2: column 'tcp_x': expected a finite number; got '-inf'");
}

TEST(TraceIoTest, RejectsTimeNotIncreasing) {
  EXPECT_EQ(ParseErrorOf(std::string(kFullHeader) + FullRow("0.3") + FullRow("0.2")),
            "f.csv:3: column 't': time not increasing: 0.2 after 0.3");
  EXPECT_EQ(ParseErrorOf(std::string(kFullHeader) + FullRow("0.3") + FullRow("0.3")),
            "f.csv:3: column 't': time not increasing: 0.3 after 0.3");
}

TEST(TraceIoTest, RejectsUnknownLabel) {
  EXPECT_EQ(ParseErrorOf(std::string(kFullHeader) + FullRow("0", "0.1", "grab")),
            "f.csv:2: column 'label': unknown label 'grab'; expected one of transfer, approach, "
            "depart, grip, ungrip, or empty");
}

TEST(TraceIoTest, RejectsBadGroup) {
  EXPECT_EQ(ParseErrorOf(std::string(kFullHeader) + FullRow("0", "0.1", "grip", "1.5")),
            "f.csv:2: column 'group': expected an integer or empty; got '1.5'");
}

TEST(TraceIoTest, RejectsWritingNan) {
  Trace trace = MakeGripTrace();
  trace.samples[1].grip_width = std::nan("");
  try {
    FormatTraceCsv(trace);
    FAIL() << "no error";
  } catch (const rpd::DataError& e) {
    EXPECT_STREQ(e.what(), "cannot write trace: sample 1 column 'grip_width' is NaN");
  }
}

TEST(TraceIoTest, SidecarErrorsNameTheField) {
  auto error_of = [](const std::string& text) -> std::string {
    try {
      ParseTraceSidecar(text, "s.json");
    } catch (const rpd::Error& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_THAT(error_of("{"), HasSubstr("s.json: invalid JSON: "));
  EXPECT_THAT(error_of(R"({"format": 1e400})"), HasSubstr("s.json: invalid JSON: "));
  EXPECT_EQ(error_of("[]"), "s.json: expected a JSON object; got array");
  EXPECT_EQ(error_of("{}"), "s.json: field 'format': expected \"rpd-trace\"; got nothing");
  EXPECT_EQ(error_of(R"({"format": "rpd-trace", "format_version": 2})"),
            "s.json: field 'format_version': expected 1; got 2");
  EXPECT_EQ(error_of(R"({"format": "rpd-trace", "format_version": 1, "seed": -3})"),
            "s.json: field 'seed': expected an unsigned integer; got -3");
  EXPECT_EQ(error_of(R"({"format": "rpd-trace", "format_version": 1, "robot": 5})"),
            "s.json: field 'robot': expected a string; got 5");
}

TEST(TraceIoTest, SidecarKeepsExtraFields) {
  const TraceMetadata m = ParseTraceSidecar(
      R"({"format": "rpd-trace", "format_version": 1, "scenario": "s", "note": {"a": [1, 2]}})",
      "s.json");
  EXPECT_EQ(m.scenario, "s");
  EXPECT_EQ(m.extra["note"]["a"][1], 2);
  EXPECT_EQ(ParseTraceSidecar(FormatTraceSidecar(m), "s2.json"), m);
}

TEST(TraceIoTest, SidecarPathReplacesCsvExtension) {
  EXPECT_EQ(SidecarPath("a/b/demo_003.csv"), "a/b/demo_003.json");
  EXPECT_EQ(SidecarPath("trace.txt"), "trace.txt.json");
}

}  // namespace
}  // namespace rpd::trace
