"""The OpenGL backend choice (placement.sim.gl): who sets MUJOCO_GL, when, and who wins.

MuJoCo reads MUJOCO_GL once, at its first import, so every check runs in a fresh
interpreter (``sys.executable -c ...``) whose environment has neither MUJOCO_GL nor
PYOPENGL_PLATFORM unless the test sets them.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
LINUX = sys.platform.startswith("linux")
linux_only = pytest.mark.skipif(not LINUX, reason="EGL, OSMesa and GLX exist only on Linux")

REPORT = """
import json, os, sys
def report(**extra):
    mj = sys.modules.get("mujoco")
    print(json.dumps({
        "env": os.environ.get("MUJOCO_GL"),
        "mujoco_imported": mj is not None,
        # bound by `import mujoco` from the MUJOCO_GL it read then (public name)
        "import_time_context": getattr(getattr(mj, "GLContext", None), "__module__", None),
        **extra,
    }))
"""

RENDERER_CONTEXT = """
def renderer_context():
    # The class mujoco.Renderer instantiates now (MuJoCo's private module, read as-is).
    from mujoco.rendering.classic import gl_context
    return getattr(getattr(gl_context, "GLContext", None), "__module__", None)
"""

TINY = (
    "mujoco.MjModel.from_xml_string('<mujoco><worldbody><geom size=\"0.1\"/></worldbody></mujoco>')"
)


def run(code: str, **env: str) -> dict:
    """Runs ``code`` in a fresh interpreter; returns the JSON of its last stdout line."""
    child = {k: v for k, v in os.environ.items() if k not in ("MUJOCO_GL", "PYOPENGL_PLATFORM")}
    child.update(env)
    proc = subprocess.run(
        [sys.executable, "-c", REPORT + RENDERER_CONTEXT + textwrap.dedent(code)],
        cwd=ROOT,
        env=child,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout.strip().splitlines()[-1])


# ------------------------------------------------------------------- (a) the library


@pytest.mark.parametrize(
    "module", ["placement", "placement.fitness.evaluation", "placement.sim.render"]
)
def test_importing_the_library_leaves_mujoco_gl_unset(module):
    out = run(f"import {module}\nreport()")
    assert out["env"] is None, f"import {module} set MUJOCO_GL={out['env']}"
    if module != "placement":  # MuJoCo was imported, and read no MUJOCO_GL
        assert out["mujoco_imported"]
        if LINUX:
            assert out["import_time_context"] == "mujoco.glfw"


def test_default_backend_is_egl_only_on_linux():
    from placement.sim.gl import default_backend

    assert default_backend("Linux") == "egl"
    assert default_backend("Darwin") is None
    assert default_backend("Windows") is None


# ------------------------------------------------------------------- (b) the command line


def test_importing_the_cli_sets_egl_before_mujoco_reads_it():
    # The CLI imports MuJoCo only when it runs; any later import reads the backend set.
    out = run("import placement.cli\nimport mujoco\nreport()")
    if LINUX:
        assert out["env"] == "egl"
        assert out["import_time_context"] == "mujoco.egl", "set after MuJoCo's first import"
    else:
        assert out["env"] is None


def test_python_m_placement_cli_help_sets_egl():
    out = run(
        """
        import runpy
        sys.argv = ["placement", "--help"]
        try:
            runpy.run_module("placement.cli", run_name="__main__", alter_sys=True)
        except SystemExit as exc:
            code = exc.code
        report(code=code)
        """
    )
    assert out["code"] == 0
    assert out["env"] == ("egl" if LINUX else None)
    if LINUX:
        assert out["import_time_context"] == "mujoco.egl"


# ------------------------------------------------------------------- (c) the user's value wins


@linux_only
@pytest.mark.parametrize(
    ("value", "context"),
    [("osmesa", "mujoco.osmesa"), ("glfw", "mujoco.glfw"), ("", "mujoco.glfw")],
)
def test_the_cli_keeps_the_users_mujoco_gl(value, context):
    out = run("import placement.cli\nimport mujoco\nreport()", MUJOCO_GL=value)
    assert out["env"] == value
    assert out["import_time_context"] == context


@linux_only
def test_the_renderer_keeps_the_users_mujoco_gl():
    out = run(
        f"""
        import mujoco
        from placement.errors import RenderError
        from placement.sim.render import make_renderer
        try:
            make_renderer({TINY}, 32, 24).close()
            error = None
        except RenderError as exc:  # no libOSMesa on this machine: fine, it was tried
            error = str(exc)
        report(renderer=renderer_context(), error=error)
        """,
        MUJOCO_GL="osmesa",
    )
    assert out["env"] == "osmesa"
    assert out["renderer"] == "mujoco.osmesa"
    if out["error"] is not None:  # the GL_FIX hint names osmesa too: check the head
        head = "offscreen OpenGL (MUJOCO_GL=osmesa, set in your environment) failed: "
        assert out["error"].startswith(head)


@linux_only
def test_the_renderer_honours_a_mujoco_gl_set_after_mujoco_was_imported():
    out = run(
        f"""
        import mujoco  # reads MUJOCO_GL (unset: GLFW)
        from placement.errors import RenderError
        from placement.sim.render import make_renderer
        os.environ["MUJOCO_GL"] = "osmesa"
        try:
            make_renderer({TINY}, 32, 24).close()
        except RenderError:  # no libOSMesa here: fine, it was tried (anything else fails)
            pass
        report(renderer=renderer_context())
        """
    )
    assert out["import_time_context"] == "mujoco.glfw"
    assert out["renderer"] == "mujoco.osmesa"
    assert out["env"] == "osmesa"


# ------------------------------------------------------------- (d) the private-module fix-up


@linux_only
def test_the_library_renders_with_egl_when_mujoco_gl_is_unset():
    out = run(
        f"""
        import mujoco
        import mujoco.egl
        from placement.sim.render import make_renderer
        r = make_renderer({TINY}, 32, 24)
        image = r.render()
        report(
            renderer=renderer_context(),
            egl=isinstance(r._gl_context, mujoco.egl.GLContext),
            shape=list(image.shape),
        )
        r.close()
        """
    )
    assert out["env"] is None, "the library wrote MUJOCO_GL"
    assert out["import_time_context"] == "mujoco.glfw"  # so the fix-up had work to do
    assert out["renderer"] == "mujoco.egl"
    assert out["egl"]
    assert out["shape"] == [24, 32, 3]


@linux_only
def test_use_renderer_backend_switches_the_renderers_context_class():
    out = run(
        f"""
        import mujoco
        import mujoco.egl
        from placement.sim.gl import use_renderer_backend
        before = renderer_context()
        use_renderer_backend(" EGL ")
        after = renderer_context()
        r = mujoco.Renderer({TINY}, 24, 32)
        egl = isinstance(r._gl_context, mujoco.egl.GLContext)
        r.close()
        use_renderer_backend("egl")  # already in effect: a no-op
        report(before=before, after=after, egl=egl, again=renderer_context())
        """
    )
    assert out["before"] == "mujoco.glfw"
    assert out["after"] == out["again"] == "mujoco.egl"
    assert out["egl"], "mujoco.Renderer did not use the EGL context"
    assert out["import_time_context"] == "mujoco.glfw"  # MuJoCo's public name is untouched
    assert out["env"] is None


def test_use_renderer_backend_leaves_mujocos_import_time_choice_alone():
    out = run(
        """
        import mujoco
        from mujoco.rendering.classic import gl_context
        from placement.sim.gl import use_renderer_backend
        use_renderer_backend("OFF")  # what MuJoCo read at import: nothing to do
        report(has_context=hasattr(gl_context, "GLContext"))
        """,
        MUJOCO_GL="off",  # MuJoCo then binds no GLContext at all
    )
    assert out["env"] == "off"
    assert out["has_context"] is False


@linux_only
def test_use_renderer_backend_names_an_unavailable_backend():
    out = run(
        """
        import mujoco
        from placement.errors import PlacementError, RenderError
        from placement.sim.gl import use_renderer_backend
        try:
            use_renderer_backend("egl")
            error, kind = None, None
        except RenderError as exc:
            error, kind = str(exc), isinstance(exc, PlacementError)
        report(error=error, placement_error=kind, renderer=renderer_context())
        """,
        PYOPENGL_PLATFORM="glx",  # mujoco.egl refuses to load under another PyOpenGL platform
    )
    assert out["error"] is not None, "no RenderError"
    head = "offscreen OpenGL (MUJOCO_GL=egl) failed: MuJoCo's egl context is unavailable: "
    assert out["error"].startswith(head)
    assert "PYOPENGL_PLATFORM" in out["error"]
    assert "libegl1" in out["error"]  # the GL_FIX hint
    assert out["placement_error"]
    assert out["renderer"] == "mujoco.glfw", "a failed switch must leave the context alone"


@linux_only
def test_use_renderer_backend_refuses_a_backend_of_another_platform():
    out = run(
        """
        import mujoco
        from placement.errors import RenderError
        from placement.sim.gl import use_renderer_backend
        try:
            use_renderer_backend("wgl")
            error = None
        except RenderError as exc:
            error = str(exc)
        report(error=error, renderer=renderer_context())
        """
    )
    assert out["error"] is not None
    assert out["error"].startswith("MUJOCO_GL=wgl: not an OpenGL backend of MuJoCo on Linux")
    assert out["renderer"] == "mujoco.glfw"


@linux_only
def test_make_renderer_names_the_remedy_when_the_backend_is_unavailable():
    out = run(
        f"""
        import mujoco
        from placement.errors import RenderError
        from placement.sim.render import make_renderer
        try:
            make_renderer({TINY}, 32, 24)
            error = None
        except RenderError as exc:
            error = str(exc)
        report(error=error)
        """,
        PYOPENGL_PLATFORM="glx",
    )
    assert out["error"] is not None
    assert "MUJOCO_GL=egl" in out["error"]
    assert "apt-get install libegl1" in out["error"]
    assert "MUJOCO_GL=osmesa" in out["error"]


# ------------------------------------------------- (e) a backend that fails: name what works


def test_the_context_error_names_the_variable_and_what_works(monkeypatch):
    """Issue 18 case 10, the message alone (the CLI run below is slow): who set
    MUJOCO_GL, and the probed backends that work; the install hint only when none does."""
    from placement.sim import gl

    monkeypatch.setenv("MUJOCO_GL", "glfw")
    monkeypatch.setattr(gl, "_chosen_here", False)
    monkeypatch.setattr(gl, "working_backends", lambda: ("egl", "glfw"))
    text = str(gl.context_error("glfw", "no display"))
    assert text.startswith("offscreen OpenGL (MUJOCO_GL=glfw, set in your environment) failed")
    assert "fix: MUJOCO_GL=egl works on this machine: set it (or unset MUJOCO_GL" in text
    monkeypatch.setattr(gl, "_chosen_here", True)  # the command line's default, not the user's
    monkeypatch.setattr(gl, "working_backends", lambda: ())
    text = str(gl.context_error("egl", "no EGL"))
    assert "(MUJOCO_GL=egl, the default here)" in text and text.endswith(gl.GL_FIX)


@linux_only
@pytest.mark.slow
def test_a_failing_backend_the_user_set_names_it_and_the_ones_that_work(tmp_path):
    """Issue 18 case 10: MUJOCO_GL=glfw on a machine without a display, where EGL works,
    used to say "install the EGL and Mesa libraries". The message must name the variable
    the user set and the backend that works here (probed, not assumed)."""
    child = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    child.pop("PYOPENGL_PLATFORM", None)
    probe = (  # a context, and MuJoCo's rendering context in it (GLFW makes the first)
        "import mujoco\nc = mujoco.GLContext(8, 8)\nc.make_current()\n"
        "mujoco.MjrContext(mujoco.MjModel.from_xml_string('<mujoco/>'), 100)\nc.free()\n"
    )
    works = tuple(
        name
        for name in ("egl", "glfw", "osmesa")
        if subprocess.run(
            [sys.executable, "-c", probe], env={**child, "MUJOCO_GL": name},
            capture_output=True, timeout=120, check=False,
        ).returncode == 0
    )  # fmt: skip
    if "egl" not in works or "glfw" in works:
        pytest.skip(f"needs EGL working and GLFW failing (no display); here: {works}")
    proc = subprocess.run(
        [sys.executable, "-m", "placement.cli", "render", "scenes/cut_contour_puma560.yaml",
         "-o", str(tmp_path / "v.mp4"), "--duration", "0.1"],
        cwd=ROOT, env={**child, "MUJOCO_GL": "glfw"}, capture_output=True, text=True,
        timeout=300,
    )  # fmt: skip
    assert proc.returncode == 2, proc.stderr
    line = proc.stderr.strip().splitlines()[-1]
    assert "MUJOCO_GL=glfw, set in your environment" in line
    assert "fix: MUJOCO_GL=egl" in line and "works on this machine" in line
    assert "install the EGL" not in line
    assert not (tmp_path / "v.mp4").exists()
    from placement.sim.gl import working_backends  # the package's probe agrees with ours

    got = subprocess.run(
        [sys.executable, "-c", "from placement.sim.gl import working_backends as w; print(w())"],
        cwd=ROOT, env={**child, "MUJOCO_GL": "egl"}, capture_output=True, text=True,
        timeout=300, check=True,
    )  # fmt: skip
    assert eval(got.stdout) == tuple(sorted(works))
    assert working_backends.cache_info().maxsize is None  # probed once per process
