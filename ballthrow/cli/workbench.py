"""`ballthrow workbench`: the paper's program in the browser (the same server as `play`)."""

from __future__ import annotations

import argparse

from .app import add_pitch_args, command
from .play import _setup as _setup_server


def _setup(p: argparse.ArgumentParser) -> None:
    add_pitch_args(p)
    _setup_server(p)


@command("workbench", _setup)
def cmd_workbench(args: argparse.Namespace) -> int:
    """Start the server and open the workbench at /workbench (with PITCH and --set, that pitch)."""
    from ..web.server import serve
    from ..web.workbench.links import link
    from .play import check_server_args

    check_server_args(args)
    return serve(args.host, args.port, args.db, args.workers, args.browser, args.rate_limit,
                 path=link(args.pitch, args.overrides))  # fmt: skip
