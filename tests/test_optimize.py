"""The optimize layer: base modes, the search, write-back, the placed MJCF and the CLI.

Small budgets and the batched evaluator (its kernels cached; the serial one is the
reference where a test compares the two) keep the whole file well under a minute.
"""

from __future__ import annotations

import io
import json
import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest
import yaml

from placement.api import optimize
from placement.cli.main import main
from placement.errors import OptionError, SceneError
from placement.fitness.evaluators import PopulationFitness
from placement.geometry.rotations import mat_angle, quat_to_mat
from placement.scene.optimizer_section import parse_constraints
from placement.scene.result import result_dict
from placement.scene.scene import load_scene
from placement.search.base_modes import FloorBase, FreeBase, inside_polygon, make_mode

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "scenes" / "paper_puma560.yaml"
MODEL = ROOT / "models" / "puma560_paper" / "puma560.xml"
SMALL = ["--method", "ga", "--population", "40", "--generations", "5", "--evaluator", "batched"]
FLOOR = {"height": 0.0, "region": {"box": {"x": [-1.5, 1.5], "y": [-1.5, 1.5]}}}


def write_scene(
    tmp_path: Path, optimizer: dict | None, name: str = "variant.yaml", **edits
) -> Path:
    """The paper scene as a new file (absolute model path), with another optimizer section."""
    raw = yaml.safe_load(PAPER.read_text())
    raw["robot"]["model"] = str(MODEL)
    raw.pop("workcell", None)
    raw.pop("optimizer", None)
    if optimizer is not None:
        raw["optimizer"] = optimizer
    raw.update(edits)
    path = tmp_path / name
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    return path


def run(argv: list[str], capsys: pytest.CaptureFixture) -> tuple[int, str, str]:
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def strip_volatile(d: dict) -> dict:
    return {k: v for k, v in d.items() if k not in ("wall_time_s", "date")}


@pytest.fixture(scope="module")
def paper():
    return load_scene(PAPER)


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    """One CLI run that writes the optimized paper scene into another folder."""
    out_dir = tmp_path_factory.mktemp("written")
    before = PAPER.read_bytes()
    argv = ["optimize", PAPER, "--output", out_dir / "sub" / "paper.yaml"]
    argv += ["--result", out_dir / "paper.json", "--quiet", *SMALL]
    code = main([str(a) for a in argv])
    assert code == 0
    assert PAPER.read_bytes() == before  # --output leaves the original untouched
    return out_dir / "sub" / "paper.yaml", out_dir / "paper.json"


# --- search ------------------------------------------------------------------------------


def test_ga_is_deterministic_per_seed(paper):
    a = optimize(paper, method="ga", population=16, generations=4, seed=3, evaluator="batched")
    b = optimize(paper, method="ga", population=16, generations=4, seed=3, evaluator="batched")
    da, db = strip_volatile(result_dict(a)), strip_volatile(result_dict(b))
    assert json.dumps(da) == json.dumps(db)
    c = optimize(paper, method="ga", population=16, generations=4, seed=4, evaluator="batched")
    assert json.dumps(strip_volatile(result_dict(c))) != json.dumps(da)


