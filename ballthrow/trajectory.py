"""The result of one simulated pitch."""

from __future__ import annotations

import csv
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .outputs import atomic_text
from .pitch import Pitch

CSV_HEADER = ("t", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz")


@dataclass(frozen=True)
class Event:
    """Something that happened: ``ground`` (first touch), ``plate`` (the centre crossed the
    front of home plate), ``passed_plate`` (the ball is wholly behind the plate), ``end``."""

    kind: str
    t: float
    position: tuple[float, float, float]

    def as_dict(self) -> dict[str, Any]:
        return {"kind": self.kind, "t": self.t, "position": list(self.position)}


@dataclass
class Trajectory:
    """World-frame, SI arrays, one row per recorded step (row 0 is the release)."""

    pitch: Pitch
    t: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    spin: np.ndarray
    quaternion: np.ndarray  # the ball's orientation (w, x, y, z), for renderers
    events: list[Event] = field(default_factory=list)
    zone_contact: np.ndarray | None = None  # per step: did the contact sensor see the zone
    extras: dict[str, Any] = field(default_factory=dict)
    plate: Any = None  # umpire.PlateCrossing in the field scene, once it crossed the front of the plate
    call: Any = None  # umpire.Call in the field scene

    def __len__(self) -> int:
        return len(self.t)

    def event(self, kind: str) -> Event | None:
        return next((e for e in self.events if e.kind == kind), None)

    def final(self) -> dict[str, Any]:
        return {
            "t": float(self.t[-1]),
            "position": self.position[-1].tolist(),
            "velocity": self.velocity[-1].tolist(),
            "spin": self.spin[-1].tolist(),
        }

    def summary(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "pitch": self.pitch.name,
            "scene": self.pitch.scene,
            "model": self.pitch.model.name,
            "steps": len(self) - 1,
            "final": self.final(),
            "events": [e.as_dict() for e in self.events],
        }
        out.update(self.extras)
        return out

    def rows(self) -> np.ndarray:
        return np.column_stack([self.t, self.position, self.velocity, self.spin])

    def to_csv(self, path: str | Path) -> None:
        """One row per step: ``t,x,y,z,vx,vy,vz,wx,wy,wz`` (SI, world frame)."""
        with atomic_text(path) as f:
            w = csv.writer(f)
            w.writerow(CSV_HEADER)
            for row in self.rows():
                w.writerow([repr(float(x)) for x in row])
