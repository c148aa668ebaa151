"""Every MJCF scene compiles, steps without a MuJoCo warning, and has what it promises."""

from pathlib import Path

import mujoco
import numpy as np
import pytest

from ballthrow import UnknownNameError, load_pitch, simulate
from ballthrow.scene import compile_pitch, models_dir, scene_path

SCENES = sorted(p for p in Path(models_dir()).glob("*.xml") if "<mujoco model=" in p.read_text())


@pytest.mark.parametrize("path", SCENES, ids=lambda p: p.name)
def test_scene_steps_without_warnings(path):
    model = mujoco.MjModel.from_xml_path(str(path))
    data = mujoco.MjData(model)
    data.qvel[:3] = (0.3, -40.0, 1.0)
    data.qvel[3:6] = (-200.0, 10.0, 5.0)
    for _ in range(2000):
        mujoco.mj_step(model, data)
    assert all(w.number == 0 for w in data.warning), [(i, w.number) for i, w in enumerate(data.warning)]
    assert np.isfinite(data.qpos).all()


def test_field_dimensions():
    inch, ft = 0.0254, 0.3048
    model, ids = compile_pitch(load_pitch("fastball"))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    # home plate: front edge 17 in at y = 17 in, back tip at the origin
    g = model.geom("home_plate")
    verts = model.mesh_vert[model.mesh_vertadr[g.dataid[0]] : model.mesh_vertadr[g.dataid[0]] + 10]
    world = (data.geom_xmat[g.id].reshape(3, 3) @ verts.T).T + data.geom_xpos[g.id]
    assert world[:, 1].max() == pytest.approx(17 * inch, abs=1e-6)
    assert world[:, 1].min() == pytest.approx(0.0, abs=1e-6)
    assert world[:, 0].max() - world[:, 0].min() == pytest.approx(17 * inch, abs=1e-6)
    # rubber: front edge 60 ft 6 in from the back tip, top 10 in above the plate
    rubber = model.geom("rubber")
    y_front = data.geom_xpos[rubber.id][1] - rubber.size[1]
    assert y_front == pytest.approx(60.5 * ft, abs=1e-4)
    assert rubber.size[0] * 2 == pytest.approx(24 * inch, abs=1e-6)
    assert data.geom_xpos[rubber.id][2] + rubber.size[2] == pytest.approx(10 * inch, abs=1e-3)
    # the ball
    assert model.body_mass[ids.ball_body] == pytest.approx(0.145)
    assert model.geom_size[ids.ball_geom][0] == pytest.approx(0.0369)
    for cam in ("catcher", "side", "pitcher", "overhead", "ball_track"):
        assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, cam) >= 0
    assert model.vis.global_.offwidth >= 1280 and model.vis.global_.offheight >= 720


def test_pitch_sets_ball_inertia_and_zone():
    p = load_pitch("fastball", ["ball.mass=0.2", "ball.inertia=1e-4", "zone.bottom=0.5", "zone.top=1.2"])
    model, ids = compile_pitch(p)
    assert model.body_mass[ids.ball_body] == pytest.approx(0.2)
    assert np.allclose(model.body_inertia[ids.ball_body], 1e-4)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    g = model.geom("strike_zone")
    a = model.mesh_vertadr[g.dataid[0]]
    verts = model.mesh_vert[a : a + model.mesh_vertnum[g.dataid[0]]]
    z = (data.geom_xmat[g.id].reshape(3, 3) @ verts.T).T[:, 2] + data.geom_xpos[g.id][2]
    assert z.min() == pytest.approx(0.5, abs=1e-6) and z.max() == pytest.approx(1.2, abs=1e-6)


def test_free_space_has_no_ground():
    tr = simulate(load_pitch("paper-fig13"))
    assert tr.position[:, 2].min() < -1 or tr.events[-1].kind == "end"
    assert [e.kind for e in tr.events] == ["end"]


def test_unknown_scene_lists_valid_names():
    with pytest.raises(UnknownNameError, match="field, free"):
        scene_path("moon")