def test_result_dict_matches_the_schema(paper):
    # Seed 2 finds a feasible start in this tiny budget (about 1% of q_s are feasible).
    r = optimize(paper, method="ga", population=16, generations=4, seed=2, evaluator="batched")
    d = result_dict(r)
    expected = {
        "scene", "scene_name", "method", "seed", "mode", "evaluator", "feasible", "ammvr",
        "q_start", "base", "branch", "nodes", "initial_best", "history", "best_generation",
        "generations", "evaluations", "wall_time_s", "stop_reason", "max_position_deviation",
        "max_orientation_deviation", "candidates", "date", "search", "runner_ups",
        "cycle_time", "validation", "robustness", "budget",
    }  # fmt: skip
    assert set(d) == expected
    # The library's optimize validates (the workflow of `placement optimize`) unless asked.
    v = d["validation"]
    assert v["passed"] == r.validation.passed and v["report"]["passed"] == v["passed"]
    assert v["tried"][0]["candidate"] == "best"
    unvalidated = optimize(
        paper, method="ga", population=16, generations=4, seed=2, evaluator="batched",
        validate=False,
    )  # fmt: skip
    assert unvalidated.validation is None and set(result_dict(unvalidated)) == expected - {
        "validation"
    }
    assert set(d["cycle_time"]) == {"paths", "cell"} and len(d["cycle_time"]["paths"]) == 1
    assert set(d["initial_best"]) == {"ammvr", "q_start", "base", "branch"}
    assert set(d["history"]) == {"best", "mean", "feasible_share"}
    assert len(d["history"]["best"]) == d["generations"] == r.generations
    # init 'feasible': generation 0 scored once more, plus up to 10 redraw rounds.
    assert 16 * (r.generations + 1) <= d["evaluations"] <= 16 * (r.generations + 11)
    plain = optimize(
        paper, method="ga", population=16, generations=4, seed=3, evaluator="batched", init="random"
    )
    assert plain.evaluations == 16 * plain.generations
    assert d["feasible"] and d["ammvr"] >= d["initial_best"]["ammvr"]


def test_de_runs_through_the_cli(tmp_path, capsys):
    res = tmp_path / "de.json"
    argv = ["optimize", PAPER, "--output", tmp_path / "de.yaml", "--result", res, *SMALL]
    code, out, _ = run([*argv, "--method", "de", "--json"], capsys)
    assert code == 0
    d = json.loads(out)
    assert d == json.loads(res.read_text())
    assert d["method"] == "de" and d["feasible"] and d["evaluations"] > 0


def test_ga_only_options_are_refused_for_de(paper, capsys):
    with pytest.raises(OptionError, match="crossover"):
        optimize(paper, method="de", crossover=0.5, population=4, generations=1)
    code, _, err = run(["optimize", PAPER, "--method", "de", "--no-elitism"], capsys)
    assert code == 2 and err.count("\n") == 1 and "--no-elitism" in err


# --- write-back --------------------------------------------------------------------------


def test_write_back_round_trip(written, capsys):
    scene_path, result_path = written
    result = json.loads(result_path.read_text())
    code, out, _ = run(["evaluate", scene_path, "--json"], capsys)
    assert code == 0
    ev = json.loads(out)
    assert abs(ev["ammvr"] - result["ammvr"]) <= 1e-12
    assert ev["q_start"] == result["q_start"]
    raw = yaml.safe_load(scene_path.read_text())
    old = yaml.safe_load(PAPER.read_text())
    assert raw["history"][-1]["base"] == old["base"]  # the old pose is recoverable
    assert raw["base"]["seed"] == result["seed"] and raw["base"]["method"] == "ga"
    # robot.model (and workcell.model) still point at the same files from the new folder.
    for section in ("robot", "workcell"):
        a = (PAPER.parent / old[section]["model"]).resolve()
        b = (scene_path.parent / raw[section]["model"]).resolve()
        assert a == b


def test_write_back_keeps_comments_and_other_bytes(written):
    scene_path, _ = written
    old_lines = PAPER.read_text().splitlines()
    new_lines = scene_path.read_text().splitlines()
    start = next(i for i, ln in enumerate(old_lines) if ln.startswith("base:"))
    end = next(
        (i for i in range(start + 1, len(old_lines)) if old_lines[i][:1] not in ("", " ", "#")),
        len(old_lines),
    )
    # Comments outside the rewritten base: block all survive, in order.
    outside = old_lines[:start] + old_lines[end:]
    comments = [ln for ln in outside if ln.lstrip().startswith("#")]
    assert [ln for ln in new_lines if ln in comments] == comments
    # Everything before the base block is byte-identical except the rewritten model path.
    for a, b in zip(old_lines[:start], new_lines[:start], strict=True):
        assert a == b or a.strip().startswith("model:")


