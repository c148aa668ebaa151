"""The pitcher game's page (``/``) and its API (docs/web.md has the contract):

    POST /api/games                    {"name", "difficulty"} -> a new game
    GET  /api/games/{id}               its state
    POST /api/games/{id}/pitches       {"pitch", "speed_mph", "spin_rpm", "spin_axis_deg",
                                        "aim_x_in", "aim_z_in"} -> the pitch, judged, and the new state
    GET  /api/scores                   the top ten
    GET  /api/pitcher/config           presets, difficulties, limits, the board, the rules

Every request is validated in full before anything changes; the pitch runs on the physics
pool; a game's pitches are one at a time (a lock per game), and games share nothing."""

from __future__ import annotations

import asyncio
import functools
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from starlette.requests import Request
from starlette.responses import JSONResponse
from starlette.routing import BaseRoute, Route

from ...baseball.sections import Zone
from ...game import board, pitching, rules
from ...game.difficulty import DIFFICULTIES
from ...physics.random import sample_seed
from ...units import INCH, MPH, MPS_TO_KMH, RADS_TO_RPM
from ..context import Context
from ..db import Conn
from ..http import ApiError, check_keys, choice, jsonable, number, read_json, text
from ..registry import APIS, PAGES, ApiGroup, Page
from ..scores import HighScores
from ..sessions import Sessions, move_number

SPEED_MPH = (20.0, 110.0)
SPEED_KMH = (round(SPEED_MPH[0] * MPH * MPS_TO_KMH), round(SPEED_MPH[1] * MPH * MPS_TO_KMH))  # 32 .. 177
SPIN_RPM = (0.0, 4000.0)
AXIS_DEG = (0.0, 360.0)
AIM_X_IN = (-30.0, 30.0)  # the board is 17 in wide: a foot and more of room either side
AIM_Z_IN = (6.0, 66.0)
NAME_LEN = 24
PITCH_FIELDS = ("pitch", "speed_mph", "speed_kmh", "spin_rpm", "spin_axis_deg", "aim_x_in", "aim_z_in", "pitch_number")
LABELS = {"pitch": "pitch", "speed_mph": "speed", "speed_kmh": "speed", "spin_rpm": "spin", "spin_axis_deg": "spin tilt",
          "aim_x_in": "aim across", "aim_z_in": "aim height"}  # the page's names for the fields  # fmt: skip
GAME_FIELDS = ("name", "difficulty")


@dataclass
class Game:
    id: str
    name: str
    difficulty: str
    seed: int  # the root of every random draw of this game (scatter and gusts per pitch)
    round: rules.Round = field(default_factory=rules.Round)
    score_id: int | None = None

    @property
    def moves(self) -> int:
        return len(self.round.pitches)

    def state(self) -> dict[str, Any]:
        return {"game": self.id, "name": self.name, "difficulty": self.difficulty, **self.round.state()}

    def to_dict(self) -> dict[str, Any]:
        return {"id": self.id, "name": self.name, "difficulty": self.difficulty, "seed": str(self.seed),
                "round": self.round.to_dict(), "score_id": self.score_id}  # fmt: skip

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Game:
        return cls(d["id"], d["name"], d["difficulty"], int(d["seed"]), rules.Round.from_dict(d["round"]), d["score_id"])


@functools.cache
def defaults(preset: str) -> dict[str, float]:
    return pitching.preset_defaults(preset)


def parse_pitch(body: dict[str, Any]) -> pitching.Choice:
    """The player's pitch, in full, or an ApiError naming the first bad field."""
    check_keys(body, PITCH_FIELDS)
    preset = choice(body, "pitch", pitching.PRESETS, None) if "pitch" in body else None
    base = defaults(preset or pitching.DEFAULT_PRESET)
    if body.get("speed_mph") is not None and body.get("speed_kmh") is not None:
        raise ApiError(400, "speed: give it in mph (speed_mph) or in km/h (speed_kmh), not both", "speed_kmh")
    L = LABELS
    speed = number(body, "speed_mph", *SPEED_MPH, unit="mph", label=L["speed_mph"])
    kmh = number(body, "speed_kmh", *SPEED_KMH, unit="km/h", label=L["speed_kmh"])  # checked in the unit chosen
    if kmh is not None:
        speed = kmh / MPS_TO_KMH / MPH
    spin = number(body, "spin_rpm", *SPIN_RPM, unit="rpm", label=L["spin_rpm"])
    axis = number(body, "spin_axis_deg", *AXIS_DEG, unit="deg", label=L["spin_axis_deg"])
    ax = number(body, "aim_x_in", *AIM_X_IN, unit="in", label=L["aim_x_in"])
    az = number(body, "aim_z_in", *AIM_Z_IN, unit="in", label=L["aim_z_in"])
    zone = Zone()
    return pitching.Choice(
        preset=preset or pitching.DEFAULT_PRESET,
        speed=(base["speed_mph"] if speed is None else speed) * MPH,
        spin_rate=(base["spin_rpm"] if spin is None else spin) / RADS_TO_RPM,
        spin_axis=base["spin_axis_deg"] if axis is None else axis,
        aim_x=0.0 if ax is None else ax * INCH,
        aim_z=(zone.bottom + zone.top) / 2 if az is None else az * INCH,
    )


