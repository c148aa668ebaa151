"""The README's picture of the workbench: the server on a free port, headless Chromium (Debian's,
driven by Playwright), the page on a link, the animation stopped at the end of the run (the
whole trail), the pointer over the time curves, a screenshot of the window.

    python scripts/workbench_screenshot.py                       # fig. 14 -> renders/showcase/workbench-fig14.png
    python scripts/workbench_screenshot.py --link "?preset=paper-fig16&ensemble=12" --out /tmp/fig16.png
"""

from __future__ import annotations

import argparse
import socket
import tempfile
import threading
import time
from pathlib import Path

ARGS = ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"]


def main() -> None:
    import uvicorn
    from playwright.sync_api import sync_playwright

    from ballthrow.outputs import atomic_path
    from ballthrow.web.app import create_app

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--link", default="?preset=paper-fig14", help="the page's query string")
    p.add_argument("--out", default="renders/showcase/workbench-fig14.png")
    p.add_argument("--size", default="1600x1300", help="the window, WIDTHxHEIGHT")
    p.add_argument("--hover", type=float, default=5.0, help="the time the pointer hovers at on r(t) (s); <0: none")
    p.add_argument("--chromium", default="/usr/bin/chromium")
    args = p.parse_args()
    width, height = (int(x) for x in args.size.split("x"))
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    scores = Path(tempfile.mkdtemp()) / "scores.sqlite3"
    app = create_app(db=scores, workers=1)
    srv = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=port, log_level="warning"))
    thread = threading.Thread(target=srv.run, daemon=True)
    thread.start()
    while not srv.started:
        time.sleep(0.1)
    try:
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=args.chromium, headless=True, args=ARGS)
            page = browser.new_context(viewport={"width": width, "height": height}, bypass_csp=True).new_page()
            page.goto(f"http://127.0.0.1:{port}/workbench{args.link}")
            page.wait_for_function("window.workbench && window.workbench.ready", timeout=120_000)
            page.evaluate("window.workbench.view.play(false)")
            page.evaluate("window.workbench.view.setTime(window.workbench.view.duration())")
            if args.hover >= 0:
                g = page.locator('figure[data-plot="time-position"] g.data')
                x0, x1, _, _ = map(float, g.get_attribute("data-domain").split())
                left, top, w, h = map(float, g.get_attribute("data-area").split())
                box = page.locator('figure[data-plot="time-position"] svg').bounding_box()
                page.mouse.move(box["x"] + left + (args.hover - x0) / (x1 - x0) * w, box["y"] + top + h * 0.4)
            page.wait_for_timeout(800)
            with atomic_path(args.out) as tmp:
                page.screenshot(path=str(tmp), type="png")
            browser.close()
    finally:
        srv.should_exit = True
        thread.join(30)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