def test_in_place_write_appends_history(tmp_path, capsys):
    text = PAPER.read_text().replace("../models/", f"{ROOT}/models/")
    scene = tmp_path / "cell.yaml"
    scene.write_text(text)
    argv = ["optimize", scene, "--result", tmp_path / "r.json", "--quiet", "--replace", *SMALL]
    assert run(argv, capsys)[0] == 0
    before = len(yaml.safe_load(text).get("history") or [])
    first = yaml.safe_load(scene.read_text())
    assert len(first["history"]) == before + 1
    assert run([*argv, "--seed", "2"], capsys)[0] == 0
    second = yaml.safe_load(scene.read_text())
    assert len(second["history"]) == before + 2
    assert second["history"][-1]["base"] == first["base"]
    assert (tmp_path / "cell.placed.xml").is_file()
    assert text.splitlines()[:5] == scene.read_text().splitlines()[:5]


def test_placed_mjcf_puts_the_tcp_on_the_path_start(written, paper):
    scene_path, result_path = written
    result = json.loads(result_path.read_text())
    xml = scene_path.parent / "paper.placed.xml"
    model = mujoco.MjModel.from_xml_path(str(xml))
    data = mujoco.MjData(model)
    for i, name in enumerate(paper.robot.joint_names):
        jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, "robot/" + name)
        data.qpos[model.jnt_qposadr[jid]] = result["q_start"][i]
    mujoco.mj_kinematics(model, data)
    site = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, "robot/tcp")
    pos, quat = paper.path.pose(0.0)
    assert np.linalg.norm(data.site_xpos[site] - pos) < 1e-9
    assert mat_angle(data.site_xmat[site].reshape(3, 3), quat_to_mat(quat)) < 1e-9


# --- base modes --------------------------------------------------------------------------


def test_floor_mode_keeps_the_base_upright_in_its_region(tmp_path):
    scene = load_scene(write_scene(tmp_path, {"mode": "floor", "floor": FLOOR}))
    r = optimize(
        scene, method="ga", population=16, generations=3, seed=1, evaluator="batched", top=3,
        robust="none",
    )  # fmt: skip
    assert r.feasible and r.config.mode == "floor"
    for c in r.candidates:
        u, v, z = c.stored.pos
        assert -1.5 <= u <= 1.5 and -1.5 <= v <= 1.5 and z == 0.0
        rot = quat_to_mat(c.stored.quat / np.linalg.norm(c.stored.quat))
        assert np.allclose(rot[:, 2], [0.0, 0.0, 1.0], atol=1e-15)
    assert r.best.stored.q_start is None and r.best.stored.branch is not None


def test_top_k_gives_distinct_bases_apart(tmp_path, capsys):
    path = write_scene(tmp_path, {"mode": "floor", "floor": FLOOR})
    argv = ["optimize", path, "--output", tmp_path / "out.yaml", "--result", tmp_path / "r.json"]
    argv += ["--method", "ga", "--population", "48", "--generations", "3"]
    argv += ["--evaluator", "batched", "--seed", "1", "--robust", "none"]
    code, out, _ = run([*argv, "--top", "3", "--min-distance", "0.3", "--json"], capsys)
    assert code == 0
    cands = json.loads(out)["candidates"]
    assert len(cands) == 3
    pos = np.array([c["base"]["pos"] for c in cands])
    d = np.linalg.norm(pos[:, None] - pos[None], axis=-1)
    assert np.all(d[np.triu_indices(3, 1)] >= 0.3)
    assert [c["ammvr"] for c in cands] == sorted((c["ammvr"] for c in cands), reverse=True)


