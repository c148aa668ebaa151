"""The penalty shoot-out's page (``/penalty``) and its API, in the pitcher game's style
(docs/web.md has the contract):

    POST /api/penalties                  {"name", "difficulty"} -> a new shoot-out
    GET  /api/penalties/{id}             its state
    POST /api/penalties/{id}/kicks       {"aim_x_m", "aim_z_m", "speed_kmh", "topspin_rps", "sidespin_rps"}
                                         -> the kick (ball and keeper on one clock), ruled, and the new state
    GET  /api/penalties/scores           the top ten shoot-outs
    GET  /api/penalties/config           limits, defaults, difficulties, the goal, the rules
    GET  /api/penalties/scene            the arena, ball and keeper as compiled, for the page to draw

Every request is validated in full before anything changes; the kick runs on the physics pool;
a shoot-out's kicks are one at a time (a lock per shoot-out), and shoot-outs share nothing."""

from __future__ import annotations

import asyncio
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from starlette.requests import Request
from starlette.responses import JSONResponse
from starlette.routing import BaseRoute, Route

from ...errors import InputError
from ...game import penalty, shootout
from ...physics.random import sample_seed
from ...units import MPS_TO_KMH
from ..context import Context
from ..db import Conn
from ..http import ApiError, check_keys, choice, jsonable, number, read_json, text
from ..registry import APIS, PAGES, ApiGroup, Page
from ..sessions import Sessions, move_number
from . import scene
from .scores import PenaltyScores

AIM_X_M = (-4.5, 4.5)  # the goal is 7.32 m wide: room to miss on purpose
AIM_Z_M = (0.0, 3.0)  # the bar is at 2.44 m
SPEED_KMH = (60.0, 130.0)  # a chip (slower ones cannot be aimed high) .. the hardest penalties measured
TOPSPIN_RPS = (-10.0, 10.0)  # rev/s; negative is backspin
SIDESPIN_RPS = (-12.0, 12.0)  # rev/s; positive curls toward +x (the kicker's left)
DEFAULTS = {"aim_x_m": 0.0, "aim_z_m": 1.22, "speed_kmh": 95.0, "topspin_rps": 0.0, "sidespin_rps": 0.0}
NAME_LEN = 24
KICK_FIELDS = (*DEFAULTS, "kick_number")
LABELS = {"aim_x_m": "aim across", "aim_z_m": "aim height", "speed_kmh": "power", "topspin_rps": "top / back spin",
          "sidespin_rps": "curl"}  # the page's names for the fields  # fmt: skip
SHOOTOUT_FIELDS = ("name", "difficulty")


@dataclass
class Match:
    id: str
    name: str
    difficulty: str
    seed: int  # the root of every random draw of this shoot-out (scatter, the keeper's guess, the knuckle)
    round: shootout.ShootOut = field(default_factory=shootout.ShootOut)
    score_id: int | None = None

    @property
    def moves(self) -> int:
        return len(self.round.kicks)

    def state(self) -> dict[str, Any]:
        return {"shootout": self.id, "name": self.name, "difficulty": self.difficulty,
                "keeper_dive": penalty.LEVELS[self.difficulty].keeper, **self.round.state()}  # fmt: skip

    def to_dict(self) -> dict[str, Any]:
        return {"id": self.id, "name": self.name, "difficulty": self.difficulty, "seed": str(self.seed),
                "round": self.round.to_dict(), "score_id": self.score_id}  # fmt: skip

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Match:
        return cls(d["id"], d["name"], d["difficulty"], int(d["seed"]), shootout.ShootOut.from_dict(d["round"]),
                   d["score_id"])  # fmt: skip


def parse_kick(body: dict[str, Any]) -> penalty.Shot:
    """The player's kick, in full, or an ApiError naming the first bad field."""
    check_keys(body, KICK_FIELDS)
    limits = {"aim_x_m": (*AIM_X_M, "m"), "aim_z_m": (*AIM_Z_M, "m"), "speed_kmh": (*SPEED_KMH, "km/h"),
              "topspin_rps": (*TOPSPIN_RPS, "rev/s"), "sidespin_rps": (*SIDESPIN_RPS, "rev/s")}  # fmt: skip
    v = {}
    for key, (lo, hi, unit) in limits.items():
        x = number(body, key, lo, hi, unit=unit, label=LABELS[key])
        v[key] = DEFAULTS[key] if x is None else x
    return penalty.Shot(aim_x=v["aim_x_m"], aim_z=v["aim_z_m"], speed=v["speed_kmh"] / MPS_TO_KMH,
                        topspin=v["topspin_rps"], sidespin=v["sidespin_rps"])  # fmt: skip


