# Every segmenter variant on paper_case and sorting (trained on 10 demonstrations, as the seed did),
# each reviewed by a person (the perfect oracle: the fewest edits within review.boundary_tolerance)
# on 20 held-out demonstrations per scenario and segmenter (one per trial; the training
# demonstrations have their own seeds): how many corrections each segmenter costs, and how long
# they take (review.cost, the keystroke-level model).
name: segmenters
scenario: paper_case
seed: 2
trials: 20
demonstrations: {training: 10, test: 1, profile: novice}
segmenter: {kind: tdnn}
oracle: {kind: perfect}
review: {boundary_tolerance: 0.3}
evaluation: {worlds: 4, simulate: true}
baselines: [full]
sweep:
  scenario: [paper_case, sorting]
  segmenter.kind: [tdnn, tdnn_viterbi, tdnn_multiclass, foa, rules, ground_truth]
report:
  group_by: [segmenter.kind, scenario]
  headline: [segmentation_frame_accuracy, review_edits, review_time_s, review_clean,
             success_rate_feasible]
