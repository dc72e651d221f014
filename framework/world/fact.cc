#include "framework/world/fact.h"

#include <cmath>

#include <fmt/format.h>

namespace rpd::world {

bool Value::operator==(const Value& other) const {
  if (kind != other.kind) return false;
  switch (kind) {
    case Kind::kSymbol:
      return symbol == other.symbol;
    case Kind::kNumber:
      return number == other.number;
    case Kind::kPosition:
      return position == other.position;
  }
  return false;
}

bool SameFact(const Fact& a, const Fact& b, double tolerance) {
  if (a.predicate != b.predicate || a.args.size() != b.args.size()) return false;
  for (size_t i = 0; i < a.args.size(); ++i) {
    const Value& x = a.args[i];
    const Value& y = b.args[i];
    if (x.kind != y.kind) return false;
    if (x.kind == Value::Kind::kPosition) {
      if ((x.position - y.position).norm() > tolerance) return false;
    } else if (!(x == y)) {
      return false;
    }
  }
  return true;
}

std::string FormatPositionMm(const Eigen::Vector3d& p_W) {
  const auto mm = [](double metres) {
    const long v = std::lround(metres * 1000.0);
    return v == 0 ? 0L : v;  // no "-0"
  };
  return fmt::format("({} {} {})", mm(p_W.x()), mm(p_W.y()), mm(p_W.z()));
}

std::string FormatFact(const Fact& fact) {
  std::string text = fact.predicate + "(";
  for (size_t i = 0; i < fact.args.size(); ++i) {
    if (i > 0) text += ",";
    const Value& v = fact.args[i];
    switch (v.kind) {
      case Value::Kind::kSymbol:
        text += v.symbol;
        break;
      case Value::Kind::kNumber:
        text += fmt::format("{}", v.number);
        break;
      case Value::Kind::kPosition:
        text += FormatPositionMm(v.position);
        break;
    }
  }
  return text + ")";
}

}  // namespace rpd::world
