"""Reading scene files: YAML 1.2 numbers, duplicate keys, degenerate geometry, cell MJCF errors.

Each failure is one :class:`~placement.errors.SceneError` line naming the file, the dotted
field (or the line and column) and the fix, and no Python warning escapes on the way
(``-W error`` in a subprocess, ``warnings.simplefilter("error")`` in process).
"""

from __future__ import annotations

import math
import re
import subprocess
import sys
import warnings

import numpy as np
import pytest

from placement.cell.workcell import assemble
from placement.errors import CellError, SceneError, one_line
from placement.geometry.pose import Pose
from placement.path.curves import Arc, Helix, Line, SplineCurve
from placement.path.path import ToolPath
from placement.scene.scene import load_scene
from placement.scene.yaml_file import parse_yaml, read_yaml

from conftest import ROOT

SCENES = ROOT / "scenes"


def _text(name: str) -> str:
    """A shipped scene's text, its model paths made absolute (for a copy in tmp_path)."""
    return (SCENES / name).read_text().replace("../models/", f"{ROOT / 'models'}/")


def _scene_file(tmp_path: ToolPath, text: str, name: str = "scene.yaml") -> ToolPath:
    path = tmp_path / name
    path.write_text(text)
    return path


def _edit(name: str, old: str, new: str) -> str:
    text = _text(name)
    assert text.count(old) == 1, old
    return text.replace(old, new)


