"""Choosing MuJoCo's headless OpenGL backend before mujoco is imported.

MuJoCo reads MUJOCO_GL once, at import, and a backend whose library is missing breaks the
import itself. So: EGL if its library is there, else OSMesa, unless the user chose; a chosen or
defaulted backend whose library is missing becomes "disabled", so that everything but
rendering still works and rendering says what to install."""

from __future__ import annotations

import ctypes.util
import os
import sys

LIBRARIES = {"egl": "EGL", "osmesa": "OSMesa"}
INSTALL = {"egl": "libegl1 libgl1-mesa-dri", "osmesa": "libosmesa6"}
missing: str | None = None  # the backend wanted but not loadable, if any
defaulted = "MUJOCO_GL" not in os.environ
too_late = defaulted and "mujoco" in sys.modules  # mujoco was imported first, without MUJOCO_GL


def choose() -> str:
    global missing
    wanted = os.environ.get("MUJOCO_GL", "").lower().strip()
    if not wanted:
        for backend, lib in LIBRARIES.items():
            if ctypes.util.find_library(lib):
                os.environ["MUJOCO_GL"] = backend
                return backend
        missing = "egl"
    elif wanted in LIBRARIES and not ctypes.util.find_library(LIBRARIES[wanted]):
        missing = wanted
    else:
        return wanted
    os.environ["MUJOCO_GL"] = "disabled"
    return "disabled"


def problem() -> str:
    """What to install, in one line."""
    if too_late:
        return "mujoco was imported before ballthrow with MUJOCO_GL unset; set MUJOCO_GL=egl or import ballthrow first"
    want = missing or os.environ.get("MUJOCO_GL", "")
    return (
        f"offscreen rendering needs OpenGL through EGL or OSMesa (MUJOCO_GL={want} is not available); "
        f"install Mesa's EGL (apt-get install {INSTALL['egl']}) or OSMesa (apt-get install {INSTALL['osmesa']}) "
        "and set MUJOCO_GL=egl or MUJOCO_GL=osmesa"
    )
