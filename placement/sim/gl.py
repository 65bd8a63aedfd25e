"""The one place the OpenGL backend of MuJoCo's offscreen renderer is chosen.

MuJoCo reads the environment variable ``MUJOCO_GL`` once, when ``mujoco`` is first
imported, and binds the OpenGL context class that ``mujoco.Renderer`` will use. This
package renders offscreen, so on Linux it wants EGL (Mesa's EGL runs on the CPU; no GPU or
display needed). What is chosen, and when:

* **A** ``MUJOCO_GL`` **you set always wins**: ``MUJOCO_GL=osmesa placement render ...``
  (or any value MuJoCo accepts: ``egl``, ``osmesa``, ``glx``/``glfw`` on Linux, ``cgl``
  or ``glfw`` on macOS, ``wgl`` or ``glfw`` on Windows). Nothing here overwrites it, even
  when it is set to the empty string.
* **The command line** (``placement ...``, ``python -m placement.cli``) calls
  :func:`choose_backend` when :mod:`placement.cli` is imported, before MuJoCo's first
  import: it sets ``MUJOCO_GL=egl`` on Linux when the variable is unset.
* **The library** never writes ``MUJOCO_GL``: ``import placement`` or any of its modules
  leaves it alone. Only a renderer made by :func:`placement.sim.render.make_renderer` asks
  for :func:`requested_backend` (your ``MUJOCO_GL``, else EGL on Linux) and, if MuJoCo was
  imported with another one, switches the renderer's context class with
  :func:`use_renderer_backend`. (Loading ``mujoco.egl`` or ``mujoco.osmesa`` sets
  ``PYOPENGL_PLATFORM`` when unset; that is MuJoCo's doing.)
* **macOS and Windows** have no EGL: there the default is MuJoCo's own (CGL, falling back
  to GLFW, on macOS; GLFW/WGL on Windows), which needs no setting. Setting
  ``MUJOCO_GL=egl`` there makes ``import mujoco`` itself fail, which is why the default is
  ``egl`` only on Linux.

When no context can be made, :func:`context_error` names the variable (whether you set
it, or the command line chose it) and the backends that work on this machine, each
probed in a subprocess (:func:`working_backends`); only when none works does it name
the libraries to install (:data:`GL_FIX`).

This module imports nothing heavy (MuJoCo only inside :func:`use_renderer_backend`), so
that it can run before MuJoCo's first import.
"""

from __future__ import annotations

import importlib
import os
import platform
import subprocess
import sys
from functools import cache

from placement.errors import RenderError

__all__ = [
    "ENV",
    "GL_FIX",
    "choose_backend",
    "context_error",
    "default_backend",
    "requested_backend",
    "use_renderer_backend",
    "working_backends",
]

ENV = "MUJOCO_GL"
"""The environment variable MuJoCo reads to pick its OpenGL backend."""
GL_FIX = (
    "fix: install the EGL and Mesa libraries (apt-get install libegl1 libgl1-mesa-dri), "
    "or set MUJOCO_GL=osmesa (apt-get install libosmesa6)"
)
"""The remedy named when no offscreen OpenGL context can be made."""

_DEFAULTS = {"Linux": "egl"}
"""The backend chosen when ``MUJOCO_GL`` is unset, per ``platform.system()``; elsewhere
MuJoCo's own default."""
_ENABLED = ("", "enable", "enabled", "on", "true", "1")
"""Values MuJoCo reads as "the platform's default backend"."""
_BACKENDS = {
    # platform.system(): {MUJOCO_GL: module of mujoco's GLContext}, as in MuJoCo 4.0's
    # mujoco/rendering/classic/gl_context.py ("glx" and "wgl" are GLFW there).
    "Linux": {"egl": "mujoco.egl", "osmesa": "mujoco.osmesa", "glx": "mujoco.glfw"},
    "Darwin": {"cgl": "mujoco.cgl"},
    "Windows": {"wgl": "mujoco.glfw"},
}
_PLATFORM_DEFAULT = {"Darwin": "cgl"}
"""What an "enabled" value (``""``, ``on``...) means per platform; elsewhere ``glfw``."""
PROBE_TIMEOUT = 30.0
"""Seconds one backend probe (a subprocess making a tiny context) may take."""
_PROBE = (
    "import mujoco\n"
    "ctx = mujoco.GLContext(8, 8)\n"
    "ctx.make_current()\n"
    "model = mujoco.MjModel.from_xml_string('<mujoco/>')\n"
    "mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_100)\n"
    "ctx.free()\n"
)
_chosen_here = False  # True once choose_backend() set MUJOCO_GL (the user did not)


