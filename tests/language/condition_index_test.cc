// The indexed normal form and matching operations (condition.cc, literal_index.h) against the
// pairwise reference (condition_reference.h) and brute force, on random literals built to hit the
// hard cases: positions and numbers within the tolerance of each other and of cell boundaries
// (matching is not transitive), frames with and without orientation, non-finite values, and many
// equal and absorbing disjuncts. Every result must be the same literal for literal.

#include "framework/language/literal_index.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "framework/core/random.h"
#include "framework/language/condition.h"
#include "framework/language/condition_reference.h"
#include "framework/language/text_format.h"

namespace rpd::language {
namespace {

uint64_t TestSeed() {
  const char* env = std::getenv("RPD_TEST_SEED");
  const uint64_t seed = env ? std::strtoull(env, nullptr, 10) : 20261212ULL;
  std::printf("RPD_TEST_SEED=%llu\n", static_cast<unsigned long long>(seed));
  return seed;
}

using core::RandomGenerator;
using core::Uniform;
using core::UniformInt;

// a coordinate near a few base values, often within the 1 mm tolerance of another and near the
// index's cell boundaries (multiples of AtomIndex::kCoordinateCell)
double Coordinate(RandomGenerator& rng) {
  const double base = static_cast<double>(UniformInt(rng, -2, 2)) * AtomIndex::kCoordinateCell;
  switch (UniformInt(rng, 0, 3)) {
    case 0:
      return base;
    case 1:
      return base + Uniform(rng, -1.2e-3, 1.2e-3);
    case 2:
      return base + static_cast<double>(UniformInt(rng, -2, 2)) * 0.7e-3;
    default:
      return base + Uniform(rng, -0.02, 0.02);
  }
}

double Number(RandomGenerator& rng) {
  static const double kValues[] = {0.0, 1.0, -1.0, 2692.0, 4939.0, 1e12, -3e-7, 0.5};
  const double v = kValues[UniformInt(rng, 0, 7)];
  switch (UniformInt(rng, 0, 5)) {
    case 0:
      return v;
    case 1:
      return v + std::max(1.0, std::abs(v)) * Uniform(rng, -1.5e-9, 1.5e-9);
    case 2:
      return v * (1 + static_cast<double>(UniformInt(rng, -2, 2)) * 0.7e-9);
    case 3:
      return v + Uniform(rng, -3.0, 3.0);
    case 4:
      return UniformInt(rng, 0, 40) == 0 ? std::numeric_limits<double>::infinity() : v;
    default:
      return UniformInt(rng, 0, 40) == 0 ? std::numeric_limits<double>::quiet_NaN() : v + 1e-10;
  }
}

Term RandomTerm(RandomGenerator& rng, bool continuous) {
  const int64_t kind = continuous ? UniformInt(rng, 0, 5) : UniformInt(rng, 0, 1);
  switch (kind) {
    case 0:
      return Term::Symbol(fmt::format("s{}", UniformInt(rng, 0, 3)));
    case 1:
      return Term::Variable(fmt::format("v{}", UniformInt(rng, 0, 2)));
    case 2:
      return Term::Number(Number(rng));
    case 3:
    case 4: {
      Eigen::Vector3d p(Coordinate(rng), Coordinate(rng), Coordinate(rng));
      if (UniformInt(rng, 0, 60) == 0) p.y() = std::numeric_limits<double>::quiet_NaN();
      return Term::Position(p);
    }
    default: {
      Frame f;
      f.p_WT = Eigen::Vector3d(Coordinate(rng), Coordinate(rng), Coordinate(rng));
      if (UniformInt(rng, 0, 1)) {
        const double a = static_cast<double>(UniformInt(rng, 0, 2)) * 0.6e-3;
        f.q_WT = Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()));
      }
      return Term::FrameTerm(f);
    }
  }
}

Literal RandomLiteral(RandomGenerator& rng, bool continuous = true) {
  static const char* kPredicates[] = {"p", "q", "on", "space", "position"};
  Atom a;
  a.predicate = kPredicates[UniformInt(rng, 0, 4)];
  const int64_t arity = UniformInt(rng, 0, 3);
  for (int64_t i = 0; i < arity; ++i) a.args.push_back(RandomTerm(rng, continuous));
  return Literal{std::move(a), UniformInt(rng, 0, 3) == 0};
}

