"""nocrash-*-v2: the reference's speed mapping (under 5 km/h is a full brake) and data autopilots
that stop for every red or yellow light they can still stop before."""

import dataclasses

import numpy as np
import pytest

from splt_bench.core.errors import SpecError
from splt_bench.oracles.nocrash import autopilot
from splt_bench.tasks import get_spec
from splt_bench.tasks.nocrash.sim import NoCrashSim

V1, V2 = "nocrash-train-v1", "nocrash-train-v2"


def observation(spec, **values):
    """One observation row with every feature named; the rest at "nothing in range"."""
    p = spec.params
    row = {"heading_error": 0.0, "lane_offset": 0.0, "speed": 0.0,
           "leader_gap": p["sensing_range_m"], "leader_speed": p["max_speed"],
           "red_light_distance": p["sensing_range_m"]} | values
    obs = np.zeros((1, spec.obs_dim), np.float32)
    for name, value in row.items():
        obs[0, spec.feature(name)] = value
    return obs


def target_speed(spec, obs, aggressiveness):
    policy = autopilot(spec, aggressiveness=aggressiveness)
    policy.reset_batch(spec, [0])
    a = policy.act_batch(obs, np.ones(1, bool)).actions[0, 0]
    return (a + 1) / 2 * spec.params["max_speed"]


@pytest.mark.parametrize("g", [0.0, 0.5, 1.0])
def test_v2_autopilot_stays_stopped_at_a_red_light_the_v1_one_runs(g):
    """Creeping up to the line at 2.5 m/s, 2.1 m short: v1's "can I stop 2 m before the line"
    test says no and it drives on (the v1 data's red-light runs); v2 can stop, and does."""
    v1, v2 = get_spec(V1), get_spec(V2)
    near = {"speed": 2.5, "red_light_distance": 2.1}
    assert target_speed(v1, observation(v1, **near), g) > 5.0
    assert target_speed(v2, observation(v2, **near), g) < v2.params["full_brake_below"]
    stopped = {"speed": 0.0, "red_light_distance": 0.3}
    assert target_speed(v2, observation(v2, **stopped), g) == 0.0


def test_v2_autopilot_drives_through_a_light_it_cannot_stop_before():
    spec = get_spec(V2)
    fast = {"speed": 11.0, "red_light_distance": 5.0}    # needs 13.4 m at 4.5 m/s^2
    assert target_speed(spec, observation(spec, **fast), 0.5) > 8.0
    far = {"speed": 11.0, "red_light_distance": 40.0}
    assert target_speed(spec, observation(spec, **far), 0.5) < 11.0


def test_an_unknown_autopilot_family_is_one_line():
    spec = get_spec(V2)
    bad = dataclasses.replace(spec, params={**spec.params, "autopilot": "fast"})
    with pytest.raises(SpecError, match="params.autopilot = 'fast'"):
        autopilot(bad)


@pytest.mark.parametrize("task, moves", [(V1, True), (V2, False)])
def test_target_speeds_under_5_kmh_are_a_full_brake_on_v2(task, moves):
    spec = get_spec(task)
    crawl = 2 * 1.2 / spec.params["max_speed"] - 1        # a 1.2 m/s target
    sim = NoCrashSim(spec)
    try:
        sim.reset(3, 0)
        start = sim.s
        for _ in range(25):
            result = sim.step(np.array([crawl, 0.0]))
        assert (result.speed > 1.0) == moves
        assert (sim.s - start > 3.0) == moves
    finally:
        sim.close()
