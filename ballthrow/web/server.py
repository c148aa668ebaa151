"""Serving the app with uvicorn: 127.0.0.1 unless told otherwise, one web process or several over
one database, Ctrl-C stops it cleanly."""

from __future__ import annotations

import contextlib
import errno
import inspect
import os
import socket
import sys
import threading
import time
import webbrowser
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..errors import InputError
from .app import create_app
from .guard import RATE
from .pool import default_workers
from .registry import PAGES
from .scores import open_db

LOCAL = ("127.0.0.1", "localhost", "::1")




def check_port(host: str, port: int) -> None:
    """Fail with one clear line when the address cannot be bound (in use, not ours)."""
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    with socket.socket(family, socket.SOCK_STREAM) as s:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            s.bind((host, port))
        except OSError as e:
            why = "it is in use (is another server running?)" if e.errno == errno.EADDRINUSE else e.strerror
            raise InputError(f"--port {port}: cannot listen on {host}:{port}: {why}") from None


@dataclass(frozen=True)
class WorkerApp:
    """The app of one web process (picklable: each of ``--processes N`` is spawned and builds its
    own, with its own physics pool over the shared database). Each prints when it answers and as
    its physics warms."""

    db: str | None
    workers: int | None
    rate_limit: float
    label: str = ""  # "" alone; "web process" with several
    started: float = 0.0  # time.time() when `ballthrow play` started: the times printed count from it

    def __call__(self) -> Any:
        t0 = time.perf_counter() - (time.time() - self.started if self.started else 0.0)
        tag = f"{self.label} {os.getpid()}: " if self.label else ""

        def ready() -> None:
            print(f"ballthrow: {tag}answering ({time.perf_counter() - t0:.1f} s); the physics warms in the background",
                  flush=True)  # fmt: skip

        def warm(k: int, n: int, seconds: float) -> None:
            print(f"ballthrow: {tag}physics workers warm: {k}/{n} ({time.perf_counter() - t0:.1f} s)", flush=True)

        return create_app(db=self.db, workers=self.workers, on_ready=ready, on_warm=warm, rate_limit=self.rate_limit)


def physics_per_process(workers: int | None, processes: int) -> int:
    """``--workers`` is per web process; by default the cores are shared out among the processes."""
    return workers if workers is not None else max(1, default_workers() // processes)


def serve(host: str = "127.0.0.1", port: int = 8000, db: str | Path | None = None, workers: int | None = None,
          open_browser: bool = True, rate_limit: float | None = None, path: str = "/", processes: int = 1) -> int:  # fmt: skip
    """Serve every registered page from ``processes`` web processes over one database; list the
    pages, and open ``path`` in the browser. Answers within seconds: each process's physics pool
    warms in the background (a pitch sent meanwhile waits for it)."""
    t0 = time.perf_counter()
    try:
        import uvicorn
    except ImportError:
        raise InputError("ballthrow play needs the web extra: pip install 'ballthrow[web]'") from None

    if not 0 < port < 65536:
        raise InputError(f"--port {port}: must be 1 .. 65535")
    if not 1 <= processes <= 64:
        raise InputError(f"--processes {processes}: must be 1 .. 64")
    if host not in LOCAL:
        print(f"ballthrow: warning: serving on {host}, reachable from other machines; the game has no login",
              file=sys.stderr)  # fmt: skip
    check_port(host, port)
    root = f"http://{'[' + host + ']' if ':' in host else host}:{port}"
    url = root + path
    database = open_db(db)  # here first: a bad --db is one line before any process starts
    print(f"ballthrow: database {database.describe()} ({database.kind}); games in play and high scores are kept there",
          flush=True)  # fmt: skip
    database.close()
    per = physics_per_process(workers, processes)
    plan = f"{processes} web processes, {per} physics workers each" if processes > 1 else f"{per} physics workers"
    print(f"ballthrow: starting {plan} ...", flush=True)
    target = str(database.path) if database.kind == "sqlite" else database.url
    factory = WorkerApp(target, per, RATE if rate_limit is None else rate_limit, "web process" if processes > 1 else "",
                        time.time() - (time.perf_counter() - t0))  # fmt: skip

    def banner() -> None:
        pages = [PAGES.get(n) for n in PAGES.names()]
        width = max(len(p.title) for p in pages)
        lines = [f"  {p.title:<{width}}  {root}{p.path}" for p in sorted(pages, key=lambda p: p.path)]
        print(f"ballthrow: serving {root} ({time.perf_counter() - t0:.1f} s; Ctrl-C stops)", *lines, sep="\n",
              flush=True)  # fmt: skip
        if path != "/":
            print(f"ballthrow: {'opening' if open_browser else 'open'} {url}", flush=True)
        if open_browser:
            threading.Timer(0.5, lambda: webbrowser.open(url)).start()

    if processes == 1:
        app = factory()
        inner = app.router.lifespan_context

        @contextlib.asynccontextmanager
        async def lifespan(a: Any) -> Any:
            async with inner(a):
                banner()
                yield

        app.router.lifespan_context = lifespan
        config = uvicorn.Config(app, host=host, port=port, log_level="warning", lifespan="on")
        sock = config.bind_socket()
        sock.listen(config.backlog)  # listening before the banner: a client that reads it gets through
        server = uvicorn.Server(config)
        # on SIGINT/SIGTERM uvicorn finishes the requests in flight and runs the lifespan's shutdown
        # (the physics pool), then raises the captured Ctrl-C again: that is a clean stop here
        with contextlib.suppress(KeyboardInterrupt):
            server.run(sockets=[sock])
    else:
        from uvicorn.supervisors import Multiprocess

        # the parent listens; each spawned process accepts on the socket it inherits, and one that
        # dies is started again by the supervisor (the games it had in play are in the database)
        config = uvicorn.Config(factory, factory=True, host=host, port=port, log_level="warning", lifespan="on",
                                workers=processes)  # fmt: skip
        sock = config.bind_socket()
        sock.listen(config.backlog)  # connections wait in the backlog until a process takes them
        banner()
        if "target" in inspect.signature(Multiprocess.__init__).parameters:  # uvicorn before 0.36
            supervisor = Multiprocess(config, target=uvicorn.Server(config).run, sockets=[sock])
        else:
            supervisor = Multiprocess(config, sockets=[sock])
        with contextlib.suppress(KeyboardInterrupt):
            supervisor.run()
    print("ballthrow: stopped", flush=True)
    return 0
