#include <cctype>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/error.h"
#include "framework/robot/inverse_kinematics.h"
#include "framework/robot/robot_info.h"
#include "framework/robot/robot_model.h"
#include "tests/robot/test_support.h"

namespace rpd::robot {
namespace {

using testing::Arm4Urdf;
using ::testing::HasSubstr;
using testing::PumaUrdf;

TEST(RobotModelTest, LoadsThePuma) {
  const RobotModel m = LoadRobotModel(PumaUrdf());
  EXPECT_EQ(m.name, "puma260");
  EXPECT_EQ(m.chain.num_joints(), 6);
  EXPECT_EQ(m.chain.base_link(), "base_link");
  EXPECT_EQ(m.chain.tool_link(), "tcp");
  EXPECT_EQ(m.chain.joint(0).name, "joint1");
  EXPECT_EQ(m.chain.joint(5).name, "joint6");
  EXPECT_NEAR(m.chain.joint(3).lower, -580.0 * M_PI / 180.0, 1e-9);
  EXPECT_EQ(m.ik_solver, IkSolverKind::kClosedFormSphericalWrist);
  ASSERT_TRUE(m.gripper.has_value());
  EXPECT_EQ(m.gripper->jaw_joints.size(), 2u);
  // flange, gripper housing and both fingers are folded into the last body
  EXPECT_NEAR(m.chain.bodies()[5].mass, 0.0093792 + 0.15 + 0.02, 1e-9);
  // the tool: 63.5 mm (flange) + 15 mm (TCP) along the last body's z
  EXPECT_NEAR((m.chain.X_LT().translation() - Eigen::Vector3d(0, 0, 0.0785)).norm(), 0.0, 1e-12);
}

TEST(RobotModelTest, GripperEncoderMapMatchesTheSeed) {
  const GripperParams g = *LoadRobotModel(PumaUrdf()).gripper;
  EXPECT_EQ(g.CountsFromWidth(g.max_width), 4939);  // the seed's open reading
  EXPECT_EQ(g.CountsFromWidth(0.040), 2692);        // closed on a 40 mm cylinder
  EXPECT_NEAR(g.WidthFromCounts(2692), 0.040, 1e-12);
}

TEST(RobotModelTest, LoadsTheSecondArmWithFoldedFixedJoint) {
  const RobotModel m = LoadRobotModel(Arm4Urdf());
  EXPECT_EQ(m.chain.num_joints(), 4);
  EXPECT_EQ(m.chain.joint(1).type, JointType::kPrismatic);
  EXPECT_EQ(m.ik_solver, IkSolverKind::kNumeric);
  EXPECT_FALSE(m.gripper.has_value());
  EXPECT_NEAR(m.chain.bodies()[0].mass, 2.5, 1e-12);  // column + folded column_head
  EXPECT_EQ(m.chain.tool_link(), "tool0");
}

// a minimal two-joint arm; the pieces are replaced by the tests
std::string Arm(
    const std::string& j2_type = "revolute",
    const std::string& j2_limit = "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>",
    const std::string& l2_inertial =
        "<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" "
        "iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial>",
    const std::string& extra = "") {
  return "<?xml version=\"1.0\"?>\n"
         "<robot name=\"arm\">\n"
         "  <link name=\"base\"/>\n"
         "  <joint name=\"j1\" type=\"revolute\">\n"
         "    <parent link=\"base\"/><child link=\"l1\"/><axis xyz=\"0 0 1\"/>\n"
         "    <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>\n"
         "  </joint>\n"
         "  <link name=\"l1\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" "
         "ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>\n"
         "  <joint name=\"j2\" type=\"" +
         j2_type +
         "\">\n"
         "    <parent link=\"l1\"/><child link=\"l2\"/><origin xyz=\"0.3 0 0\"/><axis xyz=\"0 1 "
         "0\"/>\n"
         "    " +
         j2_limit +
         "\n"
         "  </joint>\n"
         "  <link name=\"l2\">" +
         l2_inertial + "</link>\n" + extra + "</robot>\n";
}

void ExpectThrows(const std::string& xml, const std::string& message, bool parse_error) {
  try {
    ParseRobotModel(xml, "arm.urdf");
    FAIL() << "expected an error containing: " << message;
  } catch (const ParseError& e) {
    EXPECT_TRUE(parse_error) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(message));
  } catch (const DataError& e) {
    EXPECT_FALSE(parse_error) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(message));
  }
}

