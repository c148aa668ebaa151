"""Several pitches in one video, released together: the "pitch overlay" clips people share.

Each pitch keeps its own trajectory; one scene (the first pitch's arena) is rendered once per
frame with every ball drawn into it as user geoms (a sphere in the pitch's colour with two
darker seam rings that turn with its spin), each with its trail. The scene's own ball is
hidden. In the field (where there is home plate), the tunnel window (23.8 ft in front of the
plate, :mod:`ballthrow.design.tunnels`) is drawn as a pane, each pitch's crossing of it marked
once the ball is through, and the legend lists every pitch (speed now, call once known) and, as
they become known, the tunnel and plate separations: of each pair for up to three pitches, of
each pitch against the first for more. Kicks overlaid in the penalty box get no tunnels."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import mujoco
import numpy as np

from ..design.compare import short_names, unique_names
from ..design.tunnels import TUNNEL_Y, Tunnel, has_plate, tunnel_crossings, tunnels
from ..errors import InputError
from ..outputs import check_writable
from ..pitch import Pitch
from ..scene.registry import ARENAS
from ..units import M_TO_IN, MPS_TO_MPH
from . import overlay
from .render import (
    _EYE9,
    FrameMaker,
    RenderOptions,
    _ball_body,
    _state_at,
    add_trail,
    frame_times,
    output_paths,
    render_model,
    verdict_known,
    write_cameras,
)

if TYPE_CHECKING:
    from ..throw import Throw

# Distinct from the field's grass, dirt, sky and plate
PALETTE = (
    (0.92, 0.12, 0.16),  # red
    (1.00, 0.80, 0.00),  # yellow
    (0.85, 0.15, 0.85),  # magenta
    (0.00, 0.88, 0.92),  # cyan
    (1.00, 0.48, 0.00),  # orange
    (0.50, 0.25, 0.95),  # violet
    (0.08, 0.08, 0.08),  # black
    (0.55, 1.00, 0.25),  # lime
)
MAX_PITCHES = len(PALETTE)
HIDDEN_GROUP = 5  # geom group the renderer does not draw by default
EMISSION = 0.45  # balls glow a little: their colours stay readable in shade and far away
WINDOW_RGBA = np.array([1.0, 1.0, 1.0, 0.13], dtype=np.float32)
SEAM_MATS = (  # the seam rings of models/balls/baseball.xml: cylinders about the ball's y and x
    np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]], dtype=float),
    np.array([[0, 0, 1], [0, 1, 0], [-1, 0, 0]], dtype=float),
)


def _geom(scene: mujoco.MjvScene, kind: int, size, pos, mat, rgba, emission: float = 0.0) -> None:  # noqa: ANN001
    if scene.ngeom >= scene.maxgeom:
        return
    g = scene.geoms[scene.ngeom]
    mujoco.mjv_initGeom(g, kind, np.asarray(size, float), np.asarray(pos, float), np.asarray(mat, float).ravel(),
                        np.asarray(rgba, np.float32))  # fmt: skip
    g.emission = emission
    scene.ngeom += 1


class OverlayMaker(FrameMaker):
    """Frames of several trajectories from one camera, in the first pitch's scene."""

    def __init__(
        self, throws: Sequence[Throw], names: Sequence[str], camera: str, options: RenderOptions,
        model: mujoco.MjModel, pair_tunnels: Sequence[Tunnel],
    ):  # fmt: skip
        super().__init__(throws[0].trajectory, camera, options, model, throws[0].verdicts)
        self.throws, self.names = list(throws), list(names)
        shared, self.labels = short_names(self.names)  # "danny-duffy-ff" ... -> "ff" ...
        # the tunnels people look at: each pitch off the first (usually the fastball); all pairs of three
        firsts = [t for t in pair_tunnels if t.a == self.names[0]]
        self.tunnels = list(pair_tunnels) if len(self.names) <= 3 else firsts
        body = _ball_body(self.model)
        ball = [g for g in range(self.model.ngeom) if self.model.geom_bodyid[g] == body]
        self.radius = float(max(self.model.geom_size[g][0] for g in ball))
        self.model.geom_group[ball] = HIDDEN_GROUP  # the scene's own ball: every pitch is drawn instead
        self.data.qpos[self._qadr : self._qadr + 3] = (0.0, 1e4, -1e3)
        mujoco.mj_forward(self.model, self.data)
        plate = has_plate(throws[0].pitch)
        self.crossings = [tunnel_crossings(t.trajectory) if plate else (None, None) for t in self.throws]
        tunnel_points = [c[0] for c in self.crossings if c[0] is not None]
        self.window = None
        if tunnel_points and ARENAS.get(throws[0].pitch.scene).ground:
            xs, zs = [p.x for p in tunnel_points], [p.z for p in tunnel_points]
            lo, hi = np.array([min(xs), min(zs)]) - 0.3, np.array([max(xs), max(zs)]) + 0.3
            self.window = ((lo + hi) / 2, (hi - lo) / 2)
        self.hud_title = f"{shared + ': ' if shared else ''}{len(self.throws)} pitches  [{camera}]"

    def frame(self, t: float) -> np.ndarray:
        self.renderer.update_scene(self.data, camera=self.camera)
        scene = self.renderer.scene
        box, cyl, sphere = mujoco.mjtGeom.mjGEOM_BOX, mujoco.mjtGeom.mjGEOM_CYLINDER, mujoco.mjtGeom.mjGEOM_SPHERE
        if self.window is not None:
            (cx, cz), (hx, hz) = self.window
            _geom(scene, box, (hx, 0.004, hz), (cx, TUNNEL_Y, cz), _EYE9, WINDOW_RGBA)
        along_y = SEAM_MATS[0]  # a disc facing the pitcher
        for i, th in enumerate(self.throws):
            rgb = np.array(PALETTE[i])
            k, pos, quat = _state_at(th.trajectory, t)
            tunnel_at = self.crossings[i][0]
            if self.window is not None and tunnel_at is not None and t >= tunnel_at.t:
                _geom(scene, cyl, (0.8 * self.radius, 0.003, 0), (tunnel_at.x, TUNNEL_Y, tunnel_at.z), along_y,
                      (*rgb, 0.9), EMISSION)  # fmt: skip
            if self.options.trail:
                add_trail(scene, th.trajectory.position[: k + 1], pos, np.array([*rgb, 0.85], np.float32), self._trail_px)
            rot = np.empty(9)
            mujoco.mju_quat2Mat(rot, quat)
            rot = rot.reshape(3, 3)
            _geom(scene, sphere, (self.radius, 0, 0), pos, _EYE9, (*rgb, 1.0), EMISSION)
            for seam in SEAM_MATS:
                _geom(scene, cyl, (self.radius * 1.008, self.radius * 0.032, 0), pos, rot @ seam, (*(0.45 * rgb), 1.0))
        img = self.renderer.render()
        if self.options.hud:
            img = overlay.draw_legend(img, self._legend(t))
        return img

    def _legend(self, t: float) -> overlay.Legend:
        entries = []
        for i, (name, th) in enumerate(zip(self.names, self.throws, strict=True)):
            k, _, _ = _state_at(th.trajectory, t)
            text = f"{self.labels[name]}  {np.linalg.norm(th.trajectory.velocity[k]) * MPS_TO_MPH:5.1f} mph"
            for v in th.verdicts.values():
                if v.outcome and verdict_known(v, th.trajectory, t):
                    text += f"  {v.outcome.upper()}"
            entries.append((text, tuple(int(255 * c) for c in PALETTE[i])))
        notes = []
        for tn in self.tunnels:
            if tn.tunnel is None or None in tn.tunnel_time or t < max(tn.tunnel_time):
                continue
            note = f"{self.labels[tn.a]} / {self.labels[tn.b]}: {tn.tunnel * M_TO_IN:.1f} in at the tunnel"
            if tn.plate is not None and None not in tn.plate_time and t >= max(tn.plate_time):
                note += f", {tn.plate * M_TO_IN:.1f} in at the plate"
            notes.append(note)
        return overlay.Legend(self.hud_title, t, tuple(entries), tuple(notes))


