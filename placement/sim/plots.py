"""Figures of placements, after Section 6 of the paper (Figs. 6-9 and 11-15).

Each figure is a PNG written atomically into an output folder. Matplotlib draws through
its Agg canvas (``matplotlib.figure.Figure``, no pyplot, no display). The quantities come
from :func:`placement.fitness.evaluation.evaluate_at` with ``dense=True`` (the spline sampled
densely, :class:`placement.fitness.evaluation.DenseProfile`):

================================  ==========================================  ========
file                              content                                     paper
================================  ==========================================  ========
``deviation.png``                 Delta P [mm] and Delta O [deg] along s,     Fig. 6
                                  against the tolerances
``mvr_<label>.png``               MVR along s (dense), the node values and    Figs. 7-8
                                  the AMMVR line; one per placement
``convergence.png``               best and mean AMMVR per GA generation       Fig. 9
                                  (results with a ``history`` only)
``joint_angles.png``              q_i(t) [deg], placements overlaid           Fig. 11
``joint_speeds.png``              q_dot_i(t) [deg/s], placements overlaid     Fig. 12
``joint_accelerations.png``       q_ddot_i(t) [deg/s^2] of the timed spline   (beyond)
``max_min_variation.png``         max - min of each joint's angle and speed,  Fig. 13
                                  and their sums, as bars
``tcp_speed.png``                 |v|(t) [m/s] and |omega|(t) [deg/s]         Fig. 14
``twist.png``                     v_x..v_z [m/s], omega_x..omega_z [deg/s]    Fig. 15
================================  ==========================================  ========
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from placement.errors import ArgumentError, ResultError
from placement.files import atomic_path
from placement.fitness.cycle_time import joint_accel_limits
from placement.fitness.evaluation import Evaluation, evaluate, evaluate_at
from placement.fitness.problem import Problem
from placement.fitness.trajectory import SplineTrajectory
from placement.geometry.pose import Pose

COLORS = ("#d1495b", "#00798c", "#edae49", "#30638e")
"""Series colours: the first placement (e.g. the initial best) red, the second teal."""
DPI = 110


def slug(label: str) -> str:
    """A file-name-safe form of a label: ``initial best`` -> ``initial_best``."""
    s = re.sub(r"[^A-Za-z0-9]+", "_", label.strip()).strip("_").lower()
    return s or "placement"


def _save(fig: Figure, path: Path) -> Path:
    with atomic_path(path, suffix=".png") as tmp:  # the replaced file's mode, or the umask's
        fig.savefig(tmp, dpi=DPI)
    return path


def _title(label: str, ev: Evaluation) -> str:
    return f"{label} (AMMVR = {ev.ammvr:.5f})"


def _time(scene: Problem, s: np.ndarray) -> np.ndarray:
    return np.asarray(scene.speed_law.time(s, scene.path.length), dtype=float)


def plot_deviation(scene: Problem, evals: Mapping[str, Evaluation], out: Path) -> Path:
    """Fig. 6: position and orientation deviations along the path, with the tolerances."""
    fig = Figure(figsize=(8, 5.5), layout="constrained")
    ax_p, ax_o = fig.subplots(2, 1, sharex=True)
    for (label, ev), c in zip(evals.items(), COLORS, strict=False):
        d = ev.dense
        ax_p.plot(d.s, d.position_deviation * 1e3, color=c, label=_title(label, ev))
        ax_o.plot(d.s, np.degrees(d.orientation_deviation), color=c, label=_title(label, ev))
        for n in ev.nodes:
            ax_p.axvline(n.s, color=c, lw=0.4, alpha=0.3)
    ax_p.axhline(scene.tolerance.position * 1e3, color="k", ls="--", lw=1, label="tolerance")
    ax_o.axhline(
        np.degrees(scene.tolerance.orientation), color="k", ls="--", lw=1, label="tolerance"
    )
    ax_p.set_ylabel("|ΔP| [mm]")
    ax_o.set_ylabel("|ΔO| [deg]")
    ax_o.set_xlabel("arc length s [m]")
    ax_p.set_ylim(bottom=0)
    ax_o.set_ylim(bottom=0)
    ax_p.legend(fontsize=8, loc="upper right")
    ax_p.set_title(f"{scene.name}: deviations along the path (node positions as thin lines)")
    return _save(fig, out / "deviation.png")


def plot_mvr(scene: Problem, label: str, ev: Evaluation, out: Path, color: str) -> Path:
    """Figs. 7-8: MVR along the path (dense spline), the node MVRs and the AMMVR line."""
    fig = Figure(figsize=(8, 4.2), layout="constrained")
    ax = fig.subplots()
    d = ev.dense
    ax.plot(d.s, d.mvr, color=color, label="MVR along the spline (dense)")
    s_n = np.array([n.s for n in ev.nodes])
    m_n = np.array([n.mvr for n in ev.nodes])
    ax.plot(s_n, m_n, "o--", color="k", ms=4, lw=0.8, label="MVR at the nodes (approximation)")
    ax.axhline(ev.ammvr, color="k", ls=":", lw=1.2, label=f"AMMVR = {ev.ammvr:.5f}")
    k = int(np.argmin(d.mvr))
    ax.plot(
        d.s[k],
        d.mvr[k],
        "v",
        color=color,
        ms=7,
        label=f"dense minimum {d.mvr[k]:.5f} at s = {d.s[k]:.3f} m",
    )
    ax.set_xlabel("arc length s [m]")
    ax.set_ylabel("MVR")
    ax.set_title(f"{scene.name}: {_title(label, ev)}")
    ax.legend(fontsize=8)
    return _save(fig, out / f"mvr_{slug(label)}.png")


def plot_convergence(history: Mapping[str, Any], out: Path, title: str = "") -> Path | None:
    """Fig. 9: best and mean fitness (AMMVR) per generation; None when there is no history."""
    best = np.asarray(history.get("best") or [], dtype=float)
    if best.size == 0:
        return None
    mean = np.asarray(history.get("mean") or [], dtype=float)
    fig = Figure(figsize=(8, 4.2), layout="constrained")
    ax = fig.subplots()
    gen = np.arange(best.size)
    ax.plot(gen, best, color=COLORS[1], label="best AMMVR")
    if mean.size == best.size:
        ax.plot(gen, mean, color=COLORS[0], lw=0.8, label="mean fitness")
    handles, labels = ax.get_legend_handles_labels()
    share = history.get("feasible_share")
    if share is not None and len(share) == best.size:
        ax2 = ax.twinx()
        ax2.plot(
            gen,
            np.asarray(share, dtype=float),
            color="0.6",
            lw=0.6,
            ls="--",
            label="feasible share (right axis)",
        )
        ax2.set_ylabel("feasible share", color="0.4")
        ax2.set_ylim(0, 1.05)
        more = ax2.get_legend_handles_labels()  # the twin's line joins the one legend
        handles, labels = handles + more[0], labels + more[1]
    ax.set_xlabel("generation")
    ax.set_ylabel("AMMVR")
    ax.set_title(title or "AMMVR through the generations")
    ax.legend(handles, labels, fontsize=8, loc="lower right")
    return _save(fig, out / "convergence.png")


def _series(scene: Problem, ev: Evaluation, key: str) -> tuple[np.ndarray, np.ndarray]:
    """t [s] and a joint quantity (M, n) at the dense profile's arc lengths: ``q`` [rad]
    or ``qdot`` [rad/s] as the profile holds them, ``qddot`` [rad/s^2] from the timed
    spline through the nodes (:class:`~placement.fitness.trajectory.SplineTrajectory`,
    the one the replay plays and validate checks)."""
    d = ev.dense
    t = _time(scene, d.s)
    if key != "qddot":
        return t, np.asarray(getattr(d, key))
    spline = SplineTrajectory(list(ev.nodes), scene.path.length, scene.speed_law)
    return t, spline.at_time(t)[2]


def _joint_grid(
    scene: Problem,
    evals: Mapping[str, Evaluation],
    key: str,
    ylabel: str,
    title: str,
    file: Path,
    limits: np.ndarray | None = None,
    bounds: tuple[np.ndarray, np.ndarray, str] | None = None,
) -> Path:
    """One panel per joint, placements overlaid; ``limits`` [rad/s] adds each one's
    share of its limit to the legend; ``bounds`` (lower, upper [rad or rad/s], label)
    draws them as dashed lines (the axes then hold them)."""
    n = scene.robot.n
    rows = (n + 1) // 2
    fig = Figure(figsize=(9, 2.0 * rows + 0.8), layout="constrained")
    axes = np.atleast_1d(fig.subplots(rows, 2, sharex=True)).ravel()
    for (label, ev), c in zip(evals.items(), COLORS, strict=False):
        t, values = _series(scene, ev, key)
        values = np.degrees(values)
        for j in range(n):
            extra = ""
            if limits is not None:
                share = np.max(np.abs(values[:, j])) / np.degrees(limits[j])
                extra = f", max {share:.0%} of limit"
            axes[j].plot(t, values[:, j], color=c, label=f"{label}{extra}")
    for j in range(n):
        if bounds is not None:
            lower, upper, what = bounds
            for k, v in enumerate((lower[j], upper[j])):
                if np.isfinite(v):
                    axes[j].axhline(
                        np.degrees(v), color="k", ls="--", lw=0.8, label=what if k == 0 else None
                    )
        axes[j].set_ylabel(f"joint {j + 1} {ylabel}")
        axes[j].legend(fontsize=6)
        axes[j].grid(alpha=0.3)
    for ax in axes[-2:]:
        ax.set_xlabel("time t [s]")
    for ax in axes[n:]:
        ax.set_visible(False)
    fig.suptitle(f"{scene.name}: {title}")
    return _save(fig, file)


def plot_joint_angles(scene: Problem, evals: Mapping[str, Evaluation], out: Path) -> Path:
    """Fig. 11: joint angles along the trajectory, placements overlaid, with the ranges."""
    robot = scene.robot
    return _joint_grid(
        scene,
        evals,
        "q",
        "[deg]",
        "joint angles",
        out / "joint_angles.png",
        bounds=(robot.lower, robot.upper, "joint range"),
    )


def plot_joint_speeds(scene: Problem, evals: Mapping[str, Evaluation], out: Path) -> Path:
    """Fig. 12: joint speeds along the trajectory, with each one's share of its limit
    and the limits +-v_max (Eq. 16) as lines."""
    v = scene.robot.speed_limits
    return _joint_grid(
        scene,
        evals,
        "qdot",
        "[deg/s]",
        "joint speeds",
        out / "joint_speeds.png",
        limits=v,
        bounds=(-v, v, "speed limit"),
    )


def plot_joint_accelerations(scene: Problem, evals: Mapping[str, Evaluation], out: Path) -> Path:
    """Joint accelerations along the trajectory (beyond the paper: the spline is C1, so
    they jump at the nodes), with the model's ``joint_accel_limits`` as lines when it
    has them."""
    a = joint_accel_limits(scene.robot)
    return _joint_grid(
        scene,
        evals,
        "qddot",
        "[deg/s²]",
        "joint accelerations (steps at the nodes: the spline is C1)",
        out / "joint_accelerations.png",
        limits=a,
        bounds=None if a is None else (-a, a, "acceleration limit"),
    )


def plot_max_min_variation(scene: Problem, evals: Mapping[str, Evaluation], out: Path) -> Path:
    """Fig. 13: max - min of each joint's angle and speed, and the sums over the joints."""
    n = scene.robot.n
    fig = Figure(figsize=(9, 4.2), layout="constrained")
    axes = fig.subplots(1, 2)
    names = [str(j + 1) for j in range(n)] + ["sum"]
    x = np.arange(n + 1)
    width = 0.8 / max(len(evals), 1)
    for k, ((label, ev), c) in enumerate(zip(evals.items(), COLORS, strict=False)):
        d = ev.dense
        for ax, key in zip(axes, ("q", "qdot"), strict=True):
            v = np.degrees(getattr(d, key))
            var = v.max(axis=0) - v.min(axis=0)
            bars = np.concatenate([var, [var.sum()]])
            ax.bar(x + (k - (len(evals) - 1) / 2) * width, bars, width, color=c, label=label)
    axes[0].set_ylabel("max - min joint angle [deg]")
    axes[1].set_ylabel("max - min joint speed [deg/s]")
    for ax in axes:
        ax.set_xticks(x, names)
        ax.set_xlabel("joint")
        ax.legend(fontsize=8)
        ax.grid(axis="y", alpha=0.3)
    fig.suptitle(f"{scene.name}: max-min variation of the joint motion")
    return _save(fig, out / "max_min_variation.png")


