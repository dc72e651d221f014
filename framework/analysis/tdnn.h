#pragma once

// Time-delay neural networks (Waibel et al. 1989) as the seed uses them (section 3.1, Table 1):
// three layers (input, hidden, output); the hidden layer sees `delays` consecutive input frames.
//
//   window   frames t + o: centred (default), o = -(delays / 2) .. delays - 1 - delays / 2 (the
//            analysis runs offline over a whole trace); causal, o = -(delays - 1) .. 0 (the seed's
//            TDNNs: delayed inputs, the past only); frames outside the sequence are padding equal
//            to the scaled zero feature vector (no motion, no gripper event)
//   hidden   h_t = tanh(W1 x_t + b1), x_t the window flattened frame-major (5 * delays values)
//   output   kSigmoid: y_t = sigmoid(W2 h_t + b2), one output per net (the seed's bank);
//            kSoftmax: y_t = softmax(W2 h_t + b2) over `outputs` classes (the multi-class variant)
//   loss     mean over frames of the cross-entropy: sigmoid: -[y log a + (1 - y) log(1 - a)],
//            target y = 1 on frames of the net's BO, 0 elsewhere; softmax: -log a_label
//   init     W ~ Uniform(-1/sqrt(fan_in), 1/sqrt(fan_in)) drawn W1 row-major then W2, biases 0,
//            from a core::RandomGenerator (so a seed fixes the net)
//   scaling  each feature standardized with the training set's mean and standard deviation
//            (FeatureScaling, stored in the model)
//   training full-batch backpropagation with momentum (one update per epoch over all training
//            frames: v = momentum v - rate g, w += v; defaults rate 0.5, momentum 0.9), or NLopt
//            L-BFGS on the same loss and gradient with at most `epochs` evaluations.
//
// Two implementations of the same arithmetic:
//   - the kernels (Tdnn::Train, Tdnn::Forward, TdnnBankForward, TdnnFramesLossAndGradient): single
//     precision, over TdnnFrames (the scaled frames stored once, the windows read in place), in
//     16-row tiles, on AVX-512, AVX2 + FMA or portable C++ chosen at run time (TdnnIsa);
//   - the reference (BuildWindows, TdnnLossAndGradient<S>, TdnnForward<S>): Eigen over explicit
//     window matrices, a template also instantiated in double, which the tests check against
//     finite differences and the kernels against.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "framework/analysis/features.h"
#include "framework/core/random.h"

namespace rpd::analysis {

enum class TdnnOutput { kSigmoid, kSoftmax };

/// Which frames a window of `delays` frames sees around frame t (the file comment).
enum class TdnnWindow { kCentred, kCausal };
/// "centred", "causal".
std::string_view TdnnWindowName(TdnnWindow window);
/// The offset of a window's first frame from its own: -(delays / 2) centred, -(delays - 1) causal.
int WindowFirstOffset(TdnnWindow window, int delays);

struct TdnnShape {
  int delays = 1;
  int hidden = 1;
  int outputs = 1;
  TdnnOutput output = TdnnOutput::kSigmoid;
  TdnnWindow window = TdnnWindow::kCentred;

  int window_size() const { return kNumFeatures * delays; }
  /// Number of weights and biases: hidden * (5 * delays + 1) + outputs * (hidden + 1).
  int parameter_count() const { return hidden * (window_size() + 1) + outputs * (hidden + 1); }
  bool operator==(const TdnnShape&) const = default;
};

/// Weights of one net. W1: hidden x (5 * delays); b1: hidden; W2: outputs x hidden; b2: outputs.
template <typename S>
struct TdnnParams {
  using Matrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;
  Matrix w1;
  Vector b1;
  Matrix w2;
  Vector b2;

  /// Zero weights of `shape`.
  static TdnnParams Zero(const TdnnShape& shape);
  /// All parameters in the order w1 (column-major), b1, w2 (column-major), b2.
  Vector Flatten() const;
  /// Sets all parameters from Flatten()'s layout; requires the right size.
  void Unflatten(const Vector& flat);
  template <typename T>
  TdnnParams<T> Cast() const {
    return {w1.template cast<T>(), b1.template cast<T>(), w2.template cast<T>(),
            b2.template cast<T>()};
  }
};

/// Per-feature standardization: scaled = (raw - mean) * inv_std.
struct FeatureScaling {
  Eigen::Matrix<double, 1, kNumFeatures> mean = Eigen::Matrix<double, 1, kNumFeatures>::Zero();
  Eigen::Matrix<double, 1, kNumFeatures> inv_std = Eigen::Matrix<double, 1, kNumFeatures>::Ones();

