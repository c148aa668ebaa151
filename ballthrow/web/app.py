"""The Starlette application, assembled from the registered pages and API groups."""

from __future__ import annotations

import contextlib
from collections.abc import AsyncIterator, Callable
from pathlib import Path

from starlette.applications import Starlette
from starlette.exceptions import HTTPException
from starlette.middleware import Middleware
from starlette.middleware.gzip import GZipMiddleware
from starlette.requests import Request
from starlette.responses import FileResponse, JSONResponse, Response
from starlette.routing import Mount, Route
from starlette.staticfiles import StaticFiles

from ..errors import BallthrowError
from .context import Context
from .guard import RATE, Guard
from .http import ApiError
from .pool import PhysicsPool
from .registry import APIS, PAGES, Page
from .scores import HighScores, open_db

STATIC = Path(__file__).resolve().parent / "static"


def _page_route(page: Page) -> Route:
    path = STATIC / page.html

    async def serve(request: Request) -> Response:
        return FileResponse(path, media_type="text/html")  # the Guard adds the CSP to every response

    return Route(page.path, serve, methods=["GET"])


async def _api_error(request: Request, exc: Exception) -> Response:
    assert isinstance(exc, ApiError)
    return exc.response()


async def _ballthrow_error(request: Request, exc: Exception) -> Response:
    return JSONResponse({"error": str(exc), "field": None}, status_code=422)


async def _http_error(request: Request, exc: Exception) -> Response:
    assert isinstance(exc, HTTPException)
    return JSONResponse({"error": exc.detail, "field": None}, status_code=exc.status_code, headers=exc.headers)


def create_app(
    db: str | Path | None = None,
    workers: int | None = None,
    physics: PhysicsPool | None = None,
    on_ready: Callable[[], None] | None = None,
    rate_limit: float = RATE,
    on_warm: Callable[[int, int, float], None] | None = None,
) -> Starlette:
    """The app: every registered page and API group; physics on ``physics`` (default: a process
    pool of ``workers`` processes, started with the app and warming in the background); the games
    in play and the high scores in the database ``db`` (a SQLite file, default the user's, or a
    ``postgresql://`` URL); ``on_ready`` runs once requests are about to be served, ``on_warm(k, n,
    seconds)`` as each physics worker is warm; ``rate_limit``: API writes a second per client
    address (0: no limit)."""
    database = open_db(db)
    ctx = Context(physics=physics or PhysicsPool(workers), scores=HighScores(database), db=database)

    @contextlib.asynccontextmanager
    async def lifespan(app: Starlette) -> AsyncIterator[None]:
        ctx.physics.start(progress=on_warm)
        if on_ready is not None:
            on_ready()
        try:
            yield
        finally:
            ctx.physics.close()

    async def pages(request: Request) -> Response:
        return JSONResponse([{"name": n, "path": PAGES.get(n).path, "title": PAGES.get(n).title} for n in PAGES.names()])

    routes = [_page_route(PAGES.get(name)) for name in PAGES.names()]
    routes.append(Route("/api/pages", pages, methods=["GET"]))
    for name in APIS.names():
        routes.extend(APIS.get(name).routes(ctx))
    routes.append(Mount("/static", StaticFiles(directory=STATIC), name="static"))
    app = Starlette(
        routes=routes,
        lifespan=lifespan,
        middleware=[
            Middleware(Guard, rate=rate_limit, burst=max(1, int(2 * rate_limit))),  # headers, rate limit
            Middleware(GZipMiddleware, minimum_size=32 * 1024),  # the scene and props, not pitches
        ],
        exception_handlers={ApiError: _api_error, HTTPException: _http_error, BallthrowError: _ballthrow_error},
    )
    app.state.ctx = ctx
    return app
