// Condition algebra: normal form, conjoin/disjoin/negate against a brute-force truth table,
// subtraction, meets, substitution and generalization, and the seed's determine-branches on the
// Figure 6 example (cross-check against Figure 13).

#include "framework/language/condition.h"

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "framework/core/error.h"

#include "framework/core/random.h"
#include "framework/language/symbolic_state.h"
#include "framework/language/text_format.h"

namespace rpd::language {
namespace {

Condition C(std::string_view text) { return ParseCondition(text); }
std::string P(const Condition& c) { return FormatCondition(c); }

uint64_t TestSeed() {
  const char* env = std::getenv("RPD_TEST_SEED");
  const uint64_t seed = env ? std::strtoull(env, nullptr, 10) : 20260612ULL;
  std::printf("RPD_TEST_SEED=%llu\n", static_cast<unsigned long long>(seed));
  return seed;
}

TEST(ConditionTest, TrueAndFalse) {
  EXPECT_TRUE(Condition().is_true());
  EXPECT_TRUE(Condition::False().is_false());
  EXPECT_EQ(P(Condition::True()), "true");
  EXPECT_EQ(P(Condition::False()), "false");
  EXPECT_TRUE(Conjoin(C("p(a)"), Condition::False()).is_false());
  EXPECT_TRUE(Disjoin(C("p(a)"), Condition::True()).is_true());
}

TEST(ConditionTest, DuplicatesAreRemovedAndOrderKept) {
  EXPECT_EQ(P(C("in(b,c) ^ on(a,t) ^ in(b,c)")), "in(b,c) ^ on(a,t)");
  // positions within 1 mm are the same place: the first one is kept
  EXPECT_EQ(P(C("position(a,(1 2 3)) ^ position(a,(1.5 2 3))")), "position(a,(1 2 3))");
  EXPECT_EQ(P(C("position(a,(1 2 3)) ^ position(a,(2.5 2 3))")),
            "position(a,(1 2 3)) ^ position(a,(2.5 2 3))");
}

TEST(ConditionTest, ContradictoryDisjunctsAreDropped) {
  EXPECT_EQ(P(C("(p(a) ^ not p(a)) v q(b)")), "q(b)");
  EXPECT_TRUE(C("p(?x) ^ not p(?x)").is_false());
  EXPECT_EQ(P(C("p(?x) ^ not p(?y)")), "p(?x) ^ not p(?y)");
}

TEST(ConditionTest, AbsorbedDisjunctsAreRemoved) {
  EXPECT_EQ(P(C("(p(a) ^ q(b)) v p(a)")), "p(a)");
  EXPECT_EQ(P(C("(p(a) ^ q(b)) v (q(b) ^ p(a))")), "p(a) ^ q(b)");
  EXPECT_EQ(P(C("(p(a) ^ q(b) ^ r(c)) v (r(c) ^ s(d)) v (q(b) ^ p(a))")),
            "(r(c) ^ s(d)) v (q(b) ^ p(a))");
}

TEST(ConditionTest, CanonicalOrderMakesEqualConditionsPrintEqually) {
  const Condition a = C("(q(b) ^ p(a)) v r(c)");
  const Condition b = C("r(c) v (p(a) ^ q(b))");
  EXPECT_TRUE(a == b);
  EXPECT_NE(P(a), P(b));
  EXPECT_EQ(P(a.Canonical()), P(b.Canonical()));
  EXPECT_EQ(P(a.Canonical()), "(p(a) ^ q(b)) v r(c)");
  // kinds order: symbols, numbers, positions, frames, variables; positive before negative
  EXPECT_EQ(P(C("p(?x) ^ not p(a) ^ p((1 2 3)) ^ p(2) ^ p(b)").Canonical()),
            "not p(a) ^ p(b) ^ p(2) ^ p((1 2 3)) ^ p(?x)");
}

TEST(ConditionTest, NegateIsDeMorgan) {
  EXPECT_EQ(P(Negate(C("p(a) ^ q(b)"))), "not p(a) v not q(b)");
  EXPECT_EQ(P(Negate(C("p(a) v q(b)"))), "not p(a) ^ not q(b)");
  EXPECT_EQ(P(Negate(Negate(C("p(a) v (q(b) ^ r(c))")))), "p(a) v (q(b) ^ r(c))");
  EXPECT_TRUE(Negate(Condition::True()).is_false());
  EXPECT_TRUE(Negate(Condition::False()).is_true());
}

TEST(ConditionTest, ConjoinRefusesHugeProducts) {
  std::string text;
  for (int i = 0; i < 13; ++i) text += fmt::format("{}(p{}(a) v q{}(a))", i ? " ^ " : "", i, i);
  EXPECT_THROW(ParseCondition(text), rpd::ParseError);
  const Condition c = C("p0(a) v p1(a) v p2(a) v p3(a) v p4(a) v p5(a) v p6(a) v p7(a)");
  Condition acc = c;
  EXPECT_THROW(
      {
        for (int i = 0; i < 5; ++i)
          acc =
              Conjoin(acc, ReplaceTerm(c, Term::Symbol("a"), Term::Symbol(fmt::format("b{}", i))));
      },
      rpd::DataError);
}

TEST(ConditionTest, SubtractRemovesWhatThePostconditionMakesTrue) {
  const Condition upre = C("(on(a,t) ^ space(cube,(0 0 0))) v (in(b,s) ^ on(a,t))");
  const Conjunction post = C("on(a,t) ^ type(a,cube)").disjuncts()[0];
  EXPECT_EQ(P(Subtract(upre, post)), "space(cube,(0 0 0)) v in(b,s)");
  // a disjunct that loses all literals makes the result true
  EXPECT_TRUE(Subtract(C("on(a,t) v in(b,s)"), post).is_true());
  // negative literals are removed by negative effects only
  EXPECT_EQ(P(Subtract(C("not on(a,t) ^ p(x)"), post)), "not on(a,t) ^ p(x)");
  EXPECT_EQ(P(Subtract(C("not on(a,t) ^ p(x)"), C("not on(a,t)").disjuncts()[0])), "p(x)");
}

TEST(ConditionTest, MeetsWithSpaceOverlap) {
  const Condition upre = C("on(cyl2,tray) ^ space(cylinder,(-70 180 530))");
  const Conjunction freed = C("on(cub1,tray) ^ space(cube,(-72 170 530))").disjuncts()[0];
  // default: exact matching only
  EXPECT_FALSE(Meets(freed, upre));
  MatchOptions overlap;
  overlap.space_overlap = [](std::string_view, const Eigen::Vector3d& a, std::string_view,
                             const Eigen::Vector3d& b) { return (a - b).norm() < 0.015; };
  EXPECT_TRUE(Meets(freed, upre, overlap));
  EXPECT_EQ(FormatConjunction(MetLiterals(freed, upre, overlap)), "space(cylinder,(-70 180 530))");
  EXPECT_EQ(P(Subtract(upre, freed, overlap)), "on(cyl2,tray)");
  // exact space atoms meet without a callback
  EXPECT_TRUE(Meets(C("space(cylinder,(-70 180 530.4))").disjuncts()[0], upre));
}

TEST(ConditionTest, DropContradicted) {
  const Conjunction post = C("in(a,s) ^ not on(a,t)").disjuncts()[0];
  EXPECT_EQ(P(DropContradicted(C("(not in(a,s) ^ p(x)) v (on(a,t) ^ q(y)) v r(z)"), post)), "r(z)");
}

TEST(ConditionTest, SubstituteAndGeneralize) {
  const Condition c = C("on(cyl1,tray) ^ type(cyl1,cylinder) ^ position(cyl1,(220 225 460))");
  const Condition g = ReplaceTerm(c, Term::Symbol("cyl1"), Term::Variable("o"));
  EXPECT_EQ(P(g), "on(?o,tray) ^ type(?o,cylinder) ^ position(?o,(220 225 460))");
  EXPECT_EQ(Variables(g), std::set<std::string>{"o"});
  const Condition dropped =
      DropLiterals(g, [](const Literal& l) { return l.atom.predicate == "position"; });
  EXPECT_EQ(P(dropped), "on(?o,tray) ^ type(?o,cylinder)");
  EXPECT_EQ(P(RemoveLiteral(dropped, C("on(?o,tray)").disjuncts()[0][0])), "type(?o,cylinder)");
  EXPECT_EQ(P(Substitute(dropped, Binding{{"o", Term::Symbol("cyl2")}})),
            "on(cyl2,tray) ^ type(cyl2,cylinder)");
  // substitution can make disjuncts equal: they merge
  EXPECT_EQ(P(Substitute(C("p(?x) v p(?y)"),
                         Binding{{"x", Term::Symbol("a")}, {"y", Term::Symbol("a")}})),
            "p(a)");
}

// ----------------------------------------------------------------------------------------------
// randomized: DNF operations against a truth table over five ground atoms

constexpr int kAtoms = 5;

struct Expr {
  enum Kind { kAtom, kNot, kAnd, kOr } kind = kAtom;
  int atom = 0;
  std::unique_ptr<Expr> a, b;
};

std::unique_ptr<Expr> RandomExpr(core::RandomGenerator& rng, int depth) {
  auto e = std::make_unique<Expr>();
  const int64_t pick = depth == 0 ? 0 : core::UniformInt(rng, 0, 3);
  e->kind = static_cast<Expr::Kind>(pick);
  if (pick == 0) {
    e->atom = static_cast<int>(core::UniformInt(rng, 0, kAtoms - 1));
  } else {
    e->a = RandomExpr(rng, depth - 1);
    if (pick >= 2) e->b = RandomExpr(rng, depth - 1);
  }
  return e;
}

bool EvalExpr(const Expr& e, unsigned world) {
  switch (e.kind) {
    case Expr::kAtom:
      return (world >> e.atom) & 1u;
    case Expr::kNot:
      return !EvalExpr(*e.a, world);
    case Expr::kAnd:
      return EvalExpr(*e.a, world) && EvalExpr(*e.b, world);
    case Expr::kOr:
      return EvalExpr(*e.a, world) || EvalExpr(*e.b, world);
  }
  return false;
}

Atom AtomFor(int i) { return Atom{"p", {Term::Symbol(fmt::format("a{}", i))}}; }

Condition BuildByAlgebra(const Expr& e) {
  switch (e.kind) {
    case Expr::kAtom:
      return Condition::FromLiteral(Literal::Positive(AtomFor(e.atom)));
    case Expr::kNot:
      return Negate(BuildByAlgebra(*e.a));
    case Expr::kAnd:
      return Conjoin(BuildByAlgebra(*e.a), BuildByAlgebra(*e.b));
    case Expr::kOr:
      return Disjoin(BuildByAlgebra(*e.a), BuildByAlgebra(*e.b));
  }
  return {};
}

std::string ExprText(const Expr& e) {
  switch (e.kind) {
    case Expr::kAtom:
      return FormatAtom(AtomFor(e.atom));
    case Expr::kNot:
      return "not (" + ExprText(*e.a) + ")";
    case Expr::kAnd:
      return "(" + ExprText(*e.a) + " ^ " + ExprText(*e.b) + ")";
    case Expr::kOr:
      return "(" + ExprText(*e.a) + " v " + ExprText(*e.b) + ")";
  }
  return "";
}

int AtomIndex(const Atom& atom) { return atom.args[0].name()[1] - '0'; }

bool EvalDnf(const Condition& c, unsigned world) {
  for (const auto& d : c.disjuncts()) {
    bool all = true;
    for (const auto& lit : d)
      all = all && ((((world >> AtomIndex(lit.atom)) & 1u) != 0) != lit.negated);
    if (all) return true;
  }
  return false;
}

SymbolicState StateFor(unsigned world) {
  SymbolicState s;
  for (int i = 0; i < kAtoms; ++i) {
    if ((world >> i) & 1u) s.Add(AtomFor(i));
  }
  return s;
}

void ExpectNormalForm(const Condition& c) {
  for (size_t i = 0; i < c.size(); ++i) {
    const auto& d = c.disjuncts()[i];
    for (size_t x = 0; x < d.size(); ++x) {
      for (size_t y = x + 1; y < d.size(); ++y) ASSERT_FALSE(AtomsMatch(d[x].atom, d[y].atom));
    }
    for (size_t j = 0; j < c.size(); ++j) {
      if (i == j) continue;
      bool subset = true;
      for (const auto& l : c.disjuncts()[j]) {
        bool found = false;
        for (const auto& m : d) found = found || LiteralsMatch(l, m);
        subset = subset && found;
      }
      ASSERT_FALSE(subset) << "disjunct " << j << " absorbs " << i << " in " << P(c);
    }
  }
}

TEST(ConditionRandomTest, OperationsMatchTruthTable) {
  core::RandomGenerator rng(TestSeed());
  for (int trial = 0; trial < 400; ++trial) {
    const auto e = RandomExpr(rng, 4);
    const Condition by_algebra = BuildByAlgebra(*e);
    const Condition by_text = ParseCondition(ExprText(*e));
    ExpectNormalForm(by_algebra);
    ExpectNormalForm(by_text);
    EXPECT_TRUE(by_algebra == by_text) << ExprText(*e);
    // printing round trip
    EXPECT_EQ(P(ParseCondition(P(by_algebra))), P(by_algebra));
    EXPECT_TRUE(ParseCondition(P(by_algebra.Canonical())) == by_algebra);
    // a random postcondition for subtract / meets
    Conjunction post;
    for (int i = 0; i < kAtoms; ++i) {
      const int64_t r = core::UniformInt(rng, 0, 3);
      if (r == 1) post.push_back(Literal::Positive(AtomFor(i)));
      if (r == 2) post.push_back(Literal::Negative(AtomFor(i)));
    }
    const Condition sub = Subtract(by_algebra, post);
    const Condition regressed = DropContradicted(sub, post);
    bool meets_expected = false;
    for (const auto& d : by_algebra.disjuncts()) {
      for (const auto& l : d) {
        for (const auto& p : post) meets_expected = meets_expected || LiteralsMatch(l, p);
      }
    }
    EXPECT_EQ(Meets(post, by_algebra), meets_expected);
    for (unsigned world = 0; world < (1u << kAtoms); ++world) {
      const bool truth = EvalExpr(*e, world);
      ASSERT_EQ(EvalDnf(by_algebra, world), truth) << ExprText(*e) << " world " << world;
      ASSERT_EQ(Holds(by_algebra, StateFor(world)), truth) << ExprText(*e);
      ASSERT_EQ(EvalDnf(Negate(by_algebra), world), !truth) << ExprText(*e);
      // subtracting p (or not p) is substituting true for it (false for p): force the post's
      // atoms in the world and evaluate the original
      unsigned forced = world;
      for (const auto& l : post) {
        const unsigned bit = 1u << AtomIndex(l.atom);
        forced = l.negated ? (forced & ~bit) : (forced | bit);
      }
      // Subtract alone: cond at the forced world implies cond - post; with DropContradicted it
      // is exactly cond with the post's atoms substituted
      if (EvalDnf(by_algebra, forced)) {
        ASSERT_TRUE(EvalDnf(sub, world)) << ExprText(*e) << " minus " << FormatConjunction(post);
      }
      ASSERT_EQ(EvalDnf(regressed, world), EvalDnf(by_algebra, forced))
          << ExprText(*e) << " minus " << FormatConjunction(post);
    }
    // conjoin / disjoin of two random conditions
    const auto f = RandomExpr(rng, 3);
    const Condition other = BuildByAlgebra(*f);
    const Condition both = Conjoin(by_algebra, other);
    const Condition either = Disjoin(by_algebra, other);
    ExpectNormalForm(both);
    ExpectNormalForm(either);
    for (unsigned world = 0; world < (1u << kAtoms); ++world) {
      ASSERT_EQ(EvalDnf(both, world), EvalExpr(*e, world) && EvalExpr(*f, world));
      ASSERT_EQ(EvalDnf(either, world), EvalExpr(*e, world) || EvalExpr(*f, world));
    }
  }
}

// ----------------------------------------------------------------------------------------------
// the seed's determine-branches on the Figure 6 example, with this algebra

TEST(ConditionTest, DetermineBranchesOnSeedExampleGivesFigure13) {
  const Conjunction post1 =
      C("position(cyl1,(-68 240 530)) ^ in(cyl1,shelf9) ^ type(cyl1,cylinder) "
        "^ space(cylinder,(220 225 460))")
          .disjuncts()[0];
  const Condition pre1 =
      C("on(cyl1,tray) ^ type(cyl1,cylinder) ^ position(cyl1,(220 225 460)) ^ "
        "space(cylinder,(-68 240 530))");
  const Conjunction post2 = C("position(cub1,(225 205 460)) ^ on(cub1,tray) ^ type(cub1,cube) ^ "
                              "space(cube,(-72 170 530))")
                                .disjuncts()[0];
  const Condition pre2 =
      C("in(cub1,shelf10) ^ type(cub1,cube) ^ position(cub1,(-72 170 530)) ^ "
        "space(cube,(225 205 460))");
  const Conjunction post3 =
      C("position(cub2,(125 245 460)) ^ on(cub2,tray) ^ type(cub2,cube)").disjuncts()[0];
  const Condition pre3 = C("on(cub2,tray) ^ type(cub2,cube) ^ position(cub2,(260 140 460))");
  const Conjunction post4 = C("position(cyl2,(-70 180 530)) ^ in(cyl2,shelf10) ^ "
                              "type(cyl2,cylinder) ^ space(cylinder,(307 65 460))")
                                .disjuncts()[0];
  const Condition pre4 =
      C("on(cyl2,tray) ^ type(cyl2,cylinder) ^ position(cyl2,(307 65 460)) ^ "
        "space(cylinder,(-70 180 530))");
  MatchOptions overlap;  // regions of radius 7.5 mm: places closer than 15 mm overlap
  overlap.space_overlap = [](std::string_view, const Eigen::Vector3d& a, std::string_view,
                             const Eigen::Vector3d& b) { return (a - b).norm() < 0.015; };

  Condition ui =
      C("position(cyl1,(-68 240 530)) ^ in(cyl1,shelf9) ^ type(cyl1,cylinder) ^ "
        "position(cyl2,(-70 180 530)) ^ in(cyl2,shelf10) ^ type(cyl2,cylinder)");
  Condition upre = Condition::True();
  struct Group {
    const Conjunction* post;
    const Condition* pre;
  };
  const Group groups[] = {{&post1, &pre1}, {&post2, &pre2}, {&post3, &pre3}, {&post4, &pre4}};
  std::vector<std::string> roles(4);
  Condition branch;
  for (int g = 3; g >= 0; --g) {
    const auto& [post, pre] = groups[g];
    if (Meets(*post, ui, overlap)) {
      roles[g] = "intended";
      ui = Subtract(ui, *post, overlap);
      upre = Conjoin(Subtract(upre, *post, overlap), *pre);
    } else if (Meets(*post, upre, overlap)) {
      roles[g] = "branch";
      branch = Negate(Condition::FromConjunction(MetLiterals(*post, upre, overlap)));
      upre = Disjoin(upre, Conjoin(Subtract(upre, *post, overlap), *pre));
    } else {
      roles[g] = "dumped";
    }
  }
  EXPECT_EQ(roles, (std::vector<std::string>{"intended", "branch", "dumped", "intended"}));
  EXPECT_TRUE(ui.is_true());
  EXPECT_EQ(P(branch), "not space(cylinder,(-70 180 530))");
  EXPECT_EQ(upre.size(), 2u);  // the generalization factor
  // the object-selection dialog drops the cylinders' start positions
  const Condition generalized = DropLiterals(upre, [](const Literal& l) {
    return l.atom.predicate == "position" &&
           (l.atom.args[0].name() == "cyl1" || l.atom.args[0].name() == "cyl2");
  });
  const Condition figure13 = C(
      "(on(cyl1,tray) ^ type(cyl1,cylinder) ^ space(cylinder,(-68 240 530)) ^ on(cyl2,tray) ^ "
      "type(cyl2,cylinder) ^ space(cylinder,(-70 180 530))) v (on(cyl1,tray) ^ type(cyl1,cylinder) "
      "^ space(cylinder,(-68 240 530)) ^ on(cyl2,tray) ^ type(cyl2,cylinder) ^ in(cub1,shelf10) ^ "
      "type(cub1,cube) ^ position(cub1,(-72 170 530)) ^ space(cube,(225 205 460)))");
  EXPECT_TRUE(generalized == figure13) << P(generalized);
}

}  // namespace
}  // namespace rpd::language
