#pragma once

// Time-delay neural networks (Waibel et al. 1989) as the seed uses them (section 3.1, Table 1):
// three layers (input, hidden, output); the hidden layer sees `delays` consecutive input frames.
//
//   window   frames t + o, o = -(delays / 2) .. delays - 1 - delays / 2 (centred: the analysis runs
//            offline over a whole trace); frames outside the sequence are padding equal to the
//            scaled zero feature vector (no motion, no gripper event)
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
// Arithmetic is single precision (like PyTorch's default) for speed; the loss and gradient kernel
// is a template, also instantiated in double for the finite-difference tests.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/analysis/features.h"
#include "framework/core/random.h"

namespace rpd::analysis {

enum class TdnnOutput { kSigmoid, kSoftmax };

struct TdnnShape {
  int delays = 1;
  int hidden = 1;
  int outputs = 1;
  TdnnOutput output = TdnnOutput::kSigmoid;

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

/// The window matrix of one sequence: N x (5 * delays), single precision, scaled and padded as
/// described in the file comment.
Eigen::MatrixXf BuildWindows(const FeatureMatrix& features, const FeatureScaling& scaling,
                             int delays);

/// Mean cross-entropy loss of `params` on windows `x` (N x window) with `targets` (N values: 0/1
/// for a one-output sigmoid net, a class index for softmax); when `grad` is not null it receives
/// the gradient (same shapes as params). Requires consistent sizes and N >= 1.
template <typename S>
S TdnnLossAndGradient(const TdnnParams<S>& params, TdnnOutput output,
                      const Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& x,
                      const std::vector<int>& targets, TdnnParams<S>* grad);

/// Output activations (N x outputs) of `params` on windows `x`.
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

  /// Activations, N x outputs, on windows `x` (N x shape().window_size()).
  Eigen::MatrixXf Forward(const Eigen::MatrixXf& x) const;

  /// Trains on windows `x` with `targets` (see TdnnLossAndGradient). Throws ConfigError for
  /// epochs < 1, learning rate <= 0 or momentum outside [0, 1).
  TdnnTrainReport Train(const Eigen::MatrixXf& x, const std::vector<int>& targets,
                        const TdnnTrainOptions& options);

 private:
  TdnnShape shape_;
  TdnnParams<float> params_;
};

}  // namespace rpd::analysis
