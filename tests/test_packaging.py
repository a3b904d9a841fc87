import subprocess
import sys
import zipfile

import pytest


@pytest.mark.slow
def test_wheel_carries_task_specs_and_dataset_cards(tmp_path):
    root = __import__("pathlib").Path(__file__).resolve().parent.parent
    subprocess.run([sys.executable, "-m", "pip", "wheel", str(root), "--no-deps",
                    "--no-build-isolation", "-q", "-w", str(tmp_path)], check=True)
    wheel = next(tmp_path.glob("splt_bench-*.whl"))
    names = zipfile.ZipFile(wheel).namelist()
    for spec in (root / "tasks").glob("*.toml"):
        assert f"splt_bench/_specs/tasks/{spec.name}" in names
    assert "splt_bench/_specs/datasets/brake-or-go-v1/idm-mix-v1/manifest.json" in names
    assert "splt_bench/harness/results.schema.json" in names
    for actor in (root / "splt_bench" / "reference_models" / "oracles").rglob("*.safetensors"):
        assert actor.relative_to(root).as_posix() in names      # the MuJoCo oracles


def test_resources_resolve():
    from splt_bench.core.resources import datasets_dir, tasks_dir

    assert (tasks_dir() / "brake-or-go-v1.toml").is_file()
    assert (datasets_dir() / "brake-or-go-v1" / "idm-mix-v1" / "manifest.json").is_file()
