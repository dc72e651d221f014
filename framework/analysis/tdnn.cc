#include "framework/analysis/tdnn.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <nlopt.hpp>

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

Eigen::MatrixXf BuildWindows(const FeatureMatrix& features, const FeatureScaling& scaling,
                             int delays) {
  RPD_DEMAND(delays >= 1, "BuildWindows needs delays >= 1");
  const Eigen::Index n = features.rows();
  const Eigen::Matrix<float, 1, kNumFeatures> pad =
      ((-scaling.mean).array() * scaling.inv_std.array()).cast<float>();
  Eigen::Matrix<float, Eigen::Dynamic, kNumFeatures, Eigen::RowMajor> scaled(n, kNumFeatures);
  for (Eigen::Index i = 0; i < n; ++i) {
    scaled.row(i) =
        ((features.row(i) - scaling.mean).array() * scaling.inv_std.array()).cast<float>();
  }
  const int first = -(delays / 2);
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

Eigen::MatrixXf Tdnn::Forward(const Eigen::MatrixXf& x) const {
  RPD_DEMAND(x.cols() == shape_.window_size(), "Tdnn::Forward: wrong window size");
  return TdnnForward<float>(params_, shape_.output, x);
}

TdnnTrainReport Tdnn::Train(const Eigen::MatrixXf& x, const std::vector<int>& targets,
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
  TdnnTrainReport report;
  Workspace<float> w;
  TdnnParams<float> grad = TdnnParams<float>::Zero(shape_);
  const int every = std::max(1, options.progress_every);

  if (options.optimizer == TdnnOptimizer::kBackprop) {
    TdnnParams<float> velocity = TdnnParams<float>::Zero(shape_);
    const float rate = static_cast<float>(options.learning_rate);
    const float mu = static_cast<float>(options.momentum);
    for (int epoch = 0; epoch < options.epochs; ++epoch) {
      const float loss = LossAndGradientWith(params_, shape_.output, x, targets, &grad, &w);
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
    report.final_loss = LossAndGradientWith<float>(params_, shape_.output, x, targets, nullptr, &w);
    return report;
  }

  // L-BFGS: NLopt minimizes in double over the flattened parameters
  struct Context {
    Tdnn* net;
    const Eigen::MatrixXf* x;
    const std::vector<int>* targets;
    Workspace<float>* w;
    TdnnParams<float>* grad;
    const TdnnTrainOptions* options;
    int evaluations = 0;
    double best_loss = std::numeric_limits<double>::infinity();
    Eigen::VectorXf best;
  } ctx{this, &x, &targets, &w, &grad, &options, 0, std::numeric_limits<double>::infinity(), {}};
  auto objective = [](unsigned n, const double* xs, double* g, void* data) -> double {
    auto* c = static_cast<Context*>(data);
    Eigen::VectorXf flat = Eigen::Map<const Eigen::VectorXd>(xs, n).cast<float>();
    c->net->params_.Unflatten(flat);
    const double loss = LossAndGradientWith(c->net->params_, c->net->shape_.output, *c->x,
                                            *c->targets, g ? c->grad : nullptr, c->w);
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
  report.initial_loss = LossAndGradientWith<float>(params_, shape_.output, x, targets, nullptr, &w);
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
  report.final_loss = LossAndGradientWith<float>(params_, shape_.output, x, targets, nullptr, &w);
  return report;
}

}  // namespace rpd::analysis
