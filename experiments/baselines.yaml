# Direct repetition, induction without dialog and the full system, on every scenario.
name: baselines
seed: 4
trials: 10
demonstrations: {test: 1, profile: novice}
segmenter: {kind: ground_truth}
oracle: {kind: perfect}
evaluation: {worlds: 10, simulate: true}
baselines: [full, no_dialog, direct_repetition]
sweep:
  scenario: [paper_case, sorting, stacking, pallet, kitting, clear_table]