// the same literal with its continuous values moved by about the tolerance (so it matches the
// original or just fails to), or flipped
Literal NearCopy(RandomGenerator& rng, Literal l) {
  for (Term& t : l.atom.args) {
    if (t.kind() == Term::Kind::kPosition || t.kind() == Term::Kind::kFrame) {
      const Eigen::Vector3d d =
          Eigen::Vector3d(Uniform(rng, -1, 1), Uniform(rng, -1, 1), Uniform(rng, -1, 1))
              .normalized() *
          Uniform(rng, 0.0, 1.2e-3);
      if (t.kind() == Term::Kind::kPosition) {
        t = Term::Position(t.position() + d);
      } else {
        Frame f = t.frame();
        f.p_WT += d;
        t = Term::FrameTerm(f);
      }
    } else if (t.kind() == Term::Kind::kNumber) {
      t = Term::Number(t.number() +
                       std::max(1.0, std::abs(t.number())) * Uniform(rng, -1.2e-9, 1.2e-9));
    }
  }
  if (UniformInt(rng, 0, 5) == 0) l.negated = !l.negated;
  return l;
}

Conjunction RandomConjunction(RandomGenerator& rng, int64_t max_size, bool continuous = true) {
  Conjunction c;
  const int64_t n = UniformInt(rng, 0, max_size);
  for (int64_t i = 0; i < n; ++i) {
    // repeats of earlier literals, often slightly moved, so that duplicates are common
    if (!c.empty() && UniformInt(rng, 0, 2) == 0) {
      const Literal& l = c[UniformInt(rng, 0, static_cast<int64_t>(c.size()) - 1)];
      c.push_back(UniformInt(rng, 0, 1) ? l : NearCopy(rng, l));
    } else {
      c.push_back(RandomLiteral(rng, continuous));
    }
  }
  return c;
}

// the same literals in the same order, compared exactly (no tolerance)
void ExpectSameLiterals(const Conjunction& a, const Conjunction& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i) {
    // CompareTerms orders NaN as equal to everything; printing tells NaN apart
    ASSERT_EQ(FormatLiteral(a[i]), FormatLiteral(b[i])) << what << " literal " << i;
    ASSERT_EQ(CompareLiterals(a[i], b[i]), 0) << what << " literal " << i;
  }
}

void ExpectSameDisjuncts(const std::vector<Conjunction>& a, const std::vector<Conjunction>& b,
                         const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i) ExpectSameLiterals(a[i], b[i], what);
}

std::string Text(const std::vector<Conjunction>& ds) {
  std::string out;
  for (const auto& d : ds) out += fmt::format("[{}] ", FormatConjunction(d));
  return out;
}

TEST(AtomIndexTest, FindsExactlyTheMatchesOfABruteForceScan) {
  RandomGenerator rng(TestSeed());
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<Literal> inserted;
    const int64_t n = UniformInt(rng, 1, 200);
    for (int64_t i = 0; i < n; ++i) {
      inserted.push_back(i > 0 && UniformInt(rng, 0, 1)
                             ? NearCopy(rng, inserted[UniformInt(rng, 0, i - 1)])
                             : RandomLiteral(rng));
    }
    AtomIndex index;
    for (size_t i = 0; i < inserted.size(); ++i) {
      index.Insert(&inserted[i].atom, static_cast<uint32_t>(i));
    }
    EXPECT_EQ(index.size(), inserted.size());
    for (int q = 0; q < 200; ++q) {
      const int64_t pick = UniformInt(rng, 0, 2);
      const Literal query = pick == 0   ? RandomLiteral(rng)
                            : pick == 1 ? inserted[UniformInt(rng, 0, n - 1)]
                                        : NearCopy(rng, inserted[UniformInt(rng, 0, n - 1)]);
      uint32_t expected = AtomIndex::kNone;
      size_t count = 0;
      for (size_t i = 0; i < inserted.size(); ++i) {
        if (AtomsMatch(inserted[i].atom, query.atom)) {
          expected = std::min(expected, static_cast<uint32_t>(i));
          ++count;
        }
      }
      size_t found = 0;
      index.ForEachMatch(query.atom, [&](uint32_t) { ++found; });
      ASSERT_EQ(index.FirstMatch(query.atom), expected) << FormatLiteral(query);
      ASSERT_EQ(found, count) << FormatLiteral(query);
    }
  }
}

