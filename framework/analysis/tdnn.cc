#include "framework/analysis/tdnn.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <fmt/format.h>
#include <nlopt.hpp>

#include "framework/analysis/tdnn_kernels.h"
#include "framework/core/error.h"

namespace rpd::analysis {
namespace {

template <typename S>
using MatrixS = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

// buffers reused across epochs
template <typename S>
struct Workspace {
  MatrixS<S> z1, a1, z2, d2, d1;
};

template <typename S>
void ForwardInto(const TdnnParams<S>& p, TdnnOutput output, const MatrixS<S>& x, Workspace<S>* w) {
  w->z1.noalias() = x * p.w1.transpose();
  w->z1.rowwise() += p.b1.transpose();
  w->a1 = w->z1.array().tanh();
  w->z2.noalias() = w->a1 * p.w2.transpose();
  w->z2.rowwise() += p.b2.transpose();
  (void)output;
}

// loss from the pre-activations z2 (numerically stable), and dLoss/dz2 into w->d2
template <typename S>
S OutputLoss(TdnnOutput output, const std::vector<int>& targets, Workspace<S>* w, bool want_grad) {
  const Eigen::Index n = w->z2.rows();
  const S inv_n = S(1) / static_cast<S>(n);
  double loss = 0;
  if (want_grad) w->d2.resize(n, w->z2.cols());
  if (output == TdnnOutput::kSigmoid) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const S z = w->z2(i, 0);
      const S y = static_cast<S>(targets[i]);
      // softplus(z) - y z
      loss += static_cast<double>(std::max(z, S(0)) - y * z + std::log1p(std::exp(-std::abs(z))));
      if (want_grad) w->d2(i, 0) = (S(1) / (S(1) + std::exp(-z)) - y) * inv_n;
    }
  } else {
    const Eigen::Index k = w->z2.cols();
    for (Eigen::Index i = 0; i < n; ++i) {
      const S m = w->z2.row(i).maxCoeff();
      S sum = 0;
      for (Eigen::Index c = 0; c < k; ++c) sum += std::exp(w->z2(i, c) - m);
      const S log_sum = m + std::log(sum);
      loss += static_cast<double>(log_sum - w->z2(i, targets[i]));
      if (want_grad) {
        for (Eigen::Index c = 0; c < k; ++c) {
          w->d2(i, c) = (std::exp(w->z2(i, c) - log_sum) - (c == targets[i] ? S(1) : S(0))) * inv_n;
        }
      }
    }
  }
  return static_cast<S>(loss / static_cast<double>(n));
}

template <typename S>
S LossAndGradientWith(const TdnnParams<S>& p, TdnnOutput output, const MatrixS<S>& x,
                      const std::vector<int>& targets, TdnnParams<S>* grad, Workspace<S>* w) {
  RPD_DEMAND(x.rows() >= 1 && static_cast<size_t>(x.rows()) == targets.size(),
             "TDNN loss: windows and targets differ in length");
  RPD_DEMAND(x.cols() == p.w1.cols(), "TDNN loss: window size does not match W1");
  ForwardInto(p, output, x, w);
  const S loss = OutputLoss(output, targets, w, grad != nullptr);
  if (grad != nullptr) {
    grad->w2.noalias() = w->d2.transpose() * w->a1;
    grad->b2 = w->d2.colwise().sum().transpose();
    w->d1.noalias() = w->d2 * p.w2;
    w->d1.array() *= (S(1) - w->a1.array().square());
    grad->w1.noalias() = w->d1.transpose() * x;
    grad->b1 = w->d1.colwise().sum().transpose();
  }
  return loss;
}

}  // namespace

template <typename S>
TdnnParams<S> TdnnParams<S>::Zero(const TdnnShape& shape) {
  return {Matrix::Zero(shape.hidden, shape.window_size()), Vector::Zero(shape.hidden),
          Matrix::Zero(shape.outputs, shape.hidden), Vector::Zero(shape.outputs)};
}

