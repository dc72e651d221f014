#include "framework/execution/outcome.h"

namespace rpd::execution {

std::string_view OutcomeClassName(OutcomeClass c) {
  switch (c) {
    case OutcomeClass::kSucceeded:
      return "succeeded";
    case OutcomeClass::kNotApplicable:
      return "not_applicable";
    case OutcomeClass::kIkUnreachable:
      return "ik_unreachable";
    case OutcomeClass::kCollision:
      return "collision";
    case OutcomeClass::kGripMissed:
      return "grip_missed";
    case OutcomeClass::kObjectDropped:
      return "object_dropped";
    case OutcomeClass::kGoalNotReached:
      return "goal_not_reached";
    case OutcomeClass::kSimulationFailed:
      return "simulation_failed";
  }
  return "?";
}

}  // namespace rpd::execution
