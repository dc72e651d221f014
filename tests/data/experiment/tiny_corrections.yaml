# A tiny end-to-end experiment for tests/integration/rpd_run_corrections_test.cmake: the learning
# curve of experiments/corrections.yaml on a minimal setting (one trial, a briefly trained bank,
# retrained after each of two reviewed demonstrations).
name: tiny_corrections
scenario: paper_case
seed: 3
trials: 1
demonstrations: {training: 1, test: 1, profile: expert}
segmenter: {kind: tdnn, epochs_scale: 0.01}
oracle: {kind: perfect}
review: {boundary_tolerance: 0.3}
corrections: {retrain_every: 1}
evaluation: {worlds: 1, simulate: false}
baselines: [full]
sweep:
  corrections.reviewed: [0, 1, 2]
report:
  group_by: [corrections.reviewed]
  headline: [review_edits, segmentation_frame_accuracy, corrections_reviewed]
