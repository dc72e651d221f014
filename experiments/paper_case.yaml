# The main job: the seed's example end to end (Friedrich et al., section 4, Figures 6 and 10-13).
# A novice demonstrates paper_case on the simulated PUMA 260; the TDNN bank (Table 1's
# configuration, Viterbi decoding), trained once on 10 further demonstrations and cached, cuts the
# trace into BOs; the perfect oracle reviews them as the seed's user did (each correction an edit),
# answers the induction's questions, and the plan is executed through its VAL II program on the
# simulated PUMA in varied worlds, beside induction without dialog and direct repetition. The
# ground-truth segmentation is the labelled baseline of the segmentation step.
name: paper_case
description: the seed's example, demonstrated and executed on the simulated PUMA 260, segmented by the trained TDNN, induced with the perfect oracle
scenario: paper_case
seed: 1
trials: 20
demonstrations: {training: 10, test: 1, profile: novice}
segmenter: {kind: tdnn_viterbi}
review: {boundary_tolerance: 0.3}
oracle: {kind: perfect}
evaluation: {worlds: 10, select: greedy, simulate: true}
baselines: [full, no_dialog, direct_repetition]
sweep:
  segmenter.kind: [tdnn_viterbi, ground_truth]
report:
  headline: [induced, review_edits, review_time_s, success_rate_feasible, correct_refusal_rate,
             dialog_questions]
