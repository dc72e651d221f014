#include "framework/core/distribution.h"

#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "framework/core/error.h"

namespace rpd::core {

Distribution Distribution::Constant(double value) {
  Distribution d;
  d.kind_ = Kind::kConstant;
  d.a_ = value;
  return d;
}

Distribution Distribution::Uniform(double min, double max) {
  if (!(min <= max)) {
    throw ConfigError(
        fmt::format("!Uniform: expected min <= max; got min {} and max {}", min, max));
  }
  Distribution d;
  d.kind_ = Kind::kUniform;
  d.a_ = min;
  d.b_ = max;
  return d;
}

Distribution Distribution::Gaussian(double mean, double stddev) {
  if (!(stddev >= 0.0)) {
    throw ConfigError(fmt::format("!Gaussian: expected stddev >= 0; got {}", stddev));
  }
  Distribution d;
  d.kind_ = Kind::kGaussian;
  d.a_ = mean;
  d.b_ = stddev;
  return d;
}

Distribution Distribution::TruncatedGaussian(double mean, double stddev, double min, double max) {
  if (!(stddev >= 0.0)) {
    throw ConfigError(fmt::format("!TruncatedGaussian: expected stddev >= 0; got {}", stddev));
  }
  if (!(min <= max)) {
    throw ConfigError(
        fmt::format("!TruncatedGaussian: expected min <= max; got min {} and max {}", min, max));
  }
  Distribution d;
  d.kind_ = Kind::kTruncatedGaussian;
  d.a_ = mean;
  d.b_ = stddev;
  d.lo_ = min;
  d.hi_ = max;
  return d;
}

double Distribution::Sample(RandomGenerator& rng) const {
  switch (kind_) {
    case Kind::kConstant:
      return a_;
    case Kind::kUniform:
      return core::Uniform(rng, a_, b_);
    case Kind::kGaussian:
      return Normal(rng, a_, b_);
    case Kind::kTruncatedGaussian:
      return TruncatedNormal(rng, a_, b_, lo_, hi_);
  }
  RPD_DEMAND(false, "unknown distribution kind");
}

double Distribution::Mean() const {
  switch (kind_) {
    case Kind::kConstant:
    case Kind::kGaussian:
      return a_;
    case Kind::kUniform:
      return 0.5 * (a_ + b_);
    case Kind::kTruncatedGaussian: {
      if (b_ == 0.0) return std::min(std::max(a_, lo_), hi_);
      const double alpha = (lo_ - a_) / b_;
      const double beta = (hi_ - a_) / b_;
      const auto pdf = [](double z) {
        return std::isinf(z) ? 0.0 : std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
      };
      const auto cdf = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
      const double mass = cdf(beta) - cdf(alpha);
      if (mass <= 0.0) return alpha > 0 ? lo_ : hi_;
      return a_ + b_ * (pdf(alpha) - pdf(beta)) / mass;
    }
  }
  RPD_DEMAND(false, "unknown distribution kind");
}

double Distribution::Min() const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  switch (kind_) {
    case Kind::kConstant:
      return a_;
    case Kind::kUniform:
      return a_;
    case Kind::kGaussian:
      return b_ == 0.0 ? a_ : -kInf;
    case Kind::kTruncatedGaussian:
      return lo_;
  }
  RPD_DEMAND(false, "unknown distribution kind");
}

double Distribution::Max() const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  switch (kind_) {
    case Kind::kConstant:
      return a_;
    case Kind::kUniform:
      return b_;
    case Kind::kGaussian:
      return b_ == 0.0 ? a_ : kInf;
    case Kind::kTruncatedGaussian:
      return hi_;
  }
  RPD_DEMAND(false, "unknown distribution kind");
}

std::string Distribution::ToString() const {
  switch (kind_) {
    case Kind::kConstant:
      return fmt::format("{}", a_);
    case Kind::kUniform:
      return fmt::format("!Uniform {{min: {}, max: {}}}", a_, b_);
    case Kind::kGaussian:
      return fmt::format("!Gaussian {{mean: {}, stddev: {}}}", a_, b_);
    case Kind::kTruncatedGaussian:
      return fmt::format("!TruncatedGaussian {{mean: {}, stddev: {}, min: {}, max: {}}}", a_, b_,
                         lo_, hi_);
  }
  RPD_DEMAND(false, "unknown distribution kind");
}

}  // namespace rpd::core
