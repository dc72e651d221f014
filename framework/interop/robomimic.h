#pragma once

// Demonstrations in robomimic's HDF5 layout (robomimic.github.io, "Dataset Structure"), so that
// imitation-learning code (robomimic's SequenceDataset, LeRobot converters, plain h5py) can train
// on the same demonstrations rpd induces from. One file:
//
//   data                      attributes: total (samples in all demos), env_args (JSON string:
//                             env_name "rpd/SCENARIO", type 0 (no robomimic environment),
//                             env_kwargs {scenario, robot, rates, joints, objects, the action
//                             scaling, ...})
//   data/demo_N               one per trace, N = 0.. in the order of the trace files; attributes
//                             num_samples, rpd_source (the trace's file name), rpd_sidecar (the
//                             trace's JSON sidecar)
//     actions   (n, 7)        the teach-bowl command per sample: bowl_x .. bowl_rz divided by the
//                             device's full-scale count (so in [-1, 1]), then the grip button as
//                             -1 (open) / +1 (closed), robosuite's gripper convention
//     states    (n, J+1+7M)   the simulator state: J joint positions, the jaw width, then each
//                             movable object's pose (x, y, z, qw, qx, qy, qz)
//     rewards   (n,)          0, and 1 at the last sample (a written trace is a completed
//                             demonstration: the task is done when it ends)
//     dones     (n,)          0, and 1 at the last sample
//     obs/      robot0_eef_pos (n, 3) TCP position, m; robot0_eef_quat (n, 4) TCP orientation
//               (x, y, z, w, robosuite's order); robot0_gripper_qpos (n, 2) the two jaws'
//               positions (+width/2, -width/2), m; robot0_joint_pos (n, J), rad; object (n, 7M)
//               the movable objects' poses, per object (in env_kwargs.objects order) x, y, z,
//               qx, qy, qz, qw (robomimic's low-dimensional "object" key)
//     next_obs/ the same keys one sample later (the last sample repeated)
//     rpd/      t (n,) s; grip_counts (n,) encoder counts; bo_label (n,) int8, the ground-truth
//               BO index (trace::BoIndex: 0 transfer .. 4 ungrip), -1 none (attribute names);
//               group (n,) int32, the object-group index, -1 none
//   mask/train, mask/valid    filter keys: byte strings (numpy 'S') of demo names
//
// All numbers are float64 except dones (int64), bo_label (int8) and group (int32). The export
// needs full traces with state columns (`rpd generate` writes them, trace.h); `rpd import`
// (ReadRobomimic) reads such a file back to traces whose values equal the exported ones exactly.

#include <cstdint>
#include <string>
#include <vector>

#include "framework/trace/trace.h"

namespace rpd::interop {

struct RobomimicTrace {
  std::string name;  ///< the trace file's name (NAME.csv), or empty
  trace::Trace trace;
};

struct RobomimicExportOptions {
  /// Fraction of the demonstrations in mask/valid (robomimic's split_train_val.py default, 0.1;
  /// the count is rounded down as there).
  double valid_fraction = 0.1;
  /// Which demonstrations are in mask/valid: a shuffle drawn from DeriveStream(split_seed,
  /// "robomimic", "split").
  std::uint64_t split_seed = 0;
  /// The teach bowl's full-scale deflection, device counts (demo::TeachBowlConfig): actions are
  /// bowl counts divided by it.
  double bowl_full_scale_counts = 500.0;
};

/// Writes `traces` to `path` in robomimic's layout (atomically: a temporary file, then a rename).
/// Throws DataError naming the trace when one is not a full trace with state columns, has no
/// samples, or its joints and objects differ from the first trace's; ConfigError for options out
/// of range; IoError when the file cannot be written.
void WriteRobomimic(const std::vector<RobomimicTrace>& traces, const std::string& path,
                    const RobomimicExportOptions& options = {});

/// Reads a file written by WriteRobomimic back to traces (in demo order). Throws IoError when the
/// file cannot be opened, and DataError naming the file and the HDF5 path ("demos.hdf5:
/// /data/demo_0/actions: expected shape (120, 7); got (120, 6)") for a missing group, dataset or
/// attribute, a wrong shape or element type, or inconsistent counts.
std::vector<RobomimicTrace> ReadRobomimic(const std::string& path);

/// The observation keys of a demo (obs/ and next_obs/), in file order.
std::vector<std::string> RobomimicObservationKeys();

}  // namespace rpd::interop
