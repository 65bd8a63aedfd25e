"""A writer killed at random points (issue 18): the harness of tests/test_faults_kill.py.

Run as ``python tests/fault_writer.py WRITER FOLDER SEED KILLS`` (KILLS: processes
actually killed; a write that ends before its kill time is not counted). It sets up WRITER once
(the cutting scene, two tiny results A and B), then forks one child per write: the child
writes version A or B (the other one than the files hold) with the package's own writer,
and the harness SIGKILLs it after a random (seeded) delay in [0, 1.2 x the measured write
time]. The first two children run to the end, giving each file's complete bytes per
version; after each kill every file must hold the bytes of version A or B (or, for the
scene, the old text or a whole new one), and the scene's lock must be free again. One JSON
line on stdout reports the counts.

Forked children share the set-up; the harness itself renders nothing and opens no OpenGL
context, so each child makes its own.
"""

from __future__ import annotations

import hashlib
import json
import os
import signal
import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))  # this checkout's package, not an installed one
CUT = ROOT / "scenes" / "cut_contour_puma560.yaml"
TINY = {"method": "ga", "population": 10, "generations": 2, "init": "random"}


def digest(path: Path) -> str | None:
    try:
        return hashlib.sha256(path.read_bytes()).hexdigest()
    except FileNotFoundError:
        return None


def setup(writer: str, folder: Path) -> tuple[list[Path], Callable[[int], None], Callable]:
    """(the files, write(version), check(before, version) -> problem or None)."""
    import placement
    from placement.scene.scene import load_scene

    folder.mkdir(parents=True, exist_ok=True)
    scene_file = folder / "cut.yaml"
    scene_file.write_text(CUT.read_text().replace("../models/", f"{ROOT}/models/"))
    scene = load_scene(scene_file)
    results, evals = [], []
    if writer not in ("batch", "map"):  # two tiny results, A and B
        results = [placement.optimize(scene, seed=s, **TINY) for s in (1, 2)]
        assert all(r.feasible for r in results)
        evals = [r.best.evaluation for r in results]

    def no_check(before: dict, version: int) -> str | None:
        return None

    if writer == "scene":
        from placement.scene.writeback import write_outputs

        result = folder / "cut.json"
        files = [scene_file, folder / "cut.placed.xml", result]

        def write(v: int) -> None:
            done = write_outputs(
                load_scene(scene_file), results[v], scene_file, result, replace=True
            )
            assert done.refused is None, done.message

        def check(before: dict, version: int) -> str | None:
            import yaml

            text = scene_file.read_bytes()
            if text == before["text"]:
                return None
            raw = yaml.safe_load(text)  # a torn file does not parse, or lacks these
            want = results[version].best.stored.pos.tolist()
            if raw["base"]["pos"] != want or raw["history"][-1]["base"] != before["base"]:
                return "the scene is neither the old text nor a whole new one"
            load_scene(scene_file)
            return None

        return files, write, check
    if writer == "result":
        from placement.scene.result import save_result

        out = folder / "r.json"
        return [out], lambda v: save_result(out, results[v]), no_check
    if writer == "batch":
        from placement.runs.summary import write_summary

        rows = [[{"scene": "cut", "seed": s, "ammvr": a} for s in range(40)] for a in (0.6, 0.7)]
        summary = folder / "summary"
        files = [summary / "summary.json", summary / "summary.csv"]
        return files, lambda v: write_summary(summary, rows[v]), no_check
    if writer in ("render", "poster"):
        from placement.sim.render import render_poster, render_video

        sides = [placement.placed(scene, r) for r in results]
        if writer == "render":
            out = folder / "v.mp4"

            def write(v: int) -> None:
                render_video(scene, sides[v], out, width=64, height=48, fps=10, duration=0.4)

        else:
            out = folder / "p.png"

            def write(v: int) -> None:
                render_poster(scene, sides[v], out, width=64, height=48, quality="draft")

        return [out], write, no_check
    if writer == "plot":
        from placement.sim.plots import plot_mvr

        out = folder / "mvr_x.png"  # plot_mvr names it after the label
        colors = ("tab:blue", "tab:red")
        return [out], lambda v: plot_mvr(scene, "x", evals[v], folder, colors[v]), no_check
    if writer == "map":
        from placement.runs.map_picture import write_map_png
        from placement.runs.placement_map import placement_map

        maps = [placement_map(scene, cells=(3 + v, 3), yaw_samples=2) for v in (0, 1)]
        png, grid, npz = folder / "m.png", folder / "m.json", folder / "m.npz"

        def write(v: int) -> None:
            maps[v].save(grid)
            maps[v].save(npz)
            write_map_png(scene, maps[v], png)

        return [grid, npz, png], write, no_check
    raise SystemExit(f"unknown writer {writer}")


