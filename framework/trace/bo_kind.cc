#include "framework/trace/bo_kind.h"

#include <string>

#include "framework/core/error.h"

namespace rpd::trace {

std::string_view BoName(BoKind kind) {
  switch (kind) {
    case BoKind::kTransfer:
      return "transfer";
    case BoKind::kApproach:
      return "approach";
    case BoKind::kDepart:
      return "depart";
    case BoKind::kGrip:
      return "grip";
    case BoKind::kUngrip:
      return "ungrip";
  }
  RPD_DEMAND(false, "invalid BoKind " + std::to_string(static_cast<int>(kind)));
  return "";
}

std::vector<std::string> BoNames() {
  std::vector<std::string> names;
  for (BoKind kind : kAllBoKinds) names.emplace_back(BoName(kind));
  return names;
}

std::optional<BoKind> ParseBoKind(std::string_view name) {
  for (BoKind kind : kAllBoKinds) {
    if (BoName(kind) == name) return kind;
  }
  return std::nullopt;
}

BoKind BoFromIndex(int index) {
  RPD_DEMAND(index >= 0 && index < kNumBoKinds, "BO index out of range: " + std::to_string(index));
  return static_cast<BoKind>(index);
}

}  // namespace rpd::trace
