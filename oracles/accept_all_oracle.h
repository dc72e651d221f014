#pragma once

// The accept_all oracle: takes every proposal, which is induction without dialog. It intends
// every postcondition atom of every group (so every group is intended and none is dropped or
// branched), keeps every criterion whole (no literal dropped, no variable), accepts the
// segmentation and accepts every proposed loop as `while <proposal>` (rejects it when there is no
// proposed condition).

#include "framework/dialog/oracle.h"

namespace rpd::oracles {

class AcceptAllOracle : public dialog::Oracle {
 public:
  std::string name() const override { return "accept_all"; }
  dialog::SegmentationAnswer Answer(const dialog::SegmentationQuestion& q) override;
  dialog::IntentionAnswer Answer(const dialog::IntentionQuestion& q) override;
  dialog::CriterionAnswer Answer(const dialog::CriterionQuestion& q) override;
  dialog::LoopAnswer Answer(const dialog::LoopQuestion& q) override;
};

}  // namespace rpd::oracles