template <typename S>
typename TdnnParams<S>::Vector TdnnParams<S>::Flatten() const {
  Vector flat(w1.size() + b1.size() + w2.size() + b2.size());
  Eigen::Index k = 0;
  flat.segment(k, w1.size()) = w1.reshaped();
  k += w1.size();
  flat.segment(k, b1.size()) = b1;
  k += b1.size();
  flat.segment(k, w2.size()) = w2.reshaped();
  k += w2.size();
  flat.segment(k, b2.size()) = b2;
  return flat;
}

template <typename S>
void TdnnParams<S>::Unflatten(const Vector& flat) {
  RPD_DEMAND(flat.size() == w1.size() + b1.size() + w2.size() + b2.size(),
             "TdnnParams::Unflatten: wrong size");
  Eigen::Index k = 0;
  w1.reshaped() = flat.segment(k, w1.size());
  k += w1.size();
  b1 = flat.segment(k, b1.size());
  k += b1.size();
  w2.reshaped() = flat.segment(k, w2.size());
  k += w2.size();
  b2 = flat.segment(k, b2.size());
}

template struct TdnnParams<float>;
template struct TdnnParams<double>;

FeatureScaling FeatureScaling::Fit(const std::vector<FeatureMatrix>& sequences) {
  Eigen::Index rows = 0;
  Eigen::Matrix<double, 1, kNumFeatures> sum = Eigen::Matrix<double, 1, kNumFeatures>::Zero();
  for (const FeatureMatrix& f : sequences) {
    rows += f.rows();
    sum += f.colwise().sum();
  }
  RPD_DEMAND(rows > 0, "FeatureScaling::Fit needs at least one feature row");
  FeatureScaling s;
  s.mean = sum / static_cast<double>(rows);
  Eigen::Matrix<double, 1, kNumFeatures> sq = Eigen::Matrix<double, 1, kNumFeatures>::Zero();
  for (const FeatureMatrix& f : sequences) {
    sq += (f.rowwise() - s.mean).array().square().matrix().colwise().sum();
  }
  for (int c = 0; c < kNumFeatures; ++c) {
    const double sd = std::sqrt(sq[c] / static_cast<double>(rows));
    s.inv_std[c] = sd > 1e-12 ? 1.0 / sd : 1.0;
  }
  return s;
}

std::string_view TdnnWindowName(TdnnWindow window) {
  return window == TdnnWindow::kCausal ? "causal" : "centred";
}

int WindowFirstOffset(TdnnWindow window, int delays) {
  return window == TdnnWindow::kCausal ? -(delays - 1) : -(delays / 2);
}

Eigen::MatrixXf BuildWindows(const FeatureMatrix& features, const FeatureScaling& scaling,
                             int delays, TdnnWindow window) {
  RPD_DEMAND(delays >= 1, "BuildWindows needs delays >= 1");
  const Eigen::Index n = features.rows();
  const Eigen::Matrix<float, 1, kNumFeatures> pad =
      ((-scaling.mean).array() * scaling.inv_std.array()).cast<float>();
  Eigen::Matrix<float, Eigen::Dynamic, kNumFeatures, Eigen::RowMajor> scaled(n, kNumFeatures);
  for (Eigen::Index i = 0; i < n; ++i) {
    scaled.row(i) =
        ((features.row(i) - scaling.mean).array() * scaling.inv_std.array()).cast<float>();
  }
  const int first = WindowFirstOffset(window, delays);
  Eigen::MatrixXf x(n, kNumFeatures * delays);
  for (Eigen::Index t = 0; t < n; ++t) {
    for (int d = 0; d < delays; ++d) {
      const Eigen::Index src = t + first + d;
      const bool inside = src >= 0 && src < n;
      for (int c = 0; c < kNumFeatures; ++c) {
        x(t, d * kNumFeatures + c) = inside ? scaled(src, c) : pad[c];
      }
    }
  }
  return x;
}

template <typename S>
S TdnnLossAndGradient(const TdnnParams<S>& params, TdnnOutput output, const MatrixS<S>& x,
                      const std::vector<int>& targets, TdnnParams<S>* grad) {
  Workspace<S> w;
  return LossAndGradientWith(params, output, x, targets, grad, &w);
}

