"""`ballthrow workbench`: the paper's program in the browser (the same server as `play`)."""

from __future__ import annotations

import argparse

from ...cli.app import add_pitch_args, add_server_args, check_server_args, command
from ..server import serve
from .links import link


def _setup(p: argparse.ArgumentParser) -> None:
    add_pitch_args(p)
    add_server_args(p)


@command("workbench", _setup)
def cmd_workbench(args: argparse.Namespace) -> int:
    """Start the server and open the workbench at /workbench (with PITCH and --set, that pitch)."""
    check_server_args(args)
    return serve(args.host, args.port, args.db, args.workers, args.browser, args.rate_limit,
                 path=link(args.pitch, args.overrides), processes=args.processes)  # fmt: skip