  /// Mean and 1/std over all rows of `sequences` (a feature with std below 1e-12 gets inv_std 1).
  /// Requires at least one row.
  static FeatureScaling Fit(const std::vector<FeatureMatrix>& sequences);
};

/// Instruction sets of the TDNN kernels. The results of kAvx2 and kAvx512 are bit-identical;
/// kGeneric rounds every a * b + c twice where they fuse it (framework/analysis/README.md).
enum class TdnnIsa { kGeneric, kAvx2, kAvx512 };

/// "generic", "avx2", "avx512".
std::string_view TdnnIsaName(TdnnIsa isa);
/// Whether this build has the kernels of `isa` and this CPU runs them (kGeneric: always).
bool TdnnIsaAvailable(TdnnIsa isa);
/// The instruction set of the kernels when none is asked for: the environment variable
/// RPD_TDNN_ISA (generic, avx2 or avx512) if set and not empty, else the best available. Read
/// once. Throws ConfigError when the variable names an unknown or unavailable instruction set.
TdnnIsa ActiveTdnnIsa();
/// Parses an RPD_TDNN_ISA value (`source` names it in messages). Throws ConfigError for an unknown
/// name or one this build or CPU cannot run.
TdnnIsa ParseTdnnIsa(std::string_view value, std::string_view source = "RPD_TDNN_ISA");

/// Scaled frames of one or more feature sequences, stored once for every net that reads them (the
/// kernels' input): five columns, each sequence preceded and followed by max_delays / 2 (causal:
/// max_delays - 1) padding frames (the scaled zero vector), so that no window of up to
/// `max_delays` frames of `window` crosses into a neighbouring sequence. Rows are the sequences'
/// frames in order (rows() in all). Nets read frames built for their own window.
class TdnnFrames {
 public:
  /// Requires max_delays >= 1; empty sequences are allowed (they add no rows).
  TdnnFrames(const std::vector<FeatureMatrix>& sequences, const FeatureScaling& scaling,
             int max_delays, TdnnWindow window = TdnnWindow::kCentred);
  /// One sequence.
  TdnnFrames(const FeatureMatrix& sequence, const FeatureScaling& scaling, int max_delays,
             TdnnWindow window = TdnnWindow::kCentred);
  /// Rows first .. first + count - 1 of one sequence (a block of it): their windows read the
  /// sequence's frames around the block, padding only outside the sequence. Requires 0 <= first,
  /// count >= 0, first + count <= sequence.rows().
  TdnnFrames(const FeatureMatrix& sequence, Eigen::Index first, Eigen::Index count,
             const FeatureScaling& scaling, int max_delays,
             TdnnWindow window = TdnnWindow::kCentred);

  Eigen::Index rows() const { return rows_; }
  /// Calls fn(row, position) for every row with begin <= position < end, in row order.
  template <typename Fn>
  void ForEachRowIn(long begin, long end, Fn&& fn) const {
    long row = 0;
    for (std::size_t s = 0; s < starts_.size(); ++s) {
      const long first = std::max(begin, starts_[s]);
      const long last = std::min(end, starts_[s] + lengths_[s]);
      for (long p = first; p < last; ++p) fn(row + p - starts_[s], p);
      row += lengths_[s];
    }
  }
  int max_delays() const { return max_delays_; }
  TdnnWindow window() const { return window_; }
  /// Buffer position of each sequence's first frame, and its length.
  const std::vector<long>& starts() const { return starts_; }
  const std::vector<long>& lengths() const { return lengths_; }
  /// Column c of the buffer: column(c)[p] for positions p in [0, stride()).
  const float* column(int c) const { return buffer_.data() + offset_ + c * stride_; }
  long stride() const { return stride_; }
  /// Positions the kernels evaluate: [row_begin(), row_begin() + 16 tiles()) covers every row.
  long row_begin() const { return row_begin_; }
  long tiles() const { return tiles_; }

 private:
  // the rows of every sequence, or (one sequence) rows first .. first + count - 1 with context
  void Build(const std::vector<const FeatureMatrix*>& sequences, const FeatureScaling& scaling,
             Eigen::Index first = 0, Eigen::Index count = -1);

