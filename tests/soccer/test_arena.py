"""The penalty arena: IFAB dimensions read back from the compiled scene, and how a ball bounces off
the posts, the turf and the net, against the published figures (docs/soccer-model.md)."""

import math

import mujoco
import numpy as np
import pytest

from ballthrow import load_pitch, simulate
from ballthrow.physics.impact import SURFACES, impact
from ballthrow.pitch import from_dict
from ballthrow.scene.assemble import compile_scene
from ballthrow.soccer import geometry as geo
from ballthrow.soccer.wall import wall_positions

BALL = {"kind": "soccer", "mass": 0.43, "radius": 0.11, "inertia": 2 / 3 * 0.43 * 0.11**2}
BETA = 2 / 3


def kick_from(position, velocity, spin=(0, 0, 0), duration=1.0, **sections):
    raw = {"scene": "penalty", "ball": BALL, "model": {"name": "soccer"}, "keeper": {"dive": "none"},
           "release": {"position": list(position), "velocity": list(velocity), "spin": list(spin)},
           "sim": {"duration": duration, "timestep": 1e-3}, **sections}  # fmt: skip
    return from_dict(raw)


def world_box(model, data, name):
    g = model.geom(name).id
    return data.geom_xpos[g], model.geom_size[g], data.geom_xmat[g].reshape(3, 3)


def test_goal_and_markings_have_the_laws_dimensions():
    s = compile_scene(load_pitch("penalty-top-corner"))
    m, d = s.model, mujoco.MjData(s.model)
    mujoco.mj_forward(m, d)
    for name, sign in (("post_left", 1), ("post_right", -1)):
        c, size, rot = world_box(m, d, name)
        assert size[0] == pytest.approx(geo.POST_RADIUS)  # round, 12 cm
        assert abs(c[0]) - size[0] == pytest.approx(geo.HALF_WIDTH, abs=1e-9) and np.sign(c[0]) == sign
        assert c[1] == pytest.approx(0.0) and abs(rot[2, 2]) == pytest.approx(1.0)  # upright
    c, size, _ = world_box(m, d, "crossbar")
    assert c[2] - size[0] == pytest.approx(geo.GOAL_HEIGHT)  # underside of the bar
    assert 2 * size[1] == pytest.approx(geo.GOAL_WIDTH + 2 * geo.POST_RADIUS)
    assert d.geom_xpos[m.geom("penalty_mark").id][:2] == pytest.approx([0, geo.PENALTY_MARK])
    assert d.site_xpos[m.site("penalty_mark").id][1] == pytest.approx(11.0)
    c, size, _ = world_box(m, d, "net_back")
    assert -c[1] == pytest.approx(geo.NET_DEPTH)
    for name, x, y in (("goal_area_left", 3.66 + 5.5, 2.75), ("penalty_area_left", 3.66 + 16.5, 8.25)):
        assert d.geom_xpos[m.geom(name).id][:2] == pytest.approx([x, y])
    # the goal judge's panels tile the mouth exactly
    panels = [world_box(m, d, "goal/" + p) for p in geo.PANELS]
    area = sum(4 * size[0] * size[2] for _, size, _ in panels)
    assert area == pytest.approx(geo.GOAL_WIDTH * geo.GOAL_HEIGHT)
    lo = np.min([c - size for c, size, _ in panels], axis=0)
    hi = np.max([c + size for c, size, _ in panels], axis=0)
    assert lo[[0, 2]] == pytest.approx([-geo.HALF_WIDTH, 0]) and hi[[0, 2]] == pytest.approx([geo.HALF_WIDTH, geo.GOAL_HEIGHT])
    for p, (c, _, _) in zip(geo.PANELS, panels, strict=True):
        assert geo.PANELS[int(geo.panel_index(c[0], c[2]))] == p


def test_ball_and_keeper_sizes():
    s = compile_scene(load_pitch("penalty-top-corner"))
    m, d = s.model, mujoco.MjData(s.model)
    mujoco.mj_forward(m, d)
    assert m.body_mass[s.ids.ball_body] == pytest.approx(0.43)  # IFAB: 410-450 g
    assert 2 * math.pi * m.geom_size[s.ids.ball_geom][0] == pytest.approx(0.69, abs=0.01)  # 68-70 cm
    keeper = [g for g in range(m.ngeom) if s.entity_of[g] == "keeper/"]
    top = max(d.geom_xpos[g][2] + m.geom_size[g][0] for g in keeper)
    assert top == pytest.approx(1.88, abs=0.01)
    assert all(s.event_of[g] == "keeper" for g in keeper)


