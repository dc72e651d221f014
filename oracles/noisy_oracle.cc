#include "oracles/noisy_oracle.h"

#include <algorithm>
#include <set>

#include <fmt/format.h>

#include "framework/core/error.h"
#include "framework/dialog/review.h"

namespace rpd::oracles {
namespace {

// the perfect `chosen` (indices in [0, n)) with the items whose `wrong` entry (from offset) is
// set toggled
std::vector<int> FlipSet(const std::vector<int>& chosen, size_t n, const std::vector<bool>& wrong,
                         size_t offset) {
  std::set<int> in(chosen.begin(), chosen.end());
  std::vector<int> out;
  for (size_t i = 0; i < n; ++i) {
    bool member = in.count(static_cast<int>(i)) > 0;
    if (wrong[offset + i]) member = !member;
    if (member) out.push_back(static_cast<int>(i));
  }
  return out;
}

std::vector<dialog::VariableChoice> FlipVariables(const std::vector<dialog::VariableChoice>& vars,
                                                  const std::vector<std::string>& names,
                                                  const std::vector<bool>& wrong, size_t offset) {
  std::vector<dialog::VariableChoice> out;
  for (size_t i = 0; i < names.size(); ++i) {
    const auto it = std::find_if(vars.begin(), vars.end(), [&](const dialog::VariableChoice& v) {
      return v.constant == static_cast<int>(i);
    });
    bool member = it != vars.end();
    if (wrong[offset + i]) member = !member;
    if (member)
      out.push_back(it != vars.end() ? *it : dialog::VariableChoice{static_cast<int>(i), names[i]});
  }
  return out;
}

}  // namespace

NoisyOracle::NoisyOracle(const world::Scenario& scenario,
                         std::vector<dialog::ReviewItem> ground_truth,
                         const NoisyOracleOptions& options)
    : perfect_(scenario, std::move(ground_truth),
               PerfectOracleOptions{options.position_tolerance, options.boundary_tolerance}),
      options_(options),
      review_rng_(core::DeriveStream(options.seed, options.key, "oracle.noisy.review")) {}

core::RandomGenerator NoisyOracle::StreamOf(std::string_view kind, const std::string& subject,
                                            int attempt) const {
  return core::DeriveStream(options_.seed,
                            fmt::format("{}/{}/{}/{}", options_.key, kind, subject, attempt),
                            "oracle.noisy");
}

std::vector<bool> NoisyOracle::WrongItems(std::string_view kind, const std::string& subject,
                                          int attempt, size_t items,
                                          core::RandomGenerator* last) const {
  const double p = options_.error_rate;
  const bool revise = options_.reask == "revise";
  core::RandomGenerator rng = StreamOf(kind, subject, revise ? 0 : attempt);
  std::vector<bool> wrong(items);
  for (size_t i = 0; i < items; ++i) wrong[i] = core::Bernoulli(rng, p);
  if (revise) {
    // each re-ask: every item still wrong is corrected unless the user slips again (p); the
    // items that were right stay right (the reason names what failed)
    for (int j = 1; j <= attempt; ++j) {
      core::RandomGenerator again = StreamOf(kind, subject, j);
      for (size_t i = 0; i < items; ++i) {
        const bool slip = core::Bernoulli(again, p);
        if (wrong[i] && !slip) wrong[i] = false;
      }
    }
  }
  if (last) *last = std::move(rng);
  return wrong;
}

dialog::SegmentationAnswer NoisyOracle::Answer(const dialog::SegmentationQuestion& q) {
  const dialog::SegmentationAnswer perfect = perfect_.Answer(q);
  // each wrong item overlooked at the error rate, unless the other edits need it
  std::vector<bool> made(perfect.edits.size(), true);
  for (size_t i = 0; i < perfect.edits.size(); ++i) {
    if (!core::Bernoulli(review_rng_, options_.error_rate)) continue;
    made[i] = false;
    std::vector<dialog::SegmentationEdit> rest;
    for (size_t k = 0; k < made.size(); ++k) {
      if (made[k]) rest.push_back(perfect.edits[k]);
    }
    try {
      if (dialog::ApplyEdits(q.items, rest).empty()) made[i] = true;
    } catch (const DataError&) {
      made[i] = true;
    }
  }
  dialog::SegmentationAnswer a;
  for (size_t k = 0; k < made.size(); ++k) {
    if (made[k]) a.edits.push_back(perfect.edits[k]);
  }
  a.accept = a.edits.empty();
  return a;
}

dialog::IntentionAnswer NoisyOracle::Answer(const dialog::IntentionQuestion& q) {
  dialog::IntentionAnswer a = perfect_.Answer(q);
  const size_t vars = options_.flip_variables ? q.suggested_names.size() : 0;
  const std::vector<bool> wrong =
      WrongItems("intention", q.group_name, q.reask.attempt, q.atoms.size() + vars, nullptr);
  a.selected = FlipSet(a.selected, q.atoms.size(), wrong, 0);
  if (options_.flip_variables) {
    a.variables = FlipVariables(a.variables, q.suggested_names, wrong, q.atoms.size());
  }
  return a;
}

dialog::CriterionAnswer NoisyOracle::Answer(const dialog::CriterionQuestion& q) {
  dialog::CriterionAnswer a = perfect_.Answer(q);
  const size_t vars = options_.flip_variables ? q.suggested_names.size() : 0;
  const std::vector<bool> wrong =
      WrongItems("criterion", q.group_name, q.reask.attempt, q.literals.size() + vars, nullptr);
  a.keep = FlipSet(a.keep, q.literals.size(), wrong, 0);
  if (options_.flip_variables) {
    a.variables = FlipVariables(a.variables, q.suggested_names, wrong, q.literals.size());
  }
  return a;
}

dialog::LoopAnswer NoisyOracle::Answer(const dialog::LoopQuestion& q) {
  dialog::LoopAnswer a = perfect_.Answer(q);
  const std::vector<bool> wrong = WrongItems(
      "loop", q.group_names.empty() ? "" : q.group_names.front(), q.reask.attempt, 1, nullptr);
  if (wrong[0]) {
    if (a.accept) {
      a.accept = false;
    } else if (!q.proposal.empty()) {
      a.accept = true;
      a.kind = "while";
      a.condition = q.proposal;
    }
  }
  return a;
}

dialog::PlaceAnswer NoisyOracle::Answer(const dialog::PlaceQuestion& q) {
  dialog::PlaceAnswer a = perfect_.Answer(q);
  const int n = static_cast<int>(q.options.size());
  // the wrong option is drawn right after the slip, from the stream of the ask that made it
  // (redraw: this ask; revise: the first, so a slip kept is the same wrong option)
  core::RandomGenerator rng = StreamOf("place", q.group_name, 0);
  const std::vector<bool> wrong = WrongItems("place", q.group_name, q.reask.attempt, 1, &rng);
  if (n > 1 && wrong[0]) {  // another option, uniformly
    const int other = static_cast<int>(core::UniformInt(rng, 0, n - 2));
    a.choice = other >= a.choice ? other + 1 : other;
  }
  return a;
}

}  // namespace rpd::oracles
