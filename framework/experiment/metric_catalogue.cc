#include "framework/experiment/metric_catalogue.h"

#include <algorithm>
#include <cmath>

#include "framework/core/error.h"

namespace rpd::experiment {

const std::vector<MetricInfo>& MetricCatalogue() {
  using K = MetricKind;
  static const std::vector<MetricInfo> kCatalogue = {
      {"demonstrated", K::kRate, "", "demonstrated",
       "the trial's test demonstration completed on the simulated robot"},
      {"demonstration_attempts", K::kValue, "", "demo attempts",
       "demonstrations generated until one completed (at most kDemonstrationAttempts, 3)"},
      {"segmentation_frame_accuracy", K::kValue, "", "frame accuracy",
       "fraction of filtered samples the segmenter labelled right (trained segmenters)"},
      {"segmentation_exact", K::kRate, "", "exact segmentation",
       "the segmented BO sequence equals the true one"},
      {"segmentation_edit_score", K::kValue, "", "edit score",
       "segmental edit score of the BO sequence, 0 to 100"},
      {"review_edits", K::kValue, "", "review edits",
       "edits the segmentation review made (relabel, insert, delete, move a boundary)"},
      {"review_relabels", K::kValue, "", "relabels", "BOs the review gave another kind"},
      {"review_inserts", K::kValue, "", "inserts", "BOs the review inserted"},
      {"review_deletes", K::kValue, "", "deletes", "BOs the review deleted"},
      {"review_moves", K::kValue, "", "moves",
       "BO boundaries the review moved (beyond review.boundary_tolerance)"},
      {"review_time_s", K::kValue, "", "review time (s)",
       "seconds a person spends on the review (keystroke-level model, review.cost)"},
      {"review_residual_edits", K::kValue, "", "residual edits",
       "edits still needed after the review (errors it left)"},
      {"review_clean", K::kRate, "", "clean after review",
       "the reviewed BO sequence needs no further edit"},
      {"corrections_reviewed", K::kValue, "", "reviewed demos",
       "reviewed demonstrations in the segmenter's training set (corrections.reviewed, less "
       "those that failed or could not be segmented)"},
      {"corrections_retrained", K::kValue, "", "retrainings",
       "times the segmenter was retrained on reviewed demonstrations"},
      {"corrections_training", K::kValue, "", "training demos",
       "demonstrations the segmenter was trained on (ground truth and reviewed)"},
      {"corrections_edits_spent", K::kValue, "", "edits spent",
       "edits the reviews of the training set's reviewed demonstrations made"},
      {"corrections_review_time_s", K::kValue, "", "teaching time (s)",
       "seconds those reviews take a person (review.cost)"},
      {"induced", K::kRate, "", "induced", "induction returned a plan"},
      {"groups", K::kValue, "", "groups", "object groups of the demonstration"},
      {"groups_kept", K::kValue, "", "groups kept", "groups the plan keeps"},
      {"groups_conditioned", K::kValue, "", "branches", "groups kept under a branch condition"},
      {"groups_dropped", K::kValue, "", "groups dropped", "groups dropped as needless"},
      {"loops", K::kValue, "", "loops", "loops of the plan"},
      {"precondition_disjuncts", K::kValue, "", "disjuncts",
       "disjuncts of the plan's precondition"},
      {"reproduces_demonstration", K::kRate, "", "reproduces demo",
       "the plan, run on the demonstration's initial world, reaches its goal"},
      {"worlds", K::kValue, "", "worlds", "test worlds the system ran in"},
      {"worlds_feasible", K::kValue, "", "feasible worlds",
       "test worlds labelled feasible (the goal can be reached)"},
      {"worlds_infeasible", K::kValue, "", "infeasible worlds",
       "test worlds labelled infeasible (refusing is right)"},
      {"applicable_rate", K::kRate, "worlds", "applicable",
       "test worlds in which the system found an applicable plan"},
      {"success_rate", K::kRate, "worlds", "success", "test worlds whose goal was reached"},
      {"success_rate_feasible", K::kRate, "worlds_feasible", "success (feasible)",
       "feasible test worlds whose goal was reached"},
      {"correct_refusal_rate", K::kRate, "worlds_infeasible", "correct refusals",
       "infeasible test worlds the system refused"},
      {"needless_per_world", K::kValue, "", "needless/world",
       "needless manipulations executed per test world"},
      {"path_length_m", K::kValue, "", "path (m)",
       "tool path length of the successful executions, metres"},
      {"execution_time_s", K::kValue, "", "exec. time (s)",
       "simulated execution time of the successful executions, seconds"},
      {"dialog_questions", K::kValue, "", "questions", "questions the dialog asked"},
      {"dialog_items", K::kValue, "", "items", "items the user answered"},
      {"dialog_corrections", K::kValue, "", "corrections", "corrections the user made"},
      // one dialog_reasks_KIND per dialog::QuestionKindNames() entry (a new question kind adds
      // its own)
      {"dialog_reasks", K::kValue, "", "re-asks",
       "questions asked again because the answer failed its check (also in questions)"},
      {"dialog_reasks_segmentation", K::kValue, "", "re-asks (segm.)",
       "re-asks of the segmentation review"},
      {"dialog_reasks_intention", K::kValue, "", "re-asks (intention)",
       "re-asks of intention questions"},
      {"dialog_reasks_criterion", K::kValue, "", "re-asks (criterion)",
       "re-asks of object selection criterion questions"},
      {"dialog_reasks_loop", K::kValue, "", "re-asks (loop)", "re-asks of loop questions"},
      {"dialog_reasks_place", K::kValue, "", "re-asks (place)",
       "re-asks of place questions (none yet: no place check exists)"},
      {"dialog_refused", K::kRate, "", "dialog refused",
       "the induction refused: an answer still failed its check after the last re-ask"},
  };
  return kCatalogue;
}

std::vector<std::string> MetricNames() {
  std::vector<std::string> names;
  for (const MetricInfo& m : MetricCatalogue()) names.push_back(m.name);
  return names;
}

const MetricInfo* FindMetric(std::string_view name) {
  for (const MetricInfo& m : MetricCatalogue()) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

std::vector<std::string> DefaultHeadline(const std::vector<std::string>& recorded) {
  const auto has = [&](const char* name) {
    return std::find(recorded.begin(), recorded.end(), name) != recorded.end();
  };
  std::vector<std::string> out;
  for (const char* name : {"segmentation_frame_accuracy", "review_edits", "success_rate_feasible",
                           "correct_refusal_rate", "dialog_questions"}) {
    if (has(name)) out.push_back(name);
  }
  // results without any of them (a hand-made database): every recorded metric
  if (out.empty()) out = recorded;
  return out;
}

WilsonInterval Wilson95(double successes, double events) {
  RPD_DEMAND(events > 0.0, "Wilson95: events must be positive");
  RPD_DEMAND(successes >= 0.0 && successes <= events,
             "Wilson95: successes must lie in [0, events]");
  const double n = events;
  const double p = successes / n;
  const double z2 = kZ975 * kZ975;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = kZ975 / denominator * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  WilsonInterval w;
  // the bounds are exactly 0 and 1 at the ends (the formula gives them up to rounding)
  w.lo = successes == 0.0 ? 0.0 : std::clamp(centre - half, 0.0, p);
  w.hi = successes == events ? 1.0 : std::clamp(centre + half, p, 1.0);
  return w;
}

}  // namespace rpd::experiment
