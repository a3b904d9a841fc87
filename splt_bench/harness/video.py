"""``score --video N``: the first N evaluation episodes as animated GIFs beside the results.

Frames come from the task's renderer (``render_mode="rgb_array"``: highway-env's own for
highway tasks, a top-down matplotlib frame for the toy and SUMO tasks), one after the reset and
one after every step. Each episode's file, ``<results stem>.video-<seed>.gif``, is written
atomically (imageio) as soon as the episode ends, and its frames are then dropped.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from splt_bench.core.io import atomic_write


def video_path(results: Path, seed: int) -> Path:
    results = Path(results)
    return results.with_name(f"{results.stem}.video-{seed}.gif")


def write_gif(path: Path, frames: list[np.ndarray], fps: float) -> None:
    import imageio.v3 as iio

    atomic_write(Path(path), lambda tmp: iio.imwrite(tmp, np.stack(frames), extension=".gif",
                                                     duration=1000.0 / fps, loop=0))


class Filmer:
    """Collects the frames of the filmed episodes and writes each one when it ends."""

    def __init__(self, results: Path, seeds: list[int], fps: float) -> None:
        self.results, self.seeds, self.fps = Path(results), seeds, fps
        self.frames: dict[int, list[np.ndarray]] = {}

    def frame(self, k: int, t: int, image: np.ndarray) -> None:
        if t == 0 or k not in self.frames:
            self.frames[k] = []             # an episode run again starts over
        self.frames[k].append(image)

    def episode_done(self, k: int) -> None:
        frames = self.frames.pop(k, None)
        if frames:
            write_gif(video_path(self.results, self.seeds[k]), frames, self.fps)
