#include "oracles/accept_all_oracle.h"

namespace rpd::oracles {

dialog::SegmentationAnswer AcceptAllOracle::Answer(const dialog::SegmentationQuestion&) {
  return {};
}

dialog::IntentionAnswer AcceptAllOracle::Answer(const dialog::IntentionQuestion& q) {
  dialog::IntentionAnswer a;
  for (size_t i = 0; i < q.atoms.size(); ++i) a.selected.push_back(static_cast<int>(i));
  return a;
}

dialog::CriterionAnswer AcceptAllOracle::Answer(const dialog::CriterionQuestion& q) {
  dialog::CriterionAnswer a;
  for (size_t i = 0; i < q.literals.size(); ++i) a.keep.push_back(static_cast<int>(i));
  return a;
}

dialog::LoopAnswer AcceptAllOracle::Answer(const dialog::LoopQuestion& q) {
  dialog::LoopAnswer a;
  a.accept = !q.proposal.empty();
  a.kind = "while";
  a.condition = q.proposal;
  return a;
}

}  // namespace rpd::oracles
