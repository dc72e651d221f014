"""Induction from Python: a Python Oracle subclass gives the seed's Figures 12 and 13 (compared
with the golden files tests/data/language/fig12_plan.plan and fig13_plan_pre.cond), registered
oracles by object and by name, segmenter input reviewed, answers checked, exceptions propagated."""

import sys

import pytest

import rpd


def golden_text(path):
    return "\n".join(l for l in path.read_text().splitlines() if not l.startswith("#")).strip()


@pytest.fixture(scope="module")
def example(source_dir):
    sys.path.insert(0, str(source_dir / "examples"))
    import python_oracle

    return python_oracle


def test_python_oracle_induces_figures_12_and_13(example, source_dir):
    scenario, result, oracle = example.induce_paper_case()
    assert result.ok, result.reason
    data = source_dir / "tests/data/language"
    fig12 = rpd.parse_plan_file((data / "fig12_plan.plan").read_text(), "fig12_plan.plan")
    golden = fig12.find("fig12")
    # Figure 12: the body OG1 ; if not space(...) then OG2 ; OG4, as the golden plan's body
    body = str(golden).split("body:")[1].split("}")[0]
    assert result.outline == " ".join(body.split())
    assert result.roles == ["intended", "conditioned", "superfluous", "intended"]
    # Figure 13: the golden condition, as a condition and as text (literal order included)
    fig13 = golden_text(data / "fig13_plan_pre.cond")
    assert result.precondition == rpd.parse_condition(fig13, "fig13_plan_pre.cond")
    assert result.precondition == golden.pre
    assert result.precondition_text == fig13
    # the Python oracle was asked: intention for every group, criteria for the kept ones
    kinds = [k for k, _ in oracle.asked]
    assert kinds.count("intention") == 4 and kinds.count("criterion") == 3
    assert kinds.count("place") == 3  # the kept groups' release places
    assert "segmentation" not in kinds  # the script's BOs are not reviewed
    assert result.cost.questions == len(oracle.asked)
    assert "python-intention" in result.transcript


def test_same_plan_as_the_perfect_oracle(example):
    scenario, python_result, _ = example.induce_paper_case()
    bos = rpd.ground_truth_from_scenario(scenario)
    by_name = rpd.induce(scenario, bos, "perfect")
    by_object = rpd.induce(scenario, bos, rpd.make_oracle("perfect", scenario))
    assert by_name.plans == by_object.plans
    assert python_result.precondition == by_name.precondition
    assert python_result.outline == by_name.outline


def test_delegating_oracle_and_segmentation_review(demonstration):
    scenario = rpd.load_scenario("paper_case")
    f = rpd.filter_trace(demonstration)
    model = rpd.train_segmenter(rpd.SegmenterConfig("ground_truth"), [f])
    bos = rpd.segment(model, f, demonstration).bos
    assert bos.from_segmenter()
    truth = rpd.review_items(rpd.ground_truth_from_trace(demonstration))
    perfect = rpd.make_oracle("perfect", scenario, ground_truth=truth)

    class Reviewer(rpd.Oracle):
        def __init__(self):
            super().__init__()
            self.reviewed = None

        def name(self):
            return "reviewer"

        def segmentation(self, q):
            self.reviewed = list(q.items)
            assert len(q.lines) == len(q.items)
            return perfect.segmentation(q)

        def intention(self, q):
            return perfect.intention(q)

        def criterion(self, q):
            return perfect.criterion(q)

        def loop(self, q):
            return perfect.loop(q)

    oracle = Reviewer()
    r = rpd.induce(scenario, bos, oracle, trace=demonstration)
    assert r.ok, r.reason
    assert oracle.reviewed is not None and len(oracle.reviewed) == len(bos)
    # the demonstrated places differ from the script's by a fraction of a millimetre
    assert r.outline.startswith("OG1 ; if not space(cylinder,(-70")
    assert r.outline.endswith(" then OG2 ; OG4")


def test_invalid_answers_and_exceptions():
    scenario = rpd.load_scenario("paper_case")
    bos = rpd.ground_truth_from_scenario(scenario)

    class Bad(rpd.Oracle):
        def name(self):
            return "bad"

        def segmentation(self, q):
            return rpd.SegmentationAnswer()

        def intention(self, q):
            return rpd.IntentionAnswer(selected=[len(q.atoms) + 5])

        def criterion(self, q):
            return rpd.CriterionAnswer()

        def loop(self, q):
            return rpd.LoopAnswer()

    with pytest.raises(rpd.DataError):
        rpd.induce(scenario, bos, Bad())

    class Raises(Bad):
        def intention(self, q):
            raise KeyError("the user walked away")

    with pytest.raises(KeyError, match="walked away"):
        rpd.induce(scenario, bos, Raises())

    class Incomplete(rpd.Oracle):
        def name(self):
            return "incomplete"

    with pytest.raises(RuntimeError, match="intention"):
        rpd.induce(scenario, bos, Incomplete())
