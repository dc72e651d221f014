// The VAL II reader (language/valii.h): the translator's golden programs read back and resolved
// to the same motions as the neutral command list (an independent path from the BOs), a golden
// file of the resolved commands, the rest of the subset, and malformed programs with their
// FILE:LINE:COL.

#include "framework/language/valii.h"

#include <cmath>
#include <cstdlib>
#include <string>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/language/text_format.h"
#include "framework/language/translator.h"

namespace rpd::language {
namespace {

using ::testing::HasSubstr;

std::string DataPath(const std::string& name) {
  return std::string(RPD_SOURCE_DIR) + "/tests/data/language/" + name;
}

Eigen::Isometry3d ToolDownAt(const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = ToolDownOrientation().toRotationMatrix();
  X.translation() = p;
  return X;
}

std::string Print(const ValIIProgram& prog, const std::vector<ValIICommand>& cs) {
  static const char* const kNames[] = {"joint", "straight", "open", "close"};
  std::string out = fmt::format("# {} ({} statements)\n", prog.name, prog.statements.size());
  for (const ValIICommand& c : cs) {
    out += fmt::format("{} {}", c.Where(prog).substr(c.Where(prog).rfind('/') + 1),
                       kNames[static_cast<int>(c.kind)]);
    if (c.kind == ValIICommand::Kind::kJoint || c.kind == ValIICommand::Kind::kStraight) {
      const Eigen::Vector3d p = c.X_WT.translation() * 1000.0;
      const Eigen::Vector3d oat = ValIIAnglesFromRotation(Eigen::Quaterniond(c.X_WT.linear()));
      out += fmt::format(" ({:.3f}, {:.3f}, {:.3f}) mm ({:.3f}, {:.3f}, {:.3f}) deg", p.x(), p.y(),
                         p.z(), oat.x() * 180 / M_PI, oat.y() * 180 / M_PI, oat.z() * 180 / M_PI);
    }
    out +=
        fmt::format(" speed {}{}  # {}\n", c.speed, c.depart ? " depart" : "", c.statement->text);
  }
  return out;
}

Program Og1Program() {
  const PlanFile file = ParsePlanFile(core::ReadFile(DataPath("fig12_plan.plan")));
  return FlattenStraightLine(*file.Find("OG1"), file);
}

TEST(ValIIReaderTest, GoldenProgramsResolveToTheNeutralCommands) {
  for (const char* name : {"og1.v2", "oriented.v2"}) {
    SCOPED_TRACE(name);
    const ValIIProgram prog = LoadValII(DataPath(name));
    const std::string_view expected_name = std::string_view(name) == "og1.v2" ? "og1" : "oriented";
    EXPECT_EQ(prog.name, expected_name);
  }
  // og1: the translated BOs and the neutral command list computed from them directly
  const Program bos = Og1Program();
  const std::vector<RobotCommand> direct = ToCommands(bos);
  const ValIIProgram prog = ParseValII(ValIITranslator().Translate(bos, "og1"), "og1.v2");
  const std::vector<ValIICommand> cs =
      ValIICommands(prog, ToolDownAt(bos.front().source.frame().p_WT));
  ASSERT_EQ(cs.size(), direct.size());
  for (size_t i = 0; i < cs.size(); ++i) {
    SCOPED_TRACE(i);
    switch (direct[i].kind) {
      case RobotCommand::Kind::kMoveJoint:
      case RobotCommand::Kind::kMoveLinear:
        EXPECT_EQ(cs[i].kind, direct[i].kind == RobotCommand::Kind::kMoveJoint
                                  ? ValIICommand::Kind::kJoint
                                  : ValIICommand::Kind::kStraight);
        // three decimals of a millimetre in the text
        EXPECT_LT((cs[i].X_WT.translation() - direct[i].p_WT).norm(), 1e-6);
        EXPECT_LT(Eigen::Quaterniond(cs[i].X_WT.linear()).angularDistance(direct[i].q_WT), 1e-6);
        break;
      case RobotCommand::Kind::kCloseGripper:
        EXPECT_EQ(cs[i].kind, ValIICommand::Kind::kClose);
        break;
      case RobotCommand::Kind::kOpenGripper:
        EXPECT_EQ(cs[i].kind, ValIICommand::Kind::kOpen);
        break;
    }
  }
}

TEST(ValIIReaderTest, ResolvedCommandsMatchGoldenFile) {
  const std::string text =
      ".PROGRAM all.ops()\n"
      "  ; every instruction of the subset\n"
      "  set p1 = TRANS(100, -50.5, 300, 0, 180, 30)  ; tool down, turned\n"
      "  SET p2 = TRANS(0, 200, 250, 90, 90, 0)\n"
      "\n"
      "  SPEED 50\n"
      "  APPRO p1, 40\n"
      "  APPROS p1, 20\n"
      "  MOVES p1\n"
      "  CLOSEI\n"
      "  DEPART 30\n"
      "  DEPARTS +10.5\n"
      "  SPEED 100\n"
      "  MOVE p2\n"
      "  DEPARTS 5\n"
      "  OPEN\n"
      "  CLOSE\n"
      "  OPENI\n"
      ".END\n"
      "; trailing comment\n";
  const ValIIProgram prog = ParseValII(text, "all.v2");
  const std::string out = Print(prog, ValIICommands(prog, ToolDownAt({0.1, 0.0, 0.5})));
  const std::string golden_path = DataPath("valii/all_ops.commands");
  if (std::getenv("RPD_UPDATE_GOLDEN")) core::WriteFileAtomically(golden_path, out);
  EXPECT_EQ(out, core::ReadFile(golden_path));
}

TEST(ValIIReaderTest, ApproAndDepartFollowTheToolAxis) {
  // a = 90: the tool points along world +x (Rz(0) Ry(90)): APPRO backs off along -x
  const ValIIProgram prog = ParseValII(
      ".PROGRAM side\nSET s = TRANS(500, 0, 300, 0, 90, 0)\nAPPRO s, 100\nMOVES s\nDEPARTS 25\n"
      ".END\n",
      "side.v2");
  const auto cs = ValIICommands(prog, Eigen::Isometry3d::Identity());
  ASSERT_EQ(cs.size(), 3u);
  EXPECT_LT((cs[0].X_WT.translation() - Eigen::Vector3d(0.4, 0, 0.3)).norm(), 1e-12);
  EXPECT_LT((cs[1].X_WT.translation() - Eigen::Vector3d(0.5, 0, 0.3)).norm(), 1e-12);
  EXPECT_LT((cs[2].X_WT.translation() - Eigen::Vector3d(0.475, 0, 0.3)).norm(), 1e-12);
  // the rotation: an independent Rz Ry Rz product
  const Eigen::Matrix3d R = RotationFromValIIAngles(30, 45, -60).toRotationMatrix();
  const double o = 30 * M_PI / 180, a = 45 * M_PI / 180, t = -60 * M_PI / 180;
  Eigen::Matrix3d Rz1, Ry, Rz2;
  Rz1 << std::cos(o), -std::sin(o), 0, std::sin(o), std::cos(o), 0, 0, 0, 1;
  Ry << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  Rz2 << std::cos(t), -std::sin(t), 0, std::sin(t), std::cos(t), 0, 0, 0, 1;
  EXPECT_LT((R - Rz1 * Ry * Rz2).norm(), 1e-12);
  // and ValIIAnglesFromRotation inverts it
  const Eigen::Vector3d oat = ValIIAnglesFromRotation(Eigen::Quaterniond(R)) * 180 / M_PI;
  EXPECT_NEAR(oat.x(), 30, 1e-9);
  EXPECT_NEAR(oat.y(), 45, 1e-9);
  EXPECT_NEAR(oat.z(), -60, 1e-9);
}

struct Malformed {
  const char* text;
  const char* where;    // FILE:LINE:COL
  const char* message;  // part of the message
};

TEST(ValIIReaderTest, MalformedProgramsNameFileLineColumn) {
  const Malformed cases[] = {
      {"", "bad.v2:1:1", "expected .PROGRAM name; got the end of the file"},
      {"; only a comment\n", "bad.v2:2:1", "expected .PROGRAM name"},
      {"MOVE l1\n", "bad.v2:1:1", "expected .PROGRAM name; got 'MOVE'"},
      {".PROGRAM 1abc\n.END\n", "bad.v2:1:10", "a program name"},
      {".PROGRAM p\nMOVE l1\n.END\n", "bad.v2:2:6", "a location set before"},
      {".PROGRAM p\n  JUMP l1\n.END\n", "bad.v2:2:3", "expected an instruction"},
      {".PROGRAM p\nSET l1 = TRANS(1, 2, 3, 4, 5)\n.END\n", "bad.v2:2:29", "expected ','"},
      {".PROGRAM p\nSET l1 = TRANS(1, 2, 3, 4, 5, 6, 7)\n.END\n", "bad.v2:2:32", "expected ')'"},
      {".PROGRAM p\nSET l1 = TRANS(1, 2, x, 4, 5, 6)\n.END\n", "bad.v2:2:22", "z (mm)"},
      {".PROGRAM p\nSET l1 = HERE\n.END\n", "bad.v2:2:10", "TRANS(x, y, z, o, a, t)"},
      {".PROGRAM p\nSET l1 = TRANS(1e5, 2, 3, 4, 5, 6)\n.END\n", "bad.v2:2:17",
       "expected ','; got 'e5'"},
      {".PROGRAM p\nSET l1 = TRANS(100001, 2, 3, 4, 5, 6)\n.END\n", "bad.v2:2:16",
       "x (mm) within +-100000"},
      {".PROGRAM p\nSET l1 = TRANS(1, 2, 3, 4, 900, 6)\n.END\n", "bad.v2:2:28", "within +-720"},
      {".PROGRAM p\nSET l1 = TRANS(1, 2, 3, 4, 5, 6)\nAPPRO l1\n.END\n", "bad.v2:3:9",
       "expected ','; got 'end of line'"},
      {".PROGRAM p\nDEPARTS\n.END\n", "bad.v2:2:8", "a distance in mm"},
      {".PROGRAM p\nCLOSEI 5\n.END\n", "bad.v2:2:8", "the end of the statement"},
      {".PROGRAM p\nSPEED 0\n.END\n", "bad.v2:2:7", "a speed in (0, 100]"},
      {".PROGRAM p\nSPEED 150\n.END\n", "bad.v2:2:7", "a speed in (0, 100]"},
      {".PROGRAM p\nOPENI\n", "bad.v2:3:1", "expected .END; got the end of the file"},
      {".PROGRAM p\n.END\nOPENI\n", "bad.v2:3:1", "nothing after .END"},
      {".PROGRAM p\nDEPART 1.2.3\n.END\n", "bad.v2:2:8", "a number"},
      {".PROGRAM p\nDEPART 5 # x\n.END\n", "bad.v2:2:10", "got '#'"},
      {".PROGRAM p\n.PROGRAM q\n.END\n", "bad.v2:2:1", "expected an instruction"},
  };
  for (const Malformed& m : cases) {
    SCOPED_TRACE(m.text);
    try {
      ParseValII(m.text, "bad.v2");
      ADD_FAILURE() << "no error";
    } catch (const rpd::ParseError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(std::string(m.where) + ": ", 0), 0u) << what;
      EXPECT_THAT(what, HasSubstr(m.message));
    }
  }
  EXPECT_THROW(LoadValII(DataPath("valii/no_such_file.v2")), rpd::IoError);
}

}  // namespace
}  // namespace rpd::language
