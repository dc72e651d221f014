#pragma once

// Who demonstrates: an operator profile gives the distributions of the demonstrator model's
// parameters (operator_model.h explains each one in the model's equations). Every demonstration
// draws its own OperatorParameters from the profile with its own random stream, so speed and style
// vary between demonstrations as they do between people.
//
// Built-in profiles: "expert" (short delays, anticipates well, fast, few pauses, moves all axes at
// once) and "novice" (longer delays, anticipates poorly, slower, more tremor, more pauses and
// hesitations, often one axis at a time). A profile can also be read from YAML:
//
//   name: my_operator
//   reaction_time: !TruncatedGaussian {mean: 0.35, stddev: 0.08, min: 0.15, max: 0.8}
//   perception_delay: !Uniform {min: 0.15, max: 0.25}
//   ...                                   (every field below; absent fields keep the novice values)

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "framework/core/distribution.h"
#include "framework/core/random.h"
#include "framework/core/yaml_archive.h"

namespace rpd::demo {

/// One operator's parameters, drawn from a profile (SI units; deflections are fractions of the
/// teach bowl's full travel).
struct OperatorParameters {
  double reaction_time = 0.3;          ///< s, mean delay before starting each phase
  double perception_delay = 0.2;       ///< s, visual feedback delay tau
  double prediction = 0.8;             ///< [0, 1], kappa: how much of tau * v the operator foresees
  double position_gain = 3.0;          ///< 1/s, K: desired speed per metre of remaining error
  double preferred_speed = 0.08;       ///< m/s, v_pref of transfers
  double vertical_speed_factor = 0.5;  ///< approaches and departs run at this fraction of v_pref
  double neuromuscular_frequency = 2.5;  ///< Hz, f_n of the hand-on-bowl second-order lag
  double neuromuscular_damping = 0.7;    ///< zeta_n (< 1: the deflection overshoots)
  double tremor_amplitude = 0.005;       ///< RMS deflection of the tremor (fraction of full travel)
  double tremor_frequency = 9.0;         ///< Hz, centre of the physiological tremor band
  double arrival_tolerance = 0.002;      ///< m: the operator deems a waypoint reached within this
  double aim_error = 0.001;              ///< m, stddev of the operator's estimate of a waypoint
  double gain_mismatch = 1.0;            ///< actual / believed device gain (internal model error)
  double pause_probability = 0.3;        ///< probability of an extra pause after a phase
  double pause_duration = 0.8;           ///< s, mean of that pause (exponential)
  double hesitation_rate = 0.02;         ///< 1/s, hesitations (stops) during a motion (Poisson)
  double hesitation_duration = 0.4;      ///< s, mean duration of a hesitation (exponential)
  double one_axis_probability = 0.1;     ///< probability that a transfer moves one axis at a time
  double approach_height = 0.03;         ///< m, height of the approach start above a grasp/place
  double crosstalk = 0.05;               ///< bowl tilt (fraction) per unit translational deflection

  /// (name, value) pairs in declaration order (for the trace sidecar).
  std::vector<std::pair<std::string, double>> Items() const;
};

/// The distributions an operator's parameters are drawn from. Each field's comment names the
/// parameter of OperatorParameters it gives; reading checks that every draw lies in the
/// parameter's valid range (e.g. probabilities in [0, 1]) and throws ConfigError otherwise.
struct OperatorProfile {
  std::string name = "novice";
  core::Distribution reaction_time;
  core::Distribution perception_delay;
  core::Distribution prediction;
  core::Distribution position_gain;
  core::Distribution preferred_speed;
  core::Distribution vertical_speed_factor;
  core::Distribution neuromuscular_frequency;
  core::Distribution neuromuscular_damping;
  core::Distribution tremor_amplitude;
  core::Distribution tremor_frequency;
  core::Distribution arrival_tolerance;
  core::Distribution aim_error;
  core::Distribution gain_mismatch;
  core::Distribution pause_probability;
  core::Distribution pause_duration;
  core::Distribution hesitation_rate;
  core::Distribution hesitation_duration;
  core::Distribution one_axis_probability;
  core::Distribution approach_height;
  core::Distribution crosstalk;

