import pytest

from splt_bench.errors import SpecError, UnknownTaskError
from splt_bench.tasks import get_spec, list_tasks
from splt_bench.tasks.spec import load_spec

GOOD = (__import__("splt_bench.resources", fromlist=["x"]).tasks_dir()
        / "brake-or-go-v1.toml").read_text()


def write(tmp_path, text, name="brake-or-go-v1"):
    path = tmp_path / f"{name}.toml"
    path.write_text(text)
    return path


def test_every_spec_parses_with_disjoint_seeds():
    specs = list_tasks()
    assert "brake-or-go-v1" in [s.id for s in specs]
    for spec in specs:
        assert len(spec.eval_seeds) >= 1000
        ranges = list(spec.seeds.values())
        assert not any(a.overlaps(b) for i, a in enumerate(ranges) for b in ranges[i + 1:])
        assert len(spec.sha256) == 64


def test_toy_spec_values(toy_spec):
    assert toy_spec.gym_id == "splt_bench/BrakeOrGo-v1"
    assert (toy_spec.dt, toy_spec.max_steps) == (0.25, 40)
    assert toy_spec.params["stop_probability"] == 0.5


def test_overlapping_seed_ranges_are_rejected(tmp_path):
    text = GOOD.replace("tune = [1000, 2000]", "tune = [900, 2000]")
    with pytest.raises(SpecError, match=r"'seeds.eval' \[0, 1000\) and 'seeds.tune'.*overlap"):
        load_spec(write(tmp_path, text))


def test_too_few_eval_seeds_are_rejected(tmp_path):
    text = GOOD.replace("eval = [0, 1000]", "eval = [0, 999]")
    with pytest.raises(SpecError, match="at least 1000"):
        load_spec(write(tmp_path, text))


def test_missing_and_mistyped_fields_name_the_field(tmp_path):
    with pytest.raises(SpecError, match="missing field 'dt'"):
        load_spec(write(tmp_path, GOOD.replace("dt = 0.25", "")))
    with pytest.raises(SpecError, match="field 'max_steps' = '40' should be int"):
        load_spec(write(tmp_path, GOOD.replace("max_steps = 40", 'max_steps = "40"')))
    with pytest.raises(SpecError, match="does not match id"):
        load_spec(write(tmp_path, GOOD.replace("version = 1", "version = 2", 1)))


def test_unknown_task():
    with pytest.raises(UnknownTaskError, match="unknown task 'nope-v1'.*brake-or-go-v1"):
        get_spec("nope-v1")
