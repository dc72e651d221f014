#include "framework/analysis/features.h"

namespace rpd::analysis {

FeatureMatrix ComputeFeatures(const FilteredTrace& filtered) {
  const int n = static_cast<int>(filtered.vectors.size());
  FeatureMatrix f = FeatureMatrix::Zero(n, kNumFeatures);
  for (int j = 0; j < n; ++j) {
    const FilteredVector& v = filtered.vectors[j];
    // the first vector moves away from the trace's first sample
    const Eigen::Vector3d d = v.p_WT - (j > 0 ? filtered.vectors[j - 1].p_WT : filtered.p_origin_W);
    f(j, 0) = d.x();
    f(j, 1) = d.y();
    f(j, 2) = d.z();
    f(j, 4) = d.norm();
    f(j, 3) = v.grip_event;
  }
  return f;
}

}  // namespace rpd::analysis
