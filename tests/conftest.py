"""Shared fixtures and helpers: the repository root, the shipped robot models and scenes,
scene copies with absolute model paths, and the command line run in-process."""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pytest

ROOT = Path(__file__).resolve().parents[1]
MODELS = {
    "paper": ROOT / "models" / "puma560_paper" / "puma560.xml",
    "real": ROOT / "models" / "puma560" / "puma560.xml",
}
SCENES = sorted((ROOT / "scenes").glob("*.yaml"))
TETRA_OBJ = "v 0 0 0\nv 0.02 0 0\nv 0 0.02 0\nv 0 0 0.02\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
"""A 20 mm tetrahedron as an OBJ file: the smallest mesh MuJoCo reads."""


@pytest.fixture(params=sorted(MODELS), scope="session")
def robot(request):
    from placement.robot.model import Robot

    return Robot.load(MODELS[request.param])


def newton_copy(scene_path: Path, folder: Path) -> Path:
    """A copy of a shipped scene solved by damped Newton (``robot.ik: newton``, no
    branch names), with its relative model paths made absolute."""
    text = _absolute_models(scene_path.read_text())
    text = re.sub(r"(\n\s*ik:\s*)analytic", r"\1newton", text)
    text = re.sub(r"\n\s*branch:[^\n]*", "", text)
    if "ik: newton" not in text:
        text = text.replace("robot:\n", "robot:\n  ik: newton\n", 1)
    out = folder / f"{scene_path.stem}_newton.yaml"
    out.write_text(text)
    return out


def _absolute_models(text: str) -> str:
    """A shipped scene's text with its ``model: ../...`` paths made absolute."""
    return re.sub(r"(model:\s*)\.\./", lambda m: m.group(1) + str(ROOT) + "/", text)


def scene_copy(
    folder: Path,
    src: Path,
    name: str | None = None,
    *,
    replace: Sequence[tuple[str, str]] = (),
    **changes: Any,
) -> Path:
    """A copy of the shipped scene ``src`` in ``folder`` whose model paths are absolute.

    Without ``changes`` the text is copied (comments, ``base:`` and ``history:`` kept), each
    ``(old, new)`` of ``replace`` applied once (``old`` must occur). With ``changes`` the
    YAML is rewritten with those top-level keys set (a mapping merged into the section).
    """
    text = _absolute_models(src.read_text())
    for old, new in replace:
        assert old in text, f"{src.name}: no {old!r} to replace"
        text = text.replace(old, new, 1)
    if changes:
        import yaml

        raw = yaml.safe_load(text)
        for key, value in changes.items():
            if isinstance(value, dict) and isinstance(raw.get(key), dict):
                raw[key] = {**raw[key], **value}
            else:
                raw[key] = value
        text = yaml.safe_dump(raw, sort_keys=False)
    folder.mkdir(parents=True, exist_ok=True)
    out = folder / f"{name or src.stem}.yaml"
    out.write_text(text)
    return out


def run_cli(argv: Sequence[Any], capsys: pytest.CaptureFixture) -> tuple[int, str, str]:
    """``placement ARGV`` in-process: the exit code, stdout and stderr."""
    from placement.cli.main import main

    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err
