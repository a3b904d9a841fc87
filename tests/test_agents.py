import textwrap

import numpy as np
import pytest

from splt_bench.errors import AgentSpecError
from splt_bench.harness.loader import load_agent, parse_value
from splt_bench.harness.score import score

AGENTS = '''
import time
import numpy as np

class Brake:
    def reset(self, task, seed):
        self.seed = seed
    def act(self, observation):
        return np.array([-1.0], np.float32), {"predicted_return": 60.0}

def good(scale=1.0):
    return Brake()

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
            time.sleep(5)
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
    gap = np.mean([60.0 - e["return"] for e in eps])
    assert results["summary"]["optimism_gap"]["mean"] == pytest.approx(gap)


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
    ("raise", "agent raised RuntimeError: model exploded at step 2"),
    ("nan", "agent returned a bad action: action is not finite: [nan] at step 2"),
    ("shape", "agent returned a bad action: action has shape (3,), expected (1,) at step 2"),
    ("text", "agent returned a bad action: action has dtype <U4, expected a float array"),
    ("hang", "agent timed out: step took longer than 0.2 s at step 2"),
])
def test_bad_agent_fails_its_episodes_and_the_run_goes_on(agents_module, mode, reason):
    results = score("brake-or-go-v1", f"{agents_module}:bad:mode={mode}", 4, progress=False,
                    step_timeout=0.2)
    eps = results["episodes"]
    failed = [e for e in eps if e["failure"]]
    assert [e["seed"] for e in failed] == [0, 2]                # even seeds fail
    assert all(e["failure"].startswith(reason) for e in failed)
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
    assert all(e["failure"] == "agent reset failed: KeyError: 'no map'"
               for e in results["episodes"])


def test_progress_counts_every_episode_once(agents_module, toy_spec):
    from splt_bench.rollout import run_episodes

    counted = []
    loaded = load_agent(f"{agents_module}:bad:mode=raise", toy_spec)
    records = run_episodes(toy_spec, loaded.agent, [0, 1, 2, 3], on_done=counted.append)
    assert sum(counted) == len(records) == 4
    assert len(counted) > 1                     # reported as episodes end, not once at the end