def config() -> dict[str, Any]:
    return {
        "kicks": shootout.KICKS,
        "defaults": DEFAULTS,
        "difficulties": {name: lv.as_dict() for name, lv in penalty.LEVELS.items()},
        "limits": {"aim_x_m": AIM_X_M, "aim_z_m": AIM_Z_M, "speed_kmh": SPEED_KMH, "topspin_rps": TOPSPIN_RPS,
                   "sidespin_rps": SIDESPIN_RPS, "name": NAME_LEN},  # fmt: skip
        "goal": scene.goal(),
        "points": {"goal": shootout.POINTS_GOAL, "top_corner": shootout.POINTS_TOP_CORNER,
                   "low_corner": shootout.POINTS_LOW_CORNER, "perfect": shootout.POINTS_PERFECT},  # fmt: skip
        "rules": shootout.RULE_TEXT,
        "sample_rate_hz": penalty.SAMPLE_RATE,
    }


def _kick_seed(match: Match) -> np.random.SeedSequence:
    return sample_seed(match.seed, len(match.round.kicks))


def warm_up() -> None:
    """A first kick in a physics worker: the soccer law, the scene and the aim solver, compiled."""
    penalty.play(penalty.Shot(2.0, 1.5, 26.0, 1.0, 2.0), "normal", np.random.SeedSequence(0))


def routes(ctx: Context) -> list[BaseRoute]:
    matches = ctx.state.setdefault("penalty", Sessions(ctx.db, "penalty", Match, Match.from_dict, "shoot-out",
                                                       "shootout"))  # fmt: skip
    scores = PenaltyScores(ctx.db)  # the game's database, a table of its own

    async def create(request: Request) -> JSONResponse:
        body = await read_json(request)
        check_keys(body, SHOOTOUT_FIELDS)
        name = text(body, "name", NAME_LEN, "Player")
        level = choice(body, "difficulty", penalty.LEVELS, "normal")
        match = await asyncio.to_thread(matches.new, name, level)
        return JSONResponse(match.state(), status_code=201)

    async def show(request: Request) -> JSONResponse:
        return JSONResponse((await asyncio.to_thread(matches.get, request.path_params["sid"])).state())

    async def take(request: Request) -> JSONResponse:
        sid = request.path_params["sid"]
        body = await read_json(request)
        async with matches.lock(sid):
            loaded = await asyncio.to_thread(matches.read, sid)  # 404 first: an unknown shoot-out
            match = loaded.game
            if not set(body) - {"kick_number"}:
                raise ApiError(400, "body: empty; send the kick as JSON (at least its aim)", "body")
            shot = parse_kick(body)
            n = move_number(body, "kick_number", match.moves, match.round.finished, "shoot-out")
            if n is not None and n == match.moves and loaded.last is not None:
                return JSONResponse(loaded.last)  # asked again: the answer it lost, nothing kicked twice
            if match.round.finished:
                raise ApiError(409, "this shoot-out is over: start a new one", "shootout")
            try:
                result = await ctx.physics.run(penalty.play, shot, match.difficulty, _kick_seed(match))
            except InputError as e:  # that aim cannot be reached at that speed: nothing was played
                raise ApiError(422, f"power: too slow to reach that aim, kick harder or aim lower ({e})",
                               "speed_kmh") from None
            c = result["crossing"]
            record = match.round.apply(result["outcome"], result["then"], result["panel"], result["scored"],
                                       c and c["x_m"], c and c["z_m"], result["speed_kmh"])  # fmt: skip
            out = jsonable({**result, "kick_number": record.number, "kick_points": record.points, **match.state()})
            score = None
            if match.round.finished:
                r = match.round
                row = PenaltyScores.row(match.name, r.goals, r.points, match.difficulty, r.tally())

                def score(con: Conn) -> int:
                    return scores.insert(con, **row)

            await asyncio.to_thread(matches.save, loaded, out, score)
        return JSONResponse(out)

    async def top(request: Request) -> JSONResponse:
        return JSONResponse(await asyncio.to_thread(scores.top))

    async def get_config(request: Request) -> JSONResponse:
        return JSONResponse(config())

    async def get_scene(request: Request) -> JSONResponse:
        return JSONResponse(await asyncio.to_thread(scene.arena))

    return [
        Route("/api/penalties", create, methods=["POST"]),
        Route("/api/penalties/scores", top, methods=["GET"]),
        Route("/api/penalties/config", get_config, methods=["GET"]),
        Route("/api/penalties/scene", get_scene, methods=["GET"]),
        Route("/api/penalties/{sid}", show, methods=["GET"]),
        Route("/api/penalties/{sid}/kicks", take, methods=["POST"]),
    ]


PAGES.add("penalty", Page(path="/penalty", html="penalty/index.html", title="The penalty shoot-out"))
APIS.add("penalty", ApiGroup(routes=routes, description="the penalty shoot-out: shoot-outs, kicks, high scores",
                             warm_up=warm_up))  # fmt: skip
