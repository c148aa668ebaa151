"""The workbench's page (``/workbench``) and its API (docs/web.md has the contract):

    GET  /api/workbench/config    the panel (groups, fields), the presets as field texts, the limits
    POST /api/workbench/check     {"pitch": texts} -> every value in SI, or the field that is wrong
    POST /api/workbench/run       {"pitch": texts, "ensemble": N or null} -> the run, and N realisations
    POST /api/workbench/csv       {"pitch": texts} -> the run's CSV (``ballthrow simulate --csv``)
    POST /api/workbench/toml      {"pitch": texts} -> the pitch file (``ballthrow simulate`` runs it)
    POST /api/workbench/import    {"toml": text} -> a pitch file's field texts

Nothing is kept between requests: a run is a function of its texts (the noise of its seed)."""

from __future__ import annotations

import asyncio
import functools
import re
import tomllib
from typing import Any

from starlette.requests import Request
from starlette.responses import JSONResponse, Response
from starlette.routing import BaseRoute, Route

from ...pitch.loading import DEFAULT_PRESET, preset_names, preset_owner, read_raw
from ...pitch.schema import scene_of
from ...plugins import sports
from ..context import Context
from ..http import ApiError, check_keys, read_json
from ..registry import APIS, PAGES, ApiGroup, Page
from . import form, randomness, runner

DEFAULT = "paper-fig13"  # the page opens on the paper's first run


def preset_groups() -> list[tuple[str, str]]:
    """The paper's runs (the core's presets), each sport's, the robots', in that order."""
    return [("paper", "The paper (section 8)"), *((s.name, s.name.capitalize()) for s in sports()), ("robots", "Robots")]


def _group(name: str, raw: dict[str, Any]) -> str:
    """A preset's group: the robots' if it brings robots, else the plugin whose preset it is."""
    if raw.get("robots", {}).get("use"):
        return "robots"
    return preset_owner(name) or "paper"


@functools.cache
def config() -> dict[str, Any]:
    presets = []
    for name in preset_names():
        raw, _ = read_raw(name)
        presets.append({"name": name, "description": raw.get("description", ""), "group": _group(name, raw),
                        "scene": scene_of(raw), "texts": form.texts_of(raw)})  # fmt: skip
    return {
        "groups": form.describe(), "presets": presets, "preset_groups": [list(g) for g in preset_groups()],
        "default_preset": DEFAULT, "randomness": randomness.config(), "cli_default_preset": DEFAULT_PRESET,
        "limits": {"ensemble": [1, runner.MAX_MEMBERS], "steps": runner.MAX_STEPS, "fan_steps": runner.MAX_FAN_STEPS},
    }  # fmt: skip


def _raw(body: dict[str, Any]) -> dict[str, Any]:
    if "pitch" not in body:
        raise ApiError(400, "pitch: missing (an object of field texts, e.g. {\"ball.mass\": \"100 g\"})", "pitch")
    return form.raw_of(body["pitch"])


def _members(body: dict[str, Any]) -> int:
    n = body.get("ensemble")
    if n is None or n == 0:
        return 0
    if isinstance(n, bool) or not isinstance(n, int):
        raise ApiError(400, f"ensemble: expected a whole number of realisations, got {str(n)[:40]!r}", "ensemble")
    lo, hi = 1, runner.MAX_MEMBERS
    if not lo <= n <= hi:
        raise ApiError(400, f"ensemble: {n} realisations is outside {lo} .. {hi}", "ensemble")
    return n


def _checked(result: dict[str, Any]) -> dict[str, Any]:
    if "error" in result:
        raise ApiError(400, result["error"], result["field"])
    return result


def _filename(name: str, ext: str) -> str:
    return (re.sub(r"[^A-Za-z0-9._-]+", "_", name).strip("._") or "pitch")[:60] + ext


def routes(ctx: Context) -> list[BaseRoute]:
    async def get_config(request: Request) -> JSONResponse:
        return JSONResponse(config())

    async def check(request: Request) -> JSONResponse:
        body = await read_json(request)
        check_keys(body, ("pitch",))
        return JSONResponse(_checked(await ctx.physics.run(runner.check, _raw(body))))

    async def run(request: Request) -> JSONResponse:
        body = await read_json(request)
        check_keys(body, ("pitch", "ensemble"))
        raw, n = _raw(body), _members(body)
        out = _checked(await ctx.physics.run(runner.run, raw, n))
        pitch = out.pop("pitch")
        if n:
            workers = max(1, min(n, ctx.physics.workers))
            chunks = [list(range(n))[k::workers] for k in range(workers)]
            parts = await asyncio.gather(*(ctx.physics.run(runner.fan, pitch, c) for c in chunks))
            members = sorted((m for part in parts for m in part), key=lambda m: m["member"])
            out["ensemble"] = {"members": members, "label": out.pop("fan_label"), **runner.fan_stats(members)}
        return JSONResponse(out)

    async def csv(request: Request) -> Response:
        body = await read_json(request)
        check_keys(body, ("pitch",))
        out = _checked(await ctx.physics.run(runner.csv_text, _raw(body)))
        disposition = f'attachment; filename="{_filename(out["name"], ".csv")}"'
        return Response(out["csv"], media_type="text/csv", headers={"Content-Disposition": disposition})

    async def toml(request: Request) -> Response:
        body = await read_json(request)
        check_keys(body, ("pitch",))
        raw = _raw(body)
        result = _checked(await ctx.physics.run(runner.check, raw))
        disposition = f'attachment; filename="{_filename(result["si"]["name"], ".toml")}"'
        return Response(form.toml_text(raw), media_type="application/toml", headers={"Content-Disposition": disposition})

    async def import_toml(request: Request) -> JSONResponse:
        body = await read_json(request)
        check_keys(body, ("toml",))
        text = body.get("toml")
        if not isinstance(text, str):
            raise ApiError(400, "toml: expected the text of a pitch file", "toml")
        try:
            raw = tomllib.loads(text)
        except tomllib.TOMLDecodeError as e:
            raise ApiError(400, f"toml: not valid TOML ({e})", "toml") from None
        except ValueError:  # int() refuses a literal past its 4300 digits
            raise ApiError(400, "toml: not valid TOML (an integer of more than 4300 digits)", "toml") from None
        except RecursionError:
            raise ApiError(400, "toml: not valid TOML (arrays or tables nested too deep)", "toml") from None
        texts = form.texts_of(raw)
        try:
            form.raw_of(texts)
        except ApiError as e:
            raise ApiError(400, f"toml: {e.message}", "toml") from None
        return JSONResponse({"texts": texts})

    return [
        Route("/api/workbench/config", get_config, methods=["GET"]),
        Route("/api/workbench/check", check, methods=["POST"]),
        Route("/api/workbench/run", run, methods=["POST"]),
        Route("/api/workbench/csv", csv, methods=["POST"]),
        Route("/api/workbench/toml", toml, methods=["POST"]),
        Route("/api/workbench/import", import_toml, methods=["POST"]),
    ]


PAGES.add("workbench", Page(path="/workbench", html="workbench/index.html", title="The BallThrow workbench"))
APIS.add("workbench", ApiGroup(routes=routes, description="the workbench: parameters, runs, fans, CSV and TOML out"))
