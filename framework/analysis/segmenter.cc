#include "framework/analysis/segmenter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"

namespace rpd::analysis {
namespace {

using trace::BoKind;

constexpr const char* kModelFormat = "rpd-segmenter-model";
constexpr int kModelVersion = 1;

bool IsBank(const std::string& kind) { return kind == "tdnn" || kind == "tdnn_viterbi"; }

std::vector<int> GripEvents(const FilteredTrace& f) {
  std::vector<int> events;
  for (const FilteredVector& v : f.vectors) events.push_back(v.grip_event);
  return events;
}

std::vector<BoKind> ArgmaxLabels(const Eigen::MatrixXd& a) {
  std::vector<BoKind> labels(a.rows());
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    Eigen::Index k = 0;
    a.row(i).maxCoeff(&k);
    labels[i] = trace::BoFromIndex(static_cast<int>(k));
  }
  return labels;
}

std::vector<core::FieldDescription> OptionsOf(const std::set<std::string>& names) {
  std::vector<core::FieldDescription> out;
  for (const core::FieldDescription& d : core::DescribeConfig<SegmenterConfig>()) {
    const std::string top = d.path.substr(0, d.path.find('.'));
    if (names.contains(top) && d.path != "filter") out.push_back(d);
  }
  return out;
}

}  // namespace

const std::vector<SegmenterInfo>& SegmenterRegistry() {
  static const std::vector<SegmenterInfo> kRegistry = [] {
    const std::set<std::string> train = {"filter",   "epochs_scale", "optimizer", "learning_rate",
                                         "momentum", "seed",         "window"};
    auto with = [](std::set<std::string> a, std::initializer_list<std::string> b) {
      a.insert(b.begin(), b.end());
      return a;
    };
    return std::vector<SegmenterInfo>{
        {"tdnn", "the seed's bank of five TDNNs (Table 1), argmax + BO-graph heuristics", true,
         OptionsOf(with(train, {"min_run"}))},
        {"tdnn_viterbi", "the same bank, decoding constrained by the BO graph (Viterbi)", true,
         OptionsOf(with(train, {"switch_penalty"}))},
        {"tdnn_multiclass", "one TDNN with five softmax outputs, argmax + BO-graph heuristics",
         true, OptionsOf(with(train, {"hidden", "delays", "epochs", "min_run"}))},
        {"foa", "Etar's focus of attention around the initial world's objects", false,
         OptionsOf({"filter", "vicinity_m", "min_run"})},
        {"rules", "gripper events and vertical velocity", false,
         OptionsOf({"filter", "vertical_ratio", "min_run"})},
        {"ground_truth", "the trace's own labels (upper bound)", false, OptionsOf({"filter"})},
    };
  }();
  return kRegistry;
}

bool IsTrainedSegmenter(std::string_view kind) {
  for (const SegmenterInfo& info : SegmenterRegistry()) {
    if (info.name == kind) return info.trained;
  }
  return false;
}

std::string FormatSegmenterList() {
  std::string out;
  for (const SegmenterInfo& info : SegmenterRegistry()) {
    out += fmt::format("{}{}: {}\n", info.name, info.trained ? " (trained)" : "", info.help);
    for (const core::FieldDescription& d : info.options) {
      out += fmt::format("    {} ({}, default {}{}): {}\n", d.path, d.type, d.default_value,
                         d.constraint.empty() ? "" : ", " + d.constraint, d.doc);
    }
  }
  return out;
}

TdnnShape BankShape(BoKind kind) {
  // seed Table 1: hidden units and layer-1 time delays
  switch (kind) {
    case BoKind::kTransfer:
      return {10, 9, 1, TdnnOutput::kSigmoid};
    case BoKind::kApproach:
    case BoKind::kDepart:
      return {15, 10, 1, TdnnOutput::kSigmoid};
    case BoKind::kGrip:
    case BoKind::kUngrip:
      return {8, 8, 1, TdnnOutput::kSigmoid};
  }
  return {};
}

int BankEpochs(BoKind kind) {
  return (kind == BoKind::kApproach || kind == BoKind::kDepart) ? 12000 : 10000;
}

TdnnWindow WindowOf(const SegmenterConfig& config) {
  return config.window == "causal" ? TdnnWindow::kCausal : TdnnWindow::kCentred;
}

