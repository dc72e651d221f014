#pragma once

// Internal: the TDNN float kernels behind Tdnn::Train / Tdnn::Forward / TdnnBankForward, one
// implementation per instruction set, chosen at run time (tdnn.h's TdnnIsa).
//
// The kernels read the frames in place (TdnnFrames' column-major buffer, padding frames stored
// once between sequences), never a materialized window matrix. Rows are evaluated 16 at a time
// (one "tile": a 16-lane vector over consecutive positions); every path uses the same 16-lane
// partial sums and the same reduction tree, so paths differ only in how a*b+c is rounded (fused on
// AVX2/AVX-512, mul then add in the portable path). See framework/analysis/README.md.
//
// This header is also included by the per-instruction-set translation units, which are compiled
// with -mavx2 / -mavx512f: it must declare plain data and functions only (no inline code), so that
// no inline function compiled for one instruction set can be picked by the linker for another.

#include <cstddef>

namespace rpd::analysis {
enum class TdnnIsa;  // tdnn.h
}  // namespace rpd::analysis

namespace rpd::analysis::internal {

/// Vector lanes of every kernel path (rows per tile).
constexpr int kTdnnLanes = 16;

/// One net's shape and weights as the kernels read them (the layouts of TdnnParams<float>).
struct TdnnKernelNet {
  int delays;
  int first_offset;  // frame offset of window position 0: -(delays / 2)
  int hidden;
  int outputs;
  bool softmax;
  const float* w1;  // hidden x (5 delays), column-major: w1[h + hidden * (5 d + c)]
  const float* b1;  // hidden
  const float* w2;  // outputs x hidden, column-major: w2[k + outputs * h]
  const float* b2;  // outputs
};

/// Frames: 5 columns of `stride` floats, data[c * stride + p] for position p. Positions
/// row_begin .. row_begin + 16 tiles - 1 are evaluated; every position a window of the net reads
/// (p + first_offset .. p + first_offset + delays - 1) lies inside the buffer.
struct TdnnKernelFrames {
  const float* data;
  long stride;
  long row_begin;
  long tiles;
};

/// Training targets by position (indexed like the frames, p - row_begin): y[k * ld + i] the 0/1
/// target of output k, weight[i] 1/N on the N training rows and 0 on padding/gap positions.
struct TdnnKernelTargets {
  const float* y;
  const float* weight;
  long ld;
};

/// Gradient output, same layouts as TdnnKernelNet's weights (overwritten).
struct TdnnKernelGrad {
  float* w1;
  float* b1;
  float* w2;
  float* b2;
};

struct TdnnKernels {
  const char* name;
  /// Floats of scratch space the two kernels need for `net` over `tiles` tiles.
  std::size_t (*scratch_floats)(const TdnnKernelNet& net, long tiles);
  /// Output pre-activations z2 into z2_out[k * ld_out + i] (i = p - row_begin; may be null) and,
  /// when grad is not null, the gradient of sum_i weight[i] * crossentropy_i.
  void (*loss_and_gradient)(const TdnnKernelNet& net, const TdnnKernelFrames& frames,
                            const TdnnKernelTargets& targets, float* z2_out, long ld_out,
                            TdnnKernelGrad* grad, float* scratch);
  /// Output activations (sigmoid or softmax) into out[k * ld_out + i].
  void (*forward)(const TdnnKernelNet& net, const TdnnKernelFrames& frames, float* out, long ld_out,
                  float* scratch);
};

/// The portable path (plain C++, compiled without instruction-set flags).
const TdnnKernels& GenericTdnnKernels();
/// AVX2 + FMA and AVX-512F paths (only in x86-64 builds, RPD_TDNN_X86; call only when the CPU
/// supports them).
const TdnnKernels& Avx2TdnnKernels();
const TdnnKernels& Avx512TdnnKernels();
/// The kernels of `isa`; requires TdnnIsaAvailable(isa).
const TdnnKernels& TdnnKernelsFor(TdnnIsa isa);

}  // namespace rpd::analysis::internal