template <typename S>
MatrixS<S> TdnnForward(const TdnnParams<S>& params, TdnnOutput output, const MatrixS<S>& x) {
  Workspace<S> w;
  ForwardInto(params, output, x, &w);
  if (output == TdnnOutput::kSigmoid) {
    return (S(1) / (S(1) + (-w.z2.array()).exp())).matrix();
  }
  MatrixS<S> out = w.z2;
  for (Eigen::Index i = 0; i < out.rows(); ++i) {
    const S m = out.row(i).maxCoeff();
    out.row(i) = (out.row(i).array() - m).exp().matrix();
    out.row(i) /= out.row(i).sum();
  }
  return out;
}

template float TdnnLossAndGradient<float>(const TdnnParams<float>&, TdnnOutput,
                                          const MatrixS<float>&, const std::vector<int>&,
                                          TdnnParams<float>*);
template double TdnnLossAndGradient<double>(const TdnnParams<double>&, TdnnOutput,
                                            const MatrixS<double>&, const std::vector<int>&,
                                            TdnnParams<double>*);
template MatrixS<float> TdnnForward<float>(const TdnnParams<float>&, TdnnOutput,
                                           const MatrixS<float>&);
template MatrixS<double> TdnnForward<double>(const TdnnParams<double>&, TdnnOutput,
                                             const MatrixS<double>&);

Tdnn::Tdnn(const TdnnShape& shape) : shape_(shape) {
  RPD_DEMAND(shape.delays >= 1 && shape.hidden >= 1 && shape.outputs >= 1,
             "Tdnn needs positive sizes");
  RPD_DEMAND(shape.output == TdnnOutput::kSoftmax || shape.outputs == 1,
             "a sigmoid Tdnn has one output");
  params_ = TdnnParams<float>::Zero(shape);
}

void Tdnn::Initialize(core::RandomGenerator& rng) {
  auto fill = [&](Eigen::MatrixXf& m, int fan_in) {
    const double a = 1.0 / std::sqrt(static_cast<double>(fan_in));
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
      for (Eigen::Index c = 0; c < m.cols(); ++c) {
        m(r, c) = static_cast<float>(core::Uniform(rng, -a, a));
      }
    }
  };
  fill(params_.w1, shape_.window_size());
  params_.b1.setZero();
  fill(params_.w2, shape_.hidden);
  params_.b2.setZero();
}

// ---- frames and kernels

TdnnFrames::TdnnFrames(const std::vector<FeatureMatrix>& sequences, const FeatureScaling& scaling,
                       int max_delays, TdnnWindow window)
    : max_delays_(max_delays), window_(window) {
  std::vector<const FeatureMatrix*> pointers;
  for (const FeatureMatrix& f : sequences) pointers.push_back(&f);
  Build(pointers, scaling);
}

TdnnFrames::TdnnFrames(const FeatureMatrix& sequence, const FeatureScaling& scaling, int max_delays,
                       TdnnWindow window)
    : max_delays_(max_delays), window_(window) {
  Build({&sequence}, scaling);
}

TdnnFrames::TdnnFrames(const FeatureMatrix& sequence, Eigen::Index first, Eigen::Index count,
                       const FeatureScaling& scaling, int max_delays, TdnnWindow window)
    : max_delays_(max_delays), window_(window) {
  RPD_DEMAND(first >= 0 && count >= 0 && first + count <= sequence.rows(),
             "TdnnFrames: block outside the sequence");
  Build({&sequence}, scaling, first, count);
}