TEST(RobotModelTest, TheMinimalArmLoads) {
  const RobotModel m = ParseRobotModel(Arm(), "arm.urdf");
  EXPECT_EQ(m.chain.num_joints(), 2);
}

TEST(RobotModelTest, RejectsMalformedXml) {
  std::string xml = Arm();
  xml.replace(xml.find("</joint>"), 8, "</jiont>");
  ExpectThrows(xml, "arm.urdf:7:3: malformed XML: Error reading end tag.", true);
}

// A file cut short anywhere is an error naming a line and column: TinyXML's position where it
// gives one, else the end of the file (inside a comment, a tag or an attribute value).
TEST(RobotModelTest, TruncatedFilesNameALocation) {
  const std::string xml = Arm();
  // "arm.urdf:LINE:COL: message" (no std::regex: GCC 12 warns inside it under ASan)
  const auto located = [](const std::string& m) {
    const std::string prefix = "arm.urdf:";
    if (m.rfind(prefix, 0) != 0) return false;
    size_t i = prefix.size();
    for (int field = 0; field < 2; ++field) {
      const size_t digits = i;
      while (i < m.size() && std::isdigit(static_cast<unsigned char>(m[i]))) ++i;
      if (i == digits || i >= m.size() || m[i] != ':') return false;
      ++i;
    }
    return m.size() > i + 1 && m[i] == ' ';
  };
  int at_end = 0;
  for (size_t n = 0; n + 1 < xml.size(); ++n) {
    const std::string cut = xml.substr(0, n);
    try {
      ParseRobotModel(cut, "arm.urdf");
      ADD_FAILURE() << "no error for the first " << n << " characters";
    } catch (const ParseError& e) {
      EXPECT_TRUE(located(e.what())) << n << ": " << e.what();
      if (std::string(e.what()).find("end of the file") != std::string::npos ||
          std::string(e.what()).find("unexpected end of file") != std::string::npos) {
        ++at_end;
      }
    }
  }
  EXPECT_GT(at_end, 0);
  // inside a comment after the root's start (TinyXML gives no position): the end of the file
  ExpectThrows("<robot name=\"arm\">\n  <link name=\"base\"/>\n  <!-- joint",
               "arm.urdf:3:13: malformed XML: unexpected end of file (truncated?): Error reading "
               "Element value.",
               true);
  // inside the comment before the root, or after the declaration: no root element
  ExpectThrows("<?xml version=\"1.0\"?>\n<!-- a robot",
               "arm.urdf:2:13: no <robot> element before the end of the file", true);
  ExpectThrows("<?xml version=\"1.0\"?>\n",
               "arm.urdf:2:1: no <robot> element before the end of the file", true);
}

TEST(RobotModelTest, RejectsAMissingLimit) {
  ExpectThrows(Arm("revolute", ""), "arm.urdf:9:3: joint 'j2': missing <limit>", true);
}

TEST(RobotModelTest, RejectsAnIncompleteLimit) {
  ExpectThrows(Arm("prismatic", "<limit upper=\"0.1\" effort=\"1\" velocity=\"1\"/>"),
               "arm.urdf:11:5: joint 'j2': <limit> lacks 'lower'", true);
}

TEST(RobotModelTest, RejectsUnknownAndUnsupportedJointTypes) {
  ExpectThrows(
      Arm("ball"),
      "arm.urdf:9:3: joint 'j2': unknown joint type 'ball' (expected revolute, continuous, "
      "prismatic or fixed)",
      true);
  ExpectThrows(Arm("floating"),
               "arm.urdf:9:3: joint 'j2': unsupported joint type 'floating' (expected revolute, "
               "continuous, prismatic or fixed)",
               true);
}

