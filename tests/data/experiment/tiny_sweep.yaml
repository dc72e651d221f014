# Four trials over two cells, for the determinism tests (jobs, shards, MPI ranks).
name: tiny_sweep
scenario: paper_case
seed: 9
trials: 2
demonstrations: {test: 1, profile: expert}
segmenter: {kind: ground_truth}
oracle: {kind: noisy}
evaluation: {worlds: 2, simulate: false}
baselines: [full, no_dialog]
sweep:
  oracle.error_rate: [0.0, 0.2]
