# Every segmenter variant on paper_case and sorting (trained on 10 demonstrations, as the seed did).
name: segmenters
scenario: paper_case
seed: 2
trials: 3
demonstrations: {training: 10, test: 1, profile: novice}
segmenter: {kind: tdnn}
oracle: {kind: perfect}
evaluation: {worlds: 4, simulate: true}
baselines: [full]
sweep:
  scenario: [paper_case, sorting]
  segmenter.kind: [tdnn, tdnn_viterbi, tdnn_multiclass, foa, rules, ground_truth]
report: {group_by: [segmenter.kind, scenario]}
