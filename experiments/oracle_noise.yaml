# Success against oracle noise: the noisy oracle flips each answered item with probability p.
name: oracle_noise
scenario: paper_case
seed: 3
trials: 10
demonstrations: {test: 1, profile: novice}
segmenter: {kind: ground_truth}
oracle: {kind: noisy}
evaluation: {worlds: 10, simulate: true}
baselines: [full]
sweep:
  oracle.error_rate: [0.0, 0.05, 0.1, 0.2, 0.3]