TEST(RobotModelTest, RejectsAMissingInertial) {
  ExpectThrows(Arm("revolute", "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>", ""),
               "arm.urdf:13:3: link 'l2': missing <inertial> (it is moved by joint 'j2')", true);
}

TEST(RobotModelTest, RejectsAnIncompleteInertial) {
  ExpectThrows(Arm("revolute", "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>",
                   "<inertial><mass value=\"1\"/></inertial>"),
               "link 'l2': <inertial> lacks <inertia>", true);
}

TEST(RobotModelTest, RejectsATreeThatIsNotAChain) {
  const std::string branch =
      "  <joint name=\"j3\" type=\"revolute\"><parent link=\"l1\"/><child link=\"l3\"/>"
      "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n"
      "  <link name=\"l3\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" "
      "iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>\n";
  ExpectThrows(Arm("revolute", "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>",
                   "<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" "
                   "iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial>",
                   branch),
               "arm.urdf:8:3: link 'l1' has two child joints ('j2' and 'j3'): the tree is not a "
               "serial chain",
               false);
}

TEST(RobotModelTest, RejectsReversedLimitsAndUnphysicalInertia) {
  ExpectThrows(Arm("revolute", "<limit lower=\"1\" upper=\"-1\" effort=\"1\" velocity=\"1\"/>"),
               "arm.urdf:9:3: joint 'j2': <limit> lower 1 must be below upper -1", false);
  ExpectThrows(Arm("revolute", "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>",
                   "<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" "
                   "iyy=\"0.01\" iyz=\"0\" izz=\"0.05\"/></inertial>"),
               "arm.urdf:13:3: link 'l2': <inertia> is not physical", false);
}

TEST(RobotModelTest, RejectsAnUndefinedLinkAndABadNumber) {
  std::string xml = Arm();
  xml.replace(xml.find("child link=\"l2\""), 15, "child link=\"lx\"");
  ExpectThrows(xml, "arm.urdf:10:24: joint 'j2': child link 'lx' is not defined", true);
  ExpectThrows(Arm("revolute", "<limit lower=\"-1\" upper=\"one\" effort=\"1\" velocity=\"1\"/>"),
               "arm.urdf:11:5: joint 'j2': <limit> upper: expected a number; got 'one'", true);
}

TEST(RobotModelTest, RejectsAClosedFormMarkerOnAnArmWithoutTheStructure) {
  ExpectThrows(Arm("revolute", "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>",
                   "<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" "
                   "iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial>",
                   "  <rpd:ik solver=\"closed_form\"/>\n"),
               "arm.urdf:14:3: <rpd:ik solver=\"closed_form\">: the chain is not a 6R arm", false);
}

