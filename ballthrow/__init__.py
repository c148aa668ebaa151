"""ballthrow: thrown balls in MuJoCo, after Tachibana & Kawai's "Ball Throw Simulation in Game"."""

from . import gl

gl.choose()  # before anything imports mujoco: it reads MUJOCO_GL once, at import

from .errors import BallthrowError, InputError, RenderError, UnknownNameError
from .pitch import Pitch, load_pitch, preset_names
from .simulate import simulate
from .trajectory import Event, Trajectory

__all__ = [
    "BallthrowError",
    "Event",
    "InputError",
    "Pitch",
    "RenderError",
    "Trajectory",
    "UnknownNameError",
    "load_pitch",
    "preset_names",
    "simulate",
]
__version__ = "0.1.0"
