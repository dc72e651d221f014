"""Plans executed in worlds from Python: the induced plan, a knowledge base, direct repetition."""

import pytest

import rpd

OUTCOMES = {"succeeded", "not_applicable", "ik_unreachable", "collision", "grip_missed",
            "object_dropped", "goal_not_reached", "simulation_failed"}


@pytest.fixture(scope="module")
def induced():
    scenario = rpd.load_scenario("paper_case")
    bos = rpd.ground_truth_from_scenario(scenario)
    return scenario, bos, rpd.induce(scenario, bos, "perfect")


def test_execute_in_the_initial_world(induced):
    scenario, bos, result = induced
    goal = rpd.task_goal(scenario)
    out = rpd.execute(result.executable(), scenario.world, goal)
    assert out.outcome == "succeeded" and out.succeeded and out.applicable
    assert out.groups == 3 and out.path_length > 0
    assert "MOVE" in out.valii().upper()
    again = rpd.execute([result.executable()], scenario.world, goal)
    assert again.path_length == out.path_length
    direct = rpd.execute_direct_repetition(bos, scenario.world, goal)
    assert direct.outcome == "succeeded"


def test_evaluate_in_test_worlds_and_knowledge_base(induced, tmp_path):
    scenario, _, result = induced
    goal = rpd.task_goal(scenario)
    worlds = rpd.draw_test_worlds(scenario, 4, 11)
    assert [w.name for w in worlds] == ["world0", "world1", "world2", "world3"]
    metrics, outcomes = rpd.evaluate(result.executable(), worlds, goal)
    assert metrics.worlds == 4 and len(outcomes) == 4
    assert {o.outcome for o in outcomes} <= OUTCOMES
    # the aggregate is the outcomes counted
    assert metrics.succeeded == sum(o.succeeded for o in outcomes)
    assert metrics.refused == sum(o.outcome == "not_applicable" for o in outcomes)
    assert sum(metrics.outcomes.values()) == 4
    # stored in a knowledge base and loaded back: the same outcomes
    result.store(str(tmp_path / "kb"))
    plans = rpd.load_plans(str(tmp_path / "kb"))
    assert [p.name for p in plans] == ["paper_case"]
    again, outcomes2 = rpd.evaluate(plans, worlds, goal)
    assert [o.outcome for o in outcomes2] == [o.outcome for o in outcomes]
    with pytest.raises(rpd.ConfigError, match="greedy"):
        rpd.execute(plans, scenario.world, goal, select="best")
