"""The scene registries: arenas (``scene = "..."`` in a pitch file), balls (``ball.kind``), robots
(``robots.use``), the actors arenas place (:mod:`.actors`: a goalkeeper, a free-kick wall) and
props (figures drawn beside a scene, outside its physics: the pitcher). Robots and actors both
act through controllers (:mod:`ballthrow.physics.control`)."""

from ..registry import Registry

ARENAS = Registry("scene", modules=("ballthrow.scene.arenas",))
BALLS = Registry("ball kind", modules=("ballthrow.scene.balls",))
ROBOTS = Registry("robot", modules=("ballthrow.robots.catcher", "ballthrow.robots.batter"))
ACTORS = Registry("actor", modules=("ballthrow.soccer.keeper", "ballthrow.soccer.wall"))
PROPS = Registry("prop", modules=("ballthrow.scene.props",))
