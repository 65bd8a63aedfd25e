"""Table 1 of the paper: the row budgets, the per-row scene and the `placement paper` table."""

from __future__ import annotations

import numpy as np
import pytest

from placement.cli.main import main
from placement.errors import OptionError
from placement.runs.paper import (
    BEST_KNOWN,
    COLUMNS,
    PAPER_CODING,
    PAPER_ROWS,
    PAPER_SCENE,
    PAPER_SETTINGS,
    SEED_STEP,
    GaChoice,
    budget,
    row_scene,
    run_table1,
)
from placement.scene.scene import load_scene
from placement.search.optimize import OptimizerConfig

QUICK = ["paper", "--quick", "--budget-scale", "0.4", "--evaluator", "serial"]


def table_cells(text: str) -> list[list[str]]:
    rows = [ln for ln in text.splitlines() if ln.startswith("| ") and ln[2].isdigit()]
    return [[c.strip() for c in row.strip("|").split("|")] for row in rows]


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


def test_paper_settings_are_the_default():
    assert GaChoice() == PAPER_SETTINGS
    assert PAPER_SETTINGS.coding == PAPER_CODING == "real"  # docs/paper.md says why
    assert PAPER_SETTINGS.init == "random" and not PAPER_SETTINGS.elitism
    assert PAPER_SETTINGS.redraw and PAPER_SETTINGS.is_paper
    assert not GaChoice(init="feasible").is_paper and not GaChoice(elitism=True).is_paper
    assert set(BEST_KNOWN) == {(r.position_mm, r.orientation_deg) for r in PAPER_ROWS}


def test_best_known_bounds_what_the_paper_scene_stores():
    """BEST_KNOWN at the scene's own tolerance (1 mm, 0.1 deg) is at least the (node, the
    paper's Eq. 23) AMMVR of
    the stored base and of every optimum in its history, each evaluated again (not read
    back), and the stored multistart optimum comes within 0.1 % of it. Fails if a better
    placement is stored without BEST_KNOWN updated, or if BEST_KNOWN is mistyped."""
    from placement.fitness.evaluation import evaluate_with_base
    from placement.geometry.pose import Pose
    from placement.scene.base_record import base_record, last_optimum

    scene = load_scene(PAPER_SCENE)
    tol = scene.tolerance
    best = BEST_KNOWN[(round(tol.position * 1e3, 9), round(np.degrees(tol.orientation), 9))]
    records = [base_record(scene), last_optimum(scene)]
    assert all(r is not None and r.pos is not None for r in records)
    values = [
        evaluate_with_base(scene, Pose.from_quat(r.pos, r.quat), dense=False).node_ammvr
        for r in records
    ]
    assert len(values) == 2 and all(v > 1.0 for v in values), values
    assert max(values) <= best * (1 + 1e-9), (values, best)
    assert values[0] >= best * (1 - 1e-3), (values[0], best)
    assert values[0] == pytest.approx(records[0].ammvr, rel=1e-6)  # the stored value holds


