"""Where a sweep's tasks run: any ``concurrent.futures.Executor``, made here by name.

- ``processes`` (the default): a process pool on this machine, no set-up; one worker runs in
  this process.
- ``dask``: an embedded ``LocalCluster`` bound to 127.0.0.1 (the dashboard only when asked), or,
  with a scheduler address, an existing cluster. Dask is an optional extra:
  ``pip install 'ballthrow[dask]'``. The embedded cluster runs with :func:`dask_config`: the
  settings that bring its CPU per pitch within a few percent of the process pool's
  (``benchmarks/sweep_dask.py`` measures each).

Each is a context manager yielding an :class:`Executors` (the executor, None for in-process,
and how many tasks it runs at once), and always shuts down what it started."""

from __future__ import annotations

import contextlib
import os
import re
import signal
import sys
from collections.abc import Iterator
from concurrent.futures import Executor
from dataclasses import dataclass

from ..errors import InputError
from ..workers import process_pool

EXECUTORS = ("processes", "dask")
DASK_MISSING = "--executor dask needs Dask: pip install 'ballthrow[dask]'"
_ADDRESS = re.compile(r"^(tcp|tls)://[^\s/:]+:\d{1,5}$")


@dataclass
class Executors:
    executor: Executor | None  # None: run in this process
    slots: int  # tasks running at once
    description: str


@contextlib.contextmanager
def _sigint_ignored() -> Iterator[None]:
    """Processes started here inherit an ignored SIGINT (Python keeps it ignored at start)."""
    try:
        old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    except ValueError:  # not the main thread: nothing to change
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)


def check(kind: str, workers: int | None, scheduler: str | None, dashboard: bool) -> None:
    """Validate the options before anything runs."""
    if kind not in EXECUTORS:
        raise InputError(f"--executor: {kind!r} is not one of {', '.join(EXECUTORS)}")
    if workers is not None and workers < 1:
        raise InputError(f"--workers: must be at least 1, got {workers}")
    if kind != "dask" and (scheduler or dashboard):
        raise InputError(f"--{'scheduler' if scheduler else 'dashboard'}: needs --executor dask")
    if kind == "dask":
        try:
            import distributed  # noqa: F401
        except ImportError:
            raise InputError(DASK_MISSING) from None
        if scheduler and not _ADDRESS.match(scheduler):
            raise InputError(f"--scheduler: expected tcp://HOST:PORT, got {scheduler!r}")
        if scheduler and (workers is not None or dashboard):
            raise InputError(f"--{'workers' if workers is not None else 'dashboard'}: the cluster at --scheduler "
                             "has its own workers and dashboard")  # fmt: skip
        if dashboard:
            try:
                import bokeh  # noqa: F401
            except ImportError:
                raise InputError("--dashboard needs bokeh: pip install bokeh") from None


def dask_config() -> dict[str, object]:
    """The embedded cluster's Dask settings, and why (docs/sweep.md has the measurements):

    - the nanny's ``MALLOC_TRIM_THRESHOLD_=65536`` is not set in the workers: setting any malloc
      threshold turns off glibc's dynamic mmap threshold, so each of a chunk's arrays over
      128 KiB (a 32,768-pitch chunk allocates thousands per task) would be mmapped and unmapped
      afresh, a page fault per page touched: +9% CPU per pitch here. Sweep workers hold a few
      kB between tasks; they have no memory to trim;
    - the workers' statistical profiler is off: a thread that wakes every 10 ms to take the GIL
      and walk every thread's stack, while the task's Python loop wants the GIL each step;
    - the timers every process runs while idle tick less often: the event loop's health check
      (20 ms -> 1 s), the system monitor (0.5 s -> 10 s; it feeds the dashboard) and the nannies'
      memory check of their workers (0.1 s -> 1 s): idle, the cluster then burns 1% of a core
      instead of 6%."""
    return {
        "distributed.nanny.pre-spawn-environ.MALLOC_TRIM_THRESHOLD_": None,
        "distributed.worker.profile.enabled": False,
        **TIMERS,
    }