def test_polygon_region_scores_outside_points_zero(tmp_path):
    floor = {"region": {"polygon": [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]}}
    scene = load_scene(write_scene(tmp_path, {"mode": "floor", "floor": floor}))
    mode = make_mode(
        scene, "floor", floor=scene.optimizer.floor, score=PopulationFitness(scene, "serial")
    )
    assert isinstance(mode, FloorBase)
    assert np.array_equal(mode.lower[:2], [0.0, 0.0]) and np.array_equal(mode.upper[:2], [1, 1])
    x = np.array([[0.9, 0.9, 0.0], [0.2, 0.2, 0.0]])
    assert mode.fitness(x[:1])[0] == 0.0
    assert mode.base_reason(x[0]).check == "base" and mode.base_reason(x[1]) is None
    ev, _ = mode.reference(x[0])
    assert not ev.feasible and ev.failure.check == "base"
    assert list(inside_polygon(x[:, :2], np.array(floor["region"]["polygon"]))) == [False, True]


def test_free_mode_constraints_give_zero_with_a_base_reason(paper):
    cons = parse_constraints(paper.file, {"base_z": [0.0, 1.0], "max_tilt_deg": 20})
    mode = FreeBase(paper, cons, PopulationFitness(paper, "serial"))
    rng = np.random.default_rng(0)
    x = mode.lower + rng.random((40, 6)) * (mode.upper - mode.lower)
    base = mode.bases(x)
    tilt = np.degrees(np.arccos(np.clip(base.rot[:, 2, 2], -1, 1)))
    ok = (base.pos[:, 2] >= 0) & (base.pos[:, 2] <= 1) & (tilt <= 20)
    assert not ok.all()
    f = mode.fitness(x)
    assert np.all(f[~ok] == 0)
    bad = int(np.flatnonzero(~ok)[0])
    assert mode.base_reason(x[bad]).check == "base"
    assert "optimizer.constraints" in mode.base_reason(x[bad]).message


# --- errors ------------------------------------------------------------------------------


def test_impossible_scene_exits_1_and_writes_nothing(tmp_path, capsys):
    floor = {"height": 0.0, "region": {"box": {"x": [40.0, 40.05], "y": [0.0, 0.05]}}}
    path = write_scene(tmp_path, {"mode": "floor", "floor": floor})
    before = path.read_bytes()
    out_dir = tmp_path / "out"
    argv = ["optimize", path, "--output", out_dir / "s.yaml", "--result", out_dir / "r.json"]
    code, _, err = run([*argv, "--method", "ga", "--population", "8", "--generations", "2"], capsys)
    assert code == 1
    assert err.count("\n") == 1 and "no feasible placement" in err and "fix:" in err
    assert not out_dir.exists() and path.read_bytes() == before


@pytest.mark.parametrize(
    ("optimizer", "field"),
    [
        ({"population": 1}, "optimizer.population"),
        ({"method": "pso"}, "optimizer.method"),
        ({"crossover": 1.5}, "optimizer.crossover"),
        ({"popsize": 10}, "optimizer.popsize"),
        ({"elitism": "yes"}, "optimizer.elitism"),
        ({"min_distance": -1}, "optimizer.min_distance"),
        ({"mode": "floor"}, "optimizer.floor"),
        ({"mode": "floor", "floor": {"height": 0}}, "optimizer.floor.region"),
        ({"floor": {"mount": "roof", "region": FLOOR["region"]}}, "optimizer.floor.mount"),
        ({"floor": {"region": {"polygon": [[0, 0], [1, 1]]}}}, "optimizer.floor.region.polygon"),
        (
            {"floor": {"region": {"box": {"x": [1, 0], "y": [0, 1]}}}},
            "optimizer.floor.region.box.x",
        ),
        ({"constraints": {"base_z": [2.0, 1.0]}}, "optimizer.constraints.base_z"),
        ({"constraints": {"tilt": 3}}, "optimizer.constraints.tilt"),
    ],
)
def test_bad_optimizer_fields_name_the_field(tmp_path, capsys, optimizer, field):
    path = write_scene(tmp_path, optimizer)
    with pytest.raises(SceneError, match=field.replace(".", r"\.")):
        optimize(load_scene(path), evaluator="serial")
    code, _, err = run(["optimize", path, "--output", tmp_path / "o.yaml"], capsys)
    assert code == 2 and err.count("\n") == 1 and f"{field}:" in err and "fix:" in err


