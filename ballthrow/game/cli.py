"""`ballthrow play`: the pitcher game in the browser."""

from __future__ import annotations

import argparse

from ..cli.app import add_server_args, check_server_args, command
from ..web.server import serve


@command("play", add_server_args)
def cmd_play(args: argparse.Namespace) -> int:
    """Start the pitcher game's server, print its URL and open the browser."""
    check_server_args(args)
    return serve(args.host, args.port, args.db, args.workers, args.browser, args.rate_limit, processes=args.processes)
