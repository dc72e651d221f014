#include "framework/demo/operator_profile.h"

#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "framework/core/error.h"

namespace rpd::demo {
namespace {

using core::Distribution;

Distribution Tg(double mean, double stddev, double lo, double hi) {
  return Distribution::TruncatedGaussian(mean, stddev, lo, hi);
}

// Values: delays and reaction times after the human-operator literature (visual reaction ~0.2-0.5
// s, McRuer's crossover model with effective delays of 0.1-0.4 s), physiological tremor at 8-12
// Hz, neuromuscular bandwidths of 1.5-4 Hz; speeds and heights chosen so that the seed's
// workspace (parts 20-40 mm, moves of 5-35 cm) takes tens of seconds, as in its Figure 9.
OperatorProfile MakeExpert() {
  OperatorProfile p;
  p.name = "expert";
  p.reaction_time = Tg(0.25, 0.05, 0.12, 0.5);
  p.perception_delay = Tg(0.15, 0.03, 0.08, 0.25);
  p.prediction = Tg(0.85, 0.08, 0.5, 1.0);
  p.position_gain = Tg(3.0, 0.4, 2.0, 4.0);
  p.preferred_speed = Tg(0.10, 0.015, 0.06, 0.14);
  p.vertical_speed_factor = Tg(0.5, 0.08, 0.3, 0.8);
  p.neuromuscular_frequency = Tg(3.0, 0.4, 2.0, 4.5);
  p.neuromuscular_damping = Tg(0.75, 0.08, 0.5, 1.0);
  p.tremor_amplitude = Tg(0.006, 0.002, 0.002, 0.012);
  p.tremor_frequency = Tg(9.5, 1.0, 7.0, 12.0);
  p.arrival_tolerance = Tg(0.0015, 0.0003, 0.0008, 0.0025);
  p.aim_error = Tg(0.0008, 0.0002, 0.0003, 0.0015);
  p.gain_mismatch = Tg(1.0, 0.05, 0.85, 1.15);
  p.pause_probability = Distribution::Uniform(0.1, 0.3);
  p.pause_duration = Tg(0.5, 0.15, 0.2, 1.0);
  p.hesitation_rate = Distribution::Uniform(0.0, 0.03);
  p.hesitation_duration = Tg(0.3, 0.1, 0.1, 0.6);
  p.one_axis_probability = Distribution::Uniform(0.0, 0.15);
  p.approach_height = Tg(0.025, 0.005, 0.015, 0.04);
  p.crosstalk = Tg(0.04, 0.01, 0.0, 0.08);
  return p;
}

}  // namespace

OperatorProfile::OperatorProfile()
    : reaction_time(Tg(0.45, 0.1, 0.2, 0.9)),
      perception_delay(Tg(0.25, 0.05, 0.15, 0.4)),
      prediction(Tg(0.5, 0.15, 0.1, 0.85)),
      position_gain(Tg(2.2, 0.5, 1.2, 3.5)),
      preferred_speed(Tg(0.06, 0.012, 0.035, 0.09)),
      vertical_speed_factor(Tg(0.45, 0.1, 0.25, 0.7)),
      neuromuscular_frequency(Tg(2.0, 0.4, 1.2, 3.0)),
      neuromuscular_damping(Tg(0.55, 0.1, 0.3, 0.85)),
      tremor_amplitude(Tg(0.012, 0.004, 0.004, 0.025)),
      tremor_frequency(Tg(8.5, 1.0, 6.0, 11.0)),
      arrival_tolerance(Tg(0.003, 0.0007, 0.0015, 0.005)),
      aim_error(Tg(0.0015, 0.0004, 0.0006, 0.0025)),
      gain_mismatch(Tg(1.0, 0.12, 0.75, 1.3)),
      pause_probability(Distribution::Uniform(0.3, 0.6)),
      pause_duration(Tg(1.0, 0.3, 0.3, 2.0)),
      hesitation_rate(Distribution::Uniform(0.05, 0.2)),
      hesitation_duration(Tg(0.6, 0.2, 0.2, 1.5)),
      one_axis_probability(Distribution::Uniform(0.4, 0.8)),
      approach_height(Tg(0.04, 0.008, 0.025, 0.06)),
      crosstalk(Tg(0.08, 0.02, 0.02, 0.15)) {}

std::vector<std::pair<std::string, double>> OperatorParameters::Items() const {
  return {{"reaction_time", reaction_time},
          {"perception_delay", perception_delay},
          {"prediction", prediction},
          {"position_gain", position_gain},
          {"preferred_speed", preferred_speed},
          {"vertical_speed_factor", vertical_speed_factor},
          {"neuromuscular_frequency", neuromuscular_frequency},
          {"neuromuscular_damping", neuromuscular_damping},
          {"tremor_amplitude", tremor_amplitude},
          {"tremor_frequency", tremor_frequency},
          {"arrival_tolerance", arrival_tolerance},
          {"aim_error", aim_error},
          {"gain_mismatch", gain_mismatch},
          {"pause_probability", pause_probability},
          {"pause_duration", pause_duration},
          {"hesitation_rate", hesitation_rate},
          {"hesitation_duration", hesitation_duration},
          {"one_axis_probability", one_axis_probability},
          {"approach_height", approach_height},
          {"crosstalk", crosstalk}};
}

const std::vector<std::string>& BuiltinProfileNames() {
  static const std::vector<std::string> names = {"expert", "novice"};
  return names;
}

OperatorProfile BuiltinProfile(const std::string& name) {
  if (name == "expert") return MakeExpert();
  if (name == "novice") return OperatorProfile();
  throw ConfigError(
      fmt::format("profile: expected one of [expert, novice] or a YAML file; got '{}'", name));
}

OperatorProfile LoadOperatorProfile(const std::string& name_or_path) {
  for (const std::string& name : BuiltinProfileNames()) {
    if (name == name_or_path) return BuiltinProfile(name);
  }
  std::error_code ec;  // a name too long for the file system is "no such file" too
  if (!std::filesystem::exists(name_or_path, ec)) {
    throw ConfigError(
        fmt::format("profile: expected one of [expert, novice] or an existing YAML file; got '{}'",
                    name_or_path));
  }
  return core::LoadYamlFile<OperatorProfile>(name_or_path);
}

OperatorParameters SampleOperatorParameters(const OperatorProfile& p, core::RandomGenerator& rng) {
  OperatorParameters o;
  o.reaction_time = p.reaction_time.Sample(rng);
  o.perception_delay = p.perception_delay.Sample(rng);
  o.prediction = p.prediction.Sample(rng);
  o.position_gain = p.position_gain.Sample(rng);
  o.preferred_speed = p.preferred_speed.Sample(rng);
  o.vertical_speed_factor = p.vertical_speed_factor.Sample(rng);
  o.neuromuscular_frequency = p.neuromuscular_frequency.Sample(rng);
  o.neuromuscular_damping = p.neuromuscular_damping.Sample(rng);
  o.tremor_amplitude = p.tremor_amplitude.Sample(rng);
  o.tremor_frequency = p.tremor_frequency.Sample(rng);
  o.arrival_tolerance = p.arrival_tolerance.Sample(rng);
  o.aim_error = p.aim_error.Sample(rng);
  o.gain_mismatch = p.gain_mismatch.Sample(rng);
  o.pause_probability = p.pause_probability.Sample(rng);
  o.pause_duration = p.pause_duration.Sample(rng);
  o.hesitation_rate = p.hesitation_rate.Sample(rng);
  o.hesitation_duration = p.hesitation_duration.Sample(rng);
  o.one_axis_probability = p.one_axis_probability.Sample(rng);
  o.approach_height = p.approach_height.Sample(rng);
  o.crosstalk = p.crosstalk.Sample(rng);
  return o;
}

namespace internal {

std::string CheckDistributionRange(const core::Distribution& d, double lo, double hi) {
  if (d.Min() >= lo && d.Max() <= hi) return "";
  return fmt::format("expected a distribution within [{}, {}]; got {}", lo, hi, d.ToString());
}

}  // namespace internal
}  // namespace rpd::demo
