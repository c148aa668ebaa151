"""ballthrow: thrown balls in MuJoCo, after Tachibana & Kawai's "Ball Throw Simulation in Game"."""

from . import gl

gl.choose()  # before anything imports mujoco: it reads MUJOCO_GL once, at import

from .errors import BallthrowError, InputError, RenderError, UnknownNameError  # noqa: E402
from .loading import load_pitch, preset_names  # noqa: E402
from .pitch import Pitch  # noqa: E402
from .simulate import simulate  # noqa: E402
from .trajectory import Event, Trajectory  # noqa: E402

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
