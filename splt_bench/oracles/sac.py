"""Train a MuJoCo task's oracle with stable-baselines3's SAC; keep only safetensors and JSON.

``train_sac(env_id, seed, steps, out)`` runs SB3's SAC (its defaults, with RL Zoo's 10,000 random
warm-up steps for MuJoCo) on one Gymnasium environment and writes, under ``out``:

    actor-<steps>.safetensors  the deterministic actor at each evaluation point (small)
    curve.json                 env steps, wall time and evaluation return at each point
    state/                     everything needed to resume: networks, optimisers, entropy
                               coefficient and RNG states (safetensors + JSON) and the replay
                               buffer (``.npz``, read with ``allow_pickle=False``)

SB3's own ``save`` writes pickles; nothing here calls it, and the suite never loads SB3 files.
Every evaluation point ends the running episode (its last transition stays in the buffer, not
terminal, as for a time limit) and the next chunk starts a fresh one. So a killed run that
resumes from ``state/`` (``resume=True``: networks, optimisers, entropy coefficient, buffer and
every RNG, the training env's included) continues exactly as the uninterrupted run would
(checked by ``tests/test_mujoco.py``).

Generation needs none of this: :mod:`splt_bench.oracles.mujoco` reads the actor files with torch.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import torch
from safetensors import SafetensorError
from safetensors.torch import load_file, save_file

from splt_bench.core.errors import SpltBenchError
from splt_bench.core.io import atomic_write, atomic_write_json, exclusive, read_json
from splt_bench.tasks.mujoco import quiet_mujoco

LEARNING_STARTS = 10_000   # RL Zoo's MuJoCo setting; SB3's default is 100
EVAL_EPISODES = 5
BUFFER_KEYS = ("observations", "next_observations", "actions", "rewards", "dones", "timeouts")


def actor_tensors(model) -> dict[str, torch.Tensor]:
    """The deterministic actor's weights: ``latent_pi.{0,2}`` (ReLU MLP) and ``mu``."""
    sd = model.actor.state_dict()
    return {k: v.detach().clone().contiguous() for k, v in sd.items()
            if k.startswith(("latent_pi.", "mu."))}


def _evaluate(model, env_id: str, seed: int, episodes: int) -> float:
    import gymnasium as gym

    env = gym.make(env_id)
    returns = []
    try:
        for i in range(episodes):
            obs, _ = env.reset(seed=seed + i)
            done, total = False, 0.0
            while not done:
                action, _ = model.predict(obs, deterministic=True)
                obs, r, term, trunc, _ = env.step(action)
                total += float(r)
                done = term or trunc
            returns.append(total)
    finally:
        env.close()
    return float(np.mean(returns))


def _flat_optimiser(prefix: str, opt: torch.optim.Optimizer, tensors: dict, meta: dict) -> None:
    sd = opt.state_dict()
    for idx, state in sd["state"].items():
        for name, value in state.items():
            tensors[f"{prefix}/{idx}/{name}"] = torch.as_tensor(value).clone().contiguous()
    meta[prefix] = sd["param_groups"]


def _load_optimiser(prefix: str, opt: torch.optim.Optimizer, tensors: dict, meta: dict) -> None:
    state: dict[int, dict] = {}
    for key, value in tensors.items():
        if key.startswith(prefix + "/"):
            _, idx, name = key.split("/")
            state.setdefault(int(idx), {})[name] = value
    opt.load_state_dict({"state": state, "param_groups": meta[prefix]})


def _save_state(model, out: Path, curve: list) -> None:
    tensors = {f"policy/{k}": v.clone().contiguous() for k, v in model.policy.state_dict().items()}
    tensors["log_ent_coef"] = model.log_ent_coef.detach().clone()
    tensors["torch_rng"] = torch.get_rng_state()
    meta: dict = {}
    _flat_optimiser("actor_opt", model.actor.optimizer, tensors, meta)
    _flat_optimiser("critic_opt", model.critic.optimizer, tensors, meta)
    _flat_optimiser("ent_opt", model.ent_coef_optimizer, tensors, meta)
    np_state = np.random.get_state()
    rb = model.replay_buffer
    n = rb.buffer_size if rb.full else rb.pos
    meta.update(num_timesteps=model.num_timesteps, n_updates=model._n_updates,
                episode_num=model._episode_num, rb_pos=rb.pos, rb_full=bool(rb.full),
                np_rng=[np_state[0], np_state[1].tolist(), *map(float, np_state[2:])],
                space_rng=model.action_space.np_random.bit_generator.state,
                env_rng=model.env.envs[0].unwrapped.np_random.bit_generator.state, curve=curve)
    state = out / "state"

    def write_buffer(tmp: Path) -> None:
        with open(tmp, "wb") as f:
            np.savez(f, **{k: getattr(rb, k)[:n] for k in BUFFER_KEYS})

    atomic_write(state / "buffer.npz", write_buffer)
    atomic_write(state / "tensors.safetensors", lambda tmp: save_file(tensors, str(tmp)))
    atomic_write_json(state / "meta.json", meta)