def check_overlay(pitches: Sequence[Pitch]) -> None:
    """Pitches that can share one video: 1 to 8 (a colour each), all in one scene."""
    if not 1 <= len(pitches) <= MAX_PITCHES:
        raise InputError(f"--overlay: 1 to {MAX_PITCHES} pitches, got {len(pitches)}")
    scenes = sorted({p.scene for p in pitches})
    if len(scenes) > 1:
        raise InputError(f"--overlay: the pitches are in different scenes ({', '.join(scenes)}); one scene per video")


def overlay_times(throws: Sequence[Throw], options: RenderOptions) -> np.ndarray:
    """Frame times: until the longest pitch ends, then the hold."""
    return frame_times(max((t.trajectory for t in throws), key=lambda tr: float(tr.t[-1])), options)


def render_overlay(
    pitches: Sequence[Pitch], out: str | Path, options: RenderOptions | None = None,
    throws: Sequence[Throw] | None = None, progress: bool | None = None,
) -> tuple[list[Path], list[Tunnel]]:  # fmt: skip
    """Throw (unless ``throws`` are given) and render ``pitches`` released together into one
    video per camera (or one, side by side); returns the files and the pairs' tunnels."""

    options = (options or RenderOptions()).validated()
    out = Path(out)
    if out.suffix.lower() != ".mp4":
        raise InputError(f"--out: {str(out)!r} must end in .mp4")
    check_overlay(pitches)
    cameras = options.cameras or (ARENAS.get(pitches[0].scene).default_camera,)
    paths = output_paths(out, cameras, options.layout)
    for p in paths:
        check_writable(p)
    if throws is None:
        from ..throw import throw

        throws = [throw(p) for p in pitches]
    names = unique_names(list(pitches))
    plate = has_plate(pitches[0])  # tunnels only where there is home plate
    pair_tunnels = tunnels(dict(zip(names, (t.trajectory for t in throws), strict=True))) if plate else []
    everything = dataclasses.replace(throws[0].trajectory, position=np.vstack([t.trajectory.position for t in throws]))
    model = render_model(pitches[0], everything, options)
    write_cameras(paths, cameras, model, overlay_times(throws, options), options, progress, pitches[0].scene,
                  lambda cam: OverlayMaker(throws, names, cam, options, model, pair_tunnels))  # fmt: skip
    return paths, pair_tunnels
