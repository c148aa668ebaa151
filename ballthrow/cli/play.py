"""`ballthrow play`: the pitcher game in the browser."""

from __future__ import annotations

import argparse

from .app import command


def _setup(p: argparse.ArgumentParser) -> None:
    p.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1; anything else warns)")
    p.add_argument("--port", type=int, default=8000)
    p.add_argument("--no-browser", dest="browser", action="store_false", help="do not open a browser")
    p.add_argument("--db", default=None, metavar="FILE",
                   help="SQLite file of the high scores (default: scores.sqlite3 in the user's data directory)")  # fmt: skip
    p.add_argument("--workers", type=int, default=None, help="physics processes (default: one per core)")
    p.add_argument("--rate-limit", type=float, default=None, metavar="N",
                   help="API writes per second per client address (default 50; 0: no limit)")  # fmt: skip


@command("play", _setup)
def cmd_play(args: argparse.Namespace) -> int:
    """Start the pitcher game's server, print its URL and open the browser."""
    from ..web.server import serve

    check_server_args(args)
    return serve(args.host, args.port, args.db, args.workers, args.browser, args.rate_limit)


def check_server_args(args: argparse.Namespace) -> None:
    """The server options' ranges (``play`` and ``workbench`` take the same ones)."""
    from ..errors import InputError

    if args.workers is not None and not 1 <= args.workers <= 64:
        raise InputError(f"--workers {args.workers}: must be 1 .. 64")
    if args.rate_limit is not None and not 0 <= args.rate_limit <= 100_000:
        raise InputError(f"--rate-limit {args.rate_limit:g}: must be 0 .. 100000")
