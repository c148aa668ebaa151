"""Screenshots for the README and the gallery, in headless Chromium (Debian's /usr/bin/chromium
driven by Playwright, as tests/web/chromium.py does; no browser is ever downloaded).

    python scripts/docs_screenshots.py [--out renders/showcase]            # the docs site: docs-home.png, docs-api.png
    python scripts/docs_screenshots.py --game [--out renders/showcase]     # the pitcher game: pitcher-game-start.png,
                                                                           # pitcher-game.png (after one pitch)

The site is built first (``mkdocs build --strict`` into a temporary folder) and served on a free
port of 127.0.0.1 by Python's own static file server; the game is served by ``ballthrow play``'s
app, in this process."""

from __future__ import annotations

import argparse
import functools
import http.server
import os
import socket
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
ARGS = ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"]
PAGES = {"docs-home.png": "", "docs-api.png": "reference/api/ballthrow/"}


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def shoot(url_and_files: list[tuple[str, Path]], chromium: str, size: tuple[int, int], prepare=None) -> None:  # noqa: ANN001
    from playwright.sync_api import sync_playwright

    from ballthrow.outputs import atomic_path

    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=chromium, headless=True, args=ARGS)
        try:
            page = browser.new_context(viewport={"width": size[0], "height": size[1]}, bypass_csp=True).new_page()
            for url, out in url_and_files:
                page.goto(url)
                page.wait_for_load_state("networkidle")
                if prepare:
                    prepare(page, out)
                with atomic_path(out) as tmp:
                    page.screenshot(path=str(tmp), type="png")
                print(f"wrote {out}")
        finally:
            browser.close()


def docs(out: Path, chromium: str) -> None:
    with tempfile.TemporaryDirectory(prefix="ballthrow-site-") as site:
        env = {**os.environ, "PYTHONPATH": str(ROOT), "NO_MKDOCS_2_WARNING": "1"}
        subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--quiet", "-d", site], cwd=ROOT, env=env,
                       check=True)  # fmt: skip
        handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=site)
        httpd = http.server.ThreadingHTTPServer(("127.0.0.1", free_port()), handler)
        threading.Thread(target=httpd.serve_forever, daemon=True).start()
        base = f"http://127.0.0.1:{httpd.server_address[1]}/"
        try:
            shoot([(base + path, out / name) for name, path in PAGES.items()], chromium, (1400, 900))
        finally:
            httpd.shutdown()


def game(out: Path, chromium: str) -> None:
    import uvicorn

    from ballthrow.web.app import create_app

    port = free_port()
    app = create_app(db=Path(tempfile.mkdtemp()) / "scores.sqlite3", workers=1)
    srv = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=port, log_level="warning"))
    thread = threading.Thread(target=srv.run, daemon=True)
    thread.start()
    deadline = time.monotonic() + 120
    while not srv.started:
        if time.monotonic() > deadline:
            raise SystemExit("docs_screenshots: the game's server did not start")
        time.sleep(0.1)

    def prepare(page, path: Path) -> None:  # noqa: ANN001
        page.wait_for_function("window.ballthrow && window.ballthrow.ready", timeout=120_000)
        if path.name == "pitcher-game.png":  # one pitch thrown with the keyboard, the board after it
            page.keyboard.type("Docs")
            page.keyboard.press("Enter")
            page.wait_for_function("window.ballthrow.state.game !== null", timeout=120_000)
            page.keyboard.press("Space")
            page.wait_for_function("window.ballthrow.responses.length === 1 && !window.ballthrow.state.busy",
                                   timeout=120_000)  # fmt: skip
        page.wait_for_timeout(1500)  # a few frames of the scene drawn by software WebGL

    try:
        base = f"http://127.0.0.1:{port}/"
        shoot([(base, out / "pitcher-game-start.png"), (base, out / "pitcher-game.png")], chromium, (1280, 720), prepare)
    finally:
        srv.should_exit = True
        thread.join(30)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=ROOT / "renders" / "showcase")
    ap.add_argument("--game", action="store_true", help="the pitcher game's pictures instead of the docs site's")
    ap.add_argument("--chromium", default="/usr/bin/chromium")
    args = ap.parse_args(argv)
    if not Path(args.chromium).exists():
        ap.error(f"--chromium: {args.chromium} does not exist (apt-get install -y chromium)")
    args.out.mkdir(parents=True, exist_ok=True)
    (game if args.game else docs)(args.out, args.chromium)
    return 0


if __name__ == "__main__":
    sys.exit(main())
