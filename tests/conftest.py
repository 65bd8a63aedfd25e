"""Shared fixtures: the shipped robot models and scenes."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
MODELS = {
    "paper": ROOT / "models" / "puma560_paper" / "puma560.xml",
    "real": ROOT / "models" / "puma560" / "puma560.xml",
}
SCENES = sorted((ROOT / "scenes").glob("*.yaml"))


@pytest.fixture(params=sorted(MODELS), scope="session")
def robot(request):
    from placement.robot.model import Robot

    return Robot.load(MODELS[request.param])
