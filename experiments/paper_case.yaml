# The main job: the seed's example end to end (Friedrich et al., section 4, Figures 6 and 10-13).
# A novice demonstrates paper_case on the simulated PUMA 260; the ground-truth segmentation goes to
# the induction, the perfect oracle answers the dialogs as the seed's user did, and the plan is
# compared with induction without dialog and with direct repetition.
name: paper_case
description: the seed's example, demonstrated on the simulated PUMA 260, induced with the perfect oracle
scenario: paper_case
seed: 1
trials: 20
demonstrations: {test: 1, profile: novice}
segmenter: {kind: ground_truth}
oracle: {kind: perfect}
evaluation: {worlds: 10, select: greedy, simulate: true}
baselines: [full, no_dialog, direct_repetition]
