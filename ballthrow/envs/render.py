"""``render_mode="rgb_array"``: frames from the renderer ``ballthrow render`` uses
(:class:`ballthrow.viz.render.FrameMaker`: MuJoCo's offscreen renderer on the pitch's scene, the
ball's trail and the overlay), of the episode so far, at its latest state."""

from __future__ import annotations

import numpy as np

from ..viz.render import FrameMaker, RenderOptions


class LiveFrames(FrameMaker):
    """A frame maker whose trajectory grows: :meth:`show` draws the latest state of ``traj``."""

    def __init__(self, traj, camera: str, size: tuple[int, int]):  # noqa: ANN001 - Trajectory
        super().__init__(traj, camera, RenderOptions(size=size, quality="draft").validated())

    def show(self, traj) -> np.ndarray:  # noqa: ANN001 - Trajectory
        self.traj = traj
        self._joints = [(int(self.model.joint(n).qposadr[0]), v) for n, v in traj.joints.items()]
        return self.frame(float(traj.t[-1]))
