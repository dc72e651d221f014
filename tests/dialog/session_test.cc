#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/error.h"
#include "framework/dialog/session.h"
#include "framework/language/text_format.h"

namespace rpd::dialog {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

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

// answers the n-th ask of a question with answers[n] (the last one for later asks) and records the
// re-ask information it was given
struct Sequence : Oracle {
  std::vector<IntentionAnswer> answers;
  std::vector<Reask> seen;
  std::string name() const override { return "sequence"; }
  SegmentationAnswer Answer(const SegmentationQuestion&) override { return {}; }
  IntentionAnswer Answer(const IntentionQuestion& q) override {
    seen.push_back(q.reask);
    return answers[std::min<size_t>(static_cast<size_t>(q.reask.attempt), answers.size() - 1)];
  }
  CriterionAnswer Answer(const CriterionQuestion&) override { return {}; }
  LoopAnswer Answer(const LoopQuestion&) override { return {}; }
};

// passes answers that select item 1 (index 0)
std::string NeedsFirst(const IntentionQuestion&, const IntentionAnswer& a) {
  return !a.selected.empty() && a.selected[0] == 0 ? "" : "item 1 must be chosen";
}

TEST(SessionTest, AFailedCheckReasksWithTheReasonAndCountsIt) {
  Sequence oracle;
  oracle.answers = {{{1}, {}}, {{2}, {}}, {{0, 1}, {}}};
  Session session(oracle);
  const std::optional<IntentionAnswer> a = session.AskChecked(Question(), NeedsFirst);
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->selected, (std::vector<int>{0, 1}));
  ASSERT_EQ(oracle.seen.size(), 3u);
  EXPECT_EQ(oracle.seen[0].attempt, 0);
  EXPECT_EQ(oracle.seen[0].reason, "");
  EXPECT_EQ(oracle.seen[1].attempt, 1);
  EXPECT_EQ(oracle.seen[1].reason, "item 1 must be chosen");
  EXPECT_EQ(oracle.seen[2].attempt, 2);
  const Transcript& t = session.transcript();
  ASSERT_EQ(t.entries.size(), 3u);  // every ask is recorded and costs a question
  EXPECT_EQ(t.entries[0].rejected, "item 1 must be chosen");
  EXPECT_EQ(t.entries[1].rejected, "item 1 must be chosen");
  EXPECT_FALSE(t.entries[2].rejected.has_value());
  EXPECT_EQ(t.cost.questions, 3);
  EXPECT_EQ(t.cost.reasks, 2);
  EXPECT_EQ(t.ReasksOf("intention"), 2);
  EXPECT_EQ(t.ReasksOf("criterion"), 0);
  EXPECT_FALSE(session.refused());
  // the rejected answers and the re-ask count survive the YAML round trip
  const std::string yaml = FormatTranscript(t);
  EXPECT_THAT(yaml, HasSubstr("rejected: item 1 must be chosen"));
  EXPECT_THAT(yaml, Not(HasSubstr("refused")));
  const Transcript back = core::LoadYamlString<Transcript>(yaml, "t.yaml");
  EXPECT_EQ(back.cost, t.cost);
  EXPECT_EQ(back.entries[1].rejected, t.entries[1].rejected);
  EXPECT_FALSE(back.entries[2].rejected.has_value());
}

TEST(SessionTest, TheReaskBoundRefusesWithTheReason) {
  Sequence oracle;
  oracle.answers = {{{1}, {}}};  // insists
  Session session(oracle, SessionOptions{1});
  EXPECT_FALSE(session.AskChecked(Question(), NeedsFirst).has_value());
  EXPECT_EQ(oracle.seen.size(), 2u);  // the first ask and one re-ask
  EXPECT_TRUE(session.refused());
  EXPECT_EQ(session.refusal(),
            "intention OG1 (cyl1): no answer passed its check in 2 asks (at most 1 re-asks); the "
            "last: item 1 must be chosen");
  const Transcript& t = session.transcript();
  EXPECT_EQ(t.cost.questions, 2);
  EXPECT_EQ(t.cost.reasks, 1);
  EXPECT_EQ(t.ReasksOf("intention"), 1);
  EXPECT_THAT(FormatTranscript(t), HasSubstr("refused: "));
  // no re-asks at all: the first failed answer refuses
  Sequence once;
  once.answers = {{{1}, {}}};
  Session strict(once, SessionOptions{0});
  EXPECT_FALSE(strict.AskChecked(Question(), NeedsFirst).has_value());
  EXPECT_EQ(once.seen.size(), 1u);
  EXPECT_EQ(strict.transcript().cost.reasks, 0);
  // the default bound is 4 re-asks
  EXPECT_EQ(SessionOptions{}.max_reasks, 4);
  EXPECT_THROW(Session(once, SessionOptions{-1}), ConfigError);
}

TEST(SessionTest, WithoutACheckEveryValidAnswerIsUsed) {
  Sequence oracle;
  oracle.answers = {{{1}, {}}};
  Session session(oracle);
  EXPECT_TRUE(session.AskChecked(Question(), {}).has_value());
  EXPECT_EQ(session.transcript().cost.reasks, 0);
  // an invalid answer is still an error, not a re-ask
  oracle.answers = {{{7}, {}}};
  EXPECT_THROW(session.AskChecked(Question(), NeedsFirst), DataError);
}

}  // namespace
}  // namespace rpd::dialog
