#pragma once

// Terms of the planning language: the arguments of atoms and basic operations.
//
// A term is a symbol (object constant, type name, container, `manipulator`), a number, a position
// (metres, world frame; printed in millimetres), a frame (a location of the tool centre point:
// position in metres plus an optional orientation) or a variable `?x`.
//
// Two comparisons exist and they are different on purpose:
//  - `TermsMatch` (and `operator==`) is the logical identity used by normalization, unification,
//    subtraction and "meets": positions and frame positions match when their Euclidean distance is
//    at most `kPositionTolerance` (1 mm), orientations when their angle is at most
//    `kOrientationTolerance`, numbers when they differ by at most `kNumberTolerance` relatively.
//  - `CompareTerms` is a strict total order on exact values, used only to sort (canonical order,
//    deterministic binding order). It never uses a tolerance.

#include <compare>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "framework/world/fact.h"

namespace rpd::language {

/// Two positions are the same place when they are at most this far apart (metres).
inline constexpr double kPositionTolerance = 1e-3;
/// Two frame orientations are the same when the rotation between them is at most this (radians).
inline constexpr double kOrientationTolerance = 1e-3;
/// Two numbers are equal when |a - b| <= kNumberTolerance * max(1, |a|, |b|).
inline constexpr double kNumberTolerance = 1e-9;

/// A location of the tool centre point: position in the world frame (metres) and, optionally, the
/// orientation of the tool in the world frame. No orientation means the translator's default tool
/// orientation (the seed's motions are translational with the tool pointing down).
struct Frame {
  Eigen::Vector3d p_WT = Eigen::Vector3d::Zero();
  std::optional<Eigen::Quaterniond> q_WT;
};

/// One argument of an atom or of a basic operation. Build it with the factories.
class Term {
 public:
  enum class Kind { kSymbol = 0, kNumber = 1, kPosition = 2, kFrame = 3, kVariable = 4 };

  /// The default term is the symbol "" (only useful as a placeholder before assignment).
  Term() = default;

  static Term Symbol(std::string name);
  static Term Number(double value);
  /// `p_W` in metres (world frame).
  static Term Position(const Eigen::Vector3d& p_W);
  static Term FrameTerm(const Frame& frame);
  /// `name` without the leading '?'.
  static Term Variable(std::string name);
  /// Converts a ground world value (symbol, number or position in metres).
  static Term FromWorldValue(const rpd::world::Value& value);

  Kind kind() const { return kind_; }
  bool is_variable() const { return kind_ == Kind::kVariable; }
  bool is_symbol() const { return kind_ == Kind::kSymbol; }
  /// Symbol or variable name (empty for other kinds).
  const std::string& name() const { return name_; }
  double number() const { return number_; }
  /// Position of a kPosition term, or the frame's position of a kFrame term (metres).
  const Eigen::Vector3d& position() const { return frame_.p_WT; }
  const Frame& frame() const { return frame_; }

 private:
  Kind kind_ = Kind::kSymbol;
  std::string name_;
  double number_ = 0.0;
  Frame frame_;
};

/// Logical identity with tolerances (see the file comment). Variables match only the same
/// variable (this is not unification).
bool TermsMatch(const Term& a, const Term& b);
inline bool operator==(const Term& a, const Term& b) { return TermsMatch(a, b); }

/// Strict total order on exact values: kind first, then name / number / coordinates (x, y, z,
/// then orientation presence and w, x, y, z). Returns <0, 0 or >0.
int CompareTerms(const Term& a, const Term& b);

/// True when two positions (metres) are within kPositionTolerance.
bool PositionsMatch(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace rpd::language