def plot_tcp_speed(scene: Problem, evals: Mapping[str, Evaluation], out: Path) -> Path:
    """Fig. 14: magnitudes of the TCP's linear and angular velocity, J q_dot."""
    fig = Figure(figsize=(8, 5.5), layout="constrained")
    ax_v, ax_w = fig.subplots(2, 1, sharex=True)
    for (label, ev), c in zip(evals.items(), COLORS, strict=False):
        d = ev.dense
        t = _time(scene, d.s)
        ax_v.plot(t, np.linalg.norm(d.twist[:, :3], axis=1), color=c, label=_title(label, ev))
        ax_w.plot(
            t, np.degrees(np.linalg.norm(d.twist[:, 3:], axis=1)), color=c, label=_title(label, ev)
        )
    ax_v.set_ylabel("|v| [m/s]")
    ax_w.set_ylabel("|ω| [deg/s]")
    ax_w.set_xlabel("time t [s]")
    ax_v.legend(fontsize=8)
    ax_v.set_title(f"{scene.name}: TCP speed (actual twist J q_dot)")
    return _save(fig, out / "tcp_speed.png")


def plot_twist(scene: Problem, evals: Mapping[str, Evaluation], out: Path) -> Path:
    """Fig. 15: the six twist coordinates [v; omega] of the TCP in the world frame."""
    fig = Figure(figsize=(9, 6.8), layout="constrained")
    axes = fig.subplots(3, 2, sharex=True)
    names = ["v_x [m/s]", "v_y [m/s]", "v_z [m/s]", "ω_x [deg/s]", "ω_y [deg/s]", "ω_z [deg/s]"]
    for (label, ev), c in zip(evals.items(), COLORS, strict=False):
        d = ev.dense
        t = _time(scene, d.s)
        tw = np.concatenate([d.twist[:, :3], np.degrees(d.twist[:, 3:])], axis=1)
        for i in range(6):
            axes[i % 3, i // 3].plot(t, tw[:, i], color=c, label=label)
    for i in range(6):
        ax = axes[i % 3, i // 3]
        ax.set_ylabel(names[i])
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("time t [s]")
    fig.suptitle(f"{scene.name}: TCP twist coordinates (world frame)")
    return _save(fig, out / "twist.png")


def plot_placements(
    scene: Problem,
    evaluations: Mapping[str, Evaluation],
    out_dir: str | Path,
    *,
    history: Mapping[str, Any] | None = None,
) -> list[Path]:
    """Writes every figure for one or more evaluated placements.

    Args:
        scene: The scene.
        evaluations: Label -> dense evaluation (``evaluate_at(..., dense=True)``), in
            drawing order (e.g. ``{"initial best": ..., "optimum": ...}``); infeasible
            ones are left out of the figures.
        out_dir: Folder for the PNG files (created); with several paths, a sub-folder
            ``path<k>_<name>`` per path.
        history: The GA history ``{best, mean, feasible_share}`` for Fig. 9, or None.

    Returns:
        The written files.

    Raises:
        ArgumentError: No feasible, densely evaluated placement to plot.
    """
    if not isinstance(evaluations, Mapping) or not evaluations:
        raise ArgumentError(
            "evaluations", "not a non-empty mapping", "give a mapping label -> Evaluation"
        )
    if scene.other_paths:  # one folder of figures per path: path<k>_<name>/
        files: list[Path] = []
        for k, problem in enumerate(scene.paths):
            per = {
                label: ev.per_path[k]
                for label, ev in evaluations.items()
                if len(ev.per_path) == len(scene.paths)
            }
            sub = Path(out_dir) / f"path{k + 1}_{problem.label}"
            files += plot_placements(problem, per, sub, history=history if k == 0 else None)
        return files
    evals = {k: ev for k, ev in evaluations.items() if ev.feasible and ev.dense is not None}
    if not evals:
        raise ArgumentError(
            "evaluations",
            "none is feasible with a dense profile",
            "evaluate a feasible placement with dense=True",
        )
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    files = [plot_deviation(scene, evals, out)]
    files += [
        plot_mvr(scene, label, ev, out, c)
        for (label, ev), c in zip(evals.items(), COLORS, strict=False)
    ]
    if history:
        conv = plot_convergence(history, out, f"{scene.name}: AMMVR through the generations")
        if conv is not None:
            files.append(conv)
    files += [
        plot_joint_angles(scene, evals, out),
        plot_joint_speeds(scene, evals, out),
        plot_joint_accelerations(scene, evals, out),
        plot_max_min_variation(scene, evals, out),
        plot_tcp_speed(scene, evals, out),
        plot_twist(scene, evals, out),
    ]
    return files


def result_placements(result: Mapping[str, Any]) -> list[tuple[str, np.ndarray, Pose]]:
    """(label, q_start [rad], base pose) of a result's initial best (if any) and optimum.

    Raises:
        ResultError: A malformed field, named.
    """
    out = []
    initial = result.get("initial_best")
    if isinstance(initial, Mapping) and initial.get("q_start") is not None:
        out.append(("initial best", *_q_and_base(initial, "initial_best")))
    out.append(("optimum", *_q_and_base(result, "")))
    return out


def _q_and_base(d: Mapping[str, Any], where: str) -> tuple[np.ndarray, Pose]:
    pre = f"{where}." if where else ""
    try:
        q = np.asarray(d["q_start"], dtype=float)
        base = d["base"]
        pos = np.asarray(base["pos"], dtype=float)
        quat = np.asarray(base["quat"], dtype=float)
    except (KeyError, TypeError, ValueError) as exc:
        field = exc.args[0] if isinstance(exc, KeyError) else "q_start/base"
        raise ResultError(f"{pre}{field}: missing or malformed; fix: re-run optimize") from None
    if pos.shape != (3,) or quat.shape != (4,) or not np.all(np.isfinite(quat)):
        raise ResultError(
            f"{pre}base: needs pos [3] and quat [4] (w, x, y, z); fix: re-run optimize"
        )
    return q, Pose.from_quat(pos, quat / np.linalg.norm(quat))


def plot_result(scene: Problem, result: Mapping[str, Any], out_dir: str | Path) -> list[Path]:
    """All figures of a result file: the optimum against the initial generation's best.

    Both placements are re-evaluated densely with :func:`evaluate_at`.

    Args:
        scene: The result's scene, loaded.
        result: The result dict (:func:`placement.scene.result.load_result`).
        out_dir: Output folder.

    Returns:
        The written files.
    """
    evals: dict[str, Evaluation] = {}
    for label, q, base in result_placements(result):
        if q.shape != (scene.robot.n,):
            raise ResultError(
                f"{label}: q_start has {q.size} values, the arm {scene.robot.n}; fix: give "
                "the result of this scene"
            )
        evals[label] = evaluate_at(scene, q, base, dense=True)
    history = result.get("history") if isinstance(result.get("history"), Mapping) else None
    return plot_placements(scene, evals, out_dir, history=history)


def plot_scene(
    scene: Problem, out_dir: str | Path, *, label: str = "scene placement"
) -> list[Path]:
    """All figures of the scene's own placement (no history, a single series)."""
    return plot_placements(scene, {label: evaluate(scene, dense=True)}, out_dir)