void TdnnFrames::Build(const std::vector<const FeatureMatrix*>& sequences,
                       const FeatureScaling& scaling, Eigen::Index first, Eigen::Index count) {
  RPD_DEMAND(max_delays_ >= 1, "TdnnFrames needs max_delays >= 1");
  constexpr long kLanes = internal::kTdnnLanes;
  // the reach of a window on either side (a causal one reaches back only, but further)
  const long gap = window_ == TdnnWindow::kCausal ? max_delays_ - 1 : max_delays_ / 2;
  long p = gap;
  for (const FeatureMatrix* f : sequences) {
    const long n = static_cast<long>(count < 0 ? f->rows() : count);
    starts_.push_back(p);
    lengths_.push_back(n);
    rows_ += n;
    p += n + gap;
  }
  const long end = sequences.empty() ? gap : p - gap;  // one past the last frame
  row_begin_ = gap;
  tiles_ = (end - row_begin_ + kLanes - 1) / kLanes;
  stride_ = (row_begin_ + kLanes * tiles_ + gap + kLanes - 1) / kLanes * kLanes;
  const Eigen::Matrix<float, 1, kNumFeatures> pad =
      ((-scaling.mean).array() * scaling.inv_std.array()).cast<float>();
  buffer_.resize(kNumFeatures * stride_ + kLanes);
  const auto address = reinterpret_cast<std::uintptr_t>(buffer_.data());
  offset_ = ((64 - address % 64) % 64) / sizeof(float);
  for (int c = 0; c < kNumFeatures; ++c) {
    float* col = buffer_.data() + offset_ + c * stride_;
    std::fill(col, col + stride_, pad[c]);
    for (size_t s = 0; s < sequences.size(); ++s) {
      const FeatureMatrix& f = *sequences[s];
      // the sequence's rows of this block and, around them, its frames within a window's reach
      const Eigen::Index from = std::max<Eigen::Index>(0, first - gap);
      const Eigen::Index to = std::min<Eigen::Index>(f.rows(), first + lengths_[s] + gap);
      for (Eigen::Index i = from; i < to; ++i) {
        col[starts_[s] + i - first] =
            static_cast<float>((f(i, c) - scaling.mean[c]) * scaling.inv_std[c]);
      }
    }
  }
}

namespace {

internal::TdnnKernelNet KernelNet(const TdnnShape& shape, const TdnnParams<float>& p) {
  internal::TdnnKernelNet n{};
  n.delays = shape.delays;
  n.first_offset = WindowFirstOffset(shape.window, shape.delays);
  n.hidden = shape.hidden;
  n.outputs = shape.outputs;
  n.softmax = shape.output == TdnnOutput::kSoftmax;
  n.w1 = p.w1.data();
  n.b1 = p.b1.data();
  n.w2 = p.w2.data();
  n.b2 = p.b2.data();
  return n;
}

internal::TdnnKernelFrames KernelFrames(const TdnnFrames& f) {
  return {f.column(0), f.stride(), f.row_begin(), f.tiles()};
}

// calls fn(row, index) for every row, index = its position - row_begin
template <typename Fn>
void ForEachRow(const TdnnFrames& frames, Fn&& fn) {
  long row = 0;
  for (size_t s = 0; s < frames.starts().size(); ++s) {
    const long first = frames.starts()[s] - frames.row_begin();
    for (long i = 0; i < frames.lengths()[s]; ++i) fn(row++, first + i);
  }
}

TdnnIsa ChosenIsa(std::optional<TdnnIsa> isa, const char* what) {
  if (!isa) return ActiveTdnnIsa();
  if (!TdnnIsaAvailable(*isa)) {
    throw ConfigError(fmt::format("{}: instruction set '{}' is not available on this CPU or build",
                                  what, TdnnIsaName(*isa)));
  }
  return *isa;
}

// targets by position, the kernels' form, and the loss from the output pre-activations
struct KernelTargetSet {
  std::vector<float> y, weight;
  long ld = 0;
  internal::TdnnKernelTargets View() const { return {y.data(), weight.data(), ld}; }
};

KernelTargetSet MakeTargets(const TdnnShape& shape, const TdnnFrames& frames,
                            const std::vector<int>& targets) {
  RPD_DEMAND(frames.rows() >= 1 && static_cast<size_t>(frames.rows()) == targets.size(),
             "TDNN kernels: frames and targets differ in length");
  RPD_DEMAND(shape.delays <= frames.max_delays(), "TDNN kernels: frames built for fewer delays");
  KernelTargetSet t;
  t.ld = internal::kTdnnLanes * frames.tiles();
  t.y.assign(static_cast<size_t>(shape.outputs * t.ld), 0.0f);
  t.weight.assign(static_cast<size_t>(t.ld), 0.0f);
  const float inv_n = 1.0f / static_cast<float>(frames.rows());
  const bool softmax = shape.output == TdnnOutput::kSoftmax;
  ForEachRow(frames, [&](long row, long i) {
    const int target = targets[row];
    RPD_DEMAND(target >= 0 && target < (softmax ? shape.outputs : 2),
               "TDNN kernels: target out of range");
    t.weight[i] = inv_n;
    if (softmax) {
      t.y[target * t.ld + i] = 1.0f;
    } else {
      t.y[i] = static_cast<float>(target);
    }
  });
  return t;
}

double LossFromOutputs(const TdnnShape& shape, const TdnnFrames& frames,
                       const std::vector<int>& targets, const std::vector<float>& z2, long ld) {
  double loss = 0;
  ForEachRow(frames, [&](long row, long i) {
    if (shape.output == TdnnOutput::kSigmoid) {
      // softplus(z) - y z
      const double z = z2[i];
      loss += std::max(z, 0.0) - targets[row] * z + std::log1p(std::exp(-std::abs(z)));
    } else {
      double m = z2[i];
      for (int k = 1; k < shape.outputs; ++k) m = std::max(m, static_cast<double>(z2[k * ld + i]));
      double sum = 0;
      for (int k = 0; k < shape.outputs; ++k) sum += std::exp(z2[k * ld + i] - m);
      loss += m + std::log(sum) - z2[targets[row] * ld + i];
    }
  });
  return loss / static_cast<double>(frames.rows());
}

// one net's loss (and gradient) evaluations on fixed frames and targets, buffers reused
class Evaluator {
 public:
  Evaluator(const TdnnShape& shape, const TdnnFrames& frames, const std::vector<int>& targets,
            TdnnIsa isa)
      : shape_(shape),
        frames_(frames),
        targets_(targets),
        kernels_(internal::TdnnKernelsFor(isa)),
        set_(MakeTargets(shape, frames, targets)),
        z2_(static_cast<size_t>(shape.outputs * set_.ld)) {
    RPD_DEMAND(shape.window == frames.window(), "TDNN: frames built for another window");
    const TdnnParams<float> zero = TdnnParams<float>::Zero(shape);
    scratch_.resize(kernels_.scratch_floats(KernelNet(shape, zero), frames.tiles()));
  }

