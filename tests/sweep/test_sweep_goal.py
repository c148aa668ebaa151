"""Soccer sweeps: the goal judge's summary (scoring probability, outcomes, the goal-line crossing)
is the ensemble engine's for each point's pitch and seeds, the same bytes on 1 and 2 processes,
and sane against the release scatter and the goal's geometry."""

import csv
import math

import pytest

from ballthrow import ensemble, load_pitch
from ballthrow.ensemble.rules import rule_for
from ballthrow.soccer import geometry as geo
from ballthrow.soccer.outcomes import OUTCOMES
from ballthrow.sweep import Grid, Sweep, chunk_seed, parse_grid, parse_values, write
from ballthrow.sweep.plan import chunk_sizes

N, CHUNK, SEED = 1500, 500, 5
INSIDE, OUTSIDE = 2.5, 4.6  # aim x (m): well inside the post, and beyond its reach


def axes(base):
    return [parse_grid("release.speed=80km/h:110km/h:2", base), parse_values(f"release.aim[0]={INSIDE}m,{OUTSIDE}m", base)]


def test_a_penalty_sweep_gives_scoring_probability(tmp_path):
    base = load_pitch("penalty-top-corner")
    files = []
    for workers in (1, 2):
        out = tmp_path / f"w{workers}.csv"
        write(Sweep(Grid(base, axes(base)), N, SEED, CHUNK), out, workers=workers)
        files.append(out)
    assert files[0].read_bytes() == files[1].read_bytes()
    with open(files[0], newline="") as f:
        rows = list(csv.DictReader(f))
    assert "strike_probability" not in rows[0] and "ivb" not in rows[0]
    grid = Grid(base, axes(base))
    by = {}
    for i, r in enumerate(rows):
        p = grid.pitch(i)
        # the row is the goal rule's summary of the ensemble engine's chunks of this point
        s = ensemble.Summary(plot_cap=0)
        for c, size in enumerate(chunk_sizes(N, CHUNK)):
            s.add(ensemble.run_chunk(p, size, chunk_seed(SEED, i, c)))
        d = rule_for(p).summary(s)
        prob, lo, hi = (float(r[k]) for k in ("scoring_probability", "scoring_probability_lo", "scoring_probability_hi"))
        assert int(r["goals"]) == d["goals"] and prob == d["scoring_probability"] == d["goals"] / N
        assert [lo, hi] == d["scoring_probability_95"] and lo <= prob <= hi
        counts = {o: int(r[f"outcome_{o}"]) for o in OUTCOMES}
        assert counts == d["outcomes"] and sum(counts.values()) == N
        assert counts["goal"] <= d["goals"] <= counts["goal"] + counts["post"] + counts["crossbar"]
        assert [float(r["goal_x"]), float(r["goal_z"])] == d["goal_mouth_mean"]
        assert [float(r["goal_cov_xx"]), float(r["goal_cov_xz"]), float(r["goal_cov_zz"])] == [
            d["goal_mouth_cov"][0][0], d["goal_mouth_cov"][0][1], d["goal_mouth_cov"][1][1]]  # fmt: skip
        # the kicks scatter about the aim: to first order, sideways by the release direction's
        # scatter times the distance to the aim point
        aim_x, aim_z = p.release.aim
        distance = math.dist(p.release.position, (aim_x, 0.0, aim_z))
        assert float(r["goal_x"]) == pytest.approx(aim_x, abs=0.05)
        assert math.sqrt(float(r["goal_cov_xx"])) == pytest.approx(distance * math.radians(1.5), rel=0.2)
        by[float(r["release.speed [km/h]"]), aim_x] = (prob, counts)
    reach = geo.HALF_WIDTH + 2 * geo.POST_RADIUS + base.ball.radius  # a centre beyond this misses the post
    for kmh in (80.0, 110.0):
        inside, outside = by[kmh, INSIDE], by[kmh, OUTSIDE]
        assert inside[0] > 0.6 and outside[0] < 0.01
        sd = 12.0 * math.radians(1.5)
        clear = 0.5 * math.erfc((reach - OUTSIDE) / (sd * math.sqrt(2)))  # P(x > reach), x ~ N(aim, sd)
        assert outside[1]["wide"] / N == pytest.approx(clear, abs=0.02)
    # the keeper dives in 0.6 s: a 110 km/h kick beats him far more often than an 80 km/h one
    assert by[110.0, INSIDE][1]["saved"] < by[80.0, INSIDE][1]["saved"] / 4