SegmenterModel TrainSegmenter(const SegmenterConfig& config,
                              const std::vector<FilteredTrace>& training,
                              const TrainProgress& progress) {
  SegmenterModel model;
  model.config = config;
  const std::set<std::string> kinds = {"tdnn", "tdnn_viterbi", "tdnn_multiclass",
                                       "foa",  "rules",        "ground_truth"};
  if (!kinds.contains(config.kind)) {
    throw ConfigError(
        fmt::format("unknown segmenter '{}'; expected one of tdnn, tdnn_viterbi, "
                    "tdnn_multiclass, foa, rules, ground_truth",
                    config.kind));
  }
  if (!IsTrainedSegmenter(config.kind)) return model;

  std::vector<FeatureMatrix> features;
  std::vector<std::vector<BoKind>> labels;
  for (size_t i = 0; i < training.size(); ++i) {
    if (training[i].vectors.empty()) continue;
    if (!training[i].HasLabels()) {
      throw DataError(fmt::format("training trace {} has no ground-truth labels", i));
    }
    features.push_back(ComputeFeatures(training[i]));
    labels.push_back(training[i].Labels());
  }
  if (features.empty()) throw DataError("no training vectors: every training trace is empty");
  model.scaling = FeatureScaling::Fit(features);

  std::vector<TdnnShape> shapes;
  std::vector<int> epochs;
  if (IsBank(config.kind)) {
    for (BoKind k : trace::kAllBoKinds) {
      shapes.push_back(BankShape(k));
      epochs.push_back(
          std::max(1, static_cast<int>(std::lround(BankEpochs(k) * config.epochs_scale))));
    }
  } else {
    shapes.push_back({config.delays, config.hidden, trace::kNumBoKinds, TdnnOutput::kSoftmax});
    epochs.push_back(
        std::max(1, static_cast<int>(std::lround(config.epochs * config.epochs_scale))));
  }
  long total = 0;
  for (int e : epochs) total += e;
  long done_before = 0;
  // the scaled frames of all training sequences, once for every net
  int max_delays = 1;
  for (TdnnShape& shape : shapes) {
    shape.window = WindowOf(config);
    max_delays = std::max(max_delays, shape.delays);
  }
  const TdnnFrames frames(features, model.scaling, max_delays, WindowOf(config));

  for (size_t n = 0; n < shapes.size(); ++n) {
    const TdnnShape& shape = shapes[n];
    std::vector<int> targets;
    targets.reserve(frames.rows());
    for (size_t s = 0; s < features.size(); ++s) {
      for (BoKind k : labels[s]) {
        targets.push_back(shape.output == TdnnOutput::kSoftmax
                              ? trace::BoIndex(k)
                              : (trace::BoIndex(k) == static_cast<int>(n) ? 1 : 0));
      }
    }
    const std::string net_name =
        IsBank(config.kind) ? std::string(trace::BoName(trace::BoFromIndex(static_cast<int>(n))))
                            : "multiclass";
    core::RandomGenerator rng = core::DeriveStream(config.seed, "tdnn_init", net_name);
    Tdnn net(shape);
    net.Initialize(rng);
    TdnnTrainOptions options;
    options.epochs = epochs[n];
    options.learning_rate = config.learning_rate;
    options.momentum = config.momentum;
    options.optimizer =
        config.optimizer == "lbfgs" ? TdnnOptimizer::kLbfgs : TdnnOptimizer::kBackprop;
    if (progress) {
      options.progress = [&, done_before](int done) { progress(done_before + done, total); };
    }
    net.Train(frames, targets, options);
    done_before += epochs[n];
    if (progress) progress(done_before, total);
    model.nets.push_back(std::move(net));
  }
  return model;
}

Eigen::MatrixXd ComputeActivations(const SegmenterModel& model, const FeatureMatrix& features) {
  RPD_DEMAND(IsTrainedSegmenter(model.config.kind), "ComputeActivations needs a TDNN segmenter");
  RPD_DEMAND(model.nets.size() == (IsBank(model.config.kind) ? trace::kNumBoKinds : 1),
             "a TDNN bank has five nets, a multi-class TDNN segmenter one");
  // the nets share the frames (their windows are read in place)
  return TdnnSequenceActivations(model.nets, features, model.scaling);
}

