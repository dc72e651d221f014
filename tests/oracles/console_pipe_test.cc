// The console oracle read through a real pipe (scripted keystrokes), as a person at a terminal
// would type them: typos are re-asked, end of input is a clear error.

#include <unistd.h>

#include <ext/stdio_filebuf.h>

#include <istream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/error.h"
#include "framework/dialog/review.h"
#include "framework/dialog/session.h"
#include "framework/induction/induce.h"
#include "framework/language/text_format.h"
#include "oracles/console_oracle.h"

namespace rpd::oracles {
namespace {

using ::testing::HasSubstr;

// runs the paper_case induction with the console oracle reading `keys` from a pipe
induction::InductionResult RunThroughPipe(const std::string& keys, std::string* shown) {
  int fds[2];
  EXPECT_EQ(pipe(fds), 0);
  EXPECT_EQ(write(fds[1], keys.data(), keys.size()), static_cast<ssize_t>(keys.size()));
  close(fds[1]);
  __gnu_cxx::stdio_filebuf<char> buf(fds[0], std::ios::in);
  std::istream in(&buf);
  std::ostringstream out;
  ConsoleOracle oracle(in, out);
  const world::Scenario s =
      world::LoadScenario(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/paper_case.yaml");
  dialog::Session session(oracle);
  struct Output {
    std::ostringstream* out;
    std::string* shown;
    ~Output() { *shown = out->str(); }
  } guard{&out, shown};
  return induction::Induce(s.world, induction::GroundTruthFromScenario(s), session);
}

const char* kKeys =
    "1 2 x\n"          // typo: re-asked
    "9\n"              // out of range: re-asked
    "1 2 3\n"          // OG1: Figure 11
    "\n"               // no variables
    "none\n\n"         // OG2
    "none\n\n"         // OG3
    "1,2,3\n\n"        // OG4
    "3 4\n6\n"         // criterion OG1: on, type; its start position becomes a variable
    "3 4 5\n\n"        // criterion OG2: in, type, position
    "3 4\n7=start\n";  // criterion OG4 (constant 7: typo, re-asked)

TEST(ConsoleOracleTest, PipedKeystrokesReproduceFigures12And13) {
  std::string shown;
  std::string keys = kKeys;
  keys += "6=start\n";
  const auto r = RunThroughPipe(keys, &shown);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(induction::FormatPlanOutline(r.plan),
            "OG1 ; if not space(cylinder,(-70 180 530)) then OG2 ; OG4");
  EXPECT_EQ(r.plan.precondition.size(), 2u);
  EXPECT_EQ(r.plan.variables.at("(307 65 460)"), "start");
  // the prompts number the atoms
  EXPECT_THAT(shown, HasSubstr("intention, OG1 (cyl1): which postcondition atoms did you intend?\n"
                               "   1  position(cyl1,(-68 240 530))\n"
                               "   2  in(cyl1,shelf9)\n"));
  EXPECT_THAT(shown, HasSubstr("invalid input: 'x' is not a number from 1 to 4; try again"));
  EXPECT_THAT(shown, HasSubstr("invalid input: '9' is not a number from 1 to 4; try again"));
  EXPECT_THAT(shown, HasSubstr("invalid input: '7' is not a number from 1 to 6; try again"));
  EXPECT_THAT(shown, HasSubstr("   5  position(cyl1,(220 225 460))"));
}

TEST(ConsoleOracleTest, EndOfInputIsAClearError) {
  std::string shown;
  EXPECT_THAT([&] { RunThroughPipe("1 2 3\n\n", &shown); },
              ::testing::ThrowsMessage<IoError>(HasSubstr(
                  "console oracle: end of input while waiting for the intention of OG2")));
  EXPECT_THAT([&] { RunThroughPipe("", &shown); },
              ::testing::ThrowsMessage<IoError>(HasSubstr("end of input")));
}

TEST(ConsoleOracleTest, LoopAndReviewPrompts) {
  std::istringstream in("maybe\ny\nfor\nrepeat\nnot on(?x,\nnot on(?x,tray)\n");
  std::ostringstream out;
  ConsoleOracle oracle(in, out);
  dialog::LoopQuestion q;
  q.groups = {0, 1};
  q.group_names = {"OG1", "OG2"};
  q.proposal = "on(?v1,tray)";
  const dialog::LoopAnswer a = oracle.Answer(q);
  EXPECT_TRUE(a.accept);
  EXPECT_EQ(a.kind, "repeat");
  EXPECT_EQ(a.condition, "not on(?x,tray)");
  EXPECT_THAT(out.str(), HasSubstr("invalid input: expected y or n"));
  EXPECT_THAT(out.str(), HasSubstr("invalid input: expected while or repeat"));

  std::istringstream in2("n\n2 grip\n7 grip\nd 1\nm 2 7\nm 1 2\ni 3 depart 7 9\nm end 9\n\n");
  std::ostringstream out2;
  ConsoleOracle review(in2, out2);
  dialog::SegmentationQuestion sq;
  sq.items = {{trace::BoKind::kTransfer, 0, 3}, {trace::BoKind::kApproach, 4, 6}};
  sq.lines = {"transfer(...)", "approach(...)"};
  const auto sa = review.Answer(sq);
  EXPECT_FALSE(sa.accept);
  // relabel 2, delete 1, then a move that would empty BO 1 (refused with the reason), a move of
  // BO 1's start (refused: BO 1 is deleted), an insert at the end and a move of the end (refused:
  // the last BO is the inserted one)
  ASSERT_EQ(sa.edits.size(), 3u);
  EXPECT_EQ(sa.edits[0], (dialog::SegmentationEdit{dialog::EditKind::kRelabel, 1,
                                                   trace::BoKind::kGrip, -1, -1}));
  EXPECT_EQ(sa.edits[1].kind, dialog::EditKind::kDelete);
  EXPECT_EQ(sa.edits[2],
            (dialog::SegmentationEdit{dialog::EditKind::kInsert, 2, trace::BoKind::kDepart, 7, 9}));
  EXPECT_EQ(dialog::ApplyEdits(sq.items, sa.edits),
            (std::vector<dialog::ReviewItem>{{trace::BoKind::kGrip, 0, 6},
                                             {trace::BoKind::kDepart, 7, 9}}));
  EXPECT_THAT(out2.str(), HasSubstr("invalid input: expected NUMBER KIND (relabel)"));
  EXPECT_THAT(out2.str(), HasSubstr("they leave BO 1 of the result (grip) empty: [7, 6]"));
  EXPECT_THAT(out2.str(), HasSubstr("BO 1 is deleted"));
  EXPECT_THAT(out2.str(), HasSubstr("the last BO is inserted"));
}

}  // namespace
}  // namespace rpd::oracles
