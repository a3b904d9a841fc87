"""``splt-bench export DIR --format minari``: a suite dataset as a Minari dataset.

Every episode becomes one Minari episode with its T + 1 observations, T actions, rewards,
terminations and truncations, and its reset seed. The dataset's environment is the task's
registered Gymnasium env, whose kwargs are JSON-safe (``{"task": id}``, plus
``task_options`` where the data were generated at another dial value), so
``dataset.recover_environment()`` gives back the right task, the test town included.

The dataset is built in a temporary folder beside its destination and moved into place whole;
an existing dataset of the same id is never overwritten.
"""

from __future__ import annotations

import dataclasses
import os
import shutil
import tempfile
import warnings
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from splt_bench.core.errors import OptionsError, SpltBenchError
from splt_bench.data.reader import OfflineDataset
from splt_bench.tasks.registry import get_spec


def default_id(dataset: OfflineDataset) -> str:
    """``splt-bench/<task>/<recipe>-v<version>``, e.g. ``splt-bench/brake-or-go-v1/idm-mix-v1``."""
    m = dataset.manifest
    return f"splt-bench/{dataset.task_id}/{m['dataset_name']}-v{m['dataset_version']}"


def minari_root(root: Path | None) -> Path:
    """Where Minari keeps datasets: ``root``, else $MINARI_DATASETS_PATH, else its default."""
    if root is not None:
        return Path(root)
    from minari.storage.datasets_root_dir import get_dataset_path

    return get_dataset_path()


@contextmanager
def _datasets_path(path: Path):
    old = os.environ.get("MINARI_DATASETS_PATH")
    os.environ["MINARI_DATASETS_PATH"] = str(path)
    try:
        yield
    finally:
        if old is None:
            os.environ.pop("MINARI_DATASETS_PATH", None)
        else:
            os.environ["MINARI_DATASETS_PATH"] = old


def env_spec(dataset: OfflineDataset):
    """The task's registered EnvSpec, with the dataset's task options in its kwargs."""
    import gymnasium as gym

    spec = get_spec(dataset.task_id)
    options = dataset.manifest["generator"].get("task_options") or {}
    kwargs: dict[str, Any] = {"task": spec.id, **({"task_options": options} if options else {})}
    return dataclasses.replace(gym.spec(spec.gym_id), kwargs=kwargs)


def export_minari(dataset: OfflineDataset, dataset_id: str | None = None,
                  root: Path | None = None, data_format: str = "arrow") -> Path:
    """Write ``dataset`` as a Minari dataset; returns its folder."""
    try:
        import minari
        from minari.data_collector import EpisodeBuffer
        from minari.dataset.minari_dataset import parse_dataset_id
    except ImportError:
        raise SpltBenchError("export --format minari needs Minari: pip install "
                             "'minari[arrow]'") from None
    dataset_id = dataset_id or default_id(dataset)
    try:
        namespace = parse_dataset_id(dataset_id)[0]
    except Exception as e:
        raise OptionsError(f"--id = {dataset_id!r} is not a Minari dataset id "
                           f"(NAMESPACE/NAME-vN): {e}") from None
    if data_format not in ("arrow", "hdf5"):
        raise OptionsError(f"--data-format = {data_format!r} should be 'arrow' or 'hdf5'")
    root = minari_root(root)
    final = root / dataset_id
    if final.exists():
        raise OptionsError(f"{final}: a Minari dataset '{dataset_id}' is already there "
                           "(choose another --id or remove it)")
    spec = get_spec(dataset.task_id)
    buffers = [EpisodeBuffer(id=k, seed=ep.seed, observations=ep.observations,
                             actions=ep.actions, rewards=ep.rewards,
                             terminations=[False] * (len(ep.rewards) - 1) + [ep.terminated],
                             truncations=[False] * (len(ep.rewards) - 1) + [ep.truncated])
               for k, ep in enumerate(dataset.episodes())]
    m, env = dataset.manifest, env_spec(dataset)
    root.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=".splt-bench-export-", dir=root))
    try:
        with _datasets_path(staging), warnings.catch_warnings():
            warnings.filterwarnings("ignore", message="`author_email` is set to None")
            minari.create_dataset_from_buffers(
                dataset_id, buffers, env=env, eval_env=env,
                author="splt-bench",
                algorithm_name=(
                    f"{m['generator']['recipe']['oracle']} oracle, recipe "
                    f"{m['dataset_name']} v{m['dataset_version']}"),
                code_permalink="splt-bench: " + m["command"],
                description=(f"{m['dataset_id']} of {spec.id} (splt-bench), exported from "
                             f"{dataset.path.name}. {spec.description.strip()}"),
                requirements=[f"splt-bench=={m['libraries']['splt-bench']}"],
                data_format=data_format)
        final.parent.mkdir(parents=True, exist_ok=True)
        os.replace(staging / dataset_id, final)
        if namespace is not None:
            with _datasets_path(root):
                from minari.namespace import create_namespace, list_local_namespaces

                if namespace not in list_local_namespaces():
                    create_namespace(namespace)
    except (ValueError, TypeError) as e:
        raise SpltBenchError(f"Minari export of {dataset.path} failed: {e}") from None
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    return final
