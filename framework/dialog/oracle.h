#pragma once

// The Oracle interface: whoever answers the induction's questions (a simulated user from
// oracles/, or a person at the console). Implementations may throw rpd::Error subclasses for
// problems with their own input (a malformed answers file, end of console input); the Session
// checks every answer against its question.

#include <string>

#include "framework/dialog/question.h"

namespace rpd::dialog {

class Oracle {
 public:
  virtual ~Oracle() = default;
  /// The registry name ("perfect", "scripted", ...).
  virtual std::string name() const = 0;
  virtual SegmentationAnswer Answer(const SegmentationQuestion& question) = 0;
  virtual IntentionAnswer Answer(const IntentionQuestion& question) = 0;
  virtual CriterionAnswer Answer(const CriterionQuestion& question) = 0;
  virtual LoopAnswer Answer(const LoopQuestion& question) = 0;
  /// The meaning of a release place. The default keeps the proposal (options[0], the
  /// demonstrated point: the seed's constant place), for oracles that have no view on places.
  virtual PlaceAnswer Answer(const PlaceQuestion& question) {
    (void)question;
    return PlaceAnswer{};
  }
};

}  // namespace rpd::dialog