  // the loss when want_loss (else 0); the gradient into *grad when not null
  double Run(const TdnnParams<float>& params, bool want_loss, TdnnParams<float>* grad) {
    const internal::TdnnKernelNet net = KernelNet(shape_, params);
    const internal::TdnnKernelTargets targets = set_.View();
    internal::TdnnKernelGrad g{};
    if (grad != nullptr) g = {grad->w1.data(), grad->b1.data(), grad->w2.data(), grad->b2.data()};
    kernels_.loss_and_gradient(net, KernelFrames(frames_), targets,
                               want_loss ? z2_.data() : nullptr, set_.ld,
                               grad != nullptr ? &g : nullptr, scratch_.data());
    return want_loss ? LossFromOutputs(shape_, frames_, targets_, z2_, set_.ld) : 0.0;
  }

 private:
  const TdnnShape& shape_;
  const TdnnFrames& frames_;
  const std::vector<int>& targets_;
  const internal::TdnnKernels& kernels_;
  KernelTargetSet set_;
  std::vector<float> z2_;
  std::vector<float> scratch_;
};

}  // namespace

double TdnnFramesLossAndGradient(const Tdnn& net, const TdnnFrames& frames,
                                 const std::vector<int>& targets, TdnnParams<float>* grad,
                                 std::optional<TdnnIsa> isa) {
  Evaluator e(net.shape(), frames, targets, ChosenIsa(isa, "TDNN loss"));
  if (grad != nullptr) *grad = TdnnParams<float>::Zero(net.shape());
  return e.Run(net.params(), true, grad);
}