@pytest.mark.parametrize(
    ("flags", "flag"),
    [
        (["--population", "abc"], "--population"),
        (["--population", "1"], "--population"),
        (["--method", "pso"], "--method"),
        (["--mode", "wall"], "--mode"),
        (["--mutation", "2"], "--mutation"),
        (["--evaluator", "gpu"], "--evaluator"),
        (["--min-distance", "-0.1"], "--min-distance"),
    ],
)
def test_bad_flags_give_one_line(capsys, flags, flag):
    code, _, err = run(["optimize", PAPER, *flags], capsys)
    assert code == 2 and err.count("\n") == 1 and err.startswith(f"placement: error: {flag}:")


# --- progress ----------------------------------------------------------------------------


class Tty(io.StringIO):
    def isatty(self) -> bool:
        return True


@pytest.mark.parametrize(
    ("quiet", "tty", "lines"), [(False, True, 3), (True, True, 0), (False, False, 0)]
)
def test_progress_lines_only_on_a_tty_without_quiet(tmp_path, monkeypatch, quiet, tty, lines):
    floor = {"height": 0.0, "region": {"box": {"x": [40.0, 40.05], "y": [0.0, 0.05]}}}
    path = write_scene(tmp_path, {"mode": "floor", "floor": floor})
    err = Tty() if tty else io.StringIO()
    monkeypatch.setattr(sys, "stderr", err)
    argv = ["optimize", str(path), "--method", "ga", "--population", "4", "--generations", "3"]
    argv += ["--evaluator", "batched"] + (["--quiet"] if quiet else [])
    # Infeasible on purpose (the region is out of reach): quick, and progress is printed
    # during the search; the run must still end as an infeasible run, exit 1.
    assert main(argv) == 1
    progress = [ln for ln in err.getvalue().splitlines() if ln.startswith("gen ")]
    assert len(progress) == lines
    if lines:
        assert "best" in progress[0] and "feasible" in progress[0] and "ETA" in progress[0]


# --- the scene text edit -----------------------------------------------------------------

HEAD = f"# top comment\nname: t\nrobot: {{model: {MODEL}, ik: analytic}}\n"
REST = (
    "path:\n"
    "  curve: {type: helix, center: [0.0, 0.0, 1.0], axis: [0.0, 0.0, 1.0], radius: 1.5,\n"
    "          pitch: 1.0, turns: 0.527}\n"
    "  orientation: {type: euler, convention: zyz, start_deg: [0.0, 150.0, 0.0],\n"
    "                end_deg: [60.0, 130.0, 30.0]}\n"
    "speed: {type: constant, duration: 5.0}  # s(t)\n"
    "tolerance: {position_mm: 1.0, orientation_deg: 0.1}\n"
)
OLD = "q_start_deg: [92.979, 114.356, -18.319, 177.452, 50.372, -51.402]"


@pytest.fixture(scope="module")
def small_result(paper):
    return optimize(paper, method="ga", population=16, generations=4, seed=3, evaluator="batched")


