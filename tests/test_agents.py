import json
import textwrap

import numpy as np
import pytest

from splt_bench.agents.loader import parse_value
from splt_bench.core.errors import AgentSpecError
from splt_bench.harness.isolation import load_agent
from splt_bench.harness.score import score

AGENTS = '''
import os
import sys
import time
import numpy as np

class HangArray:
    def __array__(self, dtype=None, copy=None):
        time.sleep(30)

class BeforeCrash:
    """Always accelerates, and raises one step before the crash."""
    def reset(self, task, seed):
        pass
    def act(self, observation):
        ego_x, ego_v, lead_x, lead_v = observation
        if lead_x - ego_x - 0.25 * (ego_v + 0.25 - lead_v) <= 5.5:
            raise RuntimeError("bail out")
        return np.array([1.0])

def before_crash():
    return BeforeCrash()

class BadSlot:
    batched = True
    def reset_batch(self, task, seeds):
        self.n = len(seeds)
    def act_batch(self, observations, live):
        from splt_bench.core.agents import BatchAction
        return BatchAction(np.zeros((self.n, 1)), failures={999: "x"})

def bad_slot():
    return BadSlot()

class Infinite:
    def reset(self, task, seed):
        pass
    def act(self, observation):
        return np.array([0.0]), {"predicted_return": float("inf")}

def infinite():
    return Infinite()

class Brake:
    def reset(self, task, seed):
        self.seed = seed
    def act(self, observation):
        return np.array([-1.0], np.float32), {"predicted_return": 60.0}

def good(scale=1.0):
    return Brake()

class NextReward:
    prediction_terms = {"discount": 0.9, "horizon": 1}    # claims: the next reward only
    def reset(self, task, seed):
        self.t = 0
    def act(self, observation):
        self.t += 1
        return np.array([-1.0]), {"predicted_return": 2.0, "trace": {"step_no": self.t}}

def next_reward():
    return NextReward()

class BadTerms(NextReward):
    prediction_terms = {"discount": 2.0}

def bad_terms():
    return BadTerms()

def bad_trace():
    agent = NextReward()
    agent.act = lambda observation: (np.array([0.0]), {"trace": {"Bad Name": 1.0}})
    return agent

class Bad:
    def __init__(self, mode):
        self.mode = mode
    def reset(self, task, seed):
        self.seed, self.t = seed, 0
    def act(self, observation):
        self.t += 1
        if self.seed % 2 == 1 or self.t < 3:     # odd seeds are fine
            return np.array([0.0])
        if self.mode == "raise":
            raise RuntimeError("model exploded")
        if self.mode == "nan":
            return np.array([np.nan])
        if self.mode == "shape":
            return np.zeros(3)
        if self.mode == "text":
            return "left"
        if self.mode == "hang":
            time.sleep(30)
        if self.mode == "exit":
            sys.exit(0)
        if self.mode == "hard_exit":
            os._exit(3)
        if self.mode == "gil":
            while True:
                pass
        if self.mode == "array_hang":
            return HangArray()
        if self.mode == "big":
            return np.array([5.0])
        return np.array([0.0])

def bad(mode="raise"):
    return Bad(mode)

def not_an_agent():
    return 42

def broken_reset():
    class A:
        def reset(self, task, seed):
            raise KeyError("no map")
        def act(self, observation):
            return np.zeros(1)
    return A()
'''


@pytest.fixture
def agents_module(tmp_path, monkeypatch):
    (tmp_path / "my_agents.py").write_text(textwrap.dedent(AGENTS))
    monkeypatch.syspath_prepend(str(tmp_path))
    return "my_agents"


def test_parse_value():
    assert parse_value("0.4") == 0.4 and parse_value("3") == 3 and parse_value("true") is True
    assert parse_value("1,-0.5") == [1, -0.5] and parse_value("min") == "min"


def test_builtin_agents(toy_spec):
    loaded = load_agent("autopilot:z_p=0.4", toy_spec)
    assert (loaded.source, loaded.name, loaded.params) == ("builtin", "autopilot", {"z_p": 0.4})
    assert load_agent("constant:action=1.0", toy_spec).label == "constant:action=1.0"
    with pytest.raises(AgentSpecError, match="unknown parameter 'zp' .*known: z_p, noise"):
        load_agent("autopilot:zp=0.4", toy_spec)
    with pytest.raises(AgentSpecError, match="should have 1 values"):
        load_agent("constant:action=1,2", toy_spec)
    with pytest.raises(AgentSpecError, match="unknown agent 'nope'"):
        load_agent("nope", toy_spec)
    with pytest.raises(AgentSpecError, match="parameter 'z_p' should be key=value"):
        load_agent("autopilot:z_p", toy_spec)


def test_random_agent_is_seeded():
    a = score("brake-or-go-v1", "random", 10, progress=False)["episodes"]
    b = score("brake-or-go-v1", "random", 10, progress=False)["episodes"]
    assert [e["return"] for e in a] == [e["return"] for e in b]