// <rpd:home>: the PUMA's and the test arm's homes; without the element, zeros clamped into the
// limits; malformed homes are errors at the element
TEST(RobotModelTest, HomeConfigurationComesFromTheDescription) {
  Eigen::VectorXd puma(6);
  puma << 0.8, 0.5, -1.8, 0.0, 1.3, 0.0;
  EXPECT_EQ(LoadRobotModel(PumaUrdf()).home, puma);
  Eigen::VectorXd arm4(4);
  arm4 << 0.0, 0.075, 0.0, 0.0;
  EXPECT_EQ(LoadRobotModel(Arm4Urdf()).home, arm4);
  EXPECT_EQ(ParseRobotModel(Arm(), "arm.urdf").home, Eigen::VectorXd::Zero(2));
  // a joint whose range excludes zero: the default home is clamped into it
  const RobotModel lifted = ParseRobotModel(
      Arm("prismatic", "<limit lower=\"0.1\" upper=\"0.3\" effort=\"1\" velocity=\"1\"/>"),
      "arm.urdf");
  EXPECT_EQ(lifted.home, Eigen::Vector2d(0.0, 0.1));
  const std::string inertial =
      "<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" "
      "iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial>";
  const std::string limit = "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>";
  EXPECT_EQ(ParseRobotModel(Arm("revolute", limit, inertial, "  <rpd:home q=\" 0.5  -0.25 \"/>\n"),
                            "arm.urdf")
                .home,
            Eigen::Vector2d(0.5, -0.25));
  ExpectThrows(Arm("revolute", limit, inertial, "  <rpd:home q=\"0.5\"/>\n"),
               "arm.urdf:14:3: <rpd:home> q: expected 2 values (one per joint of the chain base "
               "-> l2); got 1",
               false);
  ExpectThrows(Arm("revolute", limit, inertial, "  <rpd:home q=\"0.5 1.5\"/>\n"),
               "arm.urdf:14:3: <rpd:home> q: value 2 (1.5) is outside joint 'j2''s limits [-1, 1]",
               false);
  ExpectThrows(Arm("revolute", limit, inertial, "  <rpd:home q=\"0.5 zero\"/>\n"),
               "arm.urdf:14:3: <rpd:home> q: expected a number; got 'zero'", true);
  ExpectThrows(Arm("revolute", limit, inertial, "  <rpd:home/>\n"),
               "arm.urdf:14:3: <rpd:home> needs q=\"...\" (one value per joint of the chain)",
               true);
  ExpectThrows(Arm("revolute", limit, inertial, "  <rpd:home q=\"0 0\" joints=\"j1 j2\"/>\n"),
               "arm.urdf:14:3: <rpd:home>: unknown attribute 'joints' (expected q)", true);
  ExpectThrows(
      Arm("revolute", limit, inertial, "  <rpd:home q=\"0 0\"/>\n  <rpd:home q=\"0 0\"/>\n"),
      "arm.urdf:14:3: <rpd:home>: expected one; got a second at arm.urdf:15:3", true);
}

TEST(RobotModelTest, DescribeRobotListsJointsMassesToolPoseAndReach) {
  const std::string text = DescribeRobot(LoadRobotModel(PumaUrdf()));
  EXPECT_THAT(text, HasSubstr("robot: puma260"));
  EXPECT_THAT(text, HasSubstr("chain: base_link -> tcp, 6 joints"));
  EXPECT_THAT(text, HasSubstr("joint4"));
  EXPECT_THAT(text, HasSubstr("-580.0 deg"));
  EXPECT_THAT(text, HasSubstr("tool pose at q = 0: position (0.2032, 0.1270, 0.6119) m"));
  EXPECT_THAT(text, HasSubstr("home configuration: (0.8000, 0.5000, -1.8000, 0.0000, 1.3000, "
                              "0.0000) (rad / m, <rpd:home>; default zeros)"));
  EXPECT_THAT(text, HasSubstr("estimated reach: 0.503"));
  EXPECT_THAT(text, HasSubstr("inverse kinematics: closed form"));
  EXPECT_THAT(text, HasSubstr("encoder counts = 445 + 56175 * width (open 4939)"));
  const std::string arm = DescribeRobot(LoadRobotModel(Arm4Urdf()));
  EXPECT_THAT(arm, HasSubstr("prismatic"));
  EXPECT_THAT(arm, HasSubstr("gripper: none"));
}

TEST(RobotModelTest, FileErrorsNameTheFile) {
  const std::string path = std::string(RPD_SOURCE_DIR) + "/tests/data/robot/missing_limit.urdf";
  try {
    LoadRobotModel(path);
    FAIL() << "expected a ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":14:3: joint 'j3': missing <limit>");
  }
}

TEST(RobotModelTest, UnreadableFileIsAnIoError) {
  EXPECT_THROW(LoadRobotModel("/nonexistent/arm.urdf"), IoError);
}

}  // namespace
}  // namespace rpd::robot