@pytest.mark.slow  # the same path, smaller: test_quick_table_with_our_settings
def test_quick_table_has_ten_rows_beside_the_paper(tmp_path, capsys):
    out = tmp_path / "docs" / "paper.md"
    code = main([*QUICK, "--output", str(out)])
    printed = capsys.readouterr().out
    assert code == 0
    text = out.read_text()
    assert text == printed
    assert "QUICK RUN" in text and "`placement paper --quick --budget-scale 0.4" in text
    assert f"GA: {PAPER_CODING} coding" in text and "(the paper's settings)" in text
    rows = table_cells(text)
    assert len(rows) == 10
    feasible = 0
    for i, cells in enumerate(rows, start=1):
        assert len(cells) == len(COLUMNS)
        assert cells[0] == str(i)
        ours, paper = cells[7].split(" / ")
        initial = float(cells[6].split(" / ")[0])
        ratio = cells[8].split(" / ")[0]
        assert float(paper) == PAPER_ROWS[i - 1].final
        # The final is the best ever evaluated (no elitism), never below generation 0's
        # best, and the ratio column is final / initial.
        assert float(ours) >= initial
        # The paper's random generation 0 is drawn again (seed row + 100 k) until it holds
        # a feasible chromosome, so every row has an initial solution, as in the paper.
        assert initial > 0
        assert float(ratio) == pytest.approx(float(ours) / initial, abs=1e-3)
        seed_cell = cells[COLUMNS.index("seed")]
        seed = int(seed_cell.split()[0])
        redrawn, rest = divmod(seed - i, SEED_STEP)
        assert rest == 0 and seed_cell == (f"{seed} ({redrawn} redrawn)" if redrawn else str(i))
        best = BEST_KNOWN[(PAPER_ROWS[i - 1].position_mm, PAPER_ROWS[i - 1].orientation_deg)]
        share = cells[COLUMNS.index("final / best known")]
        if np.isfinite(best):
            assert float(share.rstrip(" %")) == pytest.approx(100 * float(ours) / best, abs=0.1)
        feasible += float(ours) > 0
    # Even the tiny quick budget finds a placement on most rows.
    assert feasible >= 6


def test_quick_table_with_our_settings(capsys):
    # Ours: real coding, feasible-redrawn generation 0, elitism; two rows keep it quick.
    argv = [*QUICK, "--rows", "2,4", "--coding", "real", "--init", "feasible", "--elitism"]
    assert main([*argv, "--seed-offset", "1000"]) == 0
    text = capsys.readouterr().out
    assert "--coding real --init feasible --elitism --seed-offset 1000" in text
    assert "seed = row number + 1000" in text
    assert "GA: real coding" in text and "`init: feasible`" in text and "Elitism on" in text
    assert "(the paper's settings)" not in text
    rows = table_cells(text)
    assert [r[0] for r in rows] == ["2", "4"]
    # Seed = row + offset; nothing to redraw with a feasible generation 0.
    assert [r[COLUMNS.index("seed")] for r in rows] == ["1002", "1004"]
    assert main([*QUICK, "--seed-offset", "-1"]) == 2
    assert "--seed-offset" in capsys.readouterr().err


def test_run_table1_passes_the_coding_and_the_redraw_rule():
    scene = load_scene(PAPER_SCENE)
    kw = {"quick": True, "budget_scale": 0.4, "evaluator": "batched", "rows": (1,)}
    # Seed 1's random binary generation 0 of 12 holds no feasible chromosome: kept as it
    # is, the row has no initial solution; redrawn, it runs on seed 1 + 100 k.
    kept = run_table1(scene, ga=GaChoice(coding="binary", redraw=False), **kw)[0]
    assert kept.seed == 1 and kept.redraws == 0
    assert kept.result.initial_best.evaluation.ammvr == 0
    assert kept.result.config.coding == "binary" and kept.result.config.init == "random"
    assert kept.result.config.elitism is False
    redrawn = run_table1(scene, ga=GaChoice(coding="binary"), **kw)[0]
    assert redrawn.redraws > 0 and redrawn.seed == 1 + SEED_STEP * redrawn.redraws
    assert redrawn.result.config.seed == redrawn.seed
    assert redrawn.result.initial_best.evaluation.ammvr > 0
    default = run_table1(scene, **kw)[0]
    config = default.result.config
    assert (config.coding, config.init, config.elitism) == (PAPER_CODING, "random", False)
    assert default.result.initial_best.evaluation.ammvr > 0
    with pytest.raises(OptionError, match="coding"):
        run_table1(scene, ga=GaChoice(coding="gray"), **kw)
    with pytest.raises(OptionError, match="init"):
        run_table1(scene, ga=GaChoice(init="lucky"), **kw)


def test_bad_rows_give_one_line(capsys):
    code = main(["paper", "--quick", "--rows", "11", "--evaluator", "serial"])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "--rows" in err