def test_factory_agent_and_optimism_gap(agents_module):
    results = score("brake-or-go-v1", f"{agents_module}:good:scale=2", 6, progress=False)
    assert results["agent"]["source"] == "factory"
    assert results["agent"]["params"] == {"scale": 2}
    eps = results["episodes"]
    assert all(e["predicted_return"] == 60.0 for e in eps)
    # no declared terms: the undiscounted return-to-go, at every decision
    assert results["prediction_terms"] == {"discount": 1.0, "horizon": None, "bootstrap": False}
    assert all(e["prediction"]["decisions"] == e["length"] for e in eps)
    assert all(e["prediction"]["realised_mean"] != e["reward_sum"] for e in eps
               if e["length"] > 1)


def test_declared_terms_and_trace_cross_the_worker(agents_module, tmp_path):
    from splt_bench.harness.results import load_results
    from splt_bench.harness.trace import read_trace

    out = tmp_path / "r.json"
    results = score("brake-or-go-v1", f"{agents_module}:next_reward", 4, progress=False,
                    out=out, trace=True)
    assert results["prediction_terms"] == {"discount": 0.9, "horizon": 1, "bootstrap": False}
    eps = results["episodes"]
    # horizon 1: the realised counterpart of each decision is that step's reward
    for e in eps:
        assert e["prediction"]["realised_mean"] == pytest.approx(e["reward_sum"] / e["length"])
        assert e["trace"]["step_no"] == {"decisions": e["length"],
                                         "mean": pytest.approx((e["length"] + 1) / 2)}
    decisions = sum(e["length"] for e in eps)
    gap = sum(e["length"] * 2.0 - e["reward_sum"] for e in eps) / decisions
    assert results["summary"]["optimism_gap"]["mean"] == pytest.approx(gap)
    rows = read_trace(out, load_results(out))
    assert len(rows["step"]) == decisions == results["trace_file"]["rows"]
    assert np.all(rows["predicted"] == 2.0) and np.all(rows["step_no"] == rows["step"] + 1)


@pytest.mark.parametrize("factory, reason", [
    ("bad_terms", "prediction_terms discount = 2.0 should be in (0, 1]"),
    ("bad_trace", "trace name 'Bad Name' should be"),
])
def test_bad_terms_or_trace_fail_the_episodes(agents_module, factory, reason):
    results = score("brake-or-go-v1", f"{agents_module}:{factory}", 2, progress=False)
    assert all(reason in e["failure"]["reason"] for e in results["episodes"])


@pytest.mark.parametrize("spec, match", [
    ("missing_module_xyz:make", "cannot import module 'missing_module_xyz'"),
    ("{m}:nothing", "has no callable 'nothing'"),
    ("{m}:not_an_agent", "factory returned int, which has no reset"),
    ("{m}:bad:colour=red", "unknown parameter 'colour' .*known: mode"),
])
def test_factory_errors(agents_module, toy_spec, spec, match):
    with pytest.raises(AgentSpecError, match=match):
        load_agent(spec.format(m=agents_module), toy_spec)


@pytest.mark.parametrize("mode, reason", [
    ("raise", "agent raised RuntimeError: model exploded"),
    ("nan", "agent returned a bad action: action is not finite: [nan]"),
    ("shape", "agent returned a bad action: action has shape (3,), expected (1,)"),
    ("text", "agent returned a bad action: action has dtype <U4, expected a float array"),
    ("hang", "agent timed out: no answer in 0.5 s"),
    ("exit", "agent raised SystemExit (sys.exit(0))"),
    ("hard_exit", "agent worker exited with code 3"),
    ("gil", "agent timed out: no answer in 0.5 s"),
    ("array_hang", "agent timed out: no answer in 0.5 s"),
])
def test_bad_agent_fails_its_episodes_and_the_run_goes_on(agents_module, mode, reason):
    results = score("brake-or-go-v1", f"{agents_module}:bad:mode={mode}", 4, progress=False,
                    step_timeout=0.5)
    eps = results["episodes"]
    failed = [e for e in eps if e["failure"]]
    assert [e["seed"] for e in failed] == [0, 2]                # even seeds fail
    assert all(e["failure"] == {"reason": reason, "step": 2, "source": "agent"}
               for e in failed)
    assert all(e["collisions"] == 1 and e["driving_score"] == 0.0 for e in failed)
    assert all(e["failure"] is None and e["length"] > 2 for e in eps if e["seed"] % 2)
    assert all(not e["success"] and e["length"] == 2 for e in failed)
    assert results["summary"]["failures"]["count"] == 2


def test_out_of_space_actions_are_clipped_and_counted(agents_module):
    results = score("brake-or-go-v1", f"{agents_module}:bad:mode=big", 2, progress=False)
    even = results["episodes"][0]
    assert even["failure"] is None and even["clipped_actions"] > 0
    assert results["summary"]["clipped_actions"] == even["clipped_actions"]