  /// The novice profile's distributions (the defaults of a profile read from YAML).
  OperatorProfile();

  template <class Archive>
  void Serialize(Archive* a);
};

/// The built-in profile names: {"expert", "novice"}.
const std::vector<std::string>& BuiltinProfileNames();

/// A built-in profile by name. Throws ConfigError naming the valid choices for any other name.
OperatorProfile BuiltinProfile(const std::string& name);

/// `name_or_path` is a built-in profile name or the path of a YAML profile file. Throws
/// ConfigError / ParseError / IoError.
OperatorProfile LoadOperatorProfile(const std::string& name_or_path);

/// Draws one operator's parameters (each field once, in declaration order).
OperatorParameters SampleOperatorParameters(const OperatorProfile& profile,
                                            core::RandomGenerator& rng);

namespace internal {
/// Range check used by OperatorProfile::Serialize: "" when every draw of `d` lies in [lo, hi],
/// else the message "expected a distribution within [lo, hi]; got ...".
std::string CheckDistributionRange(const core::Distribution& d, double lo, double hi);
}  // namespace internal

template <class Archive>
void OperatorProfile::Serialize(Archive* a) {
  using core::Doc;
  struct Field {
    const char* key;
    core::Distribution* value;
    double lo, hi;
    const char* doc;
  };
  const Field fields[] = {
      {"reaction_time", &reaction_time, 0.0, 10.0, "s, mean delay before each phase"},
      {"perception_delay", &perception_delay, 0.0, 2.0, "s, visual feedback delay"},
      {"prediction", &prediction, 0.0, 1.0, "fraction of the delay the operator anticipates"},
      {"position_gain", &position_gain, 0.05, 50.0, "1/s, desired speed per metre of error"},
      {"preferred_speed", &preferred_speed, 0.001, 1.0, "m/s, transfer speed"},
      {"vertical_speed_factor", &vertical_speed_factor, 0.05, 2.0,
       "approach/depart speed as a fraction of the transfer speed"},
      {"neuromuscular_frequency", &neuromuscular_frequency, 0.2, 20.0, "Hz"},
      {"neuromuscular_damping", &neuromuscular_damping, 0.05, 5.0, "damping ratio"},
      {"tremor_amplitude", &tremor_amplitude, 0.0, 0.2, "RMS deflection, fraction of full travel"},
      {"tremor_frequency", &tremor_frequency, 1.0, 20.0, "Hz"},
      {"arrival_tolerance", &arrival_tolerance, 0.0002, 0.02, "m"},
      {"aim_error", &aim_error, 0.0, 0.01, "m, stddev"},
      {"gain_mismatch", &gain_mismatch, 0.2, 5.0, "actual / believed device gain"},
      {"pause_probability", &pause_probability, 0.0, 1.0, "per phase"},
      {"pause_duration", &pause_duration, 0.0, 30.0, "s, mean"},
      {"hesitation_rate", &hesitation_rate, 0.0, 10.0, "1/s"},
      {"hesitation_duration", &hesitation_duration, 0.0, 30.0, "s, mean"},
      {"one_axis_probability", &one_axis_probability, 0.0, 1.0, "per transfer"},
      {"approach_height", &approach_height, 0.005, 0.2, "m"},
      {"crosstalk", &crosstalk, -1.0, 1.0, "tilt per unit translational deflection"},
  };
  a->Visit("name", &name, Doc{"profile name, recorded in the trace sidecar"});
  for (const Field& f : fields) a->Visit(f.key, f.value, Doc{f.doc});
  if (!a->reading()) return;
  for (const Field& f : fields) {
    const std::string problem = internal::CheckDistributionRange(*f.value, f.lo, f.hi);
    if (!problem.empty()) a->Fail(f.key, problem);
  }
}

}  // namespace rpd::demo
