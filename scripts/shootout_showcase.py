"""The README's still of the penalty shoot-out: a server started here, headless Chromium (Debian's,
SwiftShader) on /penalty at full quality, one kick played with the keys (a curler to the top
left, against the keeper who reads it), the frame held and saved as the ball goes in.

    python scripts/shootout_showcase.py [--out renders/showcase/penalty-shootout.png] [--at 0.47]
"""

from __future__ import annotations

import argparse
import os
import shutil
import socket
import tempfile
import threading
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

KEYS = ["Shift+ArrowLeft"] * 9 + ["Shift+ArrowUp"] * 2 + ["a"] * 3 + ["w"]  # 2.7 m left, 1.82 m high, curl, 100 km/h


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="renders/showcase/penalty-shootout.png")
    ap.add_argument("--at", type=float, default=0.47, help="seconds into the flight")
    ap.add_argument("--size", default="1280x720")
    ap.add_argument("--difficulty", default="hard", help="easy, normal or hard (the keeper reads the kick)")
    args = ap.parse_args()
    import uvicorn
    from playwright.sync_api import sync_playwright

    from ballthrow.outputs import atomic_path
    from ballthrow.web.app import create_app

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    tmp = tempfile.mkdtemp(prefix="ballthrow-showcase-")
    srv = uvicorn.Server(uvicorn.Config(create_app(db=Path(tmp) / "s.sqlite3", workers=1), host="127.0.0.1", port=port,
                                        log_level="warning"))  # fmt: skip
    threading.Thread(target=srv.run, daemon=True).start()
    while not srv.started:
        time.sleep(0.1)
    w, h = (int(x) for x in args.size.split("x"))
    try:
        with sync_playwright() as p:
            b = p.chromium.launch(executable_path=shutil.which("chromium") or "/usr/bin/chromium", headless=True,
                                  args=["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"])  # fmt: skip
            page = b.new_context(viewport={"width": w, "height": h}, bypass_csp=True).new_page()
            page.goto(f"http://127.0.0.1:{port}/penalty?tempo=0.25")  # slow motion: frames close together
            page.wait_for_function("window.ballthrow && window.ballthrow.ready", timeout=120_000)
            page.click(f"#difficulty label:has(input[value={args.difficulty}])")
            page.focus("#name")
            page.keyboard.type("Showcase")
            page.keyboard.press("Enter")
            page.wait_for_function("window.ballthrow.state.shootout")
            for k in KEYS:
                page.keyboard.press(k)
            page.keyboard.press("Space")
            page.wait_for_function(f"window.ballthrow.phase === 'flight' && window.ballthrow.flightT >= {args.at}",
                                   timeout=300_000, polling=50)  # fmt: skip
            page.evaluate("window.ballthrow.pause(true)")  # hold this moment (the page's P key)
            page.evaluate("document.body.classList.remove('paused')")  # without the PAUSED sign
            page.wait_for_timeout(1500)  # a frame or two at the held moment
            Path(args.out).parent.mkdir(parents=True, exist_ok=True)
            with atomic_path(args.out) as out:
                page.screenshot(path=str(out), type="png")
            r = page.evaluate("window.ballthrow.responses[0]")
            print(f"{args.out}: {r['outcome']} {r['panel'] or ''} (the keeper went {r['keeper']['plan']})")
            b.close()
    finally:
        srv.should_exit = True
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
