#pragma once

// The 6D teach bowl (a "space mouse" on the robot's teach pendant, seed section 3.1): a knob with
// six deflection axes read as integer device counts, and a gripper button.
//
// Deflection delta (per axis, a fraction of full travel, in [-1, 1]) -> counts:
//   c = round(clamp(delta, -1, 1) * full_scale_counts)
// Counts -> commanded tool speed (translational axes; the device runs in translation-only mode, so
// the tilt axes are read and recorded but command no rotation: the tool keeps pointing down):
//   |c| <= deadband_counts:  v = 0
//   otherwise:               v = sign(c) * max_linear_speed * ((|c| - db) / (fs - db))^exponent
// An exponent above 1 gives fine control near the centre, as space-mouse drivers do.

#include <array>

#include <Eigen/Core>

#include "framework/core/yaml_archive.h"

namespace rpd::demo {

struct TeachBowlConfig {
  double full_scale_counts = 500.0;  ///< counts at full deflection
  double deadband_counts = 10.0;     ///< |counts| up to this command nothing
  double max_linear_speed = 0.15;    ///< m/s at full deflection
  double exponent = 1.5;             ///< response curve

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("full_scale_counts", &full_scale_counts, core::Range{10.0, 1e6},
             core::Doc{"device counts at full deflection"});
    a->Visit("deadband_counts", &deadband_counts, core::Range{0.0, 1e6},
             core::Doc{"counts that command nothing"});
    a->Visit("max_linear_speed", &max_linear_speed, core::Range{1e-4, 2.0},
             core::Doc{"m/s at full deflection"});
    a->Visit("exponent", &exponent, core::Range{0.5, 4.0}, core::Doc{"response curve"});
    if (a->reading() && deadband_counts >= full_scale_counts) {
      a->Fail("deadband_counts", fmt::format("expected less than full_scale_counts ({}); got {}",
                                             full_scale_counts, deadband_counts));
    }
  }
};

/// Quantizes a deflection (6 axes, fractions of full travel) to device counts (integer values).
std::array<double, 6> QuantizeDeflection(const TeachBowlConfig& bowl,
                                         const std::array<double, 6>& deflection);

/// The translational speed (m/s, world frame) the counts of axes 0..2 command.
Eigen::Vector3d CommandedVelocity(const TeachBowlConfig& bowl, const std::array<double, 6>& counts);

/// The operator's inverse of the response curve: the deflection (fraction of full travel) that
/// commands speed `v` (m/s) along one axis, in [-1, 1]; 0 for v == 0, just beyond the deadband
/// for tiny speeds.
double DeflectionForSpeed(const TeachBowlConfig& bowl, double v);

}  // namespace rpd::demo