  Eigen::Index rows_ = 0;
  int max_delays_ = 1;
  TdnnWindow window_ = TdnnWindow::kCentred;
  std::vector<long> starts_, lengths_;
  long stride_ = 0, row_begin_ = 0, tiles_ = 0;
  std::vector<float> buffer_;
  std::size_t offset_ = 0;  // of column 0 in buffer_ (64-byte aligned)
};

/// The window matrix of one sequence: N x (5 * delays), single precision, scaled and padded as
/// described in the file comment (the reference's input; the kernels read TdnnFrames instead).
Eigen::MatrixXf BuildWindows(const FeatureMatrix& features, const FeatureScaling& scaling,
                             int delays, TdnnWindow window = TdnnWindow::kCentred);

/// Reference: mean cross-entropy loss of `params` on windows `x` (N x window) with `targets` (N
/// values: 0/1 for a one-output sigmoid net, a class index for softmax); when `grad` is not null it
/// receives the gradient (same shapes as params). Requires consistent sizes and N >= 1.
template <typename S>
S TdnnLossAndGradient(const TdnnParams<S>& params, TdnnOutput output,
                      const Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& x,
                      const std::vector<int>& targets, TdnnParams<S>* grad);

/// Reference: output activations (N x outputs) of `params` on windows `x`.
template <typename S>
Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> TdnnForward(
    const TdnnParams<S>& params, TdnnOutput output,
    const Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& x);

enum class TdnnOptimizer { kBackprop, kLbfgs };

struct TdnnTrainOptions {
  int epochs = 1000;
  double learning_rate = 0.5;
  double momentum = 0.9;
  TdnnOptimizer optimizer = TdnnOptimizer::kBackprop;
  /// Called after every `progress_every` epochs with the number of epochs done (may be empty).
  std::function<void(int)> progress;
  int progress_every = 100;
  /// Kernel instruction set (default ActiveTdnnIsa()); must be available.
  std::optional<TdnnIsa> isa;
};

struct TdnnTrainReport {
  double initial_loss = 0;
  double final_loss = 0;
  int epochs = 0;  // epochs (backprop) or loss evaluations (L-BFGS) done
};

/// One net: its shape and weights (const once trained; the STYLE's description/state split).
class Tdnn {
 public:
  Tdnn() = default;
  /// A net of `shape` with zero weights. Requires positive sizes (and outputs == 1 for kSigmoid).
  explicit Tdnn(const TdnnShape& shape);

  const TdnnShape& shape() const { return shape_; }
  const TdnnParams<float>& params() const { return params_; }
  TdnnParams<float>& mutable_params() { return params_; }

  /// Draws the initial weights (see the file comment).
  void Initialize(core::RandomGenerator& rng);

  /// Activations, frames.rows() x outputs (kernels). Requires delays <= frames.max_delays().
  Eigen::MatrixXf Forward(const TdnnFrames& frames, std::optional<TdnnIsa> isa = {}) const;

  /// Trains on `frames` with `targets` (one per row: 0/1 for a sigmoid net, a class index for
  /// softmax; see TdnnLossAndGradient). Requires frames.rows() >= 1 and delays <=
  /// frames.max_delays(). Throws ConfigError for epochs < 1, learning rate <= 0, momentum outside
  /// [0, 1) or an unavailable options.isa.
  TdnnTrainReport Train(const TdnnFrames& frames, const std::vector<int>& targets,
                        const TdnnTrainOptions& options);

 private:
  TdnnShape shape_;
  TdnnParams<float> params_;
};

/// Kernels: mean cross-entropy loss of `net` on `frames` with `targets` (as Tdnn::Train) and, when
/// `grad` is not null, its gradient (same shapes as the params).
double TdnnFramesLossAndGradient(const Tdnn& net, const TdnnFrames& frames,
                                 const std::vector<int>& targets, TdnnParams<float>* grad,
                                 std::optional<TdnnIsa> isa = {});

/// Activations of several nets on the same frames, side by side: frames.rows() x (sum of the
/// nets' outputs), nets in order (the bank: five columns in BO order). The sequence is run in
/// blocks of rows, every net on a block before the next. Requires every net's delays <=
/// frames.max_delays().
Eigen::MatrixXf TdnnBankForward(const std::vector<Tdnn>& nets, const TdnnFrames& frames,
                                std::optional<TdnnIsa> isa = {});

/// The same on one feature sequence, in double (the segmenter's activations): equal to
/// TdnnBankForward(nets, TdnnFrames(features, scaling, max delays)), but the frames are built
/// block by block (1,024 rows), so a long sequence needs no frame buffer of its own length.
Eigen::MatrixXd TdnnSequenceActivations(const std::vector<Tdnn>& nets,
                                        const FeatureMatrix& features,
                                        const FeatureScaling& scaling,
                                        std::optional<TdnnIsa> isa = {});

}  // namespace rpd::analysis