def _load_state(model, out: Path) -> list:
    state = out / "state"
    meta = read_json(state / "meta.json", "SAC resume state")
    tensors = load_file(str(state / "tensors.safetensors"))
    model.policy.load_state_dict({k[len("policy/"):]: v for k, v in tensors.items()
                                  if k.startswith("policy/")})
    with torch.no_grad():
        model.log_ent_coef.copy_(tensors["log_ent_coef"])
    _load_optimiser("actor_opt", model.actor.optimizer, tensors, meta)
    _load_optimiser("critic_opt", model.critic.optimizer, tensors, meta)
    _load_optimiser("ent_opt", model.ent_coef_optimizer, tensors, meta)
    torch.set_rng_state(tensors["torch_rng"])
    kind, keys, pos, has_gauss, gauss = meta["np_rng"]
    np.random.set_state((kind, np.asarray(keys, np.uint32), int(pos), int(has_gauss), gauss))
    model.action_space.np_random.bit_generator.state = meta["space_rng"]
    model.env._reset_seeds()      # no re-seeding at the next reset: the saved stream goes on
    model.env.envs[0].unwrapped.np_random.bit_generator.state = meta["env_rng"]
    rb = model.replay_buffer
    with np.load(state / "buffer.npz", allow_pickle=False) as data:
        for k in BUFFER_KEYS:
            getattr(rb, k)[: len(data[k])] = data[k]
    rb.pos, rb.full = int(meta["rb_pos"]), bool(meta["rb_full"])
    model.num_timesteps, model._n_updates = int(meta["num_timesteps"]), int(meta["n_updates"])
    model._episode_num = int(meta["episode_num"])
    return list(meta["curve"])


def train_sac(env_id: str, seed: int, steps: int, out: Path, eval_every: int = 10_000,
              eval_seed: int = 0, resume: bool = False, learning_starts: int = LEARNING_STARTS,
              log=print) -> list[dict]:
    """Train SAC for ``steps`` env steps; an actor file and a curve point every ``eval_every``."""
    try:
        import stable_baselines3  # noqa: F401
    except ImportError as e:  # pragma: no cover - depends on the optional extra
        raise SpltBenchError(f"train-oracle needs stable-baselines3 ({e}); "
                             "pip install 'splt-bench[oracles]'") from None
    out = Path(out)
    with exclusive(out, "oracle run"):
        return _run(env_id, seed, steps, out, eval_every, eval_seed, resume, learning_starts,
                    log)


def _run(env_id: str, seed: int, steps: int, out: Path, eval_every: int, eval_seed: int,
         resume: bool, learning_starts: int, log) -> list[dict]:
    """The run itself, with ``out`` locked by :func:`train_sac`."""
    import gymnasium as gym
    from stable_baselines3 import SAC

    quiet_mujoco()
    torch.set_num_threads(1)
    env = gym.make(env_id)
    model = SAC("MlpPolicy", env, seed=seed, learning_starts=learning_starts, device="cpu",
                verbose=0)
    curve: list[dict] = []
    if resume and (out / "state" / "meta.json").exists():
        try:
            curve = _load_state(model, out)
        except (KeyError, ValueError, TypeError, RuntimeError, OSError, SafetensorError) as e:
            raise SpltBenchError(f"{out / 'state'}: not a resumable SAC state "
                                 f"({type(e).__name__}: {str(e)[:200]}); remove the folder "
                                 "to start over") from None
        log(f"resumed {env_id} seed {seed} at {model.num_timesteps} steps")
    wall = curve[-1]["wall_s"] if curve else 0.0
    while model.num_timesteps < steps:
        start, t0 = model.num_timesteps, time.perf_counter()
        chunk = min(eval_every - start % eval_every, steps - start)
        model._last_obs = None    # each chunk starts a fresh episode (see the module notes)
        model.learn(chunk, reset_num_timesteps=False, progress_bar=False)
        wall += time.perf_counter() - t0
        ret = _evaluate(model, env_id, eval_seed, EVAL_EPISODES)
        n = model.num_timesteps
        curve.append({"steps": n, "wall_s": round(wall, 1), "eval_return": round(ret, 2)})
        atomic_write(out / f"actor-{n}.safetensors",
                     lambda tmp: save_file(actor_tensors(model), str(tmp)))
        atomic_write_json(out / "curve.json", {"env_id": env_id, "seed": seed, "curve": curve})
        _save_state(model, out, curve)
        rate = (n - start) / max(time.perf_counter() - t0, 1e-9)
        eta = (steps - n) / max(rate, 1e-9)
        log(f"{env_id} seed {seed}: {n}/{steps} steps, eval return {ret:.1f}, "
            f"{rate:.1f} steps/s, ETA {eta / 60:.0f} min")
    env.close()
    return curve


if __name__ == "__main__":  # pragma: no cover - a development entry; the CLI is train-oracle
    import sys

    env_id, seed, steps, out = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), Path(sys.argv[4])
    train_sac(env_id, seed, steps, out, resume=True, log=lambda m: print(m, flush=True))
