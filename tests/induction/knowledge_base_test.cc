#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/error.h"
#include "framework/dialog/session.h"
#include "framework/induction/knowledge_base.h"
#include "framework/language/symbolic_state.h"
#include "framework/language/text_format.h"
#include "framework/language/world_state.h"
#include "oracles/perfect_oracle.h"

namespace rpd::induction {
namespace {

using ::testing::HasSubstr;

InducedPlan InduceScenario(const std::string& name, world::Scenario* out) {
  *out = world::LoadScenario(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/" + name + ".yaml");
  oracles::PerfectOracle oracle(*out, {});
  dialog::Session session(oracle);
  InductionResult r = Induce(out->world, GroundTruthFromScenario(*out), session);
  EXPECT_TRUE(r.ok) << r.reason;
  return r.plan;
}

std::string TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("rpd_kb_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir.string();
}

TEST(KnowledgeBaseTest, StoredPlanHasOnlyVariablesForObjects) {
  world::Scenario s;
  const InducedPlan plan = InduceScenario("paper_case", &s);
  const StoredPlan stored = MakeStoredPlan(plan, s.world, "paper_case", "paper_case");
  const std::string text = language::FormatPlanFile(stored.file);
  for (const char* o : {"(cyl1,", "(cyl2,", "(cub1,", "(cub2,"}) {
    EXPECT_EQ(text.find(o), std::string::npos) << o << " in\n" << text;
  }
  // the objects, then the start places the criteria dialog made variables (bound at the grip)
  EXPECT_EQ(stored.entry.parameters,
            (std::vector<std::string>{"cyl1", "cub1", "cyl2", "p2", "p7"}));
  EXPECT_EQ(stored.entry.disjuncts, 2);
  EXPECT_THAT(text, HasSubstr("plan paper_case(?cyl1,?cub1,?cyl2,?p2,?p7) {"));
  EXPECT_THAT(text,
              HasSubstr("paper_case_OG1(?cyl1,?p2) ;\n    if not space(cylinder,(-70 180 530)) "
                        "then paper_case_OG2(?cub1) ;\n    paper_case_OG4(?cyl2,?p7)"));
  EXPECT_TRUE(language::Validate(stored.file).empty());
  ASSERT_EQ(stored.entry.groups.size(), 3u);
  EXPECT_EQ(stored.entry.groups[1].role, "conditioned");
  EXPECT_EQ(stored.entry.groups[0].place_support, "shelf9");
  EXPECT_NEAR(stored.entry.groups[0].grasp_offset.z(), 0.02, 1e-9);
  // the stored precondition unifies with the demonstration's world: the objects are found again
  const auto bindings = language::Unify(stored.file.plans[0].pre, language::StateOf(s.world));
  ASSERT_FALSE(bindings.empty());
  EXPECT_EQ(language::FormatTerm(bindings[0].at("cyl1")), "cyl1");
  EXPECT_EQ(language::FormatTerm(bindings[0].at("cub1")), "cub1");
}

TEST(KnowledgeBaseTest, StoreLoadAndUseAsMacro) {
  const std::string dir = TempDir("store");
  {
    KnowledgeBase kb(dir);
    for (const char* name : {"paper_case", "pallet"}) {
      world::Scenario s;
      const InducedPlan plan = InduceScenario(name, &s);
      kb.Store(MakeStoredPlan(plan, s.world, name, name));
    }
  }
  KnowledgeBase kb(dir);  // reopened from the index
  ASSERT_EQ(kb.entries().size(), 2u);
  EXPECT_EQ(kb.entries()[1].name, "pallet");
  EXPECT_EQ(kb.entries()[1].groups[0].role, "loop");
  const language::PlanFile paper = kb.Load("paper_case");
  EXPECT_EQ(paper.plans.size(), 4u);
  // a plan that calls both stored plans as macros validates against the library
  language::PlanFile outer;
  language::Operator both =
      language::Operator::Plan("both", {kb.Macro("paper_case"), kb.Macro("pallet")});
  outer.plans.push_back(both);
  std::vector<std::string> known;
  for (const auto& p : kb.Library().plans) known.push_back(p.name);
  EXPECT_TRUE(language::Validate(outer, known).empty());
  EXPECT_EQ(kb.Macro("paper_case").pre.size(), 2u);
  EXPECT_THAT([&] { kb.Load("nothing"); },
              ::testing::ThrowsMessage<DataError>(HasSubstr("no plan named 'nothing'")));
  // storing again under the same name replaces the entry
  world::Scenario s;
  kb.Store(MakeStoredPlan(InduceScenario("paper_case", &s), s.world, "paper_case"));
  EXPECT_EQ(KnowledgeBase(dir).entries().size(), 2u);
  std::filesystem::remove_all(dir);
}

TEST(KnowledgeBaseTest, DamagedIndexAndBadNamesAreErrors) {
  const std::string dir = TempDir("bad");
  std::filesystem::create_directories(dir);
  core::WriteFileAtomically(dir + "/index.yaml", "format: rpd-knowledge-base\nversion: 2\n");
  EXPECT_THAT([&] { KnowledgeBase kb(dir); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("index.yaml:2:10: version")));
  world::Scenario s;
  const InducedPlan plan = InduceScenario("paper_case", &s);
  EXPECT_THAT([&] { MakeStoredPlan(plan, s.world, "9lives"); },
              ::testing::ThrowsMessage<DataError>(HasSubstr("got '9lives'")));
  std::filesystem::remove_all(dir);
}

TEST(KnowledgeBaseTest, IndexEntriesNamingPathsAreRefused) {
  const std::string dir = TempDir("paths");
  std::filesystem::create_directories(dir);
  const auto index = [&](const std::string& entry) {
    core::WriteFileAtomically(
        dir + "/index.yaml", "format: rpd-knowledge-base\nversion: 1\nplans:\n  - " + entry + "\n");
  };
  index("{name: evil, file: ../../etc/passwd}");
  EXPECT_THAT([&] { KnowledgeBase kb(dir); },
              ::testing::ThrowsMessage<ConfigError>(
                  HasSubstr("index.yaml:4:24: plans[0].file: expected a file name in the knowledge "
                            "base (a plain name (letters, digits, _, - and ., not starting with "
                            ".)); got '../../etc/passwd'")));
  index("{name: /abs, file: abs.plan}");
  EXPECT_THAT([&] { KnowledgeBase kb(dir); },
              ::testing::ThrowsMessage<ConfigError>(
                  HasSubstr("index.yaml:4:12: plans[0].name: expected a plan name")));
  // a plan file that is a symbolic link out of the knowledge base is not read
  const std::string outside = TempDir("paths_outside");
  std::filesystem::create_directories(outside);
  core::WriteFileAtomically(outside + "/p.plan", "plan p() { }\n");
  std::filesystem::create_symlink(outside + "/p.plan", dir + "/p.plan");
  index("{name: p, file: p.plan}");
  const KnowledgeBase kb(dir);
  EXPECT_THAT([&] { kb.Load("p"); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("through a symbolic link")));
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(outside);
}

}  // namespace
}  // namespace rpd::induction
