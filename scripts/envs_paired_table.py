"""The README's paired table from the 1,000-episode runs of scripts/envs_eval_queue.sh: for each
env, the scripted and the trained policy on the same seeded episodes, each one's rate with its
95% Wilson interval, and McNemar's exact test on the episodes where they differ (the sign test
for the batter's reward).

    python scripts/envs_paired_table.py [data/policies/eval]

A row pairs the first episodes both runs have played (all 1,000 once the queue is through).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from ballthrow.envs.evaluate import paired, sign_test

ROWS = [  # label, metric, scripted run, trained run, success of a row (scripted's, trained's)
    ("Catch, normal, 150 ms latency", "caught", "catch-150ms-scripted", "catch-150ms-trained", "caught", "caught"),
    ("Catch, normal, 20 ms (default)", "caught", "catch-scripted", "catch-trained", "caught", "caught"),
    ("Catch, normal, 20 ms: the 150 ms policy", "caught", "catch-scripted", "catch-150ms-policy-at-20ms", "caught", "caught"),
    ("Keeper (obs-only reading keeper)", "saves", "keeper-scripted", "keeper-trained", "saved", "saved"),
    ("Keeper (obs-only reading keeper)", "kept out", "keeper-scripted", "keeper-trained", "kept", "kept"),
    ("Keeper (engine's reading keeper, true state)", "saves", "keeper-trained", "keeper-trained", "engine_saved", "saved"),
    ("Keeper (engine's reading keeper, true state)", "kept out", "keeper-trained", "keeper-trained", "engine_kept", "kept"),
    ("Bat, normal", "home runs", "bat-scripted", "bat-trained", "home_run", "home_run"),
    ("Bat, normal", "fair balls", "bat-scripted", "bat-trained", "fair", "fair"),
]
TESTS = {
    "caught": lambda r: bool(r["caught"]),
    "saved": lambda r: bool(r["saved"]),
    "kept": lambda r: not r["scored"],
    "engine_saved": lambda r: r["engine_read_outcome"] == "saved",
    "engine_kept": lambda r: not r["engine_read_scored"],
    "home_run": lambda r: r["result"] == "home_run",
    "fair": lambda r: bool(r["contact"]) and r["result"] != "foul",
}


def pct(r: dict) -> str:
    lo, hi = r["rate_95"]
    return f"{r['k']} / {r['n']} ({100 * r['rate']:.1f}%, {100 * lo:.1f}-{100 * hi:.1f}%)"


def joined(folder: Path) -> dict[str, dict]:
    """Each run's pieces (JOB.FIRST.json, or JOB.json for one piece) joined in episode order; a
    run whose pieces leave a gap ends before the gap."""
    pieces: dict[str, list[dict]] = {}
    for p in sorted(folder.glob("*.json")):
        pieces.setdefault(p.name.split(".")[0], []).append(json.loads(p.read_text()))
    runs = {}
    for name, parts in pieces.items():
        parts.sort(key=lambda d: d["rows"][0]["episode"])
        rows, seconds = [], 0.0
        for d in parts:
            if d["rows"][0]["episode"] != len(rows):
                break
            rows += d["rows"]
            seconds += d["summary"]["seconds"]
        runs[name] = {"rows": rows, "seconds": seconds, "summary": parts[0]["summary"]}
    return runs


def main(folder: str = "data/policies/eval") -> int:
    runs = joined(Path(folder))
    print("| env, setting | measure | scripted | trained | episodes only scripted / only trained won | McNemar exact p |")
    print("|---|---|---|---|---|---|")
    for label, metric, a, b, sa, sb in ROWS:
        if a not in runs or b not in runs:
            print(f"| {label} | {metric} | (not run: {a if a not in runs else b}) | | | |")
            continue
        n = min(len(runs[a]["rows"]), len(runs[b]["rows"]))  # the episodes both have played so far
        ra, rb = runs[a]["rows"][:n], runs[b]["rows"][:n]
        fa, fb = TESTS[sa], TESTS[sb]
        both = paired([{"episode": r["episode"], "ok": fa(r)} for r in ra], [{"episode": r["episode"], "ok": fb(r)} for r in rb],
                      lambda r: r["ok"])  # fmt: skip
        m = both["mcnemar"]
        print(f"| {label} | {metric} | {pct(both['a'])} | {pct(both['b'])} | {m['a_only']} / {m['b_only']} | {m['p']:.3g} |")
    if "bat-scripted" in runs and "bat-trained" in runs:
        n = min(len(runs["bat-scripted"]["rows"]), len(runs["bat-trained"]["rows"]))
        ra, rb = runs["bat-scripted"]["rows"][:n], runs["bat-trained"]["rows"][:n]
        s = sign_test([r["reward"] for r in ra], [r["reward"] for r in rb])
        ma, mb = sum(r["reward"] for r in ra) / n, sum(r["reward"] for r in rb) / n
        print(f"\nBat reward: scripted mean {ma:.3f}, trained {mb:.3f}; the trained swing better on {s['better']}, "
              f"worse on {s['worse']}, equal on {s['ties']} episodes; sign test p = {s['p']:.3g}")  # fmt: skip
    print("\nrun: " + "; ".join(f"{k} {len(v['rows'])} episodes in {v['seconds']:.0f} s" for k, v in sorted(runs.items())))
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
