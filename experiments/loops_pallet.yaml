# Loop induction: cubes into the slots of a pallet, demonstrated with three repetitions.
name: loops_pallet
scenario: pallet
seed: 5
trials: 10
demonstrations: {test: 1, profile: expert}
segmenter: {kind: ground_truth}
oracle: {kind: perfect}
dialog: {loops: true}
evaluation: {worlds: 10, simulate: true}
baselines: [full, no_dialog]
