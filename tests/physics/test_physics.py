"""The MuJoCo path against exact solutions of the paper's model."""

import math

import mujoco
import numpy as np
import pytest
from helpers import make_pitch

from ballthrow import load_pitch, simulate
from ballthrow.physics.laws import model_params


def rotation_about(axis: np.ndarray, angle: float) -> np.ndarray:
    axis = axis / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


@pytest.mark.parametrize("integrator", ["RK4", "Euler"])
def test_projectile_in_vacuum(integrator):
    r0, v0, g, h = np.array([0.5, -1.0, 2.0]), np.array([3.0, 20.0, 8.0]), 9.81, 1e-3
    p = make_pitch(
        release=dict(position=tuple(r0), velocity=tuple(v0), spin=(0.0, 0.0, 0.0)),
        model=dict(gravity=g),
        sim=dict(duration=2.0, timestep=h, integrator=integrator),
    )
    tr = simulate(p)
    t = tr.t[:, None]
    exact_r = r0 + v0 * t + 0.5 * np.array([0, 0, -g]) * t**2
    exact_v = v0 + np.array([0, 0, -g]) * t
    # RK4 integrates a quadratic exactly; MuJoCo's (semi-implicit) Euler is first order: |dz| <= g h t
    tol = 1e-9 if integrator == "RK4" else g * h * 2.0
    assert np.abs(tr.position - exact_r).max() < tol
    assert np.abs(tr.velocity - exact_v).max() < 1e-9 * 100
    assert tr.events[-1].kind == "end"


def test_free_fall_from_rest():
    p = make_pitch(release=dict(position=(0, 0, 100.0), velocity=(0, 0, 0), spin=(0, 0, 0)), sim=dict(duration=3.0))
    tr = simulate(p)
    assert tr.position[-1, 2] == pytest.approx(100 - 0.5 * 9.81 * 9.0, abs=1e-9)


def test_linear_drag_with_gravity_exact_exponential():
    m, rho, g = 0.145, 0.2, 9.81
    k = rho / m
    v0 = np.array([5.0, 30.0, 10.0])
    p = make_pitch(
        release=dict(position=(0, 0, 0), velocity=tuple(v0), spin=(0, 0, 0)),
        model=dict(drag=rho, gravity=g),
        sim=dict(duration=3.0, timestep=1e-3),
    )
    tr = simulate(p)
    t = tr.t[:, None]
    v_inf = np.array([0, 0, -g / k])
    exact_v = v_inf + (v0 - v_inf) * np.exp(-k * t)
    exact_r = v_inf * t + (v0 - v_inf) * (1 - np.exp(-k * t)) / k
    assert np.abs(tr.velocity - exact_v).max() < 1e-9
    assert np.abs(tr.position - exact_r).max() < 1e-9
    # and it is really slowed: the terminal velocity pulls vz far below the vacuum value
    assert tr.velocity[-1, 1] < 0.1 * v0[1]


@pytest.mark.parametrize("tumbling", [False, True])
def test_pure_magnus_circles_and_helix(tumbling):
    """No gravity, drag or damping: dv/dt = (mu/m) omega x v rotates v about omega at
    rate mu |omega| / m; speed is conserved; the path is a helix about omega's axis."""
    m, mu = 0.145, 2e-3
    w = np.array([0.0, 30.0, 40.0])  # |w| = 50 rad/s
    v0 = np.array([10.0, 2.0, 1.0])
    p = make_pitch(
        release=dict(position=(0, 0, 0), velocity=tuple(v0), spin=tuple(w)),
        model=dict(gravity=0.0, magnus=mu),
        sim=dict(duration=2.0, timestep=1e-3),
    )
    # a tumbling start (orientation not the identity) catches body/world frame mix-ups
    orientation = np.array([0.7, 0.2, -0.5, 0.4]) if tumbling else None
    tr = simulate(p, orientation=orientation)
    rate = mu * np.linalg.norm(w) / m
    speeds = np.linalg.norm(tr.velocity, axis=1)
    assert np.abs(speeds - np.linalg.norm(v0)).max() < 1e-8
    for i in range(0, len(tr), 250):
        exact = rotation_about(w, rate * tr.t[i]) @ v0
        assert np.allclose(tr.velocity[i], exact, atol=1e-8)
    # position: integral of the rotating velocity
    w_hat = w / np.linalg.norm(w)
    v_par = (v0 @ w_hat) * w_hat
    v_perp = v0 - v_par
    T = tr.t[-1]
    exact_r = v_par * T + (np.sin(rate * T) * v_perp + (1 - np.cos(rate * T)) * np.cross(w_hat, v_perp)) / rate
    assert np.allclose(tr.position[-1], exact_r, atol=1e-7)
    assert np.allclose(tr.spin, w, atol=1e-9)  # world-frame spin constant


