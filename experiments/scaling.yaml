# Cost as the demonstrations grow: training set size of the TDNN bank (learning curve) and
# demonstrator profile.
name: scaling
scenario: paper_case
seed: 6
trials: 2
demonstrations: {training: 2, test: 1, profile: novice}
segmenter: {kind: tdnn, epochs_scale: 0.1}
oracle: {kind: perfect}
evaluation: {worlds: 2, simulate: true}
baselines: [full]
sweep:
  demonstrations.training: [2, 5, 10]
