"""What the benchmark scripts share: their Markdown tables, the load average, and the CPU of a
process tree read from Linux's /proc (the machine is shared: CPU per unit of work is steadier
than a wall rate)."""

import os
import sys
from pathlib import Path

TICK = os.sysconf("SC_CLK_TCK")


def table(title: str, header: tuple[str, ...], rows: list[tuple]) -> None:
    print(f"\n## {title}\n")
    print("| " + " | ".join(header) + " |")
    print("|" + "|".join("---" for _ in header) + "|")
    for r in rows:
        print("| " + " | ".join(str(x) for x in r) + " |")
    sys.stdout.flush()


def load() -> str:
    """The 1, 5 and 15 minute load averages, as 1.4/1.5/2.4."""
    return "/".join(f"{x:.1f}" for x in os.getloadavg())


def processes() -> dict[int, tuple[int, float, float, int]]:
    """pid -> (parent pid, user s, system s, minor page faults) of every live process."""
    out = {}
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                text = Path(f"/proc/{d}/stat").read_text()
            except OSError:
                continue
            f = text[text.rindex(")") + 2 :].split()  # after the command name, which may hold spaces
            out[int(d)] = (int(f[1]), int(f[11]) / TICK, int(f[12]) / TICK, int(f[7]))
    return out


def descendants(root: int, stats: dict[int, tuple]) -> set[int]:
    """Every live descendant of ``root`` (not ``root`` itself)."""
    kids, todo = set(), [root]
    while todo:
        pid = todo.pop()
        new = {p for p, s in stats.items() if s[0] == pid} - kids
        kids |= new
        todo.extend(new)
    return kids


def tree_cpu(root: int | None = None) -> float:
    """User + system CPU seconds of a process (default: this one) and its live descendants."""
    root = os.getpid() if root is None else root
    stats = processes()
    return sum(stats[p][1] + stats[p][2] for p in {root} | descendants(root, stats) if p in stats)
