# Success against oracle noise: the noisy oracle flips each answered item with probability p, drawn
# anew for every ask. With dialog.check_answers each answer is checked against the demonstration
# and the earlier answers first (framework/induction/answer_check.h): a failed check asks again
# with the reason, at most dialog.max_reasks (default 4) times, then the induction refuses, which
# counts as a failure in every feasible world. check_answers: false is the dialog without checks.
# A re-asked user revises the answer (oracle.reask: revise, the default: each wrong item corrected
# unless the user slips again); oracle.reask: redraw answers every re-ask anew.
name: oracle_noise
scenario: paper_case
seed: 3
trials: 10
demonstrations: {test: 1, profile: novice}
segmenter: {kind: ground_truth}
oracle: {kind: noisy}
evaluation: {worlds: 10, simulate: true}
baselines: [full]
report:
  headline: [success_rate_feasible, correct_refusal_rate, dialog_questions, dialog_reasks,
             dialog_refused]
sweep:
  oracle.error_rate: [0.0, 0.05, 0.1, 0.2, 0.3]
  dialog.check_answers: [false, true]
