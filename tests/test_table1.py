"""Table 1 of the paper: the row budgets, the per-row scene and the `placement paper` table."""

from __future__ import annotations

import numpy as np
import pytest

from placement.cli.main import main
from placement.runs.paper import COLUMNS, PAPER_ROWS, PAPER_SCENE, budget, row_scene
from placement.scene.scene import load_scene
from placement.search.optimize import OptimizerConfig


def test_rows_follow_the_paper():
    assert [r.number for r in PAPER_ROWS] == list(range(1, 11))
    by = {r.number: r for r in PAPER_ROWS}
    assert by[8].max_generations == by[10].max_generations == 1000
    assert all(by[n].max_generations == 500 for n in (1, 2, 3, 4, 5, 6, 7, 9))
    assert by[8].stall == 250 and all(by[n].stall == 100 for n in by if n != 8)
    # The paper's generation at termination never exceeds our cap.
    assert all(r.generations <= r.max_generations for r in PAPER_ROWS)
    assert budget(by[4], quick=False, scale=1.0) == (100, 500, 100)
    assert budget(by[4], quick=True, scale=1.0) == (30, 15, 15)


def test_row_scene_sets_the_row_tolerance_everywhere():
    scene = load_scene(PAPER_SCENE)
    strict = row_scene(scene, PAPER_ROWS[0])
    assert strict.tolerance.position == pytest.approx(1e-4)
    assert strict.tolerance.orientation == pytest.approx(np.radians(0.001))
    assert strict.options.tolerance == strict.tolerance
    assert strict.optimizer == OptimizerConfig()  # free, unconstrained, whatever the scene says


def test_quick_table_has_ten_rows_beside_the_paper(tmp_path, capsys):
    out = tmp_path / "docs" / "paper.md"
    argv = ["paper", "--quick", "--budget-scale", "0.4", "--evaluator", "serial"]
    code = main([*argv, "--output", str(out)])
    printed = capsys.readouterr().out
    assert code == 0
    text = out.read_text()
    assert text == printed
    assert "QUICK RUN" in text and "`placement paper --quick --budget-scale 0.4" in text
    rows = [ln for ln in text.splitlines() if ln.startswith("| ") and ln[2].isdigit()]
    assert len(rows) == 10
    feasible = 0
    for i, row in enumerate(rows, start=1):
        cells = [c.strip() for c in row.strip("|").split("|")]
        assert len(cells) == len(COLUMNS)
        assert cells[0] == str(i)
        ours, paper = cells[7].split(" / ")
        initial = float(cells[6].split(" / ")[0])
        ratio = cells[8].split(" / ")[0]
        assert float(paper) == PAPER_ROWS[i - 1].final
        # With elitism the final is never below the best of generation 0, and the ratio
        # column is final / initial (a dash when generation 0 had nothing feasible).
        assert float(ours) >= initial
        if initial > 0:
            assert float(ratio) == pytest.approx(float(ours) / initial, abs=1e-3)
        else:
            assert ratio == "-"
        feasible += float(ours) > 0
    # Even the tiny quick budget finds a placement on most rows (8 of 10 here).
    assert feasible >= 6


def test_bad_rows_give_one_line(capsys):
    code = main(["paper", "--quick", "--rows", "11", "--evaluator", "serial"])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "--rows" in err