@pytest.mark.parametrize(
    ("text", "entries"),
    [
        (HEAD + f"base: {{{OLD}}}\n# about the path\n" + REST, 1),
        (HEAD + REST, 0),
        (HEAD + REST + f"base:\n  {OLD}  # old\n\n# trailing comment\n", 1),
        (HEAD + f"history: []\nbase:\n  {OLD}\n" + REST, 1),
        (HEAD + f"history:\n  - replaced: '1'\n    base: {{{OLD}}}\nbase: {{{OLD}}}\n" + REST, 2),
        ((HEAD + f"base:\n  {OLD}\n" + REST).replace("\n", "\r\n"), 1),
    ],
    ids=["flow-base", "no-base", "base-last", "flow-history", "block-history", "crlf"],
)
def test_scene_text_edits(tmp_path, small_result, text, entries):
    from placement.scene.writeback import updated_scene_text

    src = tmp_path / "s.yaml"
    src.write_bytes(text.encode())
    scene = load_scene(src)
    new = updated_scene_text(scene, small_result, src)
    raw, old = yaml.safe_load(new), yaml.safe_load(text)
    assert raw["base"]["q_start"] == small_result.best.stored.q_start.tolist()
    assert len(raw.get("history") or []) == entries
    if entries:
        assert raw["history"][-1]["base"] == old["base"]
    assert {k: v for k, v in raw.items() if k not in ("base", "history")} == {
        k: v for k, v in old.items() if k not in ("base", "history")
    }
    comments = [ln for ln in text.splitlines() if "#" in ln and OLD not in ln]
    assert all(c in new.splitlines() for c in comments)
    if "\r\n" in text:
        assert new.count("\n") == new.count("\r\n")


@pytest.mark.parametrize(
    ("mount", "normal", "pos"),
    [
        ({"mount": "floor"}, [0, 0, 1], [0.3, 0.2, 1.0]),
        ({"mount": "ceiling"}, [0, 0, -1], [0.3, -0.2, 1.0]),
        ({"mount": "wall"}, [0, -1, 0], [0.3, 0.0, 1.2]),
        ({"mount_rpy_deg": [90, 0, 0]}, [0, -1, 0], [0.3, 0.0, 1.2]),
    ],
)
def test_mounts_put_the_base_z_axis_along_the_plane_normal(tmp_path, mount, normal, pos):
    floor = {"height": 1.0, "region": FLOOR["region"], **mount}
    scene = load_scene(write_scene(tmp_path, {"mode": "floor", "floor": floor}))
    p, q = make_mode(scene, "floor", floor=scene.optimizer.floor).poses(np.array([[0.3, 0.2, 0.7]]))
    rot = quat_to_mat(q[0] / np.linalg.norm(q[0]))
    assert np.allclose(rot[:, 2], normal, atol=1e-12)
    assert np.allclose(p[0], pos, atol=1e-12)


def _copy_of_paper(tmp_path: Path, text: str | None = None) -> Path:
    scene = tmp_path / "copy.yaml"
    scene.write_text((text or PAPER.read_text()).replace("../models/", f"{ROOT}/models/"))
    return scene


def test_a_failed_write_leaves_the_scene_untouched(tmp_path, capsys):
    scene = _copy_of_paper(tmp_path)
    before = scene.read_bytes()
    (tmp_path / "out.json").mkdir()
    code, _, err = run(["optimize", scene, "--result", tmp_path / "out.json", *SMALL], capsys)
    assert code == 2 and "is a folder" in err
    assert scene.read_bytes() == before
    assert not (tmp_path / "copy.placed.xml").exists()


def test_unusual_scene_text_is_refused_not_corrupted(tmp_path, capsys):
    text = PAPER.read_text()
    quoted = _copy_of_paper(tmp_path, text.replace("\nbase:", '\n"base":', 1))
    before = quoted.read_bytes()
    code, _, err = run(["optimize", quoted, "--result", tmp_path / "r.json", *SMALL], capsys)
    assert code == 2 and "plain `base:` line" in err and quoted.read_bytes() == before
    bad_history = _copy_of_paper(
        tmp_path, text.split("\nhistory:")[0] + "\nhistory: keep this note\n"
    )
    code, _, err = run(["evaluate", bad_history], capsys)
    assert code == 2 and "history: must be a list" in err


def test_batch_checks_options_before_running(tmp_path, capsys):
    code, _, err = run(["batch", PAPER, "--population", "1", "--out", tmp_path], capsys)
    assert code == 2 and "population: must be an integer >= 2" in err
    assert len(err.strip().splitlines()) == 1
