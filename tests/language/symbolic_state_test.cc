// Unification of conditions with hand-made symbolic states: exact binding sets for one and two
// variables, negation as failure, disjunction, tolerances, evaluators and the index.

#include "framework/language/symbolic_state.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "framework/core/error.h"
#include "framework/language/text_format.h"

namespace rpd::language {
namespace {

using rpd::world::Fact;
using rpd::world::Value;

Fact F(std::string predicate, std::vector<Value> args) {
  return Fact{std::move(predicate), std::move(args)};
}
Value S(const char* s) { return Value::Symbol(s); }
Value Pmm(double x, double y, double z) {
  return Value::Position(Eigen::Vector3d(x, y, z) / 1000.0);
}

// the seed's Figure 6 start, by hand
SymbolicState SeedWorld() {
  return SymbolicState(std::vector<Fact>{
      F("type", {S("cyl1"), S("cylinder")}),
      F("position", {S("cyl1"), Pmm(220, 225, 460)}),
      F("on", {S("cyl1"), S("tray")}),
      F("type", {S("cyl2"), S("cylinder")}),
      F("position", {S("cyl2"), Pmm(307, 65, 460)}),
      F("on", {S("cyl2"), S("tray")}),
      F("type", {S("cub1"), S("cube")}),
      F("position", {S("cub1"), Pmm(-72, 170, 530)}),
      F("in", {S("cub1"), S("shelf10")}),
      F("type", {S("cub2"), S("cube")}),
      F("position", {S("cub2"), Pmm(260, 140, 460)}),
      F("on", {S("cub2"), S("tray")}),
      F("space", {S("cylinder"), Pmm(-68, 240, 530)}),
      F("space", {S("cube"), Pmm(-68, 240, 530)}),
  });
}

// bindings printed as "x=cyl1 y=tray" one per entry, in Unify's order
std::vector<std::string> Show(const std::vector<Binding>& bindings) {
  std::vector<std::string> out;
  for (const auto& b : bindings) {
    std::string s;
    for (const auto& [name, term] : b) s += (s.empty() ? "" : " ") + name + "=" + FormatTerm(term);
    out.push_back(s);
  }
  return out;
}

std::vector<std::string> U(std::string_view condition, const SymbolicState& state) {
  return Show(Unify(ParseCondition(condition), state));
}

using V = std::vector<std::string>;

TEST(UnifyTest, OneVariable) {
  const auto s = SeedWorld();
  EXPECT_EQ(U("type(?x,cylinder)", s), (V{"x=cyl1", "x=cyl2"}));
  EXPECT_EQ(U("on(?x,tray)", s), (V{"x=cub2", "x=cyl1", "x=cyl2"}));
  EXPECT_EQ(U("on(?x,tray) ^ type(?x,cube)", s), (V{"x=cub2"}));
  EXPECT_EQ(U("in(?x,shelf9)", s), V{});
}

TEST(UnifyTest, TwoVariables) {
  const auto s = SeedWorld();
  EXPECT_EQ(U("type(?o,?t) ^ on(?o,tray)", s),
            (V{"o=cub2 t=cube", "o=cyl1 t=cylinder", "o=cyl2 t=cylinder"}));
  EXPECT_EQ(U("type(?a,cylinder) ^ type(?b,cylinder)", s),
            (V{"a=cyl1 b=cyl1", "a=cyl1 b=cyl2", "a=cyl2 b=cyl1", "a=cyl2 b=cyl2"}));
  EXPECT_EQ(U("type(?o,cube) ^ in(?o,?c)", s), (V{"c=shelf10 o=cub1"}));
  // a position variable binds the stored position
  EXPECT_EQ(U("in(?o,shelf10) ^ position(?o,?p)", s), (V{"o=cub1 p=(-72 170 530)"}));
  // repeated variable within one atom
  EXPECT_EQ(U("on(?x,?x)", s), V{});
}

TEST(UnifyTest, NegationAsFailure) {
  const auto s = SeedWorld();
  EXPECT_EQ(U("type(?x,cube) ^ not on(?x,tray)", s), (V{"x=cub1"}));
  EXPECT_EQ(U("type(?x,cylinder) ^ not in(?x,shelf10)", s), (V{"x=cyl1", "x=cyl2"}));
  // a variable only in a negative literal is existential inside the negation
  EXPECT_EQ(U("type(?x,cylinder) ^ not in(?y,shelf9)", s), (V{"x=cyl1", "x=cyl2"}));
  EXPECT_EQ(U("type(?x,cylinder) ^ not in(?y,shelf10)", s), V{});
  // ground negations
  EXPECT_EQ(U("not space(cylinder,(-70 180 530))", s), (V{""}));
  EXPECT_EQ(U("not space(cylinder,(-68 240 530))", s), V{});
  EXPECT_EQ(U("type(?a,cylinder) ^ type(?b,cylinder) ^ not type(?a,cube) ^ not on(?b,shelf9)", s),
            (V{"a=cyl1 b=cyl1", "a=cyl1 b=cyl2", "a=cyl2 b=cyl1", "a=cyl2 b=cyl2"}));
}

TEST(UnifyTest, DisjunctionIsTheUnionOfBindings) {
  const auto s = SeedWorld();
  EXPECT_EQ(U("on(?x,tray) v in(?x,shelf10)", s), (V{"x=cub1", "x=cub2", "x=cyl1", "x=cyl2"}));
  // duplicates across disjuncts appear once
  EXPECT_EQ(U("type(?x,cylinder) v on(?x,tray)", s), (V{"x=cub2", "x=cyl1", "x=cyl2"}));
  // disjuncts with different variables: each binding binds its disjunct's variables
  EXPECT_EQ(U("in(?x,shelf10) v (type(?y,cylinder) ^ on(?y,?z))", s),
            (V{"x=cub1", "y=cyl1 z=tray", "y=cyl2 z=tray"}));
}

TEST(UnifyTest, GroundConditions) {
  const auto s = SeedWorld();
  EXPECT_EQ(U("on(cyl1,tray) ^ in(cub1,shelf10)", s), (V{""}));
  EXPECT_EQ(U("on(cyl1,tray) ^ in(cub1,shelf9)", s), V{});
  EXPECT_EQ(U("true", s), (V{""}));
  EXPECT_EQ(U("false", s), V{});
  EXPECT_TRUE(Holds(ParseCondition("space(cylinder,(-68 240 530))"), s));
}

TEST(UnifyTest, PositionsMatchWithinOneMillimetre) {
  const auto s = SeedWorld();
  EXPECT_EQ(U("position(?x,(220.9 225 460))", s), (V{"x=cyl1"}));
  EXPECT_EQ(U("position(?x,(220 225.6 460.6))", s), (V{"x=cyl1"}));  // 0.85 mm
  EXPECT_EQ(U("position(?x,(221.2 225 460))", s), V{});
  // across a grid cell boundary (cells are 2 mm)
  SymbolicState t;
  t.Add(Atom{"at", {Term::Symbol("a"), Term::Position(Eigen::Vector3d(0.0019995, 0, 0))}});
  EXPECT_EQ(U("at(?x,(2.8 0 0))", t), (V{"x=a"}));
  EXPECT_EQ(U("at(?x,(1.2 0 0))", t), (V{"x=a"}));
}

TEST(UnifyTest, PlanPreconditionOfFigure13SelectsTheSeedWorld) {
  // Figure 13 with the objects generalized to variables: the seed world satisfies the second
  // disjunct (shelf10 holds a cube); every binding names two distinct cylinders
  const Condition pre = ParseCondition(
      "(on(?c1,tray) ^ type(?c1,cylinder) ^ space(cylinder,(-68 240 530)) ^ on(?c2,tray) ^ "
      "type(?c2,cylinder) ^ space(cylinder,(-70 180 530))) v (on(?c1,tray) ^ type(?c1,cylinder) ^ "
      "space(cylinder,(-68 240 530)) ^ on(?c2,tray) ^ type(?c2,cylinder) ^ in(?b,shelf10) ^ "
      "type(?b,cube) ^ position(?b,(-72 170 530)) ^ space(cube,(225 205 460)))");
  SymbolicState s = SeedWorld();
  EXPECT_EQ(Show(Unify(pre, s)), V{});  // no space for a cube on the tray yet
  s.Add(Atom{"space", {Term::Symbol("cube"), Term::Position(Eigen::Vector3d(0.225, 0.205, 0.46))}});
  EXPECT_EQ(Show(Unify(pre, s)), (V{"b=cub1 c1=cyl1 c2=cyl1", "b=cub1 c1=cyl1 c2=cyl2",
                                    "b=cub1 c1=cyl2 c2=cyl1", "b=cub1 c1=cyl2 c2=cyl2"}));
}

TEST(UnifyTest, EvaluatorDecidesGroundAtomsOnDemand) {
  SymbolicState s = SeedWorld();
  s.SetEvaluator("space", [](const Atom& a) {
    return a.args[0].name() == "cylinder" && a.args[1].position().z() > 0.5;
  });
  EXPECT_EQ(U("space(cylinder,(-70 180 530))", s), (V{""}));
  EXPECT_EQ(U("space(cylinder,(-70 180 430))", s), V{});
  EXPECT_EQ(U("type(?x,cylinder) ^ not space(cylinder,(0 0 600))", s), V{});
  // unbound variables enumerate only stored atoms
  EXPECT_EQ(U("space(?t,(-68 240 530))", s), (V{"t=cube", "t=cylinder"}));
}

TEST(UnifyTest, MaxBindingsStopsEarly) {
  const auto s = SeedWorld();
  UnifyOptions one;
  one.max_bindings = 1;
  EXPECT_EQ(Unify(ParseCondition("type(?a,?t) ^ type(?b,?u)"), s, one).size(), 1u);
}

TEST(SymbolicStateTest, IndexNarrowsCandidates) {
  const auto s = SeedWorld();
  EXPECT_EQ(s.size(), 14u);
  const Atom on_tray{"on", {Term::Variable("x"), Term::Symbol("tray")}};
  EXPECT_EQ(s.CountCandidates(on_tray), 3u);
  const Atom cyl1_pos{"position", {Term::Symbol("cyl1"), Term::Variable("p")}};
  EXPECT_EQ(s.CountCandidates(cyl1_pos), 1u);
  const Atom at{"position",
                {Term::Variable("x"), Term::Position(Eigen::Vector3d(0.22, 0.225, 0.46))}};
  EXPECT_EQ(s.CountCandidates(at), 1u);
  EXPECT_EQ(s.CountCandidates(Atom{"holds", {Term::Variable("x")}}), 0u);
  EXPECT_EQ(s.CountCandidates(Atom{"type", {Term::Variable("x"), Term::Variable("t")}}), 4u);
}

TEST(SymbolicStateTest, AddDeduplicatesAndRemoveDeletes) {
  SymbolicState s = SeedWorld();
  s.Add(Atom{"on", {Term::Symbol("cyl1"), Term::Symbol("tray")}});
  s.Add(Atom{"position",
             {Term::Symbol("cyl1"), Term::Position(Eigen::Vector3d(0.2204, 0.225, 0.46))}});
  EXPECT_EQ(s.size(), 14u);
  s.Remove(Atom{"on", {Term::Symbol("cyl1"), Term::Symbol("tray")}});
  EXPECT_EQ(s.size(), 13u);
  EXPECT_EQ(U("on(?x,tray)", s), (V{"x=cub2", "x=cyl2"}));
  try {
    s.Add(Atom{"on", {Term::Variable("x"), Term::Symbol("tray")}});
    FAIL();
  } catch (const rpd::DataError& e) {
    EXPECT_STREQ(
        e.what(),
        "symbolic state: expected a ground atom; got one with a variable (predicate 'on')");
  }
}

}  // namespace
}  // namespace rpd::language
