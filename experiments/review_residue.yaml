# What residual segmentation errors do to the plan: the noisy oracle overlooks each wrong item of
# the segmentation review at its error rate (and flips the dialog's other answers as often), on
# 20 held-out demonstrations of paper_case per cell, for a good and a poor segmenter. The review's
# residue (review_residual_edits, review_clean) beside induction and success.
name: review_residue
scenario: paper_case
seed: 4
trials: 20
demonstrations: {training: 10, test: 1, profile: novice}
segmenter: {kind: tdnn_viterbi}
oracle: {kind: noisy, error_rate: 0.1}
review: {boundary_tolerance: 0.3}
evaluation: {worlds: 4, simulate: true}
baselines: [full]
sweep:
  segmenter.kind: [tdnn_viterbi, rules]
  oracle.error_rate: [0.0, 0.1, 0.3]
report:
  group_by: [segmenter.kind, oracle.error_rate]
  headline: [review_edits, review_residual_edits, review_clean, induced, success_rate_feasible]