def test_post_rebound_has_the_published_restitution():
    """Head on into a post at 10 m/s: the normal speed comes back times e = 0.85 (FIFA's ball
    rebound on steel: 0.82-0.88)."""
    p = kick_from((geo.HALF_WIDTH + geo.POST_RADIUS, 3.0, 1.2), (0.0, -10.0, 0.0), duration=0.6,
                  model={"name": "soccer", "gravity": 0.0})  # fmt: skip
    tr = simulate(p, stop_at_events=False)
    hit = next(e for e in tr.events if e.kind == "post")
    after = tr.velocity[np.searchsorted(tr.t, hit.t + 0.02)]
    before = np.array(hit.velocity)
    assert after[1] / -before[1] == pytest.approx(0.85, abs=0.01)
    assert 0.82 <= SURFACES.get("goalpost").restitution <= 0.88


def test_turf_matches_fifas_rebound_and_angle_ball_tests():
    """Dropped from 2 m the ball rises 0.60-0.85 m (FIFA Quality Pro); at 50 km/h and 15 degrees it
    keeps 45-60% of its horizontal speed."""
    p = kick_from((0.0, 20.0, 2.0 + 0.11), (0.0, 0.0, 0.0), duration=1.3)
    tr = simulate(p, stop_at_events=False)
    bounce = next(e for e in tr.events if e.kind == "ground")
    z = tr.position[tr.t > bounce.t + 0.01, 2]
    assert 0.60 <= z.max() - 0.11 <= 0.85
    v = 50 / 3.6
    a = math.radians(15)
    out = impact(v * math.cos(a), 0, -v * math.sin(a), 0, 0, 0, 0, 0, 1, 0.11, BETA, *SURFACES.get("turf").params)
    assert 0.45 <= out[0] / (v * math.cos(a)) <= 0.60


def test_a_ball_rolls_as_far_as_on_fifas_ramp():
    """Off a 1 m ramp (rolling at sqrt(2 g h / (1 + beta)) = 3.4 m/s) a ball rolls 4-8 m on FIFA
    Quality Pro turf: the turf's rolling friction gives a constant deceleration that stops it there."""
    v0 = math.sqrt(2 * 9.81 * 1.0 / (1 + BETA))
    p = kick_from((0.0, 20.0, 0.11), (0.0, -v0, 0.0), spin=(v0 / 0.11, 0.0, 0.0), duration=1.6)
    tr = simulate(p, stop_at_events=False)
    speed = np.linalg.norm(tr.velocity, axis=1)
    t = np.array([0.4, 1.0, 1.6])
    s = np.interp(t, tr.t, speed)
    decel = (s[0] - s[2]) / (t[2] - t[0])
    assert (s[0] - s[1]) / 0.6 == pytest.approx(decel, rel=0.05)  # constant: rolling friction, not drag
    assert 4.0 <= v0 * v0 / (2 * decel) <= 8.0
    assert abs(tr.position[:, 2] - 0.11).max() < 2e-3  # it rolls on the turf


def test_the_net_stops_the_ball():
    p = load_pitch("penalty-top-corner", ["keeper.dive='none'", "release.aim=[0.5, 1.2]", "sim.duration=1.6 s"])
    tr = simulate(p, stop_at_events=False)
    net = next(e for e in tr.events if e.kind == "net")
    assert np.linalg.norm(net.velocity) > 20
    after = tr.position[tr.t > net.t]
    assert after[:, 1].min() > -geo.NET_DEPTH - 0.12 and after[:, 1].max() < 0  # it stays in the goal
    assert np.linalg.norm(tr.velocity[-1]) < 2.0


def test_the_wall_stands_where_law_13_says():
    p = load_pitch("free-kick-curl")
    feet = wall_positions(p)
    ball = np.array(p.release.position[:2])
    mid = feet.mean(axis=0)
    to_goal = -ball / np.linalg.norm(ball)
    along = (mid - ball) @ to_goal
    assert along == pytest.approx(geo.WALL_DISTANCE)
    assert len(feet) == p.wall.players == 4
    s = compile_scene(p)
    names = [s.model.geom(g).name for g in range(s.model.ngeom) if s.event_of[g] == "wall"]
    assert len(names) == 8  # a body and a head each