def _load_error(path: ToolPath) -> str:
    """The one-line SceneError of loading ``path``, with every warning an error."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(SceneError) as info:
            load_scene(path)
    message = str(info.value)
    assert len(message.splitlines()) == 1, message
    assert message.startswith(f"{path}: ") and "; fix: " in message, message
    return message


def _load(path: ToolPath):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        return load_scene(path)


CUT = "cut_contour_puma560.yaml"
WELD = "pipe_weld_puma560.yaml"
PAPER = "paper_puma560.yaml"
ARC = "angle_deg: 300.0"  # the cut contour's arc
TOLERANCE = "tolerance: {position_mm: 0.2, orientation_deg: 0.05}\n"


# ------------------------------------------------------------------------ duplicate keys


def test_a_repeated_top_level_key_names_both_lines(tmp_path):
    # The issue's case: a second tolerance: used to win silently (12 nodes became 3).
    text = _edit(CUT, TOLERANCE, TOLERANCE + "tolerance: {position_mm: 2.0, orientation_deg: 1}\n")
    line = text.splitlines().index(TOLERANCE.strip()) + 1
    message = _load_error(_scene_file(tmp_path, text))
    assert f": tolerance: duplicate key, first at line {line}, again at line {line + 1}; fix: " in (
        message
    )


def test_a_repeated_nested_key_names_its_dotted_path_and_both_lines(tmp_path):
    text = _edit(WELD, "  site: tcp\n", "  site: tcp\n  ik: newton\n  site: flange\n")
    lines = text.splitlines()
    first, again = lines.index("  site: tcp") + 1, lines.index("  site: flange") + 1
    message = _load_error(_scene_file(tmp_path, text))
    assert f"robot.site: duplicate key, first at line {first}, again at line {again}" in message


def test_a_repeated_key_in_a_list_item_and_on_one_line():
    with pytest.raises(
        SceneError, match=r"^s\.yaml: a\.b\[1\]\.c: duplicate key, first at line 4, "
    ):
        parse_yaml("a:\n  b:\n  - {c: 1}\n  - c: 1\n    d: 2\n    c: 3\n", "s.yaml")
    with pytest.raises(
        SceneError, match=r"k\[0\]\.t: .*line 2 column 4, again at line 2 column 10"
    ):
        parse_yaml("k:\n- {t: 1, t: 2}\n", "s.yaml")
    with pytest.raises(SceneError, match="duplicate key"):  # 1 and 1.0 are one dict key
        parse_yaml("1: a\n1.0: b\n", "s.yaml")


def test_merge_keys_may_be_overridden():
    data = parse_yaml("d: &d {p: 1, q: 2}\ne:\n  <<: *d\n  p: 3\n", "s.yaml")
    assert data["e"] == {"p": 3, "q": 2}


# --------------------------------------------------------------------- YAML 1.2 scalars

NUMBERS = [
    ("1e6", 1e6),
    ("1e-1", 0.1),
    ("-2E+3", -2000.0),
    ("1E3", 1000.0),
    (".5", 0.5),
    ("-.5", -0.5),
    ("+1.0", 1.0),
    ("1.", 1.0),
    ("1.0e+6", 1e6),  # YAML 1.1's spelling still reads
    ("1.5e-3", 1.5e-3),
    ("0x1F", 31),
    ("0o17", 15),
    ("0b101", 5),
    ("1_000", 1000),
    ("-7", -7),
    ("+7", 7),
    ("0", 0),
    ("007", 7),  # 7 in YAML 1.1 (octal) and 1.2 (decimal) alike
    ("09", 9),
    (".inf", math.inf),
    ("-.Inf", -math.inf),
    ("+.INF", math.inf),
]


@pytest.mark.parametrize(("text", "value"), NUMBERS, ids=[t for t, _ in NUMBERS])
def test_yaml_1_2_numbers(text, value):
    got = parse_yaml(f"a: {text}\n", "s.yaml")["a"]
    assert got == value and type(got) is type(value)


def test_nan_reads_as_a_float():
    assert math.isnan(parse_yaml("a: .nan\n", "s.yaml")["a"])


OTHER_SCALARS = [
    ("true", True),
    ("True", True),
    ("FALSE", False),
    ("yes", "yes"),  # YAML 1.1 booleans are text in YAML 1.2
    ("No", "No"),
    ("on", "on"),
    ("off", "off"),
    ("~", None),
    ("null", None),
    ("", None),
    ("'1e6'", "1e6"),
    ("12e", "12e"),
    ("1:30", "1:30"),  # not YAML 1.1's base-60 90
    ("=", "="),
    ("e3", "e3"),
    (".", "."),
    ("abc", "abc"),
]


@pytest.mark.parametrize(("text", "value"), OTHER_SCALARS, ids=[t for t, _ in OTHER_SCALARS])
def test_booleans_nulls_and_strings(text, value):
    got = parse_yaml(f"a: {text}\n", "s.yaml")["a"]
    assert got == value and type(got) is type(value)


def test_an_ambiguous_leading_zero_is_refused():
    with pytest.raises(SceneError, match=r"s\.yaml: line 2: .*010 is ambiguous: YAML 1.1 reads "):
        parse_yaml("a: 1\nb: 010\n", "s.yaml")


def test_the_shipped_scenes_read_as_with_yaml_safe_load():
    import yaml

    for path in sorted(SCENES.glob("*.yaml")):
        assert read_yaml(path) == yaml.safe_load(path.read_text()), path.name


def test_yaml_1_2_numbers_in_a_scene(tmp_path):
    # 1e2 deg (refused as "not a number" before) gives the same scene as 100.0.
    a = _load(_scene_file(tmp_path, _edit(CUT, ARC, "angle_deg: 1e2"), "a.yaml"))
    b = _load(_scene_file(tmp_path, _edit(CUT, ARC, "angle_deg: 100.0"), "b.yaml"))
    assert a.path.length == b.path.length
    c = _load(
        _scene_file(
            tmp_path,
            _edit(CUT, TOLERANCE, "tolerance: {position_mm: 2e-1, orientation_deg: 5E-2}\n"),
            "c.yaml",
        )
    )
    assert c.tolerance.position == pytest.approx(2e-4)
    d = _load(_scene_file(tmp_path, _edit(CUT, "max_nodes: 128", "max_nodes: 1.28e2"), "d.yaml"))
    assert d.options.max_nodes == 128 and isinstance(d.options.max_nodes, int)


@pytest.mark.parametrize(
    ("old", "new", "fragment"),
    [
        (
            "max_nodes: 128",
            "max_nodes: 12.5",
            "checks.max_nodes: must be an integer >= 1, got 12.5",
        ),
        ("max_nodes: 128", "max_nodes: 1e9", "checks.max_nodes: 1000000000 is far more"),
        ("deviation_checks: 5,", "deviation_checks: 1e8,", "checks.deviation_checks: 100000000"),
        (
            "use_frenet: true",
            "use_frenet: yes",
            "use_frenet: must be true or false, got 'yes' (text in YAML 1.2); fix: write true",
        ),
        ("enabled: true", "enabled: on", "collisions.enabled: must be true or false, got 'on'"),
    ],
)
def test_integers_and_booleans_in_a_scene(tmp_path, old, new, fragment):
    assert fragment in _load_error(_scene_file(tmp_path, _edit(WELD, old, new)))


# ------------------------------------------------------------------ YAML syntax, encoding


@pytest.mark.parametrize(
    ("text", "pattern"),
    [
        ("robot: [unclosed\n", r"line 2: not valid YAML at column 1: expected ',' or ']'"),
        ("a: 1\nb: c: d\n", r"line 2: not valid YAML at column 5: mapping values are not allowed"),
        ("a: 1\nb: \x01\n", r"line 2: not valid YAML at column 4: character #x0001"),
        ("a: !!float abc\n", r"line 1: not a valid value at column 4: 'abc' is not a number"),
        ("a: !!int 1.5\n", r"line 1: not a valid value at column 4: '1.5' is not an integer"),
        ("a: 2026-13-45\n", r"line 1: not a valid value at column 4: '2026-13-45' is not a date"),
        ("a: !!python/object:os.system x\n", r"line 1: not valid YAML at column 4: could not"),
        ("a: 1\n---\nb: 2\n", r"line 2: not valid YAML at column 1: .*single document"),
    ],
)
def test_yaml_errors_are_one_line_with_the_file_line_and_column(tmp_path, text, pattern):
    message = _load_error(_scene_file(tmp_path, text))
    assert re.search(pattern, message), message


def test_a_file_that_is_not_utf8(tmp_path):
    path = tmp_path / "latin1.yaml"
    path.write_bytes("name: caf\u00e9\nrobot: {}\n".encode("latin-1"))
    assert "line 1: not UTF-8 text (byte 0xe9); fix: save the file as UTF-8" in _load_error(path)


def test_an_empty_scene(tmp_path):
    assert "the file is empty" in _load_error(_scene_file(tmp_path, "# nothing\n"))


# -------------------------------------------------------------------- degenerate geometry

DEGENERATE = [
    # (scene, old, new, fragment of the message)
    (
        CUT,
        ARC,
        "angle_deg: 1e-9",
        "path.curve.angle_deg: 1e-09 deg is degenerate (arc length "
        "1.75e-12 m); fix: remove the arc or give |angle_deg| >= 0.00058",
    ),
    (CUT, ARC, "angle: 1e-7", "path.curve.angle: 1e-07 rad is degenerate"),
    (CUT, ARC, "angle_deg: .nan", "path.curve.angle_deg: must be a finite number, got nan"),
    (CUT, ARC, "angle_deg: -.inf", "path.curve.angle_deg: must be a finite number, got -inf"),
    (CUT, ARC, "angle_deg: 1e300", "path.curve.angle_deg: 1e+300 is out of range"),
    (
        CUT,
        "start: [0.1, 0.0, 0.4]",
        "start: [0.0, 0.0, 0.9]",
        "path.curve.start: lies 0 m from the arc axis (a degenerate radius)",
    ),
    (
        CUT,
        "start: [0.1, 0.0, 0.4]",
        "start_mm: [1e-4, 0.0, 400]",
        "path.curve.start_mm: lies 0.0001 mm from the arc axis",
    ),
    (
        CUT,
        "normal: [0.0, 0.0, 1.0], start",
        "normal: [0.0, 0.0, 0.0], start",
        "path.curve.normal: zero-length direction",
    ),
    (
        CUT,
        "center: [0.0, 0.0, 0.4]",
        "center: [0.0, .nan, 0.4]",
        "path.curve.center: must be [x, y, z] of finite numbers",
    ),
    (PAPER, "radius: 1.5", "radius: 0", "path.curve.radius: must be > 0, got 0"),
    (PAPER, "radius: 1.5", "radius: -1.5", "path.curve.radius: must be > 0, got -1.5"),
    (
        PAPER,
        "radius: 1.5",
        "radius_mm: 1e-6",
        "path.curve.radius_mm: 1e-06 mm is a degenerate "
        "radius; fix: give a radius of at least 0.001 mm",
    ),
    (PAPER, "turns: 0.527", "turns: 1e-12", "path.curve.turns: 1e-12 is degenerate (helix length"),
    (PAPER, "turns: 0.527", "turns: 0", "path.curve.turns: must be > 0, got 0"),
    (PAPER, "pitch: 1.0", "pitch: .inf", "path.curve.pitch: must be a finite number, got inf"),
    (WELD, "duration: 10.0", "duration: 0", "speed.duration: must be > 0, got 0"),
    (WELD, "duration: 10.0", "duration: -1e-1", "speed.duration: must be > 0, got -0.1"),
    (WELD, "duration: 10.0", "duration: .nan", "speed.duration: must be a finite number, got nan"),
    (CUT, "speed: 0.03}", "speed: 0.0}", "speed.speed: must be > 0, got 0.0"),
    (
        CUT,
        "speed: 0.03}",
        "speed: 1e-320}",
        "speed.speed: 9.99989e-321 m/s gives a duration of inf s over the path's 0.5236 m, "
        "outside 0.001 to 3600 s; fix: give a speed in [0.00015, 520] m/s, or split the path",
    ),
    (CUT, "speed: 0.03}", "speed: 1e6}", "speed.speed: 1e+06 m/s gives a duration of 5.24e-07 s"),
    (WELD, "duration: 10.0", "duration: 1e9", "speed.duration: 1e+09 s is outside 0.001 to 3600 s"),
    (
        WELD,
        "speed: {type: constant, duration: 10.0}",
        "speed: {type: trapezoidal, duration: 10.0, accel_fraction: 1e-300}",
        "speed.accel_fraction: 1e-300 is degenerate (a ramp of 1e-299 s); fix: give a value in "
        "[0.001, 0.5]",
    ),
    (CUT, "position_mm: 0.2", "position_mm: 0", "tolerance.position_mm: must be > 0"),
    (CUT, "position_mm: 0.2", "position_mm: .nan", "tolerance.position_mm: must be a finite"),
    (WELD, "tilt_deg: 180.0", "tilt_deg: .inf", "path.orientation.tilt_deg: must be a finite"),
    (
        PAPER,
        "start_deg: [0.0, 150.0, 0.0]",
        "start_deg: [0.0, .nan, 0.0]",
        "path.orientation.start_deg: must be [x, y, z] of finite numbers",
    ),
    (PAPER, "wx: [1, 1, 1, 1, 1, 1]", "wx: [1, 1, 1, 1, .inf, 1]", "mvr.wx[4]: must be a finite"),
    (PAPER, "wx: [1, 1, 1, 1, 1, 1]", "wx: [1, 1, 1, 1, 0, 1]", "mvr.wx: entries must be > 0"),
]


@pytest.mark.parametrize(
    ("scene", "old", "new", "fragment"), DEGENERATE, ids=[d[2] for d in DEGENERATE]
)
def test_degenerate_or_non_finite_values_are_refused(tmp_path, scene, old, new, fragment):
    message = _load_error(_scene_file(tmp_path, _edit(scene, old, new)))
    assert fragment in message, message


def _curve_scene(
    tmp_path: ToolPath, curve: str, orientation: str = "{type: fixed, quat: [0, 1, 0, 0]}"
):
    text = _text(CUT)
    start = text.index("  curve: {type: arc")
    end = text.index("speed:")
    text = text[:start] + f"  curve: {curve}\n  orientation: {orientation}\n" + text[end:]
    return _scene_file(tmp_path, text)


CURVES = [
    (
        "{type: line, start: [0.5, 0, 0.4], end: [0.5, 0, 0.4]}",
        "path.curve.end: 0 m from start: a degenerate line; fix: remove the line or end it at "
        "least 1e-06 m from start",
    ),
    (
        "{type: line, start_mm: [500, 0, 400], end_mm: [500, 0, 400.0001]}",
        "path.curve.end_mm: 0.0001 mm from start: a degenerate line; fix: remove the line or "
        "end it at least 0.001 mm from start",
    ),
    (
        "{type: spline, waypoints: [[0.5, 0, 0.4], [0.6, 0, 0.4], [0.6, 0, 0.4], [0.7, 0.1, 0.4]]}",
        "path.curve.waypoints[2]: 0 m from waypoints[1] (coincident points)",
    ),
    (
        "{type: composite, segments: [{type: line, start: [0.5, 0, 0.4], end: [0.6, 0, 0.4]},"
        " {type: line, start: [0.6, 0, 0.4], end: [0.6, 0.1, 0.4]},"
        " {type: arc, center: [0.6, 0.2, 0.4], normal: [0, 0, 1], start: [0.6, 0.1, 0.4],"
        " angle_deg: 1e-9}]}",
        "path.curve.segments[2].angle_deg: 1e-09 deg is degenerate (arc length 1.75e-12 m); fix: "
        "remove the arc or give |angle_deg| >= 0.00058",
    ),
    (
        "{type: composite, segments: [{type: line, start: [0.5, 0, 0.4], end: [0.5, 0, 0.4]}]}",
        "path.curve.segments[0].end: 0 m from start: a degenerate line",
    ),
]


@pytest.mark.parametrize(("curve", "fragment"), CURVES, ids=[f[:40] for _, f in CURVES])
def test_degenerate_curves_are_refused(tmp_path, curve, fragment):
    message = _load_error(_curve_scene(tmp_path, curve))
    assert fragment in message, message


def test_slerp_keys_closer_than_a_micrometre_are_refused(tmp_path):
    orientation = (
        "{type: slerp, keys: [{at: 0.0, quat: [0, 1, 0, 0]}, {at: 1e-9, quat: [0, 0, 1, 0]},"
        " {at: 1.0, quat: [0, 1, 0, 0]}]}"
    )
    path = _curve_scene(
        tmp_path, "{type: line, start: [0.5, 0, 0.4], end: [0.6, 0, 0.4]}", orientation
    )
    assert "path.orientation.keys[1].at: 1e-09 is 1e-10 m along the path from keys[0]" in (
        _load_error(path)
    )


def test_the_curve_constructors_refuse_degenerate_input():
    with pytest.raises(ValueError, match=r"^angle: 1e-09 rad is degenerate"):
        Arc([0, 0, 0], [0, 0, 1], [1, 0, 0], 1e-9)
    with pytest.raises(ValueError, match=r"^angle: 1e-05 rad is degenerate .* >= 0.0001 rad"):
        Arc([0, 0, 0], [0, 0, 1], [0.01, 0, 0], 1e-5)  # 1e-7 m of arc on r = 1 cm
    with pytest.raises(ValueError, match=r"^angle: must be finite"):
        Arc([0, 0, 0], [0, 0, 1], [1, 0, 0], math.nan)
    with pytest.raises(ValueError, match=r"^start: lies 1e-07 m from the arc axis"):
        Arc([0, 0, 0], [0, 0, 1], [1e-7, 0, 0], 1.0)
    with pytest.raises(ValueError, match=r"^end: 1e-07 m from start is a degenerate line"):
        Line([0, 0, 0], [1e-7, 0, 0])
    with pytest.raises(ValueError, match=r"^radius: must be >= 1e-06 m"):
        Helix([0, 0, 0], [0, 0, 1], 1e-7, 0.1, 1.0)
    with pytest.raises(ValueError, match=r"^turns: 1e-09 is degenerate"):
        Helix([0, 0, 0], [0, 0, 1], 0.1, 0.1, 1e-9)
    with pytest.raises(ValueError, match=r"^waypoints\[2\]: 1e-07 m from waypoints\[1\]"):
        SplineCurve([[0, 0, 0], [1, 0, 0], [1, 1e-7, 0], [2, 1, 0]])
    with pytest.raises(ValueError, match=r"^waypoints\[0\]: 5e-07 m from waypoints\[3\]"):
        # The closing point (the repeated first) is dropped; the one before it is too close.
        SplineCurve([[0, 0, 0], [1, 0, 0], [1, 1, 0], [5e-7, 0, 0], [0, 0, 0]], closed=True)
    assert Arc([0, 0, 0], [0, 0, 1], [1, 0, 0], 1e-5).length == pytest.approx(1e-5)


def test_a_path_shorter_than_a_micrometre_is_refused():
    from placement.path.orientation import FixedOrientation

    class Dot(Line):  # a curve type of a library user that does not check its length
        def __init__(self) -> None:
            super().__init__([0, 0, 0], [1, 0, 0])
            self._L = 1e-9

    with pytest.raises(ValueError, match=r"^curve: the path is 1e-09 m long, which is degenerate"):
        ToolPath(Dot(), FixedOrientation([1, 0, 0, 0]))


def test_the_issue_arc_gives_one_line_and_no_warning_on_the_command_line(tmp_path):
    # Before: NaN warnings, then "joint 1 at nan deg is outside [-160.0, 160.0] deg".
    path = _scene_file(tmp_path, _edit(WELD, "angle_deg: 120.0", "angle_deg: 1e-9"))
    run = subprocess.run(
        [sys.executable, "-W", "error", "-m", "placement.cli", "evaluate", str(path), "--json"],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=120,
        check=False,
    )
    assert run.returncode == 2, run.stderr
    assert run.stdout == ""
    assert run.stderr.splitlines() == [
        f"placement: error: {path}: path.curve.angle_deg: 1e-09 deg is degenerate (arc length "
        "9.97e-13 m); fix: remove the arc or give |angle_deg| >= 0.0011"
    ]


# ------------------------------------------------------------------------- cell MJCF errors

BROKEN_CELLS = {
    # file text, what MuJoCo's message must keep
    "parse": (
        '<mujoco>\n<worldbody>\n<body>\n<geom size="1"\n</body></worldbody></mujoco>\n',
        "XML parse error 6: | Error=XML_ERROR_PARSING_ELEMENT ErrorID=6 (0x6) Line number=4",
    ),
    "schema": (
        '<mujoco>\n<worldbody>\n<bodyy name="a">\n</bodyy></worldbody></mujoco>\n',
        "Schema violation: unrecognized element | Element 'bodyy', line 3",
    ),
    "repeated": (
        '<mujoco>\n<worldbody>\n<body name="a">\n<geom name="g" size="1"/>\n'
        '<geom name="g" size="1"/>\n</body></worldbody></mujoco>\n',
        "repeated name 'g' in geom | Element 'geom', line 5",
    ),
}


@pytest.mark.parametrize("kind", sorted(BROKEN_CELLS))
def test_a_broken_cell_mjcf_keeps_mujocos_line_number(tmp_path, kind):
    xml, kept = BROKEN_CELLS[kind]
    cell = tmp_path / "cell.xml"
    cell.write_text(xml)
    text = _edit(CUT, "optimizer:", f"workcell: {{model: {cell}}}\noptimizer:")
    message = _load_error(_scene_file(tmp_path, text))
    assert f"workcell.model: {cell}: MuJoCo cannot load the workcell: " in message
    assert kept in message, message


def test_a_cell_that_does_not_compile_keeps_mujocos_line_number(tmp_path):
    # Parses (so the scene loads) but does not compile: a geom names a mesh that is not there.
    cell = tmp_path / "cell.xml"
    cell.write_text(
        '<mujoco>\n<worldbody>\n<body name="a">\n<geom type="mesh" mesh="nope"/>\n'
        "</body></worldbody></mujoco>\n"
    )
    text = _edit(CUT, "optimizer:", f"workcell: {{model: {cell}}}\noptimizer:")
    scene = _load(_scene_file(tmp_path, text))
    with pytest.raises(CellError) as info:  # the cell layer's error (it knows no scene)
        assemble(scene, Pose(np.array([-0.7, 0.3, 0.0]), np.eye(3)))
    message = str(info.value)
    assert "\n" not in message and "fix: check the cell MJCF" in message
    assert "mesh 'nope' not found in geom 0 | Element name '', id 0, line 4" in message, message


def test_one_line_joins_the_lines_of_an_error():
    assert one_line(ValueError("XML Error: a\nElement 'b', line 3\n")) == (
        "XML Error: a | Element 'b', line 3"
    )
    assert one_line("  one \n\n two\r\nthree\u2028four ") == "one | two | three | four"
    assert one_line(KeyError()) == "KeyError"
    assert one_line(ValueError("")) == "ValueError"


# ------------------------------------------------------------------- the optimizer section


def test_optimizer_counts_may_be_written_as_yaml_1_2_floats(tmp_path):
    text = _edit(CUT, "  top: 3\n", "  top: 3e0\n  samples: 2e4\n  crossover: 1e-1\n")
    config = _load(_scene_file(tmp_path, text)).optimizer
    assert (config.top, config.samples, config.crossover) == (3, 20000, 0.1)
    assert isinstance(config.samples, int)


@pytest.mark.parametrize(
    ("old", "new", "fragment"),
    [
        ("  top: 3\n", "  top: 2.5\n", "optimizer.top: must be an integer >= 1, got 2.5"),
        (
            "  top: 3\n",
            "  top: 3\n  stall: 1e300\n",
            "optimizer.stall: must be an integer >= 1, got 1e+300",
        ),
        (
            "  top: 3\n",
            "  top: 3\n  elitism: no\n",
            "optimizer.elitism: must be true or false, "
            "got 'no' (text in YAML 1.2); fix: write false",
        ),
        (
            "box: {x: [-1.0, -0.25], y: [-0.6, 0.6]}",
            "polygon: [[0, 0], [1e300, 0], [0, 1]]",
            "optimizer.floor.region.polygon: 1e+300 is out of range (|value| <= 1e9)",
        ),
        (
            "box: {x: [-1.0, -0.25], y: [-0.6, 0.6]}",
            "polygon: [[0, 0], [1, .nan], [0, 1]]",
            "optimizer.floor.region.polygon: must be a list of [x, y] of finite numbers",
        ),
    ],
)
def test_optimizer_numbers_are_checked(tmp_path, old, new, fragment):
    message = _load_error(_scene_file(tmp_path, _edit(CUT, old, new)))
    assert fragment in message, message
