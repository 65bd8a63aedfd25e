"""The work of a search, estimated before it starts, and an ETA that holds (issue 18, case 9).

`--samples 1000000000` started silently and would have run for days; the ETA said 12 min
for a search that took 29 s (the first step, set-up plus the whole sampling stage, was
taken for the time of every step). Now a short calibration estimates the search, the
estimate is printed, a search beyond an hour needs --yes, and the ETA is measured on the
steps after the first.
"""

from __future__ import annotations

import io
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

import placement
from placement.api import check_options
from placement.cli import progress as progress_module
from placement.cli.progress import ASK_BEYOND, Progress, estimate_search, search_budget
from placement.errors import UsageError

ROOT = Path(__file__).resolve().parents[1]
CUT = ROOT / "scenes" / "cut_contour_puma560.yaml"
ENV = {**os.environ, "PYTHONPATH": str(ROOT), "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}


def test_a_search_of_days_is_refused_before_it_starts(tmp_path):
    """`--samples 1000000000`: exit 2 within seconds, one line with the estimate and the
    fix (--yes), nothing written (before, the process ran on; the timeout fails it)."""
    scene = tmp_path / "cut.yaml"
    scene.write_text(CUT.read_text().replace("../models/", f"{ROOT}/models/"))
    before = scene.read_bytes()
    t0 = time.monotonic()
    proc = subprocess.run(
        [sys.executable, "-m", "placement.cli", "optimize", str(scene), "--samples",
         "1000000000", "--result", str(tmp_path / "r.json")],
        cwd=tmp_path, env=ENV, capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert proc.returncode == 2, proc.stderr
    lines = [ln for ln in proc.stderr.strip().splitlines() if ln.startswith("placement:")]
    assert lines[0].startswith("placement: estimate: the search about ")
    assert "1,000,000,000 candidates" in lines[0]
    assert "the search is estimated at" in lines[1] and "fix: pass --yes" in lines[1]
    assert time.monotonic() - t0 < 100
    assert scene.read_bytes() == before and not (tmp_path / "r.json").exists()


def test_a_quiet_small_search_is_not_calibrated_and_a_long_one_is():
    """The calibration costs a second: a quiet run whose budget cannot reach an hour even
    at 0.1 s per candidate skips it; a long budget is calibrated even when quiet."""
    scene = placement.load_scene(CUT)
    small = check_options(scene, samples=500, starts=2, local_iterations=5)
    assert sum(search_budget(small, 3)) == 500 + 2 * 5 * 7
    assert estimate_search(scene, small, "batched", quiet=True) is None
    huge = check_options(scene, samples=10**9)
    with pytest.raises(UsageError, match="--samples / --starts"):
        estimate_search(scene, huge, "batched", quiet=True)
    est = estimate_search(scene, huge, "batched", quiet=True, yes=True)
    assert est is not None and est.seconds > ASK_BEYOND and est.samples == 10**9


def test_the_eta_ignores_the_long_first_step(monkeypatch):
    """The old ETA took the first step (9.4 s of set-up and sampling) for the rate of
    every step: 30 steps left gave 143 s where 13 s remained. The rate of the steps after
    the first gives 13 s; before a second step the estimate's remainder is shown."""
    now = [0.0]
    monkeypatch.setattr(progress_module.time, "monotonic", lambda: now[0])
    bar = Progress(31, "gen", stream=io.StringIO(), interval=1e9, estimate=25.0)
    assert bar.eta() == 25.0
    now[0] = 9.4
    bar.update(1)
    assert bar.eta() == pytest.approx(25.0 - 9.4)
    now[0] = 9.85
    bar.update(2)
    assert bar.eta() == pytest.approx(0.45 * 29)
    no_estimate = Progress(31, "gen", stream=io.StringIO(), interval=1e9)
    assert no_estimate.eta() is None


def test_the_estimate_and_the_eta_are_within_2x_of_the_real_time():
    """A real search (the cutting scene, a reduced multistart): the printed estimate,
    and every ETA once 10 % of the time has passed, predict a total within 2x of the
    time the search took (to its last step; the validation that placement.optimize runs
    after it is not part of the estimate)."""
    scene = placement.load_scene(CUT)
    opts = {"samples": 1500, "starts": 4, "local_iterations": 15, "seed": 3}
    cfg = check_options(scene, **opts)
    out = io.StringIO()
    est = estimate_search(scene, cfg, "batched", stream=out, print_from=0.0)
    assert out.getvalue().startswith("placement: estimate: the search about 0:00:")
    bar = Progress(16, "gen", stream=io.StringIO(), interval=1e9, estimate=est.seconds)
    seen = []
    t0 = time.perf_counter()

    def progress(st):
        bar.update(st.generation + 1)
        seen.append((time.perf_counter() - t0, bar.eta()))

    placement.optimize(scene, progress=progress, **opts)
    real = seen[-1][0]  # the search's last step
    assert 0.5 <= est.seconds / real <= 2.0, (est, real)
    late = [(t, eta) for t, eta in seen if t >= 0.1 * real]
    assert len(late) >= 5
    for t, eta in late:
        assert 0.5 <= (t + eta) / real <= 2.0, (t, eta, real)
