// BackwardTrace (the seed's determine-branches, kept in indexed conjunctions while it can) against
// the same algorithm written with the plain Condition algebra, on the forward traces of every
// scenario (with the world's space overlap) and on random effects (branches, contradictions,
// overlapping spaces): the same roles, branch conditions, precondition and unsatisfied intention,
// literal for literal.

#include "framework/induction/induce.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "framework/core/random.h"
#include "framework/language/text_format.h"

namespace rpd::induction {
namespace {

using language::Condition;
using language::Conjunction;
using language::Literal;

// determine-branches with Condition values (BackwardTrace's documented algorithm)
BackwardResult ReferenceBackwardTrace(const std::vector<Effects>& effects,
                                      const Conjunction& intention,
                                      const language::MatchOptions& match) {
  BackwardResult r;
  const size_t n = effects.size();
  r.roles.assign(n, GroupRole::kSuperfluous);
  r.conditions.assign(n, Condition::True());
  Condition ui = Condition::FromConjunction(intention);
  Condition upre = Condition::True();
  for (size_t k = n; k-- > 0;) {
    const Conjunction post = effects[k].Post();
    const Condition pre = Condition::FromConjunction(effects[k].pre);
    if (!intention.empty() && language::Meets(post, ui, match)) {
      r.roles[k] = GroupRole::kIntended;
      ui = language::Subtract(ui, post, match);
      upre = language::Conjoin(pre, language::Subtract(upre, post, match));
    } else if (language::Meets(post, upre, match)) {
      r.roles[k] = GroupRole::kConditioned;
      const Conjunction met = language::MetLiterals(post, upre, match);
      r.conditions[k] = language::Negate(Condition::FromConjunction(met));
      upre = language::Disjoin(upre, language::Conjoin(language::Subtract(upre, post, match), pre));
    }
  }
  r.precondition = upre;
  r.unsatisfied_intention = ui;
  return r;
}

std::string Text(const BackwardResult& r) {
  std::string out;
  for (size_t k = 0; k < r.roles.size(); ++k) {
    out += fmt::format("{}: {} if {}\n", k, GroupRoleName(r.roles[k]),
                       language::FormatCondition(r.conditions[k]));
  }
  return out + "pre: " + language::FormatCondition(r.precondition) +
         "\nui: " + language::FormatCondition(r.unsatisfied_intention);
}

void ExpectSame(const std::vector<Effects>& effects, const Conjunction& intention,
                const language::MatchOptions& match, const std::string& label) {
  const BackwardResult got = BackwardTrace(effects, intention, match);
  const BackwardResult expected = ReferenceBackwardTrace(effects, intention, match);
  ASSERT_EQ(Text(got), Text(expected)) << label;
  // exactly: no difference below the printed precision either
  ASSERT_EQ(got.precondition.size(), expected.precondition.size()) << label;
  for (size_t i = 0; i < got.precondition.size(); ++i) {
    const auto& a = got.precondition.disjuncts()[i];
    const auto& b = expected.precondition.disjuncts()[i];
    ASSERT_EQ(a.size(), b.size()) << label;
    for (size_t j = 0; j < a.size(); ++j) ASSERT_EQ(CompareLiterals(a[j], b[j]), 0) << label;
  }
}

uint64_t Seed() {
  const char* env = std::getenv("RPD_TEST_SEED");
  const uint64_t seed = env ? std::strtoull(env, nullptr, 10) : 20261212ULL;
  std::printf("RPD_TEST_SEED=%llu\n", static_cast<unsigned long long>(seed));
  return seed;
}

TEST(BackwardTraceTest, MatchesTheConditionAlgebraOnEveryScenario) {
  const uint64_t seed = Seed();
  std::vector<std::string> files;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios")) {
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  }
  ASSERT_GE(files.size(), 4u);
  for (const auto& file : files) {
    const world::Scenario s = world::LoadScenario(file);
    const std::vector<trace::DemoBo> bos = GroundTruthFromScenario(s).bos;
    const GroupingResult grouping = FormObjectGroups(bos);
    ASSERT_TRUE(grouping.ok) << grouping.reason;
    const ForwardTrace ft = TraceForward(s.world, bos, grouping.groups);
    ASSERT_TRUE(ft.ok) << ft.reason;
    std::vector<Effects> effects;
    for (const auto& g : ft.groups) effects.push_back(g.effects);
    language::MatchOptions match;
    match.space_overlap = WorldSpaceOverlap(s.world);
    match.space_reach = WorldSpaceReach(s.world);
    // intentions: every lasting change, and random subsets of it (branches appear)
    auto rng = core::DeriveStream(seed, s.name(), "intention");
    for (int trial = 0; trial < 20; ++trial) {
      Conjunction intention;
      for (const auto& l : ft.demonstration.add) {
        if (trial == 0 || core::UniformInt(rng, 0, 2) == 0) intention.push_back(l);
      }
      ExpectSame(effects, intention, match, fmt::format("{} trial {}", s.name(), trial));
    }
  }
}

Literal RandomLiteral(core::RandomGenerator& rng) {
  using language::Term;
  const int64_t kind = core::UniformInt(rng, 0, 3);
  Literal l;
  if (kind == 0) {
    const Eigen::Vector3d p(0.01 * static_cast<double>(core::UniformInt(rng, 0, 6)),
                            0.01 * static_cast<double>(core::UniformInt(rng, 0, 2)), 0.0);
    l.atom = {"space",
              {Term::Symbol(core::UniformInt(rng, 0, 1) ? "cube" : "cyl"), Term::Position(p)}};
  } else {
    l.atom = {kind == 1 ? "on" : (kind == 2 ? "in" : "type"),
              {Term::Symbol(fmt::format("o{}", core::UniformInt(rng, 0, 5))),
               Term::Symbol(fmt::format("t{}", core::UniformInt(rng, 0, 2)))}};
  }
  l.negated = core::UniformInt(rng, 0, 4) == 0;
  return l;
}

TEST(BackwardTraceTest, MatchesTheConditionAlgebraOnRandomEffects) {
  auto rng = core::RandomGenerator(Seed());
  language::MatchOptions match;
  match.space_overlap = [](std::string_view ta, const Eigen::Vector3d& pa, std::string_view tb,
                           const Eigen::Vector3d& pb) {
    return ta == tb && ((pa - pb).cwiseAbs().array() < 0.015).all();
  };
  match.space_reach = 0.015;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Effects> effects(core::UniformInt(rng, 1, 12));
    Conjunction intention;
    for (auto& e : effects) {
      for (int64_t i = core::UniformInt(rng, 0, 4); i > 0; --i) e.pre.push_back(RandomLiteral(rng));
      for (int64_t i = core::UniformInt(rng, 0, 4); i > 0; --i) {
        Literal l = RandomLiteral(rng);
        l.negated = false;
        e.add.push_back(l);
        if (core::UniformInt(rng, 0, 3) == 0) intention.push_back(l);
      }
      for (int64_t i = core::UniformInt(rng, 0, 2); i > 0; --i) {
        Literal l = RandomLiteral(rng);
        l.negated = false;
        e.del.push_back(l);
      }
    }
    try {
      ExpectSame(effects, intention, match, fmt::format("trial {}", trial));
    } catch (const DataError&) {
      // a DNF over the limit: the reference must refuse too
      EXPECT_THROW(ReferenceBackwardTrace(effects, intention, match), DataError);
    }
  }
}

}  // namespace
}  // namespace rpd::induction
