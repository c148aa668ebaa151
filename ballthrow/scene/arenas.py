"""Arenas: the world a ball flies in. The arena is the root of the scene's MjSpec; its sites
are where entities attach, and what it declares here (default camera, judges, ground) is what
every command asks instead of branching on the scene's name."""

from __future__ import annotations

from dataclasses import dataclass

from ..units import FT
from .entity import Entity
from .registry import ARENAS


@dataclass(frozen=True)
class Part:
    """An entity the arena attaches to itself at one of its sites (the field's outfield wall)."""

    entity: Entity
    prefix: str
    site: str | None = None
    decoration: bool = False  # drawn only, and only where no robot is in the scene (it would stand in its way)


@dataclass(frozen=True)
class Fence:
    """The outfield wall as the batting judge reads it: distance from home (m) against the
    spray angle (deg, 0 = centre field, + toward right field), linear between the points."""

    profile: tuple[tuple[float, float], ...]  # (spray angle deg, distance m), increasing angles
    height: float  # m

    def distance(self, spray: float) -> float | None:
        """The wall's distance at a spray angle, None outside the foul poles (a foul ball)."""
        for (a0, d0), (a1, d1) in zip(self.profile, self.profile[1:], strict=False):
            if a0 <= spray <= a1:
                return d0 + (d1 - d0) * (spray - a0) / (a1 - a0)
        return None


# 330 ft at the poles, 375 ft in the alleys, 400 ft to centre, 8 ft high (models/arenas/outfield.xml)
FIELD_FENCE = Fence(
    profile=((-45.0, 330 * FT), (-22.5, 375 * FT), (0.0, 400 * FT), (22.5, 375 * FT), (45.0, 330 * FT)),
    height=8 * FT,
)
OUTFIELD = Entity(name="outfield", mjcf="arenas/outfield.xml", event="fence")
BATTER_SILHOUETTE = Entity(name="batter_silhouette", mjcf="props/batter_silhouette.xml")


@dataclass(frozen=True)
class Arena(Entity):
    default_camera: str = ""
    slowmo: float = 1.0  # video: simulated seconds play this many times slower by default
    judges: tuple[str, ...] = ()  # judge registry names that rule on every pitch here
    ground: bool = False  # a ground plane at z = 0 (the compiled engine ends a ball on it)
    patches: tuple[str, ...] = ()  # discs (cylinder geoms) whose surface the ground has where the ball comes down in them
    auto_camera: str | None = None  # a camera the renderer re-aims to keep the whole path in view
    ball_scale: bool = False  # draw the ball bigger than life when the path is long (free space)
    parts: tuple[Part, ...] = ()  # entities the arena attaches to itself
    fence: Fence | None = None  # the outfield wall, where there is one
    actors: tuple[str, ...] = ()  # actor registry names placed for every pitch here (keeper, wall)


ARENAS.add(
    "field",
    Arena(
        name="field",
        mjcf="arenas/field.xml",
        contacts={"ground": "ground", "mound": "mound"},
        surfaces={"ground": "grass", "home_dirt": "dirt", "mound": "dirt"},
        default_camera="catcher",
        slowmo=8.0,
        judges=("umpire",),
        ground=True,
        patches=("home_dirt",),
        parts=(
            Part(OUTFIELD, "outfield/", "plate"),
            Part(BATTER_SILHOUETTE, "silhouette/", "batter_left", decoration=True),  # for scale
        ),
        fence=FIELD_FENCE,
    ),
)
ARENAS.add(
    "penalty",
    Arena(
        name="penalty",
        mjcf="arenas/penalty.xml",
        contacts={"ground": "ground", "post_left": "post", "post_right": "post", "crossbar": "crossbar"},
        event="net",  # the net's panels (and anything else of the goal) report themselves as the net
        surfaces={"ground": "turf", "post_left": "goalpost", "post_right": "goalpost", "crossbar": "goalpost",
                  "net_back": "net", "net_left": "net", "net_right": "net", "net_roof": "net"},  # fmt: skip
        default_camera="behind",
        slowmo=4.0,
        judges=("goal",),
        ground=True,
        actors=("keeper", "wall"),
    ),
)
ARENAS.add(
    "free",
    Arena(
        name="free",
        mjcf="arenas/free_space.xml",
        default_camera="overview",
        slowmo=1.0,
        auto_camera="overview",
        ball_scale=True,
    ),
)
