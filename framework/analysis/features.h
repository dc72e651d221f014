#pragma once

// Per-vector features of a filtered trace, as in the seed's Figure 7 (right part):
// (dx, dy, dz, gripper event, distance). Row j describes the step from kept vector j-1 to kept
// vector j (row 0: from the trace's first sample, FilteredTrace::p_origin_W): dx, dy, dz = p[j] -
// p[j-1] in metres, gripper event in
// {-1 opening, 0, +1 closing}, distance = |p[j] - p[j-1]| in metres.

#include <Eigen/Core>

#include "framework/analysis/filter.h"

namespace rpd::analysis {

inline constexpr int kNumFeatures = 5;

/// N x 5 features, one row per kept vector.
using FeatureMatrix = Eigen::Matrix<double, Eigen::Dynamic, kNumFeatures, Eigen::RowMajor>;

/// The features of `filtered` (N = filtered.vectors.size(); N may be 0).
FeatureMatrix ComputeFeatures(const FilteredTrace& filtered);

}  // namespace rpd::analysis
