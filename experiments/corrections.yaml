# Learning from corrections (the seed's section 3.1; issue 15 item 4): the TDNN bank starts from
# one ground-truth demonstration; each trial then has a person (the perfect oracle) review a
# stream of further novice demonstrations, each segmented by the model of the moment and
# corrected with the fewest edits, and the bank is retrained on the reviewed sequences (what the
# review produced, not ground truth) after every one of them. The learning curve: the review's
# edits and the frame accuracy on the trial's held-out test demonstration after 0, 1, 2, 5, 10
# and 20 reviewed demonstrations, for tdnn and tdnn_viterbi, on paper_case and sorting. Trial T
# reviews the same stream in every cell, so the cells share their models (cached by the hash of
# the training data, reviewed labels included): the 20-demonstration cell retrains nothing the
# others trained. A fifth of Table 1's epochs keeps the 20 retrainings per stream affordable.
# Plans run on the simulated PUMA like the rest of the suite (2 worlds per trial: the curve is
# about segmentation; success is a cross-check).
name: corrections
scenario: paper_case
seed: 5
trials: 10
demonstrations: {training: 1, test: 1, profile: novice}
segmenter: {kind: tdnn, epochs_scale: 0.2}
oracle: {kind: perfect}
review: {boundary_tolerance: 0.3}
corrections: {retrain_every: 1}
evaluation: {worlds: 2, simulate: true}
baselines: [full]
sweep:
  corrections.reviewed: [0, 1, 2, 5, 10, 20]
  segmenter.kind: [tdnn, tdnn_viterbi]
  scenario: [paper_case, sorting]
report:
  group_by: [corrections.reviewed, segmenter.kind, scenario]
  headline: [review_edits, segmentation_frame_accuracy, review_time_s, corrections_reviewed,
             corrections_edits_spent]
