#include "framework/language/term.h"

#include <algorithm>
#include <cmath>

namespace rpd::language {

namespace {
int CompareDouble(double a, double b) { return a < b ? -1 : (b < a ? 1 : 0); }
}  // namespace

Term Term::Symbol(std::string name) {
  Term t;
  t.kind_ = Kind::kSymbol;
  t.name_ = std::move(name);
  return t;
}

Term Term::Number(double value) {
  Term t;
  t.kind_ = Kind::kNumber;
  t.number_ = value + 0.0;  // -0 becomes +0
  return t;
}

Term Term::Position(const Eigen::Vector3d& p_W) {
  Term t;
  t.kind_ = Kind::kPosition;
  t.frame_.p_WT = p_W.array() + 0.0;
  return t;
}

Term Term::FrameTerm(const Frame& frame) {
  Term t;
  t.kind_ = Kind::kFrame;
  t.frame_ = frame;
  t.frame_.p_WT = frame.p_WT.array() + 0.0;
  return t;
}

Term Term::Variable(std::string name) {
  Term t;
  t.kind_ = Kind::kVariable;
  t.name_ = std::move(name);
  return t;
}

Term Term::FromWorldValue(const rpd::world::Value& value) {
  switch (value.kind) {
    case rpd::world::Value::Kind::kSymbol:
      return Symbol(value.symbol);
    case rpd::world::Value::Kind::kNumber:
      return Number(value.number);
    case rpd::world::Value::Kind::kPosition:
      return Position(value.position);
  }
  return Symbol(value.symbol);
}

bool PositionsMatch(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a - b).norm() <= kPositionTolerance;
}

namespace {
bool OrientationsMatch(const std::optional<Eigen::Quaterniond>& a,
                       const std::optional<Eigen::Quaterniond>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  return a->angularDistance(*b) <= kOrientationTolerance;
}
}  // namespace

bool TermsMatch(const Term& a, const Term& b) {
  if (a.kind() != b.kind()) return false;
  switch (a.kind()) {
    case Term::Kind::kSymbol:
    case Term::Kind::kVariable:
      return a.name() == b.name();
    case Term::Kind::kNumber: {
      const double scale = std::max({1.0, std::abs(a.number()), std::abs(b.number())});
      return std::abs(a.number() - b.number()) <= kNumberTolerance * scale;
    }
    case Term::Kind::kPosition:
      return PositionsMatch(a.position(), b.position());
    case Term::Kind::kFrame:
      return PositionsMatch(a.position(), b.position()) &&
             OrientationsMatch(a.frame().q_WT, b.frame().q_WT);
  }
  return false;
}

int CompareTerms(const Term& a, const Term& b) {
  if (a.kind() != b.kind()) return static_cast<int>(a.kind()) < static_cast<int>(b.kind()) ? -1 : 1;
  switch (a.kind()) {
    case Term::Kind::kSymbol:
    case Term::Kind::kVariable: {
      const int c = a.name().compare(b.name());
      return c < 0 ? -1 : (c > 0 ? 1 : 0);
    }
    case Term::Kind::kNumber:
      return CompareDouble(a.number(), b.number());
    case Term::Kind::kPosition:
    case Term::Kind::kFrame: {
      for (int i = 0; i < 3; ++i) {
        const int c = CompareDouble(a.position()[i], b.position()[i]);
        if (c != 0) return c;
      }
      const auto& qa = a.frame().q_WT;
      const auto& qb = b.frame().q_WT;
      if (qa.has_value() != qb.has_value()) return qa.has_value() ? 1 : -1;
      if (qa) {
        const Eigen::Vector4d va(qa->w(), qa->x(), qa->y(), qa->z());
        const Eigen::Vector4d vb(qb->w(), qb->x(), qb->y(), qb->z());
        for (int i = 0; i < 4; ++i) {
          const int c = CompareDouble(va[i], vb[i]);
          if (c != 0) return c;
        }
      }
      return 0;
    }
  }
  return 0;
}

}  // namespace rpd::language