std::vector<BoKind> FoaLabels(const FilteredTrace& filtered,
                              const std::vector<Eigen::Vector3d>& objects, double vicinity_m) {
  const int n = static_cast<int>(filtered.vectors.size());
  std::vector<bool> near(n, false);
  for (int i = 0; i < n; ++i) {
    for (const Eigen::Vector3d& o : objects) {
      if ((filtered.vectors[i].p_WT - o).norm() <= vicinity_m) near[i] = true;
    }
  }
  std::vector<BoKind> labels(n, BoKind::kTransfer);
  for (int i = 0; i < n;) {
    if (!near[i]) {
      ++i;
      continue;
    }
    int j = i;
    while (j + 1 < n && near[j + 1]) ++j;
    // attention region [i, j]
    int e0 = -1, e1 = -1;
    for (int k = i; k <= j; ++k) {
      if (filtered.vectors[k].grip_event != 0) {
        if (e0 < 0) e0 = k;
        e1 = k;
      } else if (e0 >= 0) {
        break;
      }
    }
    if (e0 >= 0) {
      const BoKind op = filtered.vectors[e0].grip_event > 0 ? BoKind::kGrip : BoKind::kUngrip;
      for (int k = i; k <= j; ++k) {
        labels[k] = k < e0 ? BoKind::kApproach : (k <= e1 ? op : BoKind::kDepart);
      }
    } else {
      int lowest = i;
      for (int k = i; k <= j; ++k) {
        if (filtered.vectors[k].p_WT.z() < filtered.vectors[lowest].p_WT.z()) lowest = k;
      }
      for (int k = i; k <= j; ++k) labels[k] = k <= lowest ? BoKind::kApproach : BoKind::kDepart;
    }
    i = j + 1;
  }
  return labels;
}

std::vector<BoKind> RuleLabels(const FilteredTrace& filtered, double vertical_ratio) {
  const FeatureMatrix f = ComputeFeatures(filtered);
  std::vector<BoKind> labels(f.rows(), BoKind::kTransfer);
  for (Eigen::Index i = 0; i < f.rows(); ++i) {
    const double dz = f(i, 2), dist = f(i, 4);
    const int event = static_cast<int>(f(i, 3));
    if (event > 0) {
      labels[i] = BoKind::kGrip;
    } else if (event < 0) {
      labels[i] = BoKind::kUngrip;
    } else if (dist <= 0) {
      labels[i] = i > 0 ? labels[i - 1] : BoKind::kTransfer;
    } else if (dz < -vertical_ratio * dist) {
      labels[i] = BoKind::kApproach;
    } else if (dz > vertical_ratio * dist) {
      labels[i] = BoKind::kDepart;
    } else {
      labels[i] = BoKind::kTransfer;
    }
  }
  return labels;
}

SegmentationResult Segment(const SegmenterModel& model, const FilteredTrace& filtered,
                           const SegmentContext& context) {
  SegmentationResult result;
  const SegmenterConfig& c = model.config;
  if (filtered.vectors.empty()) {
    result.reason = "the filtered trace has no vectors";
    return result;
  }
  const std::vector<int> events = GripEvents(filtered);
  if (c.kind == "ground_truth") {
    if (!filtered.HasLabels()) {
      result.reason = "the trace has no ground-truth labels";
      return result;
    }
    result.segments = SegmentsFromLabels(filtered.Labels());
  } else if (c.kind == "foa") {
    if (context.object_positions.empty()) {
      result.reason = "foa needs the object positions of the initial world";
      return result;
    }
    result.segments = PostProcessLabels(FoaLabels(filtered, context.object_positions, c.vicinity_m),
                                        events, c.min_run);
  } else if (c.kind == "rules") {
    result.segments = PostProcessLabels(RuleLabels(filtered, c.vertical_ratio), events, c.min_run);
  } else {
    result.activations = ComputeActivations(model, ComputeFeatures(filtered));
    if (c.kind == "tdnn_viterbi") {
      const Eigen::ArrayXd sums = result.activations.rowwise().sum().array() + 5e-9;
      Eigen::MatrixXd log_scores = (result.activations.array() + 1e-9).log().matrix();
      log_scores.colwise() -= sums.log().matrix();
      result.segments = ViterbiDecode(log_scores, c.switch_penalty);
    } else {
      result.segments = PostProcessLabels(ArgmaxLabels(result.activations), events, c.min_run);
    }
  }
  result.labels = LabelsFromSegments(result.segments, static_cast<int>(filtered.vectors.size()));
  result.bos.bos = InstantiateSegments(filtered, result.segments);
  result.bos.source = trace::SegmenterSource(c.kind);
  result.ok = true;
  return result;
}

