#pragma once

// The noisy oracle: the perfect oracle's answer with each answered item flipped with
// probability `error_rate`: each offered intention atom (selected <-> not), each criterion literal
// (kept <-> dropped), each offered constant (variable <-> constant, with the suggested name), and
// the loop's acceptance (a flipped rejection accepts `while <proposal>`; without a proposal it
// stays rejected), and the place's meaning (a flipped one is another offered option, uniformly).
// The errors in these are drawn per ask: each ask has its own stream
// core::DeriveStream(seed, "KEY/KIND/GROUP/ATTEMPT", "oracle.noisy") (KIND intention / criterion /
// loop / place, GROUP the question's (first) group, ATTEMPT its Question::reask.attempt), so a
// re-asked question is answered again, the same seed and key give the same answers, and a re-ask
// does not change the answers to the other questions. How a re-asked question is answered
// (`reask`): revise (default) - the user reads the reason and reconsiders the answer: each item
// that was wrong in the previous answer is corrected unless the user slips again (probability
// `error_rate`, drawn from the re-ask's stream), the items that were right stay right; redraw -
// every item is drawn anew from the re-ask's stream, as if the question had never been seen (each
// ask equally likely to fail). The first ask is the same in both.
// In the segmentation review it overlooks each wrong item (each edit the perfect oracle makes)
// with probability `error_rate`; an overlooked edit that the remaining ones cannot do without (the
// result would be out of order) is made after all. The review (asked once, first, unchecked) draws
// from its own stream core::DeriveStream(seed, key, "oracle.noisy.review").

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "framework/core/random.h"
#include "framework/core/yaml_archive.h"
#include "oracles/perfect_oracle.h"

namespace rpd::oracles {

struct NoisyOracleOptions {
  double error_rate = 0.1;
  std::uint64_t seed = 0;
  std::string key = "induction";
  double position_tolerance = 0.01;
  double boundary_tolerance = 0.3;
  bool flip_variables = true;
  std::string reask = "revise";
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("error_rate", &error_rate, core::Range{0.0, 1.0},
             core::Doc{"probability that an answered item is flipped"});
    a->Visit("seed", &seed, core::Doc{"seed of the oracle's random stream"});
    a->Visit("key", &key, core::Doc{"trial key of the random stream"});
    a->Visit("position_tolerance", &position_tolerance, core::Range{0.0, 1.0},
             core::Doc{"metres, as for perfect"});
    a->Visit("boundary_tolerance", &boundary_tolerance, core::Range{0.0, 60.0},
             core::Doc{"seconds, as for perfect"});
    a->Visit("flip_variables", &flip_variables,
             core::Doc{"also flip the constants made variables (false: only atoms and literals)"});
    a->Visit("reask", &reask, core::OneOf{{"revise", "redraw"}},
             core::Doc{"a re-asked question: revise (the wrong items are reconsidered, each "
                       "corrected unless the user slips again) or redraw (answered anew)"});
  }
};

class NoisyOracle : public dialog::Oracle {
 public:
  NoisyOracle(const world::Scenario& scenario, std::vector<dialog::ReviewItem> ground_truth,
              const NoisyOracleOptions& options);

  std::string name() const override { return "noisy"; }
  dialog::SegmentationAnswer Answer(const dialog::SegmentationQuestion& q) override;
  dialog::IntentionAnswer Answer(const dialog::IntentionQuestion& q) override;
  dialog::CriterionAnswer Answer(const dialog::CriterionQuestion& q) override;
  dialog::LoopAnswer Answer(const dialog::LoopQuestion& q) override;
  dialog::PlaceAnswer Answer(const dialog::PlaceQuestion& q) override;

 private:
  core::RandomGenerator StreamOf(std::string_view kind, const std::string& subject,
                                 int attempt) const;
  // which of `items` answered items are wrong at `attempt` (see `reask`); `last`: the stream the
  // slips were drawn from (redraw: the attempt's; revise: the first ask's), after the draws
  std::vector<bool> WrongItems(std::string_view kind, const std::string& subject, int attempt,
                               size_t items, core::RandomGenerator* last) const;

  PerfectOracle perfect_;
  NoisyOracleOptions options_;
  core::RandomGenerator review_rng_;
};

}  // namespace rpd::oracles
