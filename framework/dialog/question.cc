#include "framework/dialog/question.h"

namespace rpd::dialog {

std::string_view QuestionKindName(QuestionKind kind) {
  switch (kind) {
    case QuestionKind::kSegmentation:
      return "segmentation";
    case QuestionKind::kIntention:
      return "intention";
    case QuestionKind::kCriterion:
      return "criterion";
    case QuestionKind::kLoop:
      return "loop";
    case QuestionKind::kPlace:
      return "place";
  }
  return "?";
}

std::string FormatPlaceMeaning(const PlaceMeaning& m) {
  if (m.kind == "free") return "free on " + m.reference;
  if (m.kind == "on_top") return "on_top of " + m.reference;
  if (m.kind == "next_to") return "next_to " + m.reference;
  return m.kind;
}

std::vector<std::string> QuestionKindNames() {
  std::vector<std::string> out;
  for (QuestionKind k : {QuestionKind::kSegmentation, QuestionKind::kIntention,
                         QuestionKind::kCriterion, QuestionKind::kLoop, QuestionKind::kPlace}) {
    out.emplace_back(QuestionKindName(k));
  }
  return out;
}

}  // namespace rpd::dialog
