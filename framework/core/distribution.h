#pragma once

// Random settings written as distributions in configs (after Drake's schema::Distribution):
//   rate: 0.5                                         a constant
//   rate: !Uniform {min: 0.2, max: 0.8}
//   rate: !Gaussian {mean: 0.5, stddev: 0.1}
//   rate: !TruncatedGaussian {mean: 0.5, stddev: 0.1, min: 0.2, max: 0.8}
// Drawn from a RandomGenerator that is always passed in.

#include <string>

#include "framework/core/random.h"

namespace rpd::core {

class Distribution {
 public:
  enum class Kind { kConstant, kUniform, kGaussian, kTruncatedGaussian };

  Distribution() = default;
  static Distribution Constant(double value);
  /// Uniform on [min, max); throws ConfigError unless min <= max.
  static Distribution Uniform(double min, double max);
  /// Throws ConfigError unless stddev >= 0.
  static Distribution Gaussian(double mean, double stddev);
  /// Throws ConfigError unless stddev >= 0 and min <= max.
  static Distribution TruncatedGaussian(double mean, double stddev, double min, double max);

  /// One draw (a constant draws nothing from `rng`).
  double Sample(RandomGenerator& rng) const;
  /// The distribution's mean (the truncated Gaussian's is computed exactly).
  double Mean() const;
  /// Smallest and largest value a draw can take (+-inf for a Gaussian).
  double Min() const;
  double Max() const;

  Kind kind() const { return kind_; }
  double value() const { return a_; }   // constant
  double mean() const { return a_; }    // gaussians
  double stddev() const { return b_; }  // gaussians
  double min() const { return kind_ == Kind::kUniform ? a_ : lo_; }
  double max() const { return kind_ == Kind::kUniform ? b_ : hi_; }

  /// "0.5", "!Uniform {min: 0.2, max: 0.8}", ... (the YAML notation).
  std::string ToString() const;

  bool operator==(const Distribution& o) const {
    return kind_ == o.kind_ && a_ == o.a_ && b_ == o.b_ && lo_ == o.lo_ && hi_ == o.hi_;
  }
  bool operator!=(const Distribution& o) const { return !(*this == o); }

 private:
  Kind kind_ = Kind::kConstant;
  double a_ = 0.0;  // value | min | mean
  double b_ = 0.0;  // max | stddev
  double lo_ = 0.0;
  double hi_ = 0.0;
};

}  // namespace rpd::core