TEST(SpaceGridTest, VisitsEveryPositionWithinTheReach) {
  RandomGenerator rng(TestSeed());
  for (const double cell : {0.04, 0.011, std::numeric_limits<double>::infinity()}) {
    SpaceGrid grid(cell);
    std::vector<Eigen::Vector3d> points;
    for (uint32_t i = 0; i < 300; ++i) {
      points.emplace_back(Uniform(rng, -0.2, 0.2), Uniform(rng, -0.2, 0.2), Uniform(rng, 0, 0.1));
      if (i % 97 == 5) points.back().x() = std::numeric_limits<double>::infinity();
      grid.Insert(points.back(), i);
    }
    for (int q = 0; q < 200; ++q) {
      const Eigen::Vector3d p(Uniform(rng, -0.2, 0.2), Uniform(rng, -0.2, 0.2),
                              Uniform(rng, 0, 0.1));
      const double reach = UniformInt(rng, 0, 4) == 0 ? 0.1 : 0.04;
      std::vector<char> seen(points.size(), 0);
      grid.ForEachNear(p, reach, [&](uint32_t id) { seen[id] = 1; });
      for (size_t i = 0; i < points.size(); ++i) {
        const bool within =
            !points[i].allFinite() || ((points[i] - p).cwiseAbs().array() <= reach).all();
        if (within) {
          ASSERT_TRUE(seen[i]) << "cell " << cell << " point " << i;
        }
      }
    }
  }
}

TEST(ConditionIndexTest, NormalizeConjunctionMatchesThePairwiseReference) {
  RandomGenerator rng(TestSeed());
  for (int trial = 0; trial < 400; ++trial) {
    // sizes on both sides of the pairwise/indexed threshold
    const Conjunction c = RandomConjunction(rng, trial % 4 == 0 ? 300 : 40);
    Conjunction indexed = c, pairwise = c;
    const bool ok = NormalizeConjunction(&indexed);
    ASSERT_EQ(ok, reference::NormalizeConjunction(&pairwise)) << FormatConjunction(c);
    if (ok) ExpectSameLiterals(indexed, pairwise, FormatConjunction(c));
  }
}

TEST(ConditionIndexTest, FromDisjunctsMatchesThePairwiseReference) {
  RandomGenerator rng(TestSeed());
  for (int trial = 0; trial < 300; ++trial) {
    // few symbols and short disjuncts: many equal and absorbing disjuncts
    std::vector<Conjunction> ds;
    const int64_t n = UniformInt(rng, 0, trial % 3 == 0 ? 120 : 12);
    for (int64_t i = 0; i < n; ++i) {
      const bool reuse = !ds.empty() && UniformInt(rng, 0, 2) == 0;
      Conjunction d = reuse ? ds[UniformInt(rng, 0, static_cast<int64_t>(ds.size()) - 1)]
                            : RandomConjunction(rng, 6, UniformInt(rng, 0, 1) == 0);
      if (reuse && UniformInt(rng, 0, 1)) d.push_back(RandomLiteral(rng, false));
      if (reuse && !d.empty() && UniformInt(rng, 0, 1)) d.erase(d.begin());
      ds.push_back(std::move(d));
    }
    const Condition c = Condition::FromDisjuncts(ds);
    ExpectSameDisjuncts(c.disjuncts(), reference::NormalizeDisjuncts(ds), Text(ds));
  }
}

// overlap of space atoms: same type symbol and positions within 30 mm along every axis (a promise
// of reach 30 mm)
MatchOptions BoxOverlap() {
  MatchOptions o;
  o.space_overlap = [](std::string_view ta, const Eigen::Vector3d& pa, std::string_view tb,
                       const Eigen::Vector3d& pb) {
    return ta == tb && ((pa - pb).cwiseAbs().array() < 0.03).all();
  };
  o.space_reach = 0.03;
  return o;
}

Condition RandomCondition(RandomGenerator& rng, int64_t disjuncts, int64_t literals) {
  std::vector<Conjunction> ds;
  const int64_t n = UniformInt(rng, 0, disjuncts);
  for (int64_t i = 0; i < n; ++i) ds.push_back(RandomConjunction(rng, literals));
  return Condition::FromDisjuncts(std::move(ds));
}