// ---- model files

namespace {

nlohmann::json ToJson(const Eigen::MatrixXf& m) {
  return std::vector<float>(m.data(), m.data() + m.size());
}

ParseError ModelError(const std::string& file, const std::string& message) {
  return ParseError(fmt::format("{}: {}", file, message));
}

const nlohmann::json& Field(const nlohmann::json& j, const char* key, const std::string& file,
                            const std::string& where) {
  if (!j.is_object() || !j.contains(key)) {
    throw ModelError(file, fmt::format("{}missing field '{}'", where, key));
  }
  return j[key];
}

int IntField(const nlohmann::json& j, const char* key, const std::string& file,
             const std::string& where) {
  const nlohmann::json& v = Field(j, key, file, where);
  if (!v.is_number_integer() || v.get<long>() < 1 || v.get<long>() > 100000) {
    throw ModelError(file, fmt::format("{}field '{}': expected a positive integer; got {}", where,
                                       key, v.dump()));
  }
  return v.get<int>();
}

void ReadWeights(const nlohmann::json& j, const char* key, Eigen::Index rows, Eigen::Index cols,
                 const std::string& file, const std::string& where, Eigen::MatrixXf* out) {
  const nlohmann::json& v = Field(j, key, file, where);
  const Eigen::Index expected = rows * cols;
  if (!v.is_array() || static_cast<Eigen::Index>(v.size()) != expected) {
    throw ModelError(file, fmt::format("{}field '{}': expected {} numbers ({} x {}); got {}", where,
                                       key, expected, rows, cols,
                                       v.is_array() ? fmt::format("{} values", v.size())
                                                    : std::string(v.type_name())));
  }
  out->resize(rows, cols);
  for (Eigen::Index i = 0; i < expected; ++i) {
    if (!v[i].is_number()) {
      throw ModelError(file, fmt::format("{}field '{}'[{}]: expected a number; got {}", where, key,
                                         i, v[i].dump()));
    }
    const double x = v[i].get<double>();
    if (!std::isfinite(x)) {
      throw ModelError(file, fmt::format("{}field '{}'[{}]: not finite", where, key, i));
    }
    // weights are floats: a larger number would become infinite (and be written as null)
    if (std::abs(x) > static_cast<double>(std::numeric_limits<float>::max())) {
      throw ModelError(file, fmt::format("{}field '{}'[{}]: expected a float weight (|w| <= "
                                         "{:g}); got {:g}",
                                         where, key, i, std::numeric_limits<float>::max(), x));
    }
    out->data()[i] = static_cast<float>(x);
  }
}

}  // namespace

std::string FormatSegmenterModel(const SegmenterModel& model) {
  nlohmann::json j;
  j["format"] = kModelFormat;
  j["format_version"] = kModelVersion;
  j["config"] = core::SaveYamlString(model.config);
  j["scaling"] = {{"mean", std::vector<double>(model.scaling.mean.data(),
                                               model.scaling.mean.data() + kNumFeatures)},
                  {"inv_std", std::vector<double>(model.scaling.inv_std.data(),
                                                  model.scaling.inv_std.data() + kNumFeatures)}};
  nlohmann::json nets = nlohmann::json::array();
  for (const Tdnn& net : model.nets) {
    const TdnnShape& s = net.shape();
    nets.push_back({{"delays", s.delays},
                    {"hidden", s.hidden},
                    {"outputs", s.outputs},
                    {"output", s.output == TdnnOutput::kSigmoid ? "sigmoid" : "softmax"},
                    {"w1", ToJson(net.params().w1)},
                    {"b1", ToJson(net.params().b1)},
                    {"w2", ToJson(net.params().w2)},
                    {"b2", ToJson(net.params().b2)}});
  }
  j["nets"] = nets;
  return j.dump() + "\n";
}

