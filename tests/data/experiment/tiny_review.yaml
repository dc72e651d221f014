# A tiny end-to-end experiment for tests/integration/rpd_run_review_test.cmake: a heuristic and a
# (briefly) trained segmenter, each reviewed by the perfect oracle.
name: tiny_review
scenario: paper_case
seed: 3
trials: 1
demonstrations: {training: 2, test: 1, profile: expert}
segmenter: {kind: rules, epochs_scale: 0.001}
oracle: {kind: perfect}
review: {boundary_tolerance: 0.3}
evaluation: {worlds: 1, simulate: false}
baselines: [full]
sweep:
  segmenter.kind: [rules, tdnn_multiclass]
report:
  group_by: [segmenter.kind]
  headline: [review_edits, review_time_s, review_residual_edits, review_clean]
