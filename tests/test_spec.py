import pytest

from splt_bench.core.errors import SpecError, UnknownTaskError
from splt_bench.tasks import get_spec, list_tasks
from splt_bench.tasks.spec import load_spec

GOOD = (__import__("splt_bench.core.resources", fromlist=["x"]).tasks_dir()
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


FEATURES = """
[observation]
features = [
  { name = "ego_x", unit = "m" }, { name = "ego_v", unit = "m/s" },
  { name = "lead_x", unit = "m" }, { name = "lead_v", unit = "m/s" },
]

[models.splt]
n_w = 1
"""


def test_v1_specs_declare_features_and_model_defaults_beside_them():
    for spec in list_tasks():           # later versions and newer tasks carry them inline
        assert len(spec.features) == spec.obs_dim
        assert spec.declared_inline == (spec.version > 1 or spec.is_control)
    toy = get_spec("brake-or-go-v1")
    assert [f.name for f in toy.features] == ["ego_x", "ego_v", "lead_x", "lead_v"]
    assert toy.feature("lead_v") == 3 and toy.model_defaults["splt"]["history"] == 5
    assert get_spec("highway-leaderboard-v1").feature("FL.present") == 35
    with pytest.raises(SpecError, match="no feature 'gap'"):
        toy.feature("gap")


def test_a_spec_may_declare_its_observation_itself(tmp_path):
    spec = load_spec(write(tmp_path, GOOD + FEATURES))
    assert spec.declared_inline and spec.feature("lead_x") == 2
    assert spec.model_defaults == {"splt": {"n_w": 1}}
    (tmp_path / "declared").mkdir()
    (tmp_path / "declared" / "brake-or-go-v1.toml").write_text(FEATURES)
    with pytest.raises(SpecError, match="declares its observation and models itself"):
        load_spec(write(tmp_path, GOOD + FEATURES))


@pytest.mark.parametrize("change, match", [
    (lambda t: t.replace('{ name = "lead_v", unit = "m/s" },', ""),
     "3 features for obs_dim = 4"),
    (lambda t: t.replace('"lead_v"', '"ego_x"'), "'ego_x' appears twice"),
    (lambda t: t.replace('"ego_v", unit = "m/s"', '"ego_v", unit = 1'),
     r"'observation.features\[1\].unit' = 1 should be str"),
])
def test_bad_feature_declarations_name_the_field(tmp_path, change, match):
    with pytest.raises(SpecError, match=match):
        load_spec(write(tmp_path, GOOD + change(FEATURES)))
