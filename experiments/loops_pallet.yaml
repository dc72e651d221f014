# Loop induction: cubes into the slots of a pallet, demonstrated with three repetitions.
name: loops_pallet
scenario: pallet
seed: 5
trials: 3
demonstrations: {test: 1, profile: expert}
segmenter: {kind: ground_truth}
oracle: {kind: perfect}
dialog: {loops: true}
evaluation: {worlds: 8, simulate: false}
baselines: [full, no_dialog]
