"""ballthrow's speed figures, each a ratio against a baseline measured in the same run.

    python benchmarks/run_all.py            # everything (about 2-3 minutes on 2 cores)
    python benchmarks/run_all.py --quick    # smaller sizes
    python benchmarks/run_all.py --only callback ensemble render

1. callback: MuJoCo steps/s with ballthrow's passive callback vs bare mj_step, same model
   and integrator: the native callback (target: >= 85% of bare, field scene, RK4) and the Python
   one (BALLTHROW_NATIVE_CALLBACK=0, the reference).
1b. threads: steps/s of bare stepping with the callback on 2 threads against 1 (native target:
   >= 1.8x, given two idle cores), and whole pitches/s of the MuJoCo path (compile, step, record)
   on 1 and 2 threads, and on 2 processes, against the 1-thread figure of the same run.
2. ensemble: stochastic pitches/s of the ensemble engine (0.5 s flights, 1 ms steps, RK4,
   noise on) on 1 and all cores vs the MuJoCo path's one-pitch-at-a-time loop (target:
   >= 50,000/s), and the peak memory of N = 10^6 (target: a few GiB at most).
4. statcast: peak memory of the streamed Statcast replay for 10^6 rows against 10^4 rows of the
   same mix (1% real pitches, 99% rows with a bad fit, skipped with their reason): flat means a
   ratio near 1.
3. render: frames/s of the whole render pipeline (simulate, trail, overlay, encoding) vs bare
   Renderer.render() of the same scene and size (target: pipeline overhead < 25%).
"""

from __future__ import annotations

import argparse
import contextlib
import os
import resource
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

import mujoco  # noqa: E402
import numpy as np  # noqa: E402
from common import load, table  # noqa: E402 - benchmarks/common.py, beside this script

from ballthrow import ensemble, load_pitch, simulate  # noqa: E402
from ballthrow.physics.callback import PassiveForces  # noqa: E402
from ballthrow.physics.laws import law_for  # noqa: E402
from ballthrow.physics.simulate import set_release  # noqa: E402
from ballthrow.scene.assemble import compile_scene  # noqa: E402

# A stochastic pitch whose flight lasts about 0.5 s: 77 mph with the paper's Gaussian wind.
BENCH_PITCH = ["release.velocity=[0, -77, 3.5] mph", "model.noise=0.15 N*s^(1/2)", "sim.timestep=1 ms"]


def steps_per_second(model: mujoco.MjModel, data: mujoco.MjData, n: int) -> float:
    t0 = time.perf_counter()
    for _ in range(n):
        mujoco.mj_step(model, data)
    return n / (time.perf_counter() - t0)


def bench_callback(quick: bool) -> None:
    n = 3000 if quick else 20000
    rows = []
    for scene in ("field", "free"):
        for integrator in ("RK4", "Euler"):
            p = load_pitch("fastball", [f"scene={scene}", f"sim.integrator={integrator}", "model.spin_damping=1e-6"])
            compiled = compile_scene(p)
            model, ids = compiled.model, compiled.ids
            data = mujoco.MjData(model)
            model.opt.gravity[:] = 0  # keep the ball in the air for the whole run
            best = {"bare": 0.0, "native": 0.0, "python": 0.0}
            for _ in range(3):  # interleaved: a busy neighbour slows all three alike
                for kind in best:
                    set_release(model, data, ids, p)
                    if kind == "bare":
                        rate = steps_per_second(model, data, n)
                    else:
                        with PassiveForces(data, ids.ball_body, ids.dof, law_for(p), native=kind == "native") as f:
                            assert f.native == (kind == "native"), f.why_python
                            rate = steps_per_second(model, data, n)
                    best[kind] = max(best[kind], rate)
            bare = best["bare"]
            rows.append((scene, integrator, f"{bare:,.0f}", f"{best['native']:,.0f}", f"{best['native'] / bare:.0%}",
                         f"{best['python']:,.0f}", f"{best['python'] / bare:.0%}"))  # fmt: skip
    table(f"MuJoCo path: steps per second, callback vs bare mj_step (best of 3; load {load()})",
          ("scene", "integrator", "bare mj_step", "native callback", "ratio (target >= 85%)",
           "Python callback", "ratio"), rows)  # fmt: skip