TIMERS = {
    "distributed.admin.tick.interval": "1s",
    "distributed.admin.system-monitor.interval": "10s",
    "distributed.worker.memory.monitor-interval": "1s",
}
DASK_TIMERS = {  # Dask's own defaults (benchmarks/sweep_dask.py compares them)
    "distributed.admin.tick.interval": "20ms",
    "distributed.admin.system-monitor.interval": "500ms",
    "distributed.worker.memory.monitor-interval": "100ms",
}


@contextlib.contextmanager
def _environ_kept() -> Iterator[None]:
    """Nannies write their workers' environment into this process's too (Dask: 'even if this
    means poisoning the process running the Nanny'): put it back once they have started."""
    saved = dict(os.environ)
    try:
        yield
    finally:
        os.environ.clear()
        os.environ.update(saved)


def slots_of(executor: Executor) -> int:
    """How many tasks an executor runs at once (a Dask client's: its workers' threads)."""
    client = getattr(executor, "_client", None)
    if client is not None and hasattr(client, "nthreads"):
        return max(1, sum(client.nthreads().values()))
    return max(1, getattr(executor, "_max_workers", None) or os.cpu_count() or 1)


@contextlib.contextmanager
def open_executor(kind: str | Executor = "processes", workers: int | None = None, scheduler: str | None = None,
                  dashboard: bool = False, tasks: int | None = None, config: dict | None = None,
                  cluster: dict | None = None) -> Iterator[Executors]:  # fmt: skip
    """``kind`` is a name, or an executor of the caller's, used as it is and left open. For the
    embedded Dask cluster, ``config`` replaces :func:`dask_config` and ``cluster`` adds
    ``LocalCluster`` keywords (``benchmarks/sweep_dask.py`` compares set-ups with them)."""
    if isinstance(kind, Executor):
        yield Executors(kind, slots_of(kind), f"{type(kind).__name__} ({slots_of(kind)} at once)")
        return
    check(kind, workers, scheduler, dashboard)
    if kind == "processes":
        n = max(1, min(workers or os.cpu_count() or 1, tasks or sys.maxsize))
        if n == 1:
            yield Executors(None, 1, "1 process (this one)")
            return
        pool = process_pool(n)  # workers leave Ctrl-C to the driver, which cancels their work
        try:
            yield Executors(pool, n, f"{n} processes")
        except BaseException:
            pool.shutdown(wait=False, cancel_futures=True)
            raise
        pool.shutdown(wait=True)
        return
    yield from _dask(workers, scheduler, dashboard, dask_config() if config is None else config, cluster or {})


def _dask(workers: int | None, scheduler: str | None, dashboard: bool, config: dict, options: dict) -> Iterator[Executors]:
    import dask
    from distributed import Client, LocalCluster

    cluster = None
    if scheduler:
        try:
            client = Client(scheduler, timeout="10s")
        except (OSError, TimeoutError) as e:
            raise InputError(f"--scheduler: cannot reach the Dask scheduler at {scheduler} ({e})") from None
    else:
        n = workers or os.cpu_count() or 1
        # one single-threaded worker process per core: the kernel releases the GIL, but the
        # step loop around it is Python, and two threads of one process take turns at it
        kw = dict(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                  dashboard_address="127.0.0.1:8787" if dashboard else None) | options  # fmt: skip
        with _sigint_ignored(), _environ_kept(), dask.config.set(config):
            cluster = LocalCluster(**kw)
        client = Client(cluster)
        if dashboard:
            print(f"ballthrow: Dask dashboard at {client.dashboard_link}", file=sys.stderr)
    try:
        if scheduler:
            try:
                client.wait_for_workers(1, timeout=30)
            except TimeoutError:
                raise InputError(f"--scheduler: the Dask cluster at {scheduler} has no workers") from None
        slots = sum(client.nthreads().values())
        where = f"the Dask cluster at {scheduler}" if scheduler else "an embedded Dask cluster"
        yield Executors(client.get_executor(pure=False), slots, f"{where} ({slots} worker threads)")
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
