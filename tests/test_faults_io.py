"""Faults of one command's I/O (issue 11): concurrent write-backs, a worse placement over a
better one, unwritable outputs, portable and stale result files, honest budgets, Ctrl-C.

Tiny budgets on the floor-mode cutting scene (a GA of 10 x 2 finds a feasible placement in
about a second); subprocesses only where a real process matters (a race, a signal).
"""

from __future__ import annotations

import io
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
import yaml

from placement.api import optimize
from placement.cli.main import main
from placement.cli.progress import Progress
from placement.errors import OutputError
from placement.files import atomic_path, check_output_file, check_output_folder
from placement.fitness.evaluation import evaluate
from placement.lock import file_lock as scene_lock
from placement.lock import lock_file
from placement.scene import writeback
from placement.scene.scene import load_scene
from placement.scene.writeback import same_value, two_values, write_outputs

ROOT = Path(__file__).resolve().parents[1]
CUT = ROOT / "scenes" / "cut_contour_puma560.yaml"
FAST = ["--method", "ga", "--population", "10", "--generations", "2", "--init", "random"]
FAST += ["--robust", "none"]  # the nominal search: these tests are about the files
FAST += ["--quiet"]
# The AMMVR of the shipped scene's stored placement, as the messages print it (6
# significant digits tell it apart from the tiny runs' 0.6-0.75), computed now: the
# refusal must name the value `placement evaluate` gives the stored base.
STORED = f"{evaluate(load_scene(CUT), dense=False).ammvr:.6g}"
ENV = {**os.environ, "PYTHONPATH": str(ROOT), "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}
SYS = Path("/sys")  # unwritable even for root (sysfs takes no regular files)


def cut_copy(folder: Path, name: str = "cut.yaml") -> Path:
    """The shipped cutting scene (comments, base: and history: kept) with absolute models."""
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / name
    path.write_text(CUT.read_text().replace("../models/", f"{ROOT}/models/"))
    return path


def run(argv: list, capsys: pytest.CaptureFixture) -> tuple[int, str, str]:
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def cli(*args: object, cwd: Path, **kw) -> subprocess.Popen:
    return subprocess.Popen(
        [sys.executable, "-m", "placement.cli", *map(str, args)], cwd=cwd, env=ENV, **kw
    )


def one_line(err: str) -> str:
    assert "Traceback" not in err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    return lines[0]


def bases(raw: dict) -> list:
    """The base: pos of the scene and of every history entry, oldest first."""
    return [h["base"].get("pos") for h in raw.get("history") or []] + [raw["base"].get("pos")]


@pytest.fixture(scope="module")
def optimized(tmp_path_factory):
    """One tiny in-place optimize (--replace) run from the scene's folder with relative
    paths, as a new user would: (scene, result, stderr, the scene's text before)."""
    folder = tmp_path_factory.mktemp("optimized")
    scene = cut_copy(folder)
    before = scene.read_text()
    here = Path.cwd()
    os.chdir(folder)
    try:
        err = io.StringIO()
        stderr, sys.stderr = sys.stderr, err
        try:
            code = main(
                ["optimize", "cut.yaml", "--result", "results/cut.json", "--replace", *FAST]
            )
        finally:
            sys.stderr = stderr
    finally:
        os.chdir(here)
    assert code == 0, err.getvalue()
    return scene, folder / "results" / "cut.json", err.getvalue(), before


# --- worse never replaces better ---------------------------------------------------------


def test_a_worse_placement_does_not_replace_the_stored_one(tmp_path, capsys):
    scene = cut_copy(tmp_path)
    before = scene.read_bytes()
    code, out, err = run(["optimize", scene, "--result", tmp_path / "r.json", *FAST], capsys)
    assert code == 1 and out == ""
    line = one_line(err)
    assert re.search(rf"AMMVR {STORED}, better than the 0\.\d{{4,6}} found \(by 0\.0", line)
    assert "--replace" in line
    assert "nothing written" in line
    assert scene.read_bytes() == before
    assert not (tmp_path / "r.json").exists() and not (tmp_path / "cut.placed.xml").exists()


def test_replace_writes_it_and_keeps_the_old_one_in_history(optimized):
    scene, result, err, before = optimized
    old, new = yaml.safe_load(before), yaml.safe_load(scene.read_text())
    assert new["base"]["pos"] == json.loads(result.read_text())["base"]["pos"]
    assert new["history"][-1]["base"] == old["base"]
    assert len(new["history"]) == len(old.get("history") or []) + 1
    assert "replaced (--replace)" in one_line(err) and f"AMMVR {STORED}" in err


def test_values_equal_to_1e_9_are_equal_and_close_ones_are_told_apart():
    # The README's first command: 1.681779... found, the same value 2e-15 lower stored.
    assert same_value(1.681779482, 1.681779482 - 2e-15)
    assert not same_value(1.6818, 1.3136) and not same_value(1.0, 1.0 + 1e-8)
    a, b = two_values(1.68177912, 1.68177887)
    assert a != b and a.startswith("1.681779") and b.startswith("1.681778")
    assert two_values(1.6818, 1.3136) == ("1.6818", "1.3136")


@pytest.fixture(scope="module")
def two_results(tmp_path_factory):
    """A scene loaded once and two tiny results from it (seeds 1 and 2), as two runs
    that started together see it."""
    scene = load_scene(cut_copy(tmp_path_factory.mktemp("two")))
    kw = {"method": "ga", "population": 10, "generations": 2, "init": "random", "robust": "none"}
    return scene, optimize(scene, seed=1, **kw), optimize(scene, seed=2, **kw)


@pytest.mark.parametrize(("factor", "written"), [(1 + 1e-12, True), (1 + 1e-6, False)])
def test_the_same_value_is_silent_and_a_better_one_kept(
    tmp_path, monkeypatch, two_results, factor, written
):
    _, res, _ = two_results
    scene = load_scene(cut_copy(tmp_path))
    found = res.best.evaluation.ammvr
    monkeypatch.setattr(writeback, "_stored_ammvr", lambda s: found * factor)
    done = write_outputs(scene, res, scene.file, tmp_path / "r.json")
    assert (done.refused is None) == written and (tmp_path / "r.json").exists() == written
    if written:
        assert done.note is None  # no "better than the same value" warning
    else:
        assert done.refused == "kept"
        stored, got = two_values(found * factor, found)
        assert stored != got and f"AMMVR {stored}" in done.message and got in done.message


# --- concurrent write-backs --------------------------------------------------------------


def test_two_runs_writing_one_scene_at_once_lose_no_placement(tmp_path):
    scene = cut_copy(tmp_path)
    old = yaml.safe_load(scene.read_text())
    runs = [
        cli("optimize", scene, "--seed", s, "--replace", "--result", tmp_path / f"r{s}.json",
            *FAST, cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        for s in (1, 2)
    ]  # fmt: skip
    outs = [p.communicate(timeout=120) for p in runs]
    assert [p.returncode for p in runs] == [0, 0], outs
    assert all("wrote" in out for out, _ in outs)
    raw = yaml.safe_load(scene.read_text())
    found = [json.loads((tmp_path / f"r{s}.json").read_text())["base"]["pos"] for s in (1, 2)]
    seen = bases(raw)
    # Both placements are in the file (one in base:, the other in history:), and the
    # original base: moved to history once, not twice.
    assert found[0] in seen and found[1] in seen and raw["base"]["pos"] in found
    assert seen.count(old["base"]["pos"]) == bases(old).count(old["base"]["pos"])
    assert len(raw["history"]) == len(old.get("history") or []) + 2
    assert not lock_file(scene).exists()


def test_a_write_back_starts_from_the_file_as_it_is_then(tmp_path, two_results):
    _, a, b = two_results
    stale = load_scene(cut_copy(tmp_path))  # both runs loaded the scene before either wrote
    old = yaml.safe_load(stale.file.read_text())
    for i, res in enumerate((a, b)):
        done = write_outputs(stale, res, stale.file, tmp_path / f"r{i}.json", replace=True)
        assert done.refused is None
    raw = yaml.safe_load(stale.file.read_text())
    assert raw["base"]["pos"] == b.best.stored.pos.tolist()
    assert raw["history"][-1]["base"]["pos"] == a.best.stored.pos.tolist()
    assert raw["history"][-2]["base"] == old["base"]
    assert len(raw["history"]) == len(old.get("history") or []) + 2


def test_an_edit_of_the_problem_during_the_run_writes_nothing(tmp_path, two_results):
    _, res, _ = two_results
    scene = load_scene(cut_copy(tmp_path))
    edited = scene.file.read_text().replace("angle_deg: 300.0", "angle_deg: 290.0")
    scene.file.write_text(edited)
    done = write_outputs(scene, res, scene.file, tmp_path / "r.json", replace=True)
    assert done.refused == "changed" and "problem changed" in done.message
    assert scene.file.read_text() == edited and not (tmp_path / "r.json").exists()


def test_a_change_between_read_and_rename_writes_nothing(tmp_path, monkeypatch, two_results):
    _, res, _ = two_results
    scene = load_scene(cut_copy(tmp_path))
    check = writeback.check_placed_mjcf

    def editor_saves(path, *args):  # runs after the read, before the renames
        check(path, *args)
        with scene.file.open("a") as f:
            f.write("# an editor saved this\n")

    monkeypatch.setattr(writeback, "check_placed_mjcf", editor_saves)
    done = write_outputs(scene, res, scene.file, tmp_path / "r.json", replace=True)
    assert done.refused == "changed" and "changed by another program" in done.message
    assert scene.file.read_text().endswith("# an editor saved this\n")
    assert not (tmp_path / "r.json").exists() and not (tmp_path / "cut.placed.xml").exists()
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []


def _dead_pid() -> int:
    p = subprocess.Popen([sys.executable, "-c", "pass"])
    p.wait()
    return p.pid


@pytest.mark.parametrize("use_flock", [True, False], ids=["flock", "o_excl"])
def test_a_stale_lock_file_does_not_block(tmp_path, use_flock):
    scene = cut_copy(tmp_path)
    lock_file(scene).write_text(f"{_dead_pid()} elsewhere\n")
    t0 = time.monotonic()
    with scene_lock(scene, wait=5.0, use_flock=use_flock) as lock:
        assert lock.read_text().split()[0] == str(os.getpid())
    assert time.monotonic() - t0 < 2.0 and not lock_file(scene).exists()


@pytest.mark.parametrize("use_flock", [True, False], ids=["flock", "o_excl"])
def test_a_live_lock_makes_the_second_writer_wait_then_give_up(tmp_path, use_flock):
    scene = cut_copy(tmp_path)
    held, release = threading.Event(), threading.Event()

    def holder():
        with scene_lock(scene, use_flock=use_flock):
            held.set()
            release.wait(10)

    t = threading.Thread(target=holder)
    t.start()
    try:
        assert held.wait(5)
        locked = pytest.raises(OutputError, match=f"locked by PID {os.getpid()}")
        with locked, scene_lock(scene, wait=0.3, use_flock=use_flock):
            pass
    finally:
        release.set()
        t.join()
    with scene_lock(scene, wait=1.0, use_flock=use_flock):
        pass  # free again


# --- outputs checked before the work -----------------------------------------------------


@pytest.fixture
def no_work(monkeypatch):
    """Every long job fails the test if it starts: the output checks must come first."""

    def fail(*a, **k):
        raise AssertionError("the work started before the output check")

    import placement.cli.paper
    import placement.search.optimize
    import placement.sim.plots
    import placement.sim.render

    monkeypatch.setattr(placement.search.optimize, "optimize", fail)
    monkeypatch.setattr(placement.sim.render, "render_video", fail)
    monkeypatch.setattr(placement.sim.render, "render_poster", fail)
    monkeypatch.setattr(placement.sim.plots, "plot_result", fail)
    monkeypatch.setattr(placement.sim.plots, "plot_scene", fail)
    monkeypatch.setattr(placement.cli.paper, "run_table1", fail)


def _read_only(tmp_path: Path) -> Path:
    if os.geteuid() == 0:
        pytest.skip("root ignores permissions")
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    return ro


@pytest.mark.parametrize(
    ("command", "flag", "where"),
    [
        ("optimize", "--output", "sys"),
        ("optimize", "--output", "under_file"),
        ("optimize", "--output", "read_only"),
        ("optimize", "--result", "sys"),
        ("optimize", "--result", "under_file"),
        ("render", "-o", "sys"),
        ("render", "-o", "under_file"),
        ("render", "-o", "read_only"),
        ("render", "--poster", "sys"),
        ("plot", "-o", "sys"),
        ("plot", "-o", "under_file"),
        ("paper", "--output", "sys"),
    ],
)
def test_an_unwritable_output_is_one_line_before_the_work(
    tmp_path, capsys, optimized, no_work, command, flag, where
):
    if where == "sys" and not SYS.is_dir():
        pytest.skip("no /sys")
    folder = {"sys": SYS, "under_file": tmp_path / "file"}.get(where) or _read_only(tmp_path)
    (tmp_path / "file").write_text("a regular file\n")
    name = {"render": "x.mp4", "plot": "figs"}.get(command, "x.yaml")
    if flag == "--poster":
        name = "p.png"
    target = folder / name
    source = {
        "optimize": [cut_copy(tmp_path / "s")],
        "render": [optimized[1]],
        "plot": [optimized[1]],
        "paper": ["--quick"],
    }[command]
    code, out, err = run([command, *source, flag, target], capsys)
    line = one_line(err)
    assert code == 2 and out == "" and line.startswith("placement: error:")
    assert str(target) in line and flag in line and "fix:" in line


def test_a_failure_at_write_time_is_one_line_naming_the_file(
    tmp_path, capsys, monkeypatch, optimized
):
    if not SYS.is_dir():
        pytest.skip("no /sys")
    full = pytest.raises(OutputError, match=r"x\.txt: cannot write: No space left")
    with full, atomic_path(tmp_path / "x.txt") as tmp:
        tmp.write_text("half")
        raise OSError(28, "No space left on device")
    assert list(tmp_path.iterdir()) == []  # the temporary file is gone
    # The check passed (say the folder became read-only since): the writer itself fails.
    import placement.cli.render

    monkeypatch.setattr(placement.cli.render, "check_output_file", lambda p, what: p)
    argv = ["render", optimized[1], "--no-video", "--poster", SYS / "p.png"]
    code, _, err = run([*argv, "--width", "32", "--height", "24"], capsys)
    assert code == 2 and "/sys/p.png: cannot write" in one_line(err)


def test_output_checks_create_nothing(tmp_path):
    assert check_output_file(tmp_path / "a" / "b" / "x.json", "--result").name == "x.json"
    check_output_folder(tmp_path / "figs" / "sub", "-o")
    assert list(tmp_path.iterdir()) == []
    with pytest.raises(OutputError, match="is a folder"):
        check_output_file(tmp_path, "--output")


# --- result files ------------------------------------------------------------------------


def test_a_result_names_its_scene_relative_to_itself(optimized):
    scene, result, _, _ = optimized
    data = json.loads(result.read_text())
    assert data["scene"] == "../cut.yaml" and data["scene_absolute"] == str(scene)
    assert len(data["scene_digest"]) == 64


def test_a_result_reads_from_any_folder_and_after_a_move(tmp_path, capsys, monkeypatch, optimized):
    scene, result, _, _ = optimized
    monkeypatch.chdir(tmp_path)
    code, _, err = run(["validate", result, "--json"], capsys)
    assert code == 0 and "warning" not in err
    # Only the result moved: the absolute path finds the scene.
    shutil.copy(result, tmp_path / "alone.json")
    assert run(["validate", "alone.json"], capsys)[0] == 0
    # Scene and results moved together: the relative path wins (the moved copy is read:
    # a problem edit in it makes the result stale, the original is not).
    moved = tmp_path / "moved"
    shutil.copytree(scene.parent, moved)
    copy = moved / "cut.yaml"
    copy.write_text(copy.read_text().replace("position_mm: 0.2", "position_mm: 0.3"))
    code, out, err = run(["validate", moved / "results" / "cut.json"], capsys)
    assert code == 2 and out == ""
    line = one_line(err)
    assert "changed since" in line and "--force" in line and "re-run `placement optimize`" in line


def test_a_stale_result_is_refused_by_every_reader(tmp_path, capsys, monkeypatch, optimized):
    scene = optimized[0]
    moved = tmp_path / "moved"
    shutil.copytree(scene.parent, moved)
    copy, res = moved / "cut.yaml", moved / "results" / "cut.json"
    # An edit of base: only (another optimize's write-back) keeps the result valid.
    text = copy.read_text()
    copy.write_text(re.sub(r"(?m)^  date: '[^']*'$", "  date: 'later'", text, count=1))
    assert copy.read_text() != text
    assert run(["validate", res], capsys)[0] == 0
    copy.write_text(copy.read_text().replace("angle_deg: 300.0", "angle_deg: 290.0"))
    for argv in (["validate", res], ["plot", res, "-o", tmp_path / "f"],
                 ["render", res, "-o", tmp_path / "v.mp4"]):  # fmt: skip
        code, _, err = run(argv, capsys)
        assert code == 2 and "scene_digest: the scene" in one_line(err), argv
    import placement.sim.plots

    monkeypatch.setattr(placement.sim.plots, "plot_result", lambda *a: [])
    code, _, err = run(["plot", res, "-o", tmp_path / "f", "--force"], capsys)
    assert code == 0 and "warning: --force" in one_line(err)


def test_an_old_result_without_digest_loads_with_a_warning(capsys, monkeypatch, optimized):
    scene, result, _, _ = optimized
    data = json.loads(result.read_text())
    for key in ("scene_absolute", "scene_digest"):
        data.pop(key)
    data["scene"] = "cut.yaml"  # relative to the folder optimize ran in, as before
    old = result.parent / "old.json"
    old.write_text(json.dumps(data))
    monkeypatch.chdir(scene.parent)
    code, _, err = run(["validate", old], capsys)
    assert code == 0 and "scene_digest: missing" in one_line(err)


# --- honest budgets, progress, Ctrl-C ----------------------------------------------------


def test_de_reports_the_population_and_generations_that_ran(tmp_path, capsys):
    scene = cut_copy(tmp_path)
    argv = ["optimize", scene, "--method", "de", "--population", "10", "--generations", "3"]
    argv += ["--init", "random", "--output", tmp_path / "o.yaml", "--result", tmp_path / "r.json"]
    code, out, err = run(argv, capsys)
    assert code == 0
    # 3 genes: scipy's population is a multiple of 3, 12 >= 10; the budget of 30
    # evaluations in whole generations of 12 is 2 of them.
    assert "population 12 (10 asked)" in out and "2 of 3 generations run" in out
    assert "de ran 12 members per generation, not 10" in err and "2 generations, not 3" in err
    data = json.loads((tmp_path / "r.json").read_text())
    assert data["budget"] == {
        "population": 12, "population_asked": 10, "generations": 2, "generations_asked": 3
    }  # fmt: skip
    assert data["evaluations"] == 24 == 12 * data["generations"]


class Tty(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_progress_is_a_bar_on_a_terminal_and_json_stays_clean(tmp_path, capsys, monkeypatch):
    scene = cut_copy(tmp_path)
    argv = ["optimize", scene, "--output", tmp_path / "o.yaml", "--result", tmp_path / "r.json"]
    argv += ["--json", *FAST[:-1]]
    tty = Tty()
    monkeypatch.setattr(sys, "stderr", tty)
    assert main([str(a) for a in argv]) == 0
    out = capsys.readouterr().out
    assert json.loads(out) == json.loads((tmp_path / "r.json").read_text())
    assert "gen 2/2" in tty.getvalue() and "best 0." in tty.getvalue()


def test_progress_off_a_terminal_is_sparse():
    log = io.StringIO()
    with Progress(50, "frame", stream=log, interval=3600) as bar:
        for i in range(50):
            bar.update(i + 1)
    assert log.getvalue() == ""  # a short job prints nothing
    with Progress(3, "frame", stream=log, interval=0) as bar:
        for i in range(3):
            bar.update(i + 1, "2.0 frames/s")
    assert log.getvalue().splitlines()[-1].startswith("frame 3/3  2.0 frames/s  ETA")
    quiet = Tty()
    with Progress(3, "gen", stream=quiet, quiet=True) as bar:
        bar.update(1)
    assert quiet.getvalue() == ""


def test_render_shows_frames_on_a_terminal(tmp_path, capsys, monkeypatch, optimized):
    tty = Tty()
    monkeypatch.setattr(sys, "stderr", tty)
    argv = ["render", optimized[1], "-o", tmp_path / "v.mp4", "--width", "32", "--height", "24"]
    assert (
        main([str(a) for a in [*argv, "--fps", "5", "--duration", "0.6", "--quality", "draft"]])
        == 0
    )
    assert "frame 3/3" in tty.getvalue() and "frames/s" in tty.getvalue()
    assert "3 frames" in capsys.readouterr().out


def test_ctrl_c_prints_the_best_so_far_and_writes_nothing(tmp_path):
    import fcntl
    import pty
    import select
    import struct
    import termios

    scene = cut_copy(tmp_path)
    before = scene.read_bytes()
    master, slave = pty.openpty()  # stderr on a terminal: the progress bar shows it runs
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 120, 0, 0))
    long = ["--method", "ga", "--population", "20", "--generations", "100000", "--stall", "100000"]
    long += ["--yes"]  # estimated beyond an hour: confirmed
    p = cli("optimize", scene, *long, "--result", tmp_path / "r.json", cwd=tmp_path,
            stdout=subprocess.PIPE, stderr=slave)  # fmt: skip
    os.close(slave)
    seen, t0 = b"", time.monotonic()
    try:
        while b"gen 3/" not in seen and time.monotonic() - t0 < 60:
            if select.select([master], [], [], 1.0)[0]:
                seen += os.read(master, 65536)
        assert b"gen 3/" in seen, seen
        p.send_signal(signal.SIGINT)
        out, _ = p.communicate(timeout=60)
        while select.select([master], [], [], 0.5)[0]:
            try:
                chunk = os.read(master, 65536)
            except OSError:  # the child closed the terminal
                break
            if not chunk:
                break
            seen += chunk
    finally:
        if p.poll() is None:
            p.kill()
        os.close(master)
    text = seen.decode(errors="replace")
    assert p.returncode == 130 and out == b""
    assert "interrupted after" in text and "best so far: AMMVR 0." in text
    assert "base pos [" in text and "q_start [" in text and "Traceback" not in text
    assert scene.read_bytes() == before and not (tmp_path / "r.json").exists()