def trace_atomic_writes(pipe: int) -> None:
    """Makes every ``atomic_path`` of the package report on ``pipe``: ``o`` when its
    temporary file is open (the body writes it next), ``c`` when the body is done (the
    rename follows)."""
    import contextlib

    import placement.files

    original = placement.files.atomic_path

    @contextlib.contextmanager
    def traced(*args, **kwargs):
        with original(*args, **kwargs) as tmp:
            os.write(pipe, b"o")
            yield tmp
            os.write(pipe, b"c")

    for module in list(sys.modules.values()):
        if getattr(module, "__name__", "").startswith("placement") and (
            getattr(module, "atomic_path", None) is original
        ):
            module.atomic_path = traced


def child(write: Callable[[int], None], version: int, pipe: int) -> None:
    try:
        trace_atomic_writes(pipe)
        write(version)
        code = 0
    except BaseException:  # reported by the exit code
        import traceback

        traceback.print_exc()
        code = 3
    os._exit(code)


def run_child(
    write: Callable[[int], None], version: int, kill: tuple[int, float] | None
) -> tuple[bool, list[tuple[bytes, float]]]:
    """Runs one write in a fork: to the end (``kill`` None), or SIGKILLed ``kill[1]`` s
    after its ``kill[0]``-th event (0: after the start; k: the k-th temporary file
    opened). Returns (killed before it ended, the events with their times)."""
    import select

    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:
        os.close(r)
        child(write, version, w)
    os.close(w)
    t0 = time.monotonic()
    events: list[tuple[bytes, float]] = []
    deadline = t0 + kill[1] if kill is not None and kill[0] == 0 else None
    opened = 0
    while True:
        timeout = 0.05 if deadline is None else max(0.0, deadline - time.monotonic())
        ready = select.select([r], [], [], timeout)[0]
        if ready:
            data = os.read(r, 64)
            if not data:  # the child ended
                break
            for b in data:
                events.append((bytes([b]), time.monotonic() - t0))
                if bytes([b]) == b"o":
                    opened += 1
                    if kill is not None and kill[0] == opened and deadline is None:
                        deadline = time.monotonic() + kill[1]
        if deadline is not None and time.monotonic() >= deadline:
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
            os.close(r)
            return True, events
    os.close(r)
    _, status = os.waitpid(pid, 0)
    assert os.waitstatus_to_exitcode(status) == 0, "a write failed"
    return False, events


def main() -> None:
    writer, folder, seed, kills = sys.argv[1], Path(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
    files, write, check = setup(writer, folder)
    complete: list[dict[Path, str | None]] = []
    durations, opens, bodies = [], 0, []
    for v in (0, 1):  # unkilled: the complete bytes of each version
        t0 = time.monotonic()
        _, events = run_child(write, v, None)
        durations.append(time.monotonic() - t0)
        complete.append({f: digest(f) for f in files})
        opened = [t for e, t in events if e == b"o"]
        closed = [t for e, t in events if e == b"c"]
        opens = len(opened)
        bodies += [c - o for o, c in zip(opened, closed, strict=False)]
    body = max(bodies) if bodies else 0.0
    rng = np.random.default_rng(seed)
    stats = {"writer": writer, "kills": 0, "torn": 0, "mid_write": 0, "checked": 0, "lock": 0}
    problems = []
    attempts = 0
    while stats["kills"] < kills and attempts < 3 * kills:  # a write may end before its kill
        attempts += 1
        state = {f: digest(f) for f in files}
        held = [v for v in (0, 1) if all(complete[v][f] == state[f] for f in files)]
        version = 1 - held[0] if held else 0
        before = {"text": files[0].read_bytes()}
        if writer == "scene":
            import yaml

            before["base"] = yaml.safe_load(before["text"])["base"]
        if opens and rng.random() < 0.5:  # while a temporary file is being written
            kill = (int(rng.integers(1, opens + 1)), float(rng.uniform(0.0, 1.5 * body)))
        else:  # anywhere in the whole write, computing included
            kill = (0, float(rng.uniform(0.0, 1.2 * max(durations))))
        killed, _ = run_child(write, version, kill)
        stats["kills"] += killed
        litter = [p for p in folder.rglob(".*") if p.is_file() and not p.name.endswith(".lock")]
        stats["mid_write"] += bool(litter)  # a temporary file left: the kill hit a write
        for p in litter:
            p.unlink()
        for f in files:
            stats["checked"] += 1
            now = digest(f)
            whole = now in (complete[0][f], complete[1][f], state[f])
            if writer == "scene" and f == files[0]:
                problem = check(before, version)
            else:
                problem = None if whole else f"{f.name}: neither version's bytes"
            if problem:
                stats["torn"] += 1
                problems.append(problem)
        if writer == "scene":
            from placement.lock import file_lock

            with file_lock(files[0], wait=1.0):  # a dead writer's flock is released
                stats["lock"] += 1
    report = {
        **stats,
        "attempts": attempts,
        "problems": problems[:3],
        "write_s": durations,
        "body_s": body,
    }
    print(json.dumps(report), flush=True)


if __name__ == "__main__":
    main()
