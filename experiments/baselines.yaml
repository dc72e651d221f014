# Direct repetition, induction without dialog and the full system, on every scenario: the real
# system (the trained TDNN bank with the edit-based review, plans run on the simulated PUMA).
name: baselines
seed: 4
trials: 10
demonstrations: {training: 10, test: 1, profile: novice}
segmenter: {kind: tdnn_viterbi}
oracle: {kind: perfect}
review: {boundary_tolerance: 0.3}
evaluation: {worlds: 10, simulate: true}
baselines: [full, no_dialog, direct_repetition]
sweep:
  scenario: [paper_case, sorting, stacking, pallet, kitting, clear_table]
