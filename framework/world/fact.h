#pragma once

// Ground facts: the symbolic state that relation extraction computes from a geometric world. This
// is the hand-over point between `world` (which decides relations from geometry) and `language`
// (which unifies conditions against the facts). `world` may not use `language` (DESIGN.md section
// 2), so facts are plain values here and language converts them to its atoms.

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace rpd::world {

/// A ground argument of a relation: a symbol (object, type, container or `manipulator` name), a
/// number, or a position in metres in the world frame.
struct Value {
  enum class Kind { kSymbol, kNumber, kPosition };
  Kind kind = Kind::kSymbol;
  std::string symbol;
  double number = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // metres

  static Value Symbol(std::string s) {
    Value v;
    v.kind = Kind::kSymbol;
    v.symbol = std::move(s);
    return v;
  }
  static Value Number(double x) {
    Value v;
    v.kind = Kind::kNumber;
    v.number = x;
    return v;
  }
  static Value Position(const Eigen::Vector3d& p_W) {
    Value v;
    v.kind = Kind::kPosition;
    v.position = p_W;
    return v;
  }

  /// Exact equality of kind and the member that kind uses.
  bool operator==(const Value& other) const;
};

/// One ground atom such as in(cyl1, shelf9) or position(cyl1, (-0.068, 0.240, 0.530)).
struct Fact {
  std::string predicate;
  std::vector<Value> args;

  /// Exact equality (positions compared exactly; see SameFact for a tolerance).
  bool operator==(const Fact& other) const = default;
};

/// Equal predicates and arguments, positions within `tolerance` metres (default 1 mm, the world's
/// kPositionTolerance).
bool SameFact(const Fact& a, const Fact& b, double tolerance = 0.001);

/// The seed's notation, for display, logs and tests: `in(cyl1,shelf9)`, `position(cyl1,(-68 240
/// 530))` (positions in whole millimetres, rounded), numbers in shortest form. The planning
/// language (framework/language) owns the exact, round-trip text format.
std::string FormatFact(const Fact& fact);
/// A position in the seed's notation: "(-68 240 530)" (whole millimetres).
std::string FormatPositionMm(const Eigen::Vector3d& p_W);

}  // namespace rpd::world