@pytest.mark.parametrize("tumbling", [False, True])
def test_spin_decay_exponential_and_direction_kept(tumbling):
    inertia, nu = 1e-5, 2e-6
    w0 = np.array([20.0, -50.0, 100.0])
    p = make_pitch(
        ball=dict(mass=0.1, inertia=inertia),
        release=dict(position=(0, 0, 0), velocity=(0, 10, 0), spin=tuple(w0)),
        model=dict(spin_damping=nu),
        sim=dict(duration=5.0, timestep=1e-3),
    )
    tr = simulate(p, orientation=np.array([0.3, -0.8, 0.1, 0.5]) if tumbling else None)
    exact = w0 * np.exp(-nu * tr.t / inertia)[:, None]
    assert np.abs(tr.spin - exact).max() < 1e-8 * np.linalg.norm(w0)
    assert tr.spin[-1] @ w0 / np.linalg.norm(tr.spin[-1]) / np.linalg.norm(w0) == pytest.approx(1.0, abs=1e-12)
    # the body really turned: the orientation is far from where it started
    assert abs(tr.quaternion[-1] @ tr.quaternion[0]) < 0.99


def test_paper_fig13_same_for_K20_and_K100():
    """The paper: at fixed t_max = 10 s the results do not change for K >= 20. They do not: on a
    220 m path K = 20 is 1.6 mm off a 1 ms run and K = 100 2.5 um, RK4's fourth order (the error
    shrinks 5^4 = 625 times for 5 times smaller steps); the end points 1.8 mm apart (README)."""
    runs = {K: simulate(load_pitch("paper-fig13", [f"sim.timestep={10.0 / K}"])) for K in (20, 100)}
    fine = simulate(load_pitch("paper-fig13", ["sim.timestep=0.001"]))
    assert np.abs(fine.position).max() > 200
    err = {}
    for K, tr in runs.items():
        idx = np.round(tr.t / 0.001).astype(int)
        err[K] = np.abs(tr.position - fine.position[idx]).max()
    assert err[20] < 2e-3 and err[100] < 4e-6, err
    assert 300 < err[20] / err[100] < 1200  # fourth order
    a, b = runs[20], runs[100]
    assert np.linalg.norm(a.position[-1] - b.position[-1]) < 2e-3


def test_same_seed_same_bits_different_seed_differs():
    p = load_pitch("paper-fig16")
    a, b, c = simulate(p, seed=11), simulate(p, seed=11), simulate(p, seed=12)
    assert np.array_equal(a.position, b.position) and np.array_equal(a.velocity, b.velocity)
    assert not np.allclose(a.position, c.position)
    assert simulate(p).position.tobytes() == simulate(p).position.tobytes()  # the pitch's own seed


@pytest.mark.parametrize("h", [1e-3, 1e-2])
def test_wiener_noise_ornstein_uhlenbeck_variance(h):
    """dv = -(rho/m) v dt + (gamma/m) dW: Var v(T) = (gamma/m)^2 (1 - exp(-2 k T)) / (2 k)."""
    m, rho, gamma, T, n = 0.145, 0.29, 0.2, 1.0, 300
    p = make_pitch(
        release=dict(position=(0, 0, 0), velocity=(0, 0, 0), spin=(0, 0, 0)),
        model=dict(gravity=0.0, drag=rho, noise=gamma, noise_scaling="wiener"),
        sim=dict(duration=T, timestep=h),
    )
    root = np.random.SeedSequence(2024)
    finals = np.array([simulate(p, seed=s).velocity[-1] for s in root.spawn(n)])
    k = rho / m
    exact = (gamma / m) ** 2 * (1 - math.exp(-2 * k * T)) / (2 * k)
    samples = finals.ravel()  # 3 independent components
    var = samples.var()
    sd_of_var = exact * math.sqrt(2 / samples.size)
    assert abs(var - exact) < 4 * sd_of_var, (var, exact)
    assert abs(samples.mean()) < 4 * math.sqrt(exact / samples.size)


