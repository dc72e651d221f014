#pragma once

// Segmenters: the seed's TDNN bank and its variants, chosen by name with typed, documented options
// (SegmenterConfig; `rpd list segmenters` prints SegmenterRegistry()).
//
//   tdnn             the seed: one sigmoid TDNN per BO with Table 1's hidden units, delays and
//                    epochs (times epochs_scale); per vector the BO with the highest activation;
//                    then PostProcessLabels (the BO-graph heuristics)
//   tdnn_viterbi     the same nets; decoding by ViterbiDecode over the BO graph with log-scores
//                    log(a_k / sum_j a_j)
//   tdnn_multiclass  one TDNN with five softmax outputs (hidden, delays, epochs options); argmax
//                    then PostProcessLabels
//   foa              Etar's focus of attention: vectors within vicinity_m (default three inches)
//                    of an object position of the initial world are attended; everything between
//                    two vicinities is one transfer; inside a vicinity: before the first gripper
//                    event approach, the gripper-event vectors grip (closing) / ungrip (opening),
//                    after them depart (without an event: approach down to the lowest point, then
//                    depart); then PostProcessLabels
//   rules            per vector: gripper event -> grip / ungrip; else dz < -vertical_ratio * dist
//   ->
//                    approach, dz > vertical_ratio * dist -> depart, else transfer (a vector that
//                    does not move keeps the previous label); then PostProcessLabels
//   ground_truth     the trace's own labels (the upper bound); fails on a trace without labels
//
// A trained segmenter is a SegmenterModel (config + feature scaling + nets), saved as a versioned
// JSON file; the untrained kinds save their config only, so every kind segments from a model file.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "framework/analysis/bo_sequence.h"
#include "framework/analysis/features.h"
#include "framework/analysis/filter.h"
#include "framework/analysis/tdnn.h"
#include "framework/core/yaml_archive.h"

namespace rpd::analysis {

/// Options of every segmenter kind (which ones apply to which kind: SegmenterRegistry()).
struct SegmenterConfig {
  std::string kind = "tdnn";
  FilterOptions filter;
  // training (tdnn, tdnn_viterbi, tdnn_multiclass)
  double epochs_scale = 1.0;
  std::string optimizer = "backprop";
  double learning_rate = 0.5;
  double momentum = 0.9;
  std::uint64_t seed = 1;
  /// The TDNNs' input window (framework/analysis/tdnn.h): "centred" or "causal" (the seed's
  /// delayed inputs).
  std::string window = "centred";
  // tdnn_multiclass architecture
  int hidden = 16;
  int delays = 15;
  int epochs = 12000;
  // decoding
  int min_run = 2;
  double switch_penalty = 0.0;
  // foa
  double vicinity_m = 0.0762;
  // rules
  double vertical_ratio = 0.7;

