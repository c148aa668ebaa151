"""The workbench's speed: a run (and a fan) asked of the server, against the same physics called
in this process with no server (the baseline, measured in the same run).

    python benchmarks/workbench.py            # 2 workers, 7 requests per case
    python benchmarks/workbench.py --workers 1 --repeat 3

Per case: the server's median round trip (HTTP, JSON of every step, the pool), the same work in
this process (`throw` and the movement for a run; the noiseless run and the N realisations one
after another for a fan), their ratio, and the answer's size. The server adds the JSON of every
step and a process hop; a fan's members are spread over the workers.
"""

from __future__ import annotations

import argparse
import os
import statistics
import tempfile
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

CASES = (("paper-fig14", 0), ("four-seam", 0), ("curveball", 0), ("paper-fig16", 50), ("wild-wind", 50))


def median_seconds(fn, repeat: int) -> float:  # noqa: ANN001
    fn()  # warm (compiles, caches)
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def main() -> None:
    from starlette.testclient import TestClient

    from ballthrow.web.app import create_app
    from ballthrow.web.workbench import form, runner

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--repeat", type=int, default=7)
    args = p.parse_args()
    app = create_app(db=Path(tempfile.mkdtemp()) / "scores.sqlite3", workers=args.workers)
    print(f"workbench, {args.workers} workers, median of {args.repeat} (load average {os.getloadavg()[0]:.1f})")
    print(f"{'case':<22}{'server':>10}{'in-process':>12}{'ratio':>8}{'answer':>10}")
    with TestClient(app) as client:
        presets = {x["name"]: x["texts"] for x in client.get("/api/workbench/config").json()["presets"]}
        for name, n in CASES:
            body = {"pitch": presets[name], "ensemble": n}
            size = [0]

            def served(body=body, size=size) -> None:
                r = client.post("/api/workbench/run", json=body)
                assert r.status_code == 200, r.text
                size[0] = len(r.content)

            raw = form.raw_of(presets[name])

            def local(raw=raw, n=n) -> None:
                out = runner.run(raw, n)
                if n:
                    runner.fan(out["pitch"], list(range(n)))

            s, b = median_seconds(served, args.repeat), median_seconds(local, args.repeat)
            label = f"{name}" + (f" + fan of {n}" if n else "")
            print(f"{label:<22}{s * 1e3:>8.0f} ms{b * 1e3:>9.0f} ms{s / b:>8.2f}{size[0] / 1e3:>7.0f} kB")


if __name__ == "__main__":
    main()
