// Full YAML round trips of the dialog's transcript structs: every field set to a non-default value.

#include <filesystem>
#include <string>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/core/yaml_archive.h"
#include "framework/dialog/review.h"
#include "framework/dialog/transcript.h"
#include "tests/core/config_round_trip.h"

namespace rpd::dialog {
namespace {

TEST(DialogConfigRoundTripTest, ReviewOptionsWithEveryField) {
  ReviewOptions o;
  o.boundary_tolerance = 0.7;
  o.cost = {1.5, 2.5, 3.5, 4.5, 5.5};
  const auto back = core::LoadYamlString<ReviewOptions>(test::ExpectFullRoundTrip(o));
  EXPECT_EQ(back.boundary_tolerance, 0.7);
  EXPECT_EQ(back.cost.check_s, 1.5);
  EXPECT_EQ(back.cost.move_s, 5.5);
  EXPECT_THAT([] { core::LoadYamlString<ReviewOptions>("boundary_tolerance: -1\n", "r.yaml"); },
              ::testing::Throws<ConfigError>());
}

InteractionCost NonDefaultCost() {
  InteractionCost c;
  c.questions = 9;
  c.items_answered = 41;
  c.corrections = 17;
  c.reasks = 3;
  return c;
}

TranscriptEntry NonDefaultEntry() {
  TranscriptEntry e;
  e.kind = "intention";
  e.subject = "OG1 (cyl1)";
  e.offered = {"position(cyl1,(-68 240 530))", "in(cyl1,shelf9)", "type(cyl1,cylinder)"};
  e.answer = {"1", "2", "#: a comment-like answer"};  // needs quoting
  e.items_answered = 4;
  e.corrections = 1;
  e.rejected = "OG1 (cyl1): the demonstration does not reach what was chosen";
  return e;
}

TEST(DialogConfigRoundTripTest, InteractionCost) {
  const InteractionCost c = NonDefaultCost();
  const auto back = core::LoadYamlString<InteractionCost>(test::ExpectFullRoundTrip(c));
  EXPECT_EQ(back, c);
  EXPECT_EQ(back.questions, 9);
  EXPECT_EQ(back.items_answered, 41);
  EXPECT_EQ(back.corrections, 17);
  EXPECT_EQ(back.reasks, 3);
}

TEST(DialogConfigRoundTripTest, TranscriptEntry) {
  const TranscriptEntry e = NonDefaultEntry();
  const auto back = core::LoadYamlString<TranscriptEntry>(test::ExpectFullRoundTrip(e));
  EXPECT_EQ(back.kind, e.kind);
  EXPECT_EQ(back.subject, e.subject);
  EXPECT_EQ(back.offered, e.offered);
  EXPECT_EQ(back.answer, e.answer);
  EXPECT_EQ(back.items_answered, e.items_answered);
  EXPECT_EQ(back.corrections, e.corrections);
  EXPECT_EQ(back.rejected, e.rejected);
}

TEST(DialogConfigRoundTripTest, TranscriptWithEveryEntryKind) {
  Transcript t;
  t.oracle = "scripted";
  t.cost = NonDefaultCost();
  t.entries.push_back(NonDefaultEntry());
  t.refused = "intention OG1 (cyl1): no answer passed its check in 3 asks (at most 2 re-asks)";
  TranscriptEntry segmentation;
  segmentation.kind = "segmentation";
  segmentation.subject = "BO sequence";
  segmentation.offered = {"transfer 0-10", "approach 11-20"};
  segmentation.answer = {"accept"};
  segmentation.items_answered = 2;
  t.entries.push_back(segmentation);
  TranscriptEntry criterion;
  criterion.kind = "criterion";
  criterion.subject = "OG2 (cub1)";
  criterion.offered = {"on(cub1,tray)"};
  criterion.items_answered = 1;  // answer left empty: an empty list round-trips too
  t.entries.push_back(criterion);
  TranscriptEntry loop;
  loop.kind = "loop";
  loop.subject = "OG2-OG4";
  loop.answer = {"no"};
  loop.corrections = 1;
  t.entries.push_back(loop);
  TranscriptEntry place;
  place.kind = "place";
  place.subject = "OG2 (cub1)";
  place.offered = {"point", "free on tray"};
  place.answer = {"free on tray"};
  place.items_answered = 1;
  place.corrections = 1;
  t.entries.push_back(place);
  const std::string text = test::ExpectFullRoundTrip(t);
  const Transcript back = core::LoadYamlString<Transcript>(text);
  EXPECT_EQ(back.oracle, "scripted");
  EXPECT_EQ(back.cost, t.cost);
  EXPECT_EQ(back.refused, t.refused);
  ASSERT_EQ(back.entries.size(), 5u);
  EXPECT_EQ(back.entries[4].kind, "place");
  EXPECT_EQ(back.entries[4].answer, t.entries[4].answer);
  EXPECT_EQ(back.entries[0].answer, t.entries[0].answer);
  EXPECT_EQ(back.entries[1].kind, "segmentation");
  EXPECT_TRUE(back.entries[2].answer.empty());
  EXPECT_EQ(back.entries[3].subject, "OG2-OG4");
  EXPECT_EQ(back.entries[3].corrections, 1);
  // FormatTranscript writes the same text, and a saved file reads back (LoadTranscript)
  EXPECT_EQ(FormatTranscript(back), text);
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("rpd_dialog_round_trip_" + std::to_string(::getpid()) + ".yaml"))
                               .string();
  SaveTranscript(t, path);
  EXPECT_EQ(FormatTranscript(LoadTranscript(path)), text);
  std::filesystem::remove(path);
}

std::string LoadErrorOf(const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("rpd_dialog_bad_transcript_" + std::to_string(::getpid()) + ".yaml"))
                               .string();
  core::WriteFileAtomically(path, text);
  std::string message = "no error";
  try {
    LoadTranscript(path);
  } catch (const ConfigError& e) {
    message = e.what();
  }
  std::filesystem::remove(path);
  // the path is the file's; the rest is FILE:LINE:COL: key: message
  const std::string prefix = path + ":";
  if (message.rfind(prefix, 0) == 0) message = "FILE:" + message.substr(prefix.size());
  return message;
}

TEST(DialogConfigRoundTripTest, MalformedTranscriptsGiveLocatedMessages) {
  EXPECT_EQ(LoadErrorOf("oracle: perfect\ncost: {questions: 1, item_answered: 2}\n"),
            "FILE:2:22: cost.item_answered: unknown key; expected one of [questions, "
            "items_answered, corrections, reasks]");
  EXPECT_EQ(LoadErrorOf("oracle: perfect\nentries:\n  - kind: loop\n    items_answered: many\n"),
            "FILE:4:21: entries[0].items_answered: expected an integer; got 'many'");
  EXPECT_EQ(LoadErrorOf("entries:\n  - kind: question\n"),
            "FILE:2:11: entries[0].kind: expected one of [segmentation, intention, criterion, "
            "loop, place]; got 'question'");
}

}  // namespace
}  // namespace rpd::dialog