def test_the_noise_scale_has_the_unit_of_its_scaling():
    """Wiener: the held force is gamma N(0,1)/sqrt(h), so gamma is N s^(1/2); the paper's
    dB = h N(0,1) holds gamma N(0,1) itself: N. A force given for a Wiener gamma is an error."""
    from ballthrow.errors import InputError
    from ballthrow.pitch import from_dict, schema

    assert from_dict({"model": {"noise": "0.15 N*s^(1/2)"}}).model.noise == pytest.approx(0.15)
    assert from_dict({"model": {"noise": "3000 dyn", "noise_scaling": "paper"}}).model.noise == pytest.approx(0.03)
    assert from_dict({"model": {"noise": 0.2}}).model.noise == 0.2  # plain numbers are SI in either
    with pytest.raises(InputError, match=r"model.noise: '0.1 N' has the wrong dimension.*N s\^\(1/2\) with noise_scaling = wiener"):
        from_dict({"model": {"noise": "0.1 N"}})
    with pytest.raises(InputError, match="model.noise"):
        from_dict({"model": {"noise": "0.1 N*s^(1/2)", "noise_scaling": "paper"}})
    assert schema()["model"]["noise"]["unit"] == "N*s^(1/2)"


def test_paper_noise_scaling_depends_on_step():
    """The paper's dB = h N(0,1): the kick per step shrinks like h, not sqrt(h)."""
    base = dict(
        release=dict(position=(0, 0, 0), velocity=(0, 0, 0), spin=(0, 0, 0)),
        model=dict(gravity=0.0, noise=0.2, noise_scaling="paper"),
    )
    spread = {}
    for h in (1e-3, 1e-2):
        p = make_pitch(**base, sim=dict(duration=1.0, timestep=h))
        v = np.array([simulate(p, seed=s).velocity[-1] for s in range(60)])
        spread[h] = v.std()
    # exact: std = gamma/m * h * sqrt(T/h) = gamma/m sqrt(h T): a factor sqrt(10) between the two
    assert spread[1e-2] / spread[1e-3] == pytest.approx(math.sqrt(10), rel=0.25)


def test_mujoco_fluid_model_agrees_on_magnus_sign_and_size():
    """MuJoCo's ellipsoid fluid model, Magnus coefficient C_M only, gives a sphere the net
    lift (C_M - 0.5) rho_air V omega x v; our -mu v x omega with that mu must match it."""
    from ballthrow.physics.simulate import set_release
    from ballthrow.scene.assemble import build_spec, ids_of

    rho_air, c_m = 1.2, 1.0
    p = make_pitch(
        release=dict(position=(0, 0, 0), velocity=(0, 40.0, 0), spin=(250.0, 0, 0)),
        model=dict(gravity=0.0),
        sim=dict(duration=0.5, timestep=1e-3),
    )
    r = p.ball.radius
    mu = (c_m - 0.5) * rho_air * 4 / 3 * math.pi * r**3
    ours = simulate(p.replace(model=model_params("paper", gravity=0.0, magnus=mu)))

    spec, _ = build_spec(p)
    spec.option.density = rho_air
    g = spec.geom("ball/ball")
    g.fluid_ellipsoid = 1
    g.fluid_coefs = [0.0, 0.0, 0.0, 0.0, c_m]
    model = spec.compile()
    data = mujoco.MjData(model)
    ids = ids_of(model, p.ball.kind)
    set_release(model, data, ids, p)
    positions = []
    for _ in range(len(ours) - 1):
        mujoco.mj_step(model, data)
        positions.append(data.qpos[:3].copy())
    theirs = np.array(positions)
    # the backspin lifts the ball: +z
    assert ours.position[-1, 2] > 0.05
    assert np.allclose(ours.position[1:], theirs, rtol=0, atol=2e-4 * np.abs(ours.position).max())


def test_air_viscosity_is_the_standard_atmospheres():
    """Sutherland's law gives the ISA sea-level air (15 deg C, 1.225 kg/m^3) its tabulated
    kinematic viscosity, 1.4607e-5 m^2/s (ICAO Doc 7488), and air at 20 deg C, 1.204 kg/m^3,
    1.81e-5 Pa s / 1.204 kg/m^3 = 1.503e-5 m^2/s (the tables' viscosity of air at 20 deg C)."""
    from ballthrow.physics.air import kinematic_viscosity

    assert kinematic_viscosity(288.15, 1.225) == pytest.approx(1.4607e-5, rel=2e-3)
    assert kinematic_viscosity(293.15, 1.204) == pytest.approx(1.81e-5 / 1.204, rel=5e-3)