  template <class Archive>
  void Serialize(Archive* a) {
    using core::Doc;
    using core::OneOf;
    using core::Range;
    a->Visit("kind", &kind,
             OneOf{{"tdnn", "tdnn_viterbi", "tdnn_multiclass", "foa", "rules", "ground_truth"}},
             Doc{"segmenter variant"});
    a->Visit("filter", &filter, Doc{"filter applied before segmentation (and training)"});
    a->Visit("epochs_scale", &epochs_scale, Range{1e-5, 100.0},
             Doc{"factor on the training epochs (Table 1's for the bank)"});
    a->Visit("optimizer", &optimizer, OneOf{{"backprop", "lbfgs"}},
             Doc{"backpropagation with momentum, or NLopt L-BFGS (epochs = max evaluations)"});
    a->Visit("learning_rate", &learning_rate, Range{1e-6, 100.0}, Doc{"backprop learning rate"});
    a->Visit("momentum", &momentum, Range{0.0, 0.999}, Doc{"backprop momentum"});
    a->Visit("seed", &seed, Doc{"seed of the weight initialization"});
    a->Visit("window", &window, OneOf{{"centred", "causal"}},
             Doc{"TDNN input window: centred on the frame, or causal (the frame and the past "
                 "only, as the seed's delayed inputs)"});
    a->Visit("hidden", &hidden, Range{1, 1024}, Doc{"tdnn_multiclass hidden units"});
    a->Visit("delays", &delays, Range{1, 128}, Doc{"tdnn_multiclass time delays on layer 1"});
    a->Visit("epochs", &epochs, Range{1, 1e8}, Doc{"tdnn_multiclass training epochs"});
    a->Visit("min_run", &min_run, Range{1, 100},
             Doc{"post-processing: shorter runs between two equal runs are absorbed, vectors"});
    a->Visit("switch_penalty", &switch_penalty, Range{0.0, 1e6},
             Doc{"tdnn_viterbi: log-score cost of every BO change"});
    a->Visit("vicinity_m", &vicinity_m, Range{1e-4, 10.0},
             Doc{"foa: radius of an object's vicinity, metres (three inches)"});
    a->Visit("vertical_ratio", &vertical_ratio, Range{0.0, 1.0},
             Doc{"rules: |dz| / distance above which a step is an approach or depart"});
  }
};

/// The TdnnWindow `config.window` names.
TdnnWindow WindowOf(const SegmenterConfig& config);

/// A segmenter kind as `rpd list segmenters` shows it.
struct SegmenterInfo {
  std::string name;
  std::string help;
  bool trained = false;
  /// The options that apply, with type, default, bounds and help (from SegmenterConfig).
  std::vector<core::FieldDescription> options;
};

/// Every segmenter kind, in a fixed order.
const std::vector<SegmenterInfo>& SegmenterRegistry();
/// Whether segmenter `kind` is trained (its registry entry says so; false for an unknown kind).
bool IsTrainedSegmenter(std::string_view kind);

/// Text listing of the registry (name, help, then one indented line per option).
std::string FormatSegmenterList();

/// Table 1 shape of the bank net for `kind`.
TdnnShape BankShape(trace::BoKind kind);
/// Table 1 training epochs of the bank net for `kind`.
int BankEpochs(trace::BoKind kind);

/// A segmenter ready to run: config plus, for the TDNN kinds, the scaling and the nets (five in
/// BoIndex order for the bank, one for tdnn_multiclass).
struct SegmenterModel {
  SegmenterConfig config;
  FeatureScaling scaling;
  std::vector<Tdnn> nets;
};

/// Training progress: (epochs done, epochs total) over all nets.
using TrainProgress = std::function<void(long done, long total)>;

/// Trains the segmenter `config.kind` on filtered traces with labels (the untrained kinds just
/// keep the config). Throws DataError when a training trace has no labels or there is no vector
/// at all, ConfigError for an unknown kind.
SegmenterModel TrainSegmenter(const SegmenterConfig& config,
                              const std::vector<FilteredTrace>& training,
                              const TrainProgress& progress = {});

/// What a segmenter needs besides the trace.
struct SegmentContext {
  /// Object positions of the initial world, metres (foa only).
  std::vector<Eigen::Vector3d> object_positions;
};

/// The outcome of segmenting one trace: a value, also when it fails ("not segmentable").
struct SegmentationResult {
  bool ok = false;
  std::string reason;  // why it failed (empty when ok)
  std::vector<BoSegment> segments;
  std::vector<trace::BoKind> labels;  // per filtered vector
  /// N x 5 activations (columns in BoIndex order) for the TDNN kinds; empty otherwise.
  Eigen::MatrixXd activations;
  /// The segments as the BO sequence the induction takes (InstantiateSegments), source
  /// "segmenter KIND"; its origin (trace file, scenario, rate) is the caller's to set
  /// (trace::SetTraceOrigin), as is the model in the source.
  trace::BoSequence bos;
};

/// Segments a filtered trace. Fails (ok = false) on an empty trace, for ground_truth without
/// labels, for foa without object positions.
SegmentationResult Segment(const SegmenterModel& model, const FilteredTrace& filtered,
                           const SegmentContext& context = {});

/// N x 5 activations of the bank (model kind tdnn / tdnn_viterbi) or the multi-class net.
Eigen::MatrixXd ComputeActivations(const SegmenterModel& model, const FeatureMatrix& features);

/// The per-vector labels of the foa and rules heuristics, before post-processing.
std::vector<trace::BoKind> FoaLabels(const FilteredTrace& filtered,
                                     const std::vector<Eigen::Vector3d>& objects,
                                     double vicinity_m);
std::vector<trace::BoKind> RuleLabels(const FilteredTrace& filtered, double vertical_ratio);

/// Model files: JSON {"format": "rpd-segmenter-model", "format_version": 1, "config": YAML text,
/// "scaling": {"mean", "inv_std"}, "nets": [{"delays", "hidden", "outputs", "output", "w1", "b1",
/// "w2", "b2"}]}, weights column-major.
std::string FormatSegmenterModel(const SegmenterModel& model);
/// Parses a model; `file_name` names it in messages. Throws ParseError for invalid JSON, a wrong
/// format or version, a missing or mistyped field, or weights whose count does not match the
/// declared shape; ConfigError for an invalid config.
SegmenterModel ParseSegmenterModel(const std::string& text, const std::string& file_name);
void SaveSegmenterModel(const SegmenterModel& model, const std::string& path);
SegmenterModel LoadSegmenterModel(const std::string& path);

}  // namespace rpd::analysis
