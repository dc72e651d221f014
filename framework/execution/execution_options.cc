#include "framework/execution/execution_options.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "framework/core/error.h"

namespace rpd::execution {

const std::vector<std::string>& SelectionPolicyNames() {
  static const std::vector<std::string> names = {"greedy", "cost"};
  return names;
}

const std::vector<std::string>& InstantiationPolicyNames() {
  static const std::vector<std::string> names = {"first", "random", "cheapest"};
  return names;
}

SelectionPolicy ParseSelectionPolicy(std::string_view name) {
  const auto& names = SelectionPolicyNames();
  if (name == names[0]) return SelectionPolicy::kGreedy;
  if (name == names[1]) return SelectionPolicy::kCost;
  throw ConfigError(
      fmt::format("selection: expected one of [{}]; got '{}'", fmt::join(names, ", "), name));
}

InstantiationPolicy ParseInstantiationPolicy(std::string_view name) {
  const auto& names = InstantiationPolicyNames();
  if (name == names[0]) return InstantiationPolicy::kFirst;
  if (name == names[1]) return InstantiationPolicy::kRandom;
  if (name == names[2]) return InstantiationPolicy::kCheapest;
  throw ConfigError(
      fmt::format("instantiation: expected one of [{}]; got '{}'", fmt::join(names, ", "), name));
}

ExecutablePlan FromStored(const induction::StoredPlan& stored) {
  return ExecutablePlan{stored.file, stored.entry};
}

std::vector<ExecutablePlan> LoadPlans(const induction::KnowledgeBase& kb) {
  std::vector<ExecutablePlan> plans;
  for (const auto& e : kb.entries()) plans.push_back(ExecutablePlan{kb.Load(e.name), e});
  return plans;
}

}  // namespace rpd::execution
