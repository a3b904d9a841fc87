"""The leaderboard page in a real browser: every table renders and sorting works."""

import os
import re
import shutil
import subprocess

import pytest

from splt_bench.harness.leaderboard import publish
from splt_bench.harness.score import score

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


def dump_dom(url: str, tmp_path) -> str:
    if CHROMIUM is None:
        if os.environ.get("SPLT_BENCH_REQUIRE_CHROMIUM"):
            pytest.fail("chromium is required here (SPLT_BENCH_REQUIRE_CHROMIUM is set)")
        pytest.skip("headless Chromium not found: `apt-get install chromium` to run this test")
    out = subprocess.run(
        [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
         "--no-first-run", "--disable-background-networking", "--disable-component-update",
         "--disable-sync", f"--user-data-dir={tmp_path / 'profile'}",
         "--virtual-time-budget=2000", "--dump-dom", url],
        capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr[-2000:]
    return out.stdout


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    root = tmp_path_factory.mktemp("page")
    for name, agent in [("idm", "autopilot:z_p=0.4"), ("go", "constant:action=1.0"),
                        ("mix", "autopilot"), ("rnd", "random")]:
        score("brake-or-go-v1", agent, 10, out=root / "results" / f"{name}.json",
              progress=False)
    publish([root / "results"], root)
    return root / "index.html"


def column(dom: str, task: str, index: int) -> list[str]:
    table = re.search(rf"<table class=\"board\" data-task=\"{task}\">(.*?)</table>", dom, re.S)
    assert table, f"table {task} did not render"
    rows = re.findall(r"<tr>(.*?)</tr>", table.group(1).split("<tbody>")[1], re.S)
    return [re.findall(r"<td[^>]*data-v=\"([^\"]*)\"", row)[index] for row in rows]


def test_page_renders_every_table_in_the_default_order(page, tmp_path):
    dom = dump_dom(page.as_uri(), tmp_path)
    assert dom.count("<table class=\"board\"") == 1 and "id=\"definitions\"" in dom
    returns = [float(v) for v in column(dom, "brake-or-go-v1", 3)]   # headline: return
    assert len(returns) == 4 and returns == sorted(returns, reverse=True)


@pytest.mark.parametrize("index, descending", [(3, False), (4, True), (0, False)])
def test_sorting_by_a_column(page, tmp_path, index, descending):
    suffix = "" if descending else ":asc"
    dom = dump_dom(f"{page.as_uri()}#sort=brake-or-go-v1:{index}{suffix}", tmp_path)
    values = column(dom, "brake-or-go-v1", index)
    key = (lambda v: v) if index == 0 else float
    assert [key(v) for v in values] == sorted(map(key, values), reverse=descending)
    assert len(values) == 4
