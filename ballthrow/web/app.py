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
from .http import ApiError
from .pool import PhysicsPool
from .registry import APIS, PAGES, Page
from .scores import HighScores

STATIC = Path(__file__).resolve().parent / "static"
# the page's own scripts may load from here only: no CDN, no inline script
CSP = "default-src 'self'; img-src 'self' data: blob:; style-src 'self' 'unsafe-inline'; connect-src 'self'"


def _page_route(page: Page) -> Route:
    path = STATIC / page.html

    async def serve(request: Request) -> Response:
        return FileResponse(path, media_type="text/html", headers={"Content-Security-Policy": CSP})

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
) -> Starlette:
    """The app: every registered page and API group; physics on ``physics`` (default: a warmed
    process pool of ``workers`` processes, started with the app), scores in SQLite at ``db``;
    ``on_ready`` runs once the pool is warm and requests are about to be served."""
    ctx = Context(physics=physics or PhysicsPool(workers), scores=HighScores(db))

    @contextlib.asynccontextmanager
    async def lifespan(app: Starlette) -> AsyncIterator[None]:
        ctx.physics.start()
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
        middleware=[Middleware(GZipMiddleware, minimum_size=32 * 1024)],  # the scene and props, not pitches
        exception_handlers={ApiError: _api_error, HTTPException: _http_error, BallthrowError: _ballthrow_error},
    )
    app.state.ctx = ctx
    return app
