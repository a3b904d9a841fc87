"""Rendering: every task's Gymnasium env gives RGB frames, and `score --video` writes GIFs."""

import gymnasium as gym
import numpy as np
import pytest
from PIL import Image

from splt_bench.core.errors import OptionsError
from splt_bench.harness.score import score
from splt_bench.tasks import list_tasks


@pytest.mark.parametrize("task", [s.id for s in list_tasks()])
def test_every_task_renders_rgb_frames_that_follow_the_episode(task):
    spec = next(s for s in list_tasks() if s.id == task)
    env = gym.make(spec.gym_id, render_mode="rgb_array")
    assert "rgb_array" in env.metadata["render_modes"]
    env.reset(seed=1)
    first = env.render()
    for _ in range(5):
        env.step(np.zeros(spec.action_dim, np.float32) + 0.5 * (np.arange(spec.action_dim) == 0))
    later = env.render()
    env.close()
    assert first.dtype == np.uint8 and first.ndim == 3 and first.shape[2] == 3
    assert first.shape == later.shape and first.std() > 0
    assert not np.array_equal(first, later)           # the scene moved
    assert gym.make(spec.gym_id).unwrapped.render() is None      # no render mode, no frame


def test_unknown_render_mode_is_refused():
    from splt_bench.tasks.brake_or_go import BrakeOrGoEnv

    with pytest.raises(ValueError, match="render_mode = 'ansi'"):
        BrakeOrGoEnv(render_mode="ansi")


def test_score_video_writes_one_gif_per_filmed_episode(tmp_path):
    out = tmp_path / "r.json"
    results = score("brake-or-go-v1", "autopilot", 3, out=out, progress=False, video=2)
    gifs = sorted(tmp_path.glob("r.video-*.gif"))
    assert [g.name for g in gifs] == ["r.video-0.gif", "r.video-1.gif"]
    for gif, episode in zip(gifs, results["episodes"], strict=False):
        with Image.open(gif) as image:
            assert image.n_frames == episode["length"] + 1      # the reset, then every step
    with pytest.raises(OptionsError, match="--video needs --out"):
        score("brake-or-go-v1", "autopilot", 1, progress=False, video=1)