def test_agent_reset_failure(agents_module):
    results = score("brake-or-go-v1", f"{agents_module}:broken_reset", 2, progress=False)
    assert all(e["failure"]["reason"] == "agent reset failed: KeyError: 'no map'"
               for e in results["episodes"])


def test_failing_before_the_crash_scores_no_better_than_crashing(agents_module):
    """The agent that raises one step before the crash may not beat always-accelerate."""
    dodge = score("brake-or-go-v1", f"{agents_module}:before_crash", 20, progress=False)
    honest = score("brake-or-go-v1", "constant:action=1.0", 20, progress=False)
    d, h = dodge["summary"], honest["summary"]
    assert d["failures"]["count"] == 10
    for key in ("return", "success_rate", "route_completion", "driving_score"):
        assert d[key]["mean"] <= h[key]["mean"], key
    for key in ("collisions_per_km", "infractions_per_km"):
        assert d[key]["mean"] >= h[key]["mean"], key


def test_batched_agent_with_a_bad_output_fails_its_episodes(agents_module):
    results = score("brake-or-go-v1", f"{agents_module}:bad_slot", 3, progress=False)
    assert all("is not a slot in [0, 3)" in e["failure"]["reason"] for e in results["episodes"])


def test_non_finite_predicted_return_fails_the_episode(agents_module):
    results = score("brake-or-go-v1", f"{agents_module}:infinite", 2, progress=False)
    assert all(e["failure"]["reason"] == "agent returned a bad predicted_return: inf"
               for e in results["episodes"])


@pytest.mark.parametrize("spec, match", [
    ("splt-toy-reference:horizon=0", "horizon = 0 should be an integer in"),
    ("splt-toy-reference:history=0", "history = 0 should be an integer in"),
    ("autopilot:z_p=nan", "z_p = nan is not a finite number"),
    ("autopilot:noise=-1", "noise = -1 should be a number in"),
])
def test_agent_options_have_ranges(toy_spec, spec, match):
    with pytest.raises(AgentSpecError, match=match):
        load_agent(spec, toy_spec)


@pytest.mark.parametrize("kw, match", [
    ({"step_timeout": 0}, "--step-timeout = 0"), ({"step_timeout": -1}, "--step-timeout"),
    ({"step_timeout": float("inf")}, "--step-timeout"),
    ({"step_timeout": float("nan")}, "--step-timeout"), ({"batch_size": 0}, "--batch-size"),
])
def test_run_options_have_ranges(kw, match):
    from splt_bench.core.errors import OptionsError

    with pytest.raises(OptionsError, match=match):
        score("brake-or-go-v1", "random", 2, progress=False, **kw)


def test_interrupted_run_keeps_finished_episodes(tmp_path, monkeypatch):
    import splt_bench.harness.score as score_module
    from splt_bench.harness.results import read_results

    real = score_module.run_episodes

    def interrupted(*args, on_record, **kw):
        spec, agent, seeds, options = args
        real(spec, agent, seeds[:3], options[:3], on_record=on_record, **kw)
        raise KeyboardInterrupt

    monkeypatch.setattr(score_module, "run_episodes", interrupted)
    out = tmp_path / "r.json"
    with pytest.raises(KeyboardInterrupt):
        score("brake-or-go-v1", "random", 10, out=out, progress=False)
    results = read_results(out)
    assert results["complete"] is False and results["eval_seeds"] == [0, 1, 2]


def test_progress_counts_every_episode_once(agents_module, toy_spec):
    from splt_bench.rollout import run_episodes

    counted = []
    loaded = load_agent(f"{agents_module}:bad:mode=raise", toy_spec)
    records = run_episodes(toy_spec, loaded.agent, [0, 1, 2, 3], on_done=counted.append)
    assert sum(counted) == len(records) == 4
    assert len(counted) > 1                     # reported as episodes end, not once at the end


def test_trace_file_is_checked_and_diagnosed(agents_module, tmp_path):
    from splt_bench.core.errors import ResultsError
    from splt_bench.harness.diagnose import diagnose
    from splt_bench.harness.trace import trace_path

    out = tmp_path / "r.json"
    score("brake-or-go-v1", f"{agents_module}:next_reward", 3, progress=False, out=out,
          trace=True)
    rows = diagnose([out], tmp_path)
    assert rows[0]["traced"] and rows[0]["decisions"] == sum(
        e["length"] for e in json.loads(out.read_text())["episodes"])
    assert rows[0]["trace"]["step_no"] > 1
    assert (tmp_path / "diagnose.png").read_bytes()[:4] == b"\x89PNG"
    assert "step_no" in (tmp_path / "diagnose.md").read_text()
    trace = trace_path(out)
    trace.write_bytes(trace.read_bytes() + b"x")                       # tampered
    with pytest.raises(ResultsError, match="sha256 does not match"):
        diagnose([out])
    trace.unlink()
    with pytest.raises(ResultsError, match="trace file not found"):
        diagnose([out])
