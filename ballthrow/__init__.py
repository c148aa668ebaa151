"""ballthrow: thrown balls in MuJoCo, after Tachibana & Kawai's "Ball Throw Simulation in Game"."""

from . import gl

gl.choose()  # before anything imports mujoco: it reads MUJOCO_GL once, at import

from .errors import BallthrowError, InputError, PhysicsError, RenderError, RunError, UnknownNameError  # noqa: E402
from .judges import judge  # noqa: E402
from .physics.simulate import simulate  # noqa: E402
from .physics.trajectory import Event, Trajectory  # noqa: E402
from .pitch import Pitch, load_pitch, preset_names  # noqa: E402
from .throw import Throw, throw  # noqa: E402
from .viz.notebook import show  # noqa: E402

__all__ = [
    "BallthrowError",
    "Event",
    "InputError",
    "PhysicsError",
    "Pitch",
    "RenderError",
    "RunError",
    "Throw",
    "Trajectory",
    "UnknownNameError",
    "judge",
    "load_pitch",
    "preset_names",
    "show",
    "simulate",
    "throw",
]
__version__ = "0.2.0"