SegmenterModel ParseSegmenterModel(const std::string& text, const std::string& file) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse_error and out_of_range (number overflow)
    throw ModelError(file, fmt::format("not a segmenter model (invalid JSON: {})", e.what()));
  }
  if (!j.is_object() || !j.contains("format") || j["format"] != kModelFormat) {
    throw ModelError(
        file, fmt::format("not a segmenter model: field 'format' is not \"{}\"", kModelFormat));
  }
  const nlohmann::json& version = Field(j, "format_version", file, "");
  if (!version.is_number_integer() || version.get<int>() != kModelVersion) {
    throw ModelError(file, fmt::format("unsupported model format_version {}; this build reads {}",
                                       version.dump(), kModelVersion));
  }
  SegmenterModel model;
  const nlohmann::json& config = Field(j, "config", file, "");
  if (!config.is_string()) throw ModelError(file, "field 'config': expected YAML text");
  model.config = core::LoadYamlString<SegmenterConfig>(config.get<std::string>(), file + " config");

  const nlohmann::json& scaling = Field(j, "scaling", file, "");
  for (const char* key : {"mean", "inv_std"}) {
    const nlohmann::json& v = Field(scaling, key, file, "scaling: ");
    if (!v.is_array() || v.size() != kNumFeatures) {
      throw ModelError(file, fmt::format("scaling: field '{}': expected {} numbers; got {}", key,
                                         kNumFeatures, v.dump()));
    }
    for (int c = 0; c < kNumFeatures; ++c) {
      if (!v[c].is_number()) {
        throw ModelError(file, fmt::format("scaling: field '{}'[{}]: expected a number", key, c));
      }
      (std::string(key) == "mean" ? model.scaling.mean : model.scaling.inv_std)[c] =
          v[c].get<double>();
    }
  }

  const nlohmann::json& nets = Field(j, "nets", file, "");
  if (!nets.is_array()) throw ModelError(file, "field 'nets': expected a list");
  const size_t expected_nets = IsBank(model.config.kind)
                                   ? trace::kNumBoKinds
                                   : (IsTrainedSegmenter(model.config.kind) ? 1 : 0);
  if (nets.size() != expected_nets) {
    throw ModelError(file, fmt::format("segmenter '{}' needs {} nets; the file has {}",
                                       model.config.kind, expected_nets, nets.size()));
  }
  for (size_t n = 0; n < nets.size(); ++n) {
    const std::string where = fmt::format("nets[{}]: ", n);
    TdnnShape s;
    s.delays = IntField(nets[n], "delays", file, where);
    s.hidden = IntField(nets[n], "hidden", file, where);
    s.outputs = IntField(nets[n], "outputs", file, where);
    const nlohmann::json& output = Field(nets[n], "output", file, where);
    if (output == "sigmoid") {
      s.output = TdnnOutput::kSigmoid;
    } else if (output == "softmax") {
      s.output = TdnnOutput::kSoftmax;
    } else {
      throw ModelError(file, fmt::format("{}field 'output': expected \"sigmoid\" or \"softmax\"; "
                                         "got {}",
                                         where, output.dump()));
    }
    s.window = WindowOf(model.config);  // the config's, for every net
    const bool bank = IsBank(model.config.kind);
    TdnnShape bank_shape = BankShape(trace::BoFromIndex(static_cast<int>(n)));
    bank_shape.window = s.window;
    if (bank && s != bank_shape) {
      const TdnnShape& e = bank_shape;
      throw ModelError(
          file, fmt::format("{}net '{}' has delays {}, hidden {}, outputs {}; the "
                            "bank (Table 1) needs delays {}, hidden {}, outputs 1",
                            where, trace::BoName(trace::BoFromIndex(static_cast<int>(n))), s.delays,
                            s.hidden, s.outputs, e.delays, e.hidden));
    }
    if (!bank && (s.output != TdnnOutput::kSoftmax || s.outputs != trace::kNumBoKinds)) {
      throw ModelError(file, where + "the multi-class net needs 5 softmax outputs");
    }
    Tdnn net(s);
    TdnnParams<float>& p = net.mutable_params();
    Eigen::MatrixXf m;
    ReadWeights(nets[n], "w1", s.hidden, s.window_size(), file, where, &p.w1);
    ReadWeights(nets[n], "b1", s.hidden, 1, file, where, &m);
    p.b1 = m.col(0);
    ReadWeights(nets[n], "w2", s.outputs, s.hidden, file, where, &p.w2);
    ReadWeights(nets[n], "b2", s.outputs, 1, file, where, &m);
    p.b2 = m.col(0);
    model.nets.push_back(std::move(net));
  }
  return model;
}

void SaveSegmenterModel(const SegmenterModel& model, const std::string& path) {
  core::WriteFileAtomically(path, FormatSegmenterModel(model));
}

SegmenterModel LoadSegmenterModel(const std::string& path) {
  return ParseSegmenterModel(core::ReadFile(path), path);
}

}  // namespace rpd::analysis