def _pitch_seed(game: Game) -> np.random.SeedSequence:
    return sample_seed(game.seed, len(game.round.pitches))


def config() -> dict[str, Any]:
    zone = Zone()
    return {
        "presets": {name: defaults(name) for name in pitching.PRESETS},
        "default_preset": pitching.DEFAULT_PRESET,
        "difficulties": {name: d.as_dict() for name, d in DIFFICULTIES.items()},
        "limits": {"speed_mph": SPEED_MPH, "speed_kmh": SPEED_KMH, "spin_rpm": SPIN_RPM, "spin_axis_deg": AXIS_DEG,
                   "aim_x_in": AIM_X_IN, "aim_z_in": AIM_Z_IN, "name": NAME_LEN},  # fmt: skip
        "labels": LABELS,
        "zone_in": [zone.bottom / INCH, zone.top / INCH],
        "board": [
            {"panel": p.number, "x_in": p.x / INCH, "z_in": p.z / INCH,
             "half_width_in": p.half_width / INCH, "half_height_in": p.half_height / INCH}
            for p in board.layout(zone.bottom, zone.top)
        ],  # fmt: skip
        "pitches": rules.PITCHES,
        "points": {"panel": rules.POINTS_PANEL, "strike": rules.POINTS_STRIKE, "line": rules.POINTS_LINE},
        "rules": rules.RULE_TEXT,
        "sample_rate_hz": pitching.SAMPLE_RATE,
    }


def routes(ctx: Context) -> list[BaseRoute]:
    games = ctx.state.setdefault("pitcher", Sessions(ctx.db, "pitcher", Game, Game.from_dict, "game", "game"))

    async def create(request: Request) -> JSONResponse:
        body = await read_json(request)
        check_keys(body, GAME_FIELDS)
        name = text(body, "name", NAME_LEN, "Player")
        level = choice(body, "difficulty", DIFFICULTIES, "normal")
        game = await asyncio.to_thread(games.new, name, level)
        return JSONResponse(game.state(), status_code=201)

    async def show(request: Request) -> JSONResponse:
        return JSONResponse((await asyncio.to_thread(games.get, request.path_params["gid"])).state())

    async def pitch(request: Request) -> JSONResponse:
        gid = request.path_params["gid"]
        body = await read_json(request)
        async with games.lock(gid):
            loaded = await asyncio.to_thread(games.read, gid)  # 404 first: an unknown game
            game = loaded.game
            if not set(body) - {"pitch_number"}:
                raise ApiError(400, "body: empty; send the pitch as JSON (at least its \"pitch\")", "body")
            chosen = parse_pitch(body)
            n = move_number(body, "pitch_number", game.moves, game.round.finished, "game")
            if n is not None and n == game.moves and loaded.last is not None:
                return JSONResponse(loaded.last)  # asked again: the answer it lost, nothing played twice
            if game.round.finished:
                raise ApiError(409, "this game is over: start a new one", "game")
            result = await ctx.physics.run(pitching.play, chosen, game.difficulty, _pitch_seed(game))
            record = game.round.apply(
                result["call"], result["touched"], result["plate_x_in"], result["plate_z_in"], result["speed_mph"]
            )
            out = jsonable({**result, "panel": record.panel, "points": record.points,
                            "new_lines": [list(x) for x in record.lines], "pitch_number": record.number,
                            **game.state()})  # fmt: skip
            score = None
            if game.round.finished:
                st = game.round.stats()
                row = HighScores.row(game.name, game.round.score, game.difficulty, st["panels_out"], st["strikes"],
                                     st["pitches"])  # fmt: skip

                def score(con: Conn) -> int:
                    return ctx.scores.insert(con, **row)

            await asyncio.to_thread(games.save, loaded, out, score)
        return JSONResponse(out)

    async def scores(request: Request) -> JSONResponse:
        return JSONResponse(await asyncio.to_thread(ctx.scores.top))

    async def get_config(request: Request) -> JSONResponse:
        return JSONResponse(config())

    return [
        Route("/api/games", create, methods=["POST"]),
        Route("/api/games/{gid}", show, methods=["GET"]),
        Route("/api/games/{gid}/pitches", pitch, methods=["POST"]),
        Route("/api/scores", scores, methods=["GET"]),
        Route("/api/pitcher/config", get_config, methods=["GET"]),
    ]


PAGES.add("pitcher", Page(path="/", html="pitcher/index.html", title="The pitcher game"))
def warm_up() -> None:
    """A first pitch in a physics worker: the baseball law, the field and the aim solver, compiled."""
    pitching.play(pitching.Choice("four-seam", 90 * MPH, 230.0, 210.0, 0.0, 30 * INCH), "normal",
                  np.random.SeedSequence(0))  # fmt: skip


APIS.add("pitcher", ApiGroup(routes=routes, description="the pitcher game: games, pitches, high scores",
                             warm_up=warm_up))  # fmt: skip
