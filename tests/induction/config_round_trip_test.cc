// Full YAML round trips of the knowledge base's index structs: every field set to a non-default
// value.

#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/core/yaml_archive.h"
#include "framework/induction/knowledge_base.h"
#include "tests/core/config_round_trip.h"

namespace rpd::induction {
namespace {

KnowledgeGroup NonDefaultGroup() {
  KnowledgeGroup g;
  g.plan = "paper_case_OG1";
  g.role = "conditioned";
  g.object = "cyl1";
  g.type = "cylinder";
  g.grasp_offset = Eigen::Vector3d(0.001, -0.002, 0.02);
  g.place = Eigen::Vector3d(-0.068, 0.24, 1.0 / 3.0);
  g.place_support = "shelf9";
  g.place_meaning = "on_top";
  g.place_reference = "previous";
  g.place_offset = Eigen::Vector3d(0.001, 0.0, 1.0 / 7.0);

  g.pick_yaw = 0.25;
  g.place_yaw = -1.0 / 3.0;
  return g;
}

KnowledgeEntry NonDefaultEntry() {
  KnowledgeEntry e;
  e.name = "paper_case";
  e.file = "paper_case.plan";
  e.scenario = "paper_case";
  e.parameters = {"cyl1", "cub1", "cyl2"};
  e.disjuncts = 2;
  e.pre = "(on(?cyl1,tray) ^ in(?cub1,shelf10)) v (on(?cyl1,tray))";
  e.post = "position(?cyl1,(-68 240 530)) ^ in(?cyl1,shelf9)";
  e.groups.push_back(NonDefaultGroup());
  KnowledgeGroup loop = NonDefaultGroup();
  loop.plan = "paper_case_OG2";
  loop.role = "loop";
  loop.object = "cub1";
  loop.type = "cube";
  e.groups.push_back(loop);
  return e;
}

TEST(InductionConfigRoundTripTest, KnowledgeGroup) {
  const KnowledgeGroup g = NonDefaultGroup();
  const auto back = core::LoadYamlString<KnowledgeGroup>(test::ExpectFullRoundTrip(g));
  EXPECT_EQ(back.plan, g.plan);
  EXPECT_EQ(back.role, g.role);
  EXPECT_EQ(back.object, g.object);
  EXPECT_EQ(back.type, g.type);
  EXPECT_EQ(back.grasp_offset, g.grasp_offset);
  EXPECT_EQ(back.place, g.place);  // exactly: shortest round-trip form
  EXPECT_EQ(back.place_support, g.place_support);
  EXPECT_EQ(back.pick_yaw, g.pick_yaw);
  EXPECT_EQ(back.place_yaw, g.place_yaw);
}

TEST(InductionConfigRoundTripTest, KnowledgeEntry) {
  const KnowledgeEntry e = NonDefaultEntry();
  const auto back = core::LoadYamlString<KnowledgeEntry>(test::ExpectFullRoundTrip(e));
  EXPECT_EQ(back.name, e.name);
  EXPECT_EQ(back.file, e.file);
  EXPECT_EQ(back.scenario, e.scenario);
  EXPECT_EQ(back.parameters, e.parameters);
  EXPECT_EQ(back.disjuncts, 2);
  EXPECT_EQ(back.pre, e.pre);
  EXPECT_EQ(back.post, e.post);
  ASSERT_EQ(back.groups.size(), 2u);
  EXPECT_EQ(back.groups[1].role, "loop");
  EXPECT_EQ(back.groups[1].place, e.groups[1].place);
}

TEST(InductionConfigRoundTripTest, KnowledgeIndex) {
  KnowledgeIndex index;
  index.plans.push_back(NonDefaultEntry());
  KnowledgeEntry second = NonDefaultEntry();
  second.name = "sorting";
  second.file = "sorting.plan";
  second.groups.clear();
  index.plans.push_back(second);
  // format and version admit only their defaults (OneOf / Range{1, 1}): the helper compares them
  // against other values so that they still count as written and read
  KnowledgeIndex defaults;
  defaults.format = "";
  defaults.version = 0;
  const std::string text = test::ExpectFullRoundTrip(index, defaults);
  const auto back = core::LoadYamlString<KnowledgeIndex>(text);
  EXPECT_EQ(back.format, "rpd-knowledge-base");
  EXPECT_EQ(back.version, 1);
  ASSERT_EQ(back.plans.size(), 2u);
  EXPECT_EQ(back.plans[0].groups.size(), 2u);
  EXPECT_EQ(back.plans[1].name, "sorting");
  EXPECT_TRUE(back.plans[1].groups.empty());
}

// KnowledgeBase(dir) reads DIR/index.yaml; the message is FILE:LINE:COL: key: ...
std::string IndexErrorOf(const std::string& index) {
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("rpd_kb_round_trip_" + std::to_string(::getpid())))
          .string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  core::WriteFileAtomically(dir + "/index.yaml", index);
  std::string message = "no error";
  try {
    KnowledgeBase kb(dir);
  } catch (const ConfigError& e) {
    message = e.what();
  }
  std::filesystem::remove_all(dir);
  const std::string prefix = dir + "/index.yaml:";
  if (message.rfind(prefix, 0) == 0) message = "index.yaml:" + message.substr(prefix.size());
  return message;
}

TEST(InductionConfigRoundTripTest, MalformedIndexGivesLocatedMessages) {
  const std::string head =
      "format: rpd-knowledge-base\nversion: 1\nplans:\n  - name: p\n    file: p.plan\n";
  EXPECT_EQ(IndexErrorOf(head), "no error");
  EXPECT_EQ(IndexErrorOf(head + "    disjunct: 2\n"),
            "index.yaml:6:5: plans[0].disjunct: unknown key; expected one of [name, file, "
            "scenario, parameters, disjuncts, pre, post, groups]");
  EXPECT_EQ(IndexErrorOf(head + "    groups:\n      - {plan: p_OG1, place: [0, 0]}\n"),
            "index.yaml:7:30: plans[0].groups[0].place: expected 3 numbers; got 2");
  EXPECT_EQ(IndexErrorOf(head + "    parameters: cyl1\n"),
            "index.yaml:6:17: plans[0].parameters: expected a sequence; got 'cyl1'");
}

}  // namespace
}  // namespace rpd::induction
