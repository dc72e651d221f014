#pragma once

// The five Basic Operations (BOs) of the seed's planning language, in the order of the seed's
// Table 1 (transfer, approach, depart, grip, ungrip). The numeric value is the "BO identifier" the
// seed prints in Figure 8 ("(0 2) transfer(...)", "(3 17) grip(...)").

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rpd::trace {

enum class BoKind : int { kTransfer = 0, kApproach = 1, kDepart = 2, kGrip = 3, kUngrip = 4 };

/// Number of BO kinds (5).
inline constexpr int kNumBoKinds = 5;

/// Every BO kind in identifier order.
inline constexpr std::array<BoKind, kNumBoKinds> kAllBoKinds = {
    BoKind::kTransfer, BoKind::kApproach, BoKind::kDepart, BoKind::kGrip, BoKind::kUngrip};

/// The lower-case name used in trace files and printed BO sequences: "transfer", "approach",
/// "depart", "grip", "ungrip".
std::string_view BoName(BoKind kind);

/// Every name, in identifier order (for choices in messages and strict readers).
std::vector<std::string> BoNames();

/// The kind named `name` (exact, lower case), or nullopt.
std::optional<BoKind> ParseBoKind(std::string_view name);

/// The identifier (0..4) of `kind`.
inline constexpr int BoIndex(BoKind kind) { return static_cast<int>(kind); }

/// The kind with identifier `index`; requires 0 <= index < kNumBoKinds (aborts otherwise).
BoKind BoFromIndex(int index);

}  // namespace rpd::trace
