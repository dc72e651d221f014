#pragma once

// The console oracle: a person answers at the terminal (or through a pipe). Each prompt shows the
// offered items numbered from 1 and reads one line:
//   intention / criterion: the numbers of the chosen items separated by spaces (or commas),
//     `all` or `none`; then the numbers of the constants to turn into variables (empty line: none),
//     each optionally `N=name` to choose the variable's name (default: the suggestion);
//   loop: `y` or `n`; then the kind (`while` / `repeat`, empty: while) and the condition in the
//     text format (empty: the proposal);
//   segmentation review: `y` (accept) or `n`, then edits one per line (framework/dialog/review.h)
//     and an empty line to finish: `NUMBER KIND` relabels BO NUMBER, `d NUMBER` deletes it,
//     `i NUMBER KIND FIRST LAST` inserts a BO over samples FIRST..LAST before BO NUMBER (n + 1: at
//     the end), `m NUMBER SAMPLE` moves the start of BO NUMBER to SAMPLE, `m end SAMPLE` the end of
//     the last BO. An edit that does not apply with the ones before it is refused with the reason.
// Invalid input (a number out of range, a word that is not a number, an unparsable condition)
// prints why and asks again. End of input throws rpd::IoError "console oracle: end of input while
// waiting for ...": a closed pipe never hangs.

#include <istream>
#include <ostream>

#include "framework/dialog/oracle.h"

namespace rpd::oracles {

class ConsoleOracle : public dialog::Oracle {
 public:
  /// Both streams must outlive the oracle.
  ConsoleOracle(std::istream& in, std::ostream& out);

  std::string name() const override { return "console"; }
  dialog::SegmentationAnswer Answer(const dialog::SegmentationQuestion& q) override;
  dialog::IntentionAnswer Answer(const dialog::IntentionQuestion& q) override;
  dialog::CriterionAnswer Answer(const dialog::CriterionQuestion& q) override;
  dialog::LoopAnswer Answer(const dialog::LoopQuestion& q) override;

 private:
  /// A re-asked question (reask.attempt > 0): says why the previous answer was not used.
  void ShowReask(const dialog::Reask& reask);
  std::string ReadLine(const std::string& waiting_for);
  std::vector<int> AskNumbers(const std::string& prompt, size_t n, bool allow_all,
                              const std::string& waiting_for);
  std::vector<dialog::VariableChoice> AskVariables(const std::vector<language::Term>& constants,
                                                   const std::vector<std::string>& names,
                                                   const std::string& waiting_for);

  std::istream& in_;
  std::ostream& out_;
};

}  // namespace rpd::oracles