namespace {

// the nets on frames, every block of rows through all nets; set(row, column, value) stores
class BankRunner {
 public:
  BankRunner(const std::vector<Tdnn>& nets, std::optional<TdnnIsa> isa)
      : nets_(nets), kernels_(internal::TdnnKernelsFor(ChosenIsa(isa, "TDNN forward"))) {
    size_t scratch = 0;
    for (const Tdnn& net : nets) {
      columns_ += net.shape().outputs;
      max_delays_ = std::max(max_delays_, net.shape().delays);
      RPD_DEMAND(net.shape().window == nets.front().shape().window,
                 "TDNN forward: the nets of a bank share one window");
      window_ = net.shape().window;
      scratch = std::max(scratch, kernels_.scratch_floats(KernelNet(net.shape(), net.params()), 0));
    }
    scratch_.resize(scratch);
    out_.resize(static_cast<size_t>(columns_ * kLd));
  }

  int columns() const { return columns_; }
  int max_delays() const { return max_delays_; }
  TdnnWindow window() const { return window_; }

  template <typename Set>
  void Run(const TdnnFrames& frames, Set&& set) {
    RPD_DEMAND(max_delays_ <= frames.max_delays(), "TDNN forward: frames built for fewer delays");
    RPD_DEMAND(nets_.empty() || window_ == frames.window(),
               "TDNN forward: frames built for another window");
    for (long i0 = 0; i0 < frames.tiles(); i0 += kBlockTiles) {
      internal::TdnnKernelFrames block = KernelFrames(frames);
      block.row_begin += internal::kTdnnLanes * i0;
      block.tiles = std::min(kBlockTiles, frames.tiles() - i0);
      int column = 0;
      for (const Tdnn& net : nets_) {
        kernels_.forward(KernelNet(net.shape(), net.params()), block, out_.data() + column * kLd,
                         kLd, scratch_.data());
        column += net.shape().outputs;
      }
      const long end = block.row_begin + internal::kTdnnLanes * block.tiles;
      for (int k = 0; k < columns_; ++k) {
        frames.ForEachRowIn(block.row_begin, end, [&](long row, long p) {
          set(row, k, out_[k * kLd + p - block.row_begin]);
        });
      }
    }
  }

  // 64 tiles: 1,024 rows, 20 KB of frames, stay in the L1 cache while every net reads them
  static constexpr long kBlockTiles = 64;
  static constexpr long kBlockRows = internal::kTdnnLanes * kBlockTiles;

 private:
  static constexpr long kLd = kBlockRows;
  const std::vector<Tdnn>& nets_;
  const internal::TdnnKernels& kernels_;
  int columns_ = 0;
  int max_delays_ = 1;
  TdnnWindow window_ = TdnnWindow::kCentred;
  std::vector<float> scratch_, out_;
};

}  // namespace

Eigen::MatrixXf TdnnBankForward(const std::vector<Tdnn>& nets, const TdnnFrames& frames,
                                std::optional<TdnnIsa> isa) {
  BankRunner runner(nets, isa);
  Eigen::MatrixXf a(frames.rows(), runner.columns());
  runner.Run(frames, [&](long row, int k, float v) { a(row, k) = v; });
  return a;
}

Eigen::MatrixXd TdnnSequenceActivations(const std::vector<Tdnn>& nets,
                                        const FeatureMatrix& features,
                                        const FeatureScaling& scaling, std::optional<TdnnIsa> isa) {
  BankRunner runner(nets, isa);
  Eigen::MatrixXd a(features.rows(), runner.columns());
  for (Eigen::Index first = 0; first < features.rows(); first += BankRunner::kBlockRows) {
    const Eigen::Index count =
        std::min<Eigen::Index>(BankRunner::kBlockRows, features.rows() - first);
    const TdnnFrames block(features, first, count, scaling, runner.max_delays(), runner.window());
    runner.Run(block, [&](long row, int k, float v) { a(first + row, k) = v; });
  }
  return a;
}

Eigen::MatrixXf Tdnn::Forward(const TdnnFrames& frames, std::optional<TdnnIsa> isa) const {
  return TdnnBankForward({*this}, frames, isa);
}