def _stepping(model: mujoco.MjModel, p, kind: str, threads: int, n: int, chunk: int = 1) -> float:  # noqa: ANN001
    """Steps per second of ``threads`` threads, each stepping its own MjData ``n`` times (started
    together; ``chunk`` steps per mj_step call) with the force law installed (``kind`` native or
    python) or none (bare)."""
    ids = compile_scene(p).ids
    barrier = threading.Barrier(threads + 1)

    def run(data: mujoco.MjData) -> None:
        set_release(model, data, ids, p)
        with contextlib.ExitStack() as stack:
            if kind != "bare":
                stack.enter_context(PassiveForces(data, ids.ball_body, ids.dof, law_for(p), native=kind == "native"))
            barrier.wait()
            for _ in range(n // chunk):
                mujoco.mj_step(model, data, nstep=chunk)

    workers = [threading.Thread(target=run, args=(mujoco.MjData(model),)) for _ in range(threads)]
    for w in workers:
        w.start()
    barrier.wait()
    t0 = time.perf_counter()
    for w in workers:
        w.join()
    return threads * n / (time.perf_counter() - t0)


def bench_threads(quick: bool) -> None:
    from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

    # bare stepping with the callback: what threads gain once the law holds no GIL; bare mj_step
    # (which holds no GIL either) is the ceiling the machine allows now. One step per call, the
    # Python loop holds the GIL between the steps (8% of a step, measured loaded); 100 steps per call, only
    # the law can
    sp = load_pitch("fastball", ["scene=field", "sim.integrator=RK4", "model.spin_damping=1e-6"])
    model = compile_scene(sp).model
    model.opt.gravity[:] = 0  # keep the ball in the air for the whole run
    steps = 3000 if quick else 20000
    labels = {"native": "native callback", "python": "Python callback", "bare": "bare mj_step (the ceiling)"}
    runs = [("native", 1), ("native", 100), ("python", 1), ("python", 100), ("bare", 1), ("bare", 100)]
    rates = {(kind, chunk, k): 0.0 for kind, chunk in runs for k in (1, 2)}
    for _ in range(3):  # interleaved: a busy neighbour slows all alike
        for kind, chunk, k in rates:
            rates[kind, chunk, k] = max(rates[kind, chunk, k], _stepping(model, sp, kind, k, steps, chunk))
    table(f"MuJoCo path: steps per second stepping on threads (field, RK4, best of 3; "
          f"{os.cpu_count()} cores, load {load()})",
          ("stepping with", "steps per mj_step call", "1 thread", "2 threads", "2 threads vs 1 (target >= 1.8x, native)"),
          [(labels[kind], chunk, f"{rates[kind, chunk, 1]:,.0f}", f"{rates[kind, chunk, 2]:,.0f}",
            f"{rates[kind, chunk, 2] / rates[kind, chunk, 1]:.2f}x") for kind, chunk in runs])  # fmt: skip

    p = load_pitch("wild-wind", BENCH_PITCH)
    n = 60 if quick else 240
    simulate(p)  # warm up imports and registries

    def run(executor=None) -> float:  # noqa: ANN001
        t0 = time.perf_counter()
        if executor is None:
            for i in range(n):
                simulate(p, seed=i)
        else:
            list(executor.map(_one_pitch, [p] * n, range(n)))
        return n / (time.perf_counter() - t0)

    best = {"1 thread": 0.0, "2 threads": 0.0, "2 processes": 0.0}
    with ThreadPoolExecutor(2) as threads, ProcessPoolExecutor(2) as procs:
        list(procs.map(_one_pitch, [p] * 4, range(4)))  # start the workers
        for _ in range(3):
            best["1 thread"] = max(best["1 thread"], run())
            best["2 threads"] = max(best["2 threads"], run(threads))
            best["2 processes"] = max(best["2 processes"], run(procs))
    base = best["1 thread"]
    table(f"MuJoCo path: whole pitches per second on threads (wild-wind, {n} pitches, best of 3; load {load()})",
          ("runs on", "pitches/s", "vs 1 thread"),
          [(k, f"{v:,.0f}", f"{v / base:.2f}x") for k, v in best.items()])  # fmt: skip


def _one_pitch(p, seed):  # noqa: ANN001, ANN202 - a module-level function: picklable for processes
    return simulate(p, seed=seed).t[-1]


def bench_ensemble(quick: bool) -> None:
    p = load_pitch("wild-wind", BENCH_PITCH)
    n_mj = 100 if quick else 300
    t0 = time.perf_counter()
    flights = [simulate(p, seed=i).t[-1] for i in range(n_mj)]
    mj_rate = n_mj / (time.perf_counter() - t0)
    n = 50_000 if quick else 200_000
    rows = [("MuJoCo path, one pitch at a time", 1, n_mj, f"{mj_rate:,.0f}", "1.0x")]
    for workers in (1, os.cpu_count() or 1):
        list(ensemble.run(p, 2000, seed=0, workers=workers))  # warm the pool's compiled kernel
        t0 = time.perf_counter()
        s = ensemble.Summary()
        for _, r in ensemble.run(p, n, seed=1, workers=workers):
            s.add(r)
        rate = n / (time.perf_counter() - t0)
        rows.append((f"ensemble engine ({workers} process{'es' if workers > 1 else ''})", workers, n, f"{rate:,.0f}",
                     f"{rate / mj_rate:,.0f}x"))  # fmt: skip
    table(f"Stochastic pitches per second (mean flight {np.mean(flights):.3f} s, 1 ms steps, RK4; target >= 50,000/s)",
          ("engine", "cores", "pitches", "pitches/s", "vs MuJoCo loop"), rows)  # fmt: skip
    n_big = 200_000 if quick else 1_000_000
    code = (
        "import resource, sys; from ballthrow import ensemble, load_pitch; from ballthrow.cli import main;"
        f"sys.exit(main(['ensemble', 'wild-wind', '-n', '{n_big}', '--csv', sys.argv[1]] + "
        f"sum((['--set', s] for s in {BENCH_PITCH!r}), [])))"
    )
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        r = subprocess.run([sys.executable, "-c", code, str(Path(tmp) / "e.csv")], capture_output=True, text=True)
        secs = time.perf_counter() - t0
        size = (Path(tmp) / "e.csv").stat().st_size if r.returncode == 0 else 0
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024**2  # KiB -> GiB
    table("Memory: one ensemble run streamed to CSV",
          ("pitches", "wall time", "peak RSS (largest process)", "CSV written"),
          [(f"{n_big:,}", f"{secs:.1f} s", f"{peak:.2f} GiB", f"{size / 1024**2:.0f} MiB")])  # fmt: skip
    if r.returncode:
        print(r.stderr)


def bench_statcast(quick: bool) -> None:
    import csv

    good = {"": "0", "pitch_type": "FF", "description": "called_strike", "plate_x": "0.1", "plate_z": "2.5",
            "release_pos_x": "-1.5", "release_pos_y": "54.0", "release_pos_z": "6.0", "vx0": "5.0", "vy0": "-135.0",
            "vz0": "-5.0", "ax": "-10.0", "ay": "28.0", "az": "-15.0", "sz_top": "3.4", "sz_bot": "1.6"}  # fmt: skip
    bad = {**good, "vx0": ""}
    sizes = (10_000, 100_000) if quick else (10_000, 1_000_000)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in sizes:
            src = Path(tmp) / f"s{n}.csv"
            with src.open("w", newline="") as f:
                w = csv.DictWriter(f, fieldnames=list(good))
                w.writeheader()
                for i in range(n):
                    w.writerow({**(good if i % 100 == 0 else bad), "": str(i)})
            code = (
                "import resource, subprocess, sys; subprocess.run([sys.executable, '-m', 'ballthrow', 'statcast', "
                "sys.argv[1], '--out', sys.argv[2]], check=True, capture_output=True); "
                "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)"
            )
            t0 = time.perf_counter()
            r = subprocess.run([sys.executable, "-c", code, str(src), str(Path(tmp) / "out.csv")], capture_output=True,
                               text=True, check=True)  # fmt: skip
            secs = time.perf_counter() - t0
            rows.append((f"{n:,}", f"{src.stat().st_size / 1024**2:.0f} MiB", f"{secs:.1f} s",
                         f"{int(r.stdout.split()[-1]) / 1024:.0f} MiB"))  # fmt: skip
    ratio = float(rows[1][3].split()[0]) / float(rows[0][3].split()[0])
    table(f"Statcast replay streamed: peak memory, {sizes[1]:,} rows vs {sizes[0]:,} (ratio {ratio:.2f}; flat is ~1)",
          ("rows", "CSV", "wall time", "peak RSS (largest process)"), rows)  # fmt: skip


def bench_render(quick: bool) -> None:
    from ballthrow.viz.render import RenderOptions, frame_times, render_model, render_pitch

    rows = []
    size = (640, 360) if quick else (1280, 720)
    for quality in ("draft", "high"):
        opts = RenderOptions(size=size, quality=quality, hold=0.0)
        p = load_pitch("fastball")
        traj = simulate(p)
        n = len(frame_times(traj, opts))
        model = render_model(p, traj, opts)
        data = mujoco.MjData(model)
        mujoco.mj_forward(model, data)
        bare = pipe = 0.0
        for _ in range(1 if quick else 3):  # alternate, keep the best of each: this VM is noisy
            t0 = time.perf_counter()  # bare: a Renderer of the same scene and size, N render() calls
            renderer = mujoco.Renderer(model, height=size[1], width=size[0])
            if quality == "draft":
                renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = False
                renderer.scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = False
            renderer.update_scene(data, camera="catcher")
            for _ in range(n):
                renderer.render()
            bare = max(bare, n / (time.perf_counter() - t0))
            renderer.close()
            with tempfile.TemporaryDirectory() as tmp:
                t0 = time.perf_counter()
                render_pitch(p, Path(tmp) / "b.mp4", opts, progress=False)  # simulates too
                pipe = max(pipe, n / (time.perf_counter() - t0))
        rows.append((quality, f"{size[0]}x{size[1]}", n, f"{bare:.1f}", f"{pipe:.1f}", f"{bare / pipe - 1:.0%}"))
    table("Rendering: frames per second (best of 3), whole pipeline (simulate, trail, overlay, encoding) vs a bare "
          "Renderer (created, then render() per frame) of the same scene and size (catcher camera)",
          ("quality", "size", "frames", "bare render", "pipeline", "overhead (target < 25%)"), rows)  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--only", nargs="*", default=["callback", "threads", "ensemble", "statcast", "render"])
    args = ap.parse_args()
    print(
        f"# ballthrow benchmarks ({os.cpu_count()} cores, mujoco {mujoco.__version__}, MUJOCO_GL={os.environ['MUJOCO_GL']})"
    )
    for name in args.only:
        benches = {"callback": bench_callback, "threads": bench_threads, "ensemble": bench_ensemble,
                   "statcast": bench_statcast, "render": bench_render}  # fmt: skip
        benches[name](args.quick)


if __name__ == "__main__":
    main()
