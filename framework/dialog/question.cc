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
  }
  return "?";
}

}  // namespace rpd::dialog