def default_backend(system: str | None = None) -> str | None:
    """The backend this package wants when ``MUJOCO_GL`` is unset.

    Args:
        system: A ``platform.system()`` name; default: this machine's.

    Returns:
        ``"egl"`` on Linux; None elsewhere, meaning MuJoCo's own default (CGL or GLFW on
        macOS, GLFW on Windows): EGL does not exist there.
    """
    return _DEFAULTS.get(platform.system() if system is None else system)


def requested_backend() -> str | None:
    """The backend a renderer should use: ``MUJOCO_GL`` if set, else :func:`default_backend`.

    Returns:
        The user's ``MUJOCO_GL`` normalized as MuJoCo does (stripped, lower case), possibly
        ``""``; or the default when the variable is unset (None off Linux).
    """
    value = os.environ.get(ENV)
    return default_backend() if value is None else value.strip().lower()


def choose_backend() -> str | None:
    """Sets ``MUJOCO_GL`` to :func:`default_backend` when it is unset; a set value is kept.

    Call it before MuJoCo's first import (the command line does, in
    :mod:`placement.cli`): MuJoCo reads the variable only then. Called later it still sets
    the variable, which :func:`placement.sim.render.make_renderer` then honours.

    Returns:
        The backend now requested (:func:`requested_backend`); None when the variable is
        unset and MuJoCo's default applies (macOS, Windows).
    """
    global _chosen_here
    if ENV not in os.environ and (backend := default_backend()) is not None:
        os.environ[ENV] = backend
        _chosen_here = True
    return requested_backend()


def _candidates(system: str | None = None) -> list[str]:
    system = platform.system() if system is None else system
    return sorted({"glfw", *_BACKENDS.get(system, {})} - {"glx", "wgl"})


@cache
def working_backends() -> tuple[str, ...]:
    """The ``MUJOCO_GL`` values that make an offscreen context on this machine.

    Each candidate of the platform (``egl``, ``osmesa``, ``glfw`` on Linux) is tried in a
    fresh subprocess with this environment (a backend is bound once per process, and a
    failed one can leave PyOpenGL bound to its platform), making an 8 x 8 context and a
    MuJoCo rendering context in it. Cached: the answer does not change while the process
    runs.

    Returns:
        The backends that worked, in name order (possibly none).
    """
    works = []
    for name in _candidates():
        env = {**os.environ, ENV: name}  # the user's PYOPENGL_PLATFORM counts too
        try:
            done = subprocess.run(
                [sys.executable, "-c", _PROBE],
                env=env,
                capture_output=True,
                timeout=PROBE_TIMEOUT,
                check=False,
            )
        except (OSError, subprocess.TimeoutExpired):
            continue
        if done.returncode == 0:
            works.append(name)
    return tuple(works)


def context_error(backend: str | None, reason: str) -> RenderError:
    """The error when no offscreen OpenGL context could be made with ``backend``.

    It names the variable and who set it (you, or the command line's default), and the
    fix: the backends that work here (:func:`working_backends`) when there are any,
    else the libraries to install.

    Args:
        backend: The ``MUJOCO_GL`` value tried (None: MuJoCo's default).
        reason: Why it failed (one line).
    """
    if backend is None:
        which = "MuJoCo's default backend"
    elif _chosen_here:
        which = f"MUJOCO_GL={backend}, the default here"
    elif ENV in os.environ:
        which = f"MUJOCO_GL={backend}, set in your environment"
    else:
        which = f"MUJOCO_GL={backend}"
    works = [b for b in working_backends() if b != backend]
    if works:
        listed = " or ".join(f"MUJOCO_GL={b}" for b in works)
        fix = f"fix: {listed} works on this machine: set it"
        if ENV in os.environ and not _chosen_here:
            fix += f" (or unset {ENV} for the default)"
    else:
        fix = GL_FIX
    return RenderError(f"offscreen OpenGL ({which}) failed: {reason}; {fix}")


