#!/usr/bin/env python3
"""A person's intention written in Python answers the induction's dialog for the seed's example.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python_oracle.py [KB_DIR]

The demonstration is the paper_case script's (the seed's Figure 6 task); the oracle below is a
plain Python class (no C++ oracle behind it) that knows what the user wanted: the two cylinders
in shelves 9 and 10 (the seed's Figure 11), from wherever they stand on the tray (their start
positions become variables: Figure 13). It prints the plan (Figure 12), its precondition
(Figure 13) and the dialog's cost, then executes the plan in three test worlds. With KB_DIR the
plan is also stored there, ready for `rpd execute --plan KB_DIR`.
"""

import sys

import rpd

# the seed's Figure 11: what the user intended
GOAL = {
    "position(cyl1,(-68 240 530))", "in(cyl1,shelf9)", "type(cyl1,cylinder)",
    "position(cyl2,(-70 180 530))", "in(cyl2,shelf10)", "type(cyl2,cylinder)",
}
# objects that may be taken from anywhere on their support: their start positions become variables
ANYWHERE = {"cyl1", "cyl2"}


class PaperCaseIntention(rpd.Oracle):
    """Answers the four question types from GOAL and ANYWHERE; records what it was asked."""

    def __init__(self):
        super().__init__()
        self.asked = []

    def name(self):
        return "python-intention"

    def segmentation(self, question):
        # the BOs come from the script: nothing to correct
        self.asked.append(("segmentation", len(question.items)))
        return rpd.SegmentationAnswer(accept=True)

    def intention(self, question):
        self.asked.append(("intention", question.group_name))
        selected = [i for i, atom in enumerate(question.atoms) if str(atom) in GOAL]
        return rpd.IntentionAnswer(selected=selected)

    def criterion(self, question):
        self.asked.append(("criterion", question.group_name))
        keep, variables = [], []
        constants = [str(c) for c in question.constants]
        for i, literal in enumerate(question.literals):
            if literal.predicate in ("on", "in", "type"):
                keep.append(i)
            elif literal.predicate == "position":
                if question.object in ANYWHERE:
                    where = str(literal.args[1])
                    if where in constants:
                        k = constants.index(where)
                        variables.append(rpd.VariableChoice(k, question.suggested_names[k]))
                else:
                    keep.append(i)
            # sensor literals (grip_counts, grip_frame) go: any cylinder of that type will do
        return rpd.CriterionAnswer(keep=keep, variables=variables)

    def loop(self, question):
        self.asked.append(("loop", tuple(question.group_names)))
        return rpd.LoopAnswer(accept=False)

    def place(self, question):
        # the cylinders' exact points; cub1 only has to leave shelf10: anywhere free on the tray
        self.asked.append(("place", question.group_name))
        kinds = [m.kind for m in question.options]
        if question.object == "cub1" and "free" in kinds:
            return rpd.PlaceAnswer(kinds.index("free"))
        return rpd.PlaceAnswer(0)


def induce_paper_case():
    """(scenario, Induction, oracle) of the paper_case script answered by PaperCaseIntention."""
    scenario = rpd.load_scenario("paper_case")
    oracle = PaperCaseIntention()
    result = rpd.induce(scenario, rpd.ground_truth_from_scenario(scenario), oracle)
    return scenario, result, oracle


def main(argv):
    scenario, result, oracle = induce_paper_case()
    if not result.ok:
        print(f"no plan: {result.reason}", file=sys.stderr)
        return 1
    print("plan (Figure 12):\n  " + result.outline)
    print("precondition (Figure 13):\n  " + result.precondition.multiline("  "))
    print(f"roles: {', '.join(result.roles)}")
    cost = result.cost
    print(f"dialog ({oracle.name()}): {cost.questions} questions, {cost.items_answered} items "
          f"answered, {cost.corrections} corrections")
    plan = result.executable()
    goal = rpd.task_goal(scenario)
    worlds = rpd.draw_test_worlds(scenario, 3, seed=1)
    metrics, outcomes = rpd.evaluate(plan, worlds, goal)
    for world, outcome in zip(worlds, outcomes):
        print(f"{world.name} (feasible: {world.feasible}): {outcome.outcome} {outcome.reason}")
    print(f"succeeded in {metrics.succeeded} of {metrics.worlds} worlds")
    if len(argv) > 1:
        result.store(argv[1])
        print(f"stored in {argv[1]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