TdnnTrainReport Tdnn::Train(const TdnnFrames& frames, const std::vector<int>& targets,
                            const TdnnTrainOptions& options) {
  if (options.epochs < 1) {
    throw ConfigError(fmt::format("TDNN training: epochs: expected >= 1; got {}", options.epochs));
  }
  if (!(options.learning_rate > 0)) {
    throw ConfigError(
        fmt::format("TDNN training: learning_rate: expected > 0; got {}", options.learning_rate));
  }
  if (!(options.momentum >= 0 && options.momentum < 1)) {
    throw ConfigError(
        fmt::format("TDNN training: momentum: expected in [0, 1); got {}", options.momentum));
  }
  Evaluator eval(shape_, frames, targets, ChosenIsa(options.isa, "TDNN training"));
  TdnnTrainReport report;
  TdnnParams<float> grad = TdnnParams<float>::Zero(shape_);
  const int every = std::max(1, options.progress_every);

  if (options.optimizer == TdnnOptimizer::kBackprop) {
    TdnnParams<float> velocity = TdnnParams<float>::Zero(shape_);
    const float rate = static_cast<float>(options.learning_rate);
    const float mu = static_cast<float>(options.momentum);
    for (int epoch = 0; epoch < options.epochs; ++epoch) {
      // the loss is not needed for the update: only the first epoch's is computed
      const double loss = eval.Run(params_, epoch == 0, &grad);
      if (epoch == 0) report.initial_loss = loss;
      velocity.w1 = mu * velocity.w1 - rate * grad.w1;
      velocity.b1 = mu * velocity.b1 - rate * grad.b1;
      velocity.w2 = mu * velocity.w2 - rate * grad.w2;
      velocity.b2 = mu * velocity.b2 - rate * grad.b2;
      params_.w1 += velocity.w1;
      params_.b1 += velocity.b1;
      params_.w2 += velocity.w2;
      params_.b2 += velocity.b2;
      if (options.progress && (epoch + 1) % every == 0) options.progress(epoch + 1);
    }
    report.epochs = options.epochs;
    report.final_loss = eval.Run(params_, true, nullptr);
    return report;
  }

  // L-BFGS: NLopt minimizes in double over the flattened parameters
  struct Context {
    Tdnn* net;
    Evaluator* eval;
    TdnnParams<float>* grad;
    const TdnnTrainOptions* options;
    int evaluations = 0;
    double best_loss = std::numeric_limits<double>::infinity();
    Eigen::VectorXf best;
  } ctx{this, &eval, &grad, &options, 0, std::numeric_limits<double>::infinity(), {}};
  auto objective = [](unsigned n, const double* xs, double* g, void* data) -> double {
    auto* c = static_cast<Context*>(data);
    Eigen::VectorXf flat = Eigen::Map<const Eigen::VectorXd>(xs, n).cast<float>();
    c->net->params_.Unflatten(flat);
    const double loss = c->eval->Run(c->net->params_, true, g ? c->grad : nullptr);
    if (g) Eigen::Map<Eigen::VectorXd>(g, n) = c->grad->Flatten().cast<double>();
    if (loss < c->best_loss) {
      c->best_loss = loss;
      c->best = flat;
    }
    ++c->evaluations;
    const int every_eval = std::max(1, c->options->progress_every);
    if (c->options->progress && c->evaluations % every_eval == 0)
      c->options->progress(c->evaluations);
    return loss;
  };
  const unsigned n = static_cast<unsigned>(shape_.parameter_count());
  std::vector<double> start(n);
  Eigen::Map<Eigen::VectorXd>(start.data(), n) = params_.Flatten().cast<double>();
  report.initial_loss = eval.Run(params_, true, nullptr);
  nlopt::opt opt(nlopt::LD_LBFGS, n);
  opt.set_min_objective(objective, &ctx);
  opt.set_maxeval(options.epochs);
  opt.set_ftol_rel(1e-12);
  double value = 0;
  try {
    opt.optimize(start, value);
  } catch (const std::exception&) {
    // roundoff-limited or similar: keep the best point seen
  }
  if (ctx.best.size() == static_cast<Eigen::Index>(n)) params_.Unflatten(ctx.best);
  report.epochs = ctx.evaluations;
  report.final_loss = eval.Run(params_, true, nullptr);
  return report;
}

}  // namespace rpd::analysis