def use_renderer_backend(backend: str) -> None:
    """Makes ``mujoco.Renderer`` create its OpenGL context with ``backend`` from now on.

    Needed when ``mujoco`` was imported before ``MUJOCO_GL`` named ``backend``: a library
    user who imported :mod:`placement.fitness.evaluation` (which imports MuJoCo) with the
    variable unset, then renders; or a variable changed in-process after ``import mujoco``.
    A no-op when MuJoCo already chose ``backend`` at import, which is the case whenever
    the variable was set before the process started or before MuJoCo's first import.

    Why a private module: in MuJoCo 4.0.1, ``import mujoco`` runs
    ``mujoco/rendering/classic/gl_context.py``, which reads ``MUJOCO_GL`` exactly once
    (into its ``_MUJOCO_GL``), raises ``RuntimeError`` from ``import mujoco`` for a value
    the platform does not offer (e.g. ``egl`` on macOS), and binds ``GLContext`` to
    ``mujoco.egl``/``osmesa``/``glfw``/``cgl``'s class (or to a placeholder that raises
    ``ImportError`` when that backend's dependencies are missing). ``mujoco.Renderer``
    (``rendering/classic/renderer.py``) takes no context or backend argument (only model,
    height, width, max_geom, font_scale) and looks up that module's ``GLContext`` each
    time it is constructed. The public ``mujoco.gl_context`` and ``mujoco.GLContext`` are
    star-import copies made at import: rebinding them does not reach the renderer. So no
    public API selects the backend after import; the alternatives are reimplementing the
    renderer on ``MjrContext``/``mjr_render`` or forbidding MuJoCo imports before
    rendering. This function rebinds ``GLContext`` (and ``_MUJOCO_GL``) of
    ``mujoco.rendering.classic.gl_context``; the names ``mujoco.GLContext`` and
    ``mujoco.gl_context.GLContext`` keep MuJoCo's import-time class.

    Args:
        backend: A ``MUJOCO_GL`` value (case and surrounding blanks ignored).

    Raises:
        RenderError: The backend does not exist on this platform (``MUJOCO_GL=<value>:
            not an OpenGL backend of MuJoCo on <system>``), or its context module cannot
            be imported (``MUJOCO_GL=<value>: MuJoCo's <value> context is unavailable``:
            a missing library or package, or ``PYOPENGL_PLATFORM`` naming another
            platform).
    """
    from mujoco.rendering.classic import gl_context  # private; see the docstring

    wanted = backend.strip().lower()
    if getattr(gl_context, "_MUJOCO_GL", None) == wanted:
        return
    system = platform.system()
    name = _PLATFORM_DEFAULT.get(system, "glfw") if wanted in _ENABLED else wanted
    modules = {"glfw": "mujoco.glfw", **_BACKENDS.get(system, {})}
    if name not in modules:
        offered = ", ".join(sorted(modules))
        raise RenderError(
            f"MUJOCO_GL={wanted}: not an OpenGL backend of MuJoCo on {system}; "
            f"fix: set MUJOCO_GL to one of {offered}, or unset it"
        )
    try:
        context_class = importlib.import_module(modules[name]).GLContext
    except Exception as exc:  # ImportError, OSError, AttributeError from the bindings
        text = str(exc).strip().splitlines()
        reason = text[0] if text else type(exc).__name__
        raise context_error(wanted, f"MuJoCo's {name} context is unavailable: {reason}") from None
    gl_context.GLContext = context_class
    gl_context._MUJOCO_GL = wanted