TEST(ConditionIndexTest, AlgebraMatchesThePairwiseReference) {
  RandomGenerator rng(TestSeed());
  const MatchOptions overlap = BoxOverlap();
  for (int trial = 0; trial < 300; ++trial) {
    const bool big = trial % 3 == 0;
    const Condition a = RandomCondition(rng, big ? 3 : 6, big ? 120 : 10);
    const Condition b = RandomCondition(rng, big ? 3 : 6, big ? 120 : 10);
    const Conjunction post = RandomConjunction(rng, big ? 60 : 8);
    const std::string what = FormatCondition(a) + " / " + FormatConjunction(post);
    for (const MatchOptions* options : {&overlap, static_cast<const MatchOptions*>(nullptr)}) {
      const MatchOptions o = options ? *options : MatchOptions{};
      const auto expected = reference::Subtract(a.disjuncts(), post, o);
      ExpectSameDisjuncts(Subtract(a, post, o).disjuncts(), expected, "subtract " + what);
      ExpectSameDisjuncts(Subtract(Condition(a), post, o).disjuncts(), expected,
                          "subtract&& " + what);
      ExpectSameLiterals(MetLiterals(post, a, o), reference::MetLiterals(post, a.disjuncts(), o),
                         "met " + what);
      ASSERT_EQ(Meets(post, a, o), reference::Meets(post, a.disjuncts(), o)) << what;
    }
    ExpectSameDisjuncts(DropContradicted(a, post).disjuncts(),
                        reference::DropContradicted(a.disjuncts(), post), "drop " + what);
    // conjoin and disjoin: the normal form of the products and of the union
    std::vector<Conjunction> products, both = a.disjuncts();
    for (const auto& da : a.disjuncts()) {
      for (const auto& db : b.disjuncts()) {
        Conjunction d = da;
        d.insert(d.end(), db.begin(), db.end());
        products.push_back(std::move(d));
      }
    }
    both.insert(both.end(), b.disjuncts().begin(), b.disjuncts().end());
    const auto conjoined = reference::NormalizeDisjuncts(products);
    const auto disjoined = reference::NormalizeDisjuncts(both);
    const std::string ab = FormatCondition(a) + " , " + FormatCondition(b);
    ExpectSameDisjuncts(Conjoin(a, b).disjuncts(), conjoined, "conjoin " + ab);
    ExpectSameDisjuncts(Conjoin(Condition(a), Condition(b)).disjuncts(), conjoined,
                        "conjoin&& " + ab);
    ExpectSameDisjuncts(Disjoin(a, b).disjuncts(), disjoined, "disjoin " + ab);
    ExpectSameDisjuncts(Disjoin(Condition(a), Condition(b)).disjuncts(), disjoined,
                        "disjoin&& " + ab);
  }
}

TEST(ConditionIndexTest, IndexedConjunctionMatchesTheConditionAlgebra) {
  RandomGenerator rng(TestSeed());
  const MatchOptions overlap = BoxOverlap();
  for (int trial = 0; trial < 60; ++trial) {
    Condition start = Condition::FromConjunction(RandomConjunction(rng, 30));
    IndexedConjunction indexed(start, overlap.space_reach);
    Condition algebra = start;
    for (int step = 0; step < 40; ++step) {
      const std::string before = FormatCondition(algebra);
      if (UniformInt(rng, 0, 1)) {
        const Conjunction post = RandomConjunction(rng, 10);
        const bool meets = Meets(post, algebra, overlap);
        ASSERT_EQ(indexed.Meets(post, overlap), meets) << before;
        const size_t removed = indexed.Subtract(post, overlap);
        algebra = Subtract(algebra, post, overlap);
        ASSERT_EQ(removed > 0, meets) << before;
      } else {
        // mostly consistent preconditions, so that the conjunction rarely becomes false
        Conjunction pre = RandomConjunction(rng, 6);
        for (auto& l : pre) l.negated = l.negated && UniformInt(rng, 0, 3) == 0;
        const Condition p = Condition::FromConjunction(pre);
        if (p.size() > 1) continue;
        indexed.ConjoinFront(p);
        algebra = Conjoin(p, algebra);
      }
      ASSERT_EQ(indexed.is_false(), algebra.is_false()) << before;
      ExpectSameDisjuncts(indexed.ToCondition().disjuncts(), algebra.disjuncts(), before);
      if (algebra.is_false()) break;
    }
  }
}

TEST(ConditionIndexTest, LongConjunctionsParseInTheirOrderWithoutDuplicates) {
  std::string text;
  for (int i = 0; i < 3000; ++i) {
    const int k = i % 1500;  // the second half repeats the first
    if (i) text += " ^ ";
    text += fmt::format("position(o{},({} 2 3))", k, k % 7);
  }
  const Condition c = ParseCondition(text);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c.disjuncts()[0].size(), 1500u);
  EXPECT_EQ(FormatLiteral(c.disjuncts()[0][1499]), "position(o1499,(1 2 3))");
  // the printed form parses back to itself
  EXPECT_EQ(FormatCondition(ParseCondition(FormatCondition(c))), FormatCondition(c));
}

}  // namespace
}  // namespace rpd::language
