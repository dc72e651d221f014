#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/error.h"
#include "framework/dialog/session.h"
#include "framework/language/text_format.h"

namespace rpd::dialog {
namespace {

using ::testing::HasSubstr;

// answers with whatever it is told to
struct Canned : Oracle {
  IntentionAnswer intention;
  CriterionAnswer criterion;
  LoopAnswer loop;
  SegmentationAnswer segmentation;
  std::string name() const override { return "canned"; }
  SegmentationAnswer Answer(const SegmentationQuestion&) override { return segmentation; }
  IntentionAnswer Answer(const IntentionQuestion&) override { return intention; }
  CriterionAnswer Answer(const CriterionQuestion&) override { return criterion; }
  LoopAnswer Answer(const LoopQuestion&) override { return loop; }
};

IntentionQuestion Question() {
  IntentionQuestion q;
  q.group_name = "OG1";
  q.object = "cyl1";
  for (const char* a : {"in(cyl1,shelf9)", "type(cyl1,cylinder)", "position(cyl1,(1 2 3))"}) {
    q.atoms.push_back(language::ParseCondition(a).disjuncts()[0][0]);
  }
  q.constants = {language::Term::Symbol("cyl1"), language::Term::Symbol("shelf9")};
  q.suggested_names = {"cyl1", "shelf9"};
  return q;
}

TEST(SessionTest, RecordsQuestionsAnswersAndCost) {
  Canned oracle;
  oracle.intention.selected = {2, 0};
  oracle.intention.variables = {{0, "c"}};
  Session session(oracle);
  const IntentionAnswer a = session.Ask(Question());
  EXPECT_EQ(a.selected, (std::vector<int>{0, 2}));  // sorted
  LoopQuestion lq;
  lq.group_names = {"OG1", "OG2"};
  lq.proposal = "on(?v1,tray)";
  oracle.loop = {true, "while", "on(?v1,tray)"};
  session.Ask(lq);
  const Transcript& t = session.transcript();
  EXPECT_EQ(t.oracle, "canned");
  ASSERT_EQ(t.entries.size(), 2u);
  EXPECT_EQ(t.entries[0].subject, "OG1 (cyl1)");
  EXPECT_EQ(t.entries[0].answer, (std::vector<std::string>{"1 3", "cyl1 -> ?c"}));
  EXPECT_EQ(t.entries[0].items_answered, 4);
  EXPECT_EQ(t.entries[0].corrections, 2);  // one atom not intended, one variable
  EXPECT_EQ(t.entries[1].corrections, 0);  // the loop as proposed
  EXPECT_EQ(t.cost, (InteractionCost{2, 6, 2}));
  const std::string yaml = FormatTranscript(t);
  EXPECT_THAT(yaml, HasSubstr("oracle: canned"));
  const Transcript back = core::LoadYamlString<Transcript>(yaml, "t.yaml");
  EXPECT_EQ(back.cost, t.cost);
  EXPECT_EQ(back.entries[0].offered, t.entries[0].offered);
}

TEST(SessionTest, InvalidAnswersAreDataErrors) {
  Canned oracle;
  Session session(oracle);
  oracle.intention.selected = {3};
  EXPECT_THAT([&] { session.Ask(Question()); },
              ::testing::ThrowsMessage<DataError>(HasSubstr(
                  "canned oracle: intention OG1: item 4 was not offered (expected 1..3)")));
  oracle.intention.selected = {1, 1};
  EXPECT_THAT([&] { session.Ask(Question()); },
              ::testing::ThrowsMessage<DataError>(HasSubstr("item 2 answered twice")));
  oracle.intention.selected = {};
  oracle.intention.variables = {{1, "9x"}};
  EXPECT_THAT([&] { session.Ask(Question()); },
              ::testing::ThrowsMessage<DataError>(HasSubstr("got '9x'")));
  LoopQuestion lq;
  lq.group_names = {"OG1", "OG2"};
  oracle.loop = {true, "until", "x"};
  EXPECT_THAT([&] { session.Ask(lq); },
              ::testing::ThrowsMessage<DataError>(HasSubstr("expected kind while or repeat")));
  // (an edit's kind is a trace::BoKind: a wrong name is caught where it is read)
  oracle.segmentation = {false, {}};
  EXPECT_THAT([&] { session.Ask(SegmentationQuestion{}); },
              ::testing::ThrowsMessage<DataError>(
                  HasSubstr("segmentation review: expected at least one edit (or accept); got "
                            "none")));
  SegmentationQuestion sq;
  sq.items = {{trace::BoKind::kTransfer, 0, 9}};
  oracle.segmentation = {false, {{EditKind::kRelabel, 3, trace::BoKind::kGrip, -1, -1}}};
  EXPECT_THAT([&] { session.Ask(sq); },
              ::testing::ThrowsMessage<DataError>(
                  HasSubstr("canned oracle: segmentation review: segmentation edit 1 (relabel 4 "
                            "grip): expected a BO from 1 to 1")));
  oracle.segmentation = {false, {{EditKind::kDelete, 0, trace::BoKind::kGrip, -1, -1}}};
  EXPECT_THAT([&] { session.Ask(sq); },
              ::testing::ThrowsMessage<DataError>(HasSubstr("they leave no BO")));
  EXPECT_TRUE(session.transcript().entries.empty());
}

TEST(TranscriptTest, MalformedFileIsAConfigError) {
  EXPECT_THAT([] { core::LoadYamlString<Transcript>("entries:\n  - kind: chat\n", "t.yaml"); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("t.yaml:2:11: entries[0].kind")));
}

}  // namespace
}  // namespace rpd::dialog
