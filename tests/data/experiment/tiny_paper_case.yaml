# A tiny end-to-end experiment for tests/integration/rpd_run_test.cmake.
name: tiny_paper_case
scenario: paper_case
seed: 1
trials: 1
demonstrations: {test: 1, profile: expert}
segmenter: {kind: ground_truth}
oracle: {kind: perfect}
evaluation: {worlds: 2, simulate: false}
baselines: [full]
report: {headline: [induced, groups_dropped, groups_conditioned, precondition_disjuncts]}
