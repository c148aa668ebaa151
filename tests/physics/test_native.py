"""The native passive callback (ballthrow.physics.native): every force law compiled from its own
Python source gives the Python callback's forces, to the bit, on random states; whole runs of a
baseball, soccer and cricket preset fly the same path to 1e-9 m both ways; a law that fails fails
with the Python path's error; a law numba cannot compile runs as Python and says why; an mjData not
in the table is left alone; the compiled code is reused by the next process."""

import ctypes
import dataclasses
import json
import os
import signal
import subprocess
import sys
import threading
from concurrent.futures import ThreadPoolExecutor

import mujoco
import numpy as np
import pytest

from ballthrow import InputError, PhysicsError, interrupts, load_pitch, simulate
from ballthrow.judges import judges_for
from ballthrow.physics import callback, native
from ballthrow.physics.control import Controller
from ballthrow.physics.laws import LAWS, law_for
from ballthrow.physics.paper_law import PaperLaw
from ballthrow.physics.random import rng_for
from ballthrow.physics.stepper import Stepper
from ballthrow.scene.assemble import compile_scene

# every registered law, on presets and settings that take each of its branches (a law missing here fails)
LAW_PITCHES = {
    "paper": [("wild-wind", ["model.noise=0.3"]), ("paper-fig13", [])],
    "statcast": [("four-seam", ["model.name='statcast'", "model.acceleration=[-3, 8, -20] m/s^2"])],
    "baseball": [
        ("four-seam", []), ("curveball", ["model.wind=[3, -2, 1] m/s", "model.lift_model='sawicki'"]),
        ("slider", ["model.lift_model='cross'"]),
        ("four-seam", ["model.lift_model='constant'", "model.lift_coefficient=0.2", "model.drag_coefficient=0.35"]),
    ],
    "soccer": [
        ("knuckleball", []), ("free-kick-curl", ["model.lift_slope=0.9"]),
        ("penalty-top-corner", ["model.drag_coefficient=0.25", "model.lift_coefficient=0.2", "model.wind=[1, 2, 0] m/s"]),
    ],
    "cricket": [
        ("cricket-inswinger", []), ("cricket-reverse-yorker", ["model.ball_condition='old'"]),
        ("cricket-outswinger", ["model.ball_condition='roughened'", "model.wind=[2, 1, 0] m/s"]),
        ("cricket-legbreak", ["model.swing_scale=0"]),
    ],
    "golf": [("golf-drive", [])],  # the example sport's (tests/example_sport), when it is installed
}  # fmt: skip
FREE_BALL = "<mujoco><worldbody><body><freejoint/><geom size='0.05' mass='0.2'/></body></worldbody></mujoco>"
APPLY = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p)


def _states(rng, n, wind):  # noqa: ANN001, ANN202
    """Random velocities, body spins, attitudes and held draws, with the branch points among them:
    no air speed (v = wind), no spin, no draw."""
    v = rng.uniform(-60, 60, (n, 3))
    w = rng.uniform(-400, 400, (n, 3)) * rng.uniform(0, 1, (n, 1)) ** 3  # many slow spins (knuckling)
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    noise = rng.normal(0, 2, (n, 3)) * (rng.uniform(size=(n, 1)) < 0.5)
    v[:3] = wind
    w[3:6] = 0.0
    return v, w, q, noise


@pytest.mark.parametrize("name", LAWS.names())
def test_every_law_compiled_gives_the_python_forces_bit_for_bit(name):
    assert name in LAW_PITCHES, f"force law {name!r} has no pitches in LAW_PITCHES: add some"
    model = mujoco.MjModel.from_xml_string(FREE_BALL)
    data = mujoco.MjData(model)
    rng = np.random.default_rng(23)
    checked = 0
    for preset, overrides in LAW_PITCHES[name]:
        p = load_pitch(preset, overrides)
        law = law_for(p)
        assert law.name == name
        wind = np.asarray(getattr(law, "wind", (0.0, 0.0, 0.0)))
        python = callback.PassiveForces(data, 1, 0, law, native=False)
        compiled = callback.PassiveForces(data, 1, 0, law, native=True)
        assert compiled.native, compiled.why_python
        apply = APPLY(compiled._function)
        for v, w, q, noise in zip(*_states(rng, 400, wind), strict=True):
            data.qpos[3:7], data.qvel[:3], data.qvel[3:6] = q, v, w
            mujoco.mj_kinematics(model, data)
            python.noise = compiled.noise = tuple(noise.tolist())
            start = rng.normal(size=6)  # the callback adds to what MuJoCo put there
            data.qfrc_passive[:] = start
            python()
            assert python.error is None, python.error
            expected = data.qfrc_passive.copy()
            data.qfrc_passive[:] = start
            apply(None, None, compiled._block.ctypes.data)
            assert compiled._block[native.ERROR] == 0.0
            assert np.array_equal(data.qfrc_passive, expected), (preset, v, w, q, noise, data.qfrc_passive - expected)
            checked += 1
            if not expected[:3].any() and not noise.any():  # no force at all is no test: count the real ones
                checked -= 1
    assert checked > 300 * len(LAW_PITCHES[name])


def _fly(p, native_on, monkeypatch):  # noqa: ANN001, ANN202
    monkeypatch.setenv(native.ENV, "1" if native_on else "0")
    return simulate(p)


@pytest.mark.parametrize(
    ("preset", "overrides"),
    [
        ("four-seam", ["model.noise=0.2", "model.wind=[2, -3, 0.5] m/s"]),  # baseball, white noise
        ("curveball", []),
        ("knuckleball", []),  # soccer: band noise, shaped into the knuckle
        ("free-kick-curl", ["model.noise=0.4"]),
        ("cricket-inswinger", []),  # cricket: the seam reads the attitude; bounces on the pitch
        ("cricket-reverse-yorker", []),
        ("wild-wind", []),  # the paper's law
        ("four-seam", ["model.name='statcast'", "model.acceleration=[-3, 8, -20] m/s^2", "model.noise=0.2"]),
    ],
)  # fmt: skip
def test_simulate_flies_the_same_path_natively_as_in_python(preset, overrides, monkeypatch):
    p = load_pitch(preset, overrides)
    assert isinstance(native.compiled_for(law_for(p)), int)  # the native run below is native
    a, b = _fly(p, True, monkeypatch), _fly(p, False, monkeypatch)
    assert len(a.t) == len(b.t) > 100 and np.array_equal(a.t, b.t)
    assert np.abs(a.position - b.position).max() <= 1e-9
    assert np.abs(a.velocity - b.velocity).max() <= 1e-9 and np.abs(a.spin - b.spin).max() <= 1e-9
    assert [(e.kind, round(e.t, 9)) for e in a.events] == [(e.kind, round(e.t, 9)) for e in b.events]
    assert callback.active() == 0 and native.in_use() == 0


def _run(p, seed, native_on):  # noqa: ANN001, ANN202 - simulate(), with the callback chosen
    judges = judges_for(p)
    stepper = Stepper(compile_scene(p, judges), p, law_for(p), rng_for(seed), judges, native=native_on)
    assert stepper.forces.native == native_on
    tr = stepper.run()
    return tr.t.tobytes() + tr.position.tobytes() + tr.spin.tobytes()


def test_native_and_python_laws_run_side_by_side_on_threads():
    """The native dispatcher serves both: a Python law's slot calls the ctypes trampoline."""
    pitches = [load_pitch("four-seam", ["model.noise=0.2"]), load_pitch("knuckleball", [])]
    serial = {(i, n): _run(p, i, n) for i, p in enumerate(pitches) for n in (True, False)}
    assert all(serial[i, True] == serial[i, False] for i in range(len(pitches)))  # same bits either way
    jobs = [(i % 2, bool(i // 2 % 2)) for i in range(16)]
    with ThreadPoolExecutor(4) as pool:
        results = list(pool.map(lambda job: _run(pitches[job[0]], job[0], job[1]), jobs))
    assert all(r == serial[job] for r, job in zip(results, jobs, strict=True))
    assert callback.active() == 0 and native.in_use() == 0


def test_an_mjdata_not_in_the_table_is_left_alone():
    model = mujoco.MjModel.from_xml_string(FREE_BALL)
    mine, other = mujoco.MjData(model), mujoco.MjData(model)
    for d in (mine, other):
        d.qvel[:6] = (30.0, -5.0, 2.0, 100.0, 50.0, -20.0)
    law = PaperLaw(0.05, 0.001, 1e-5)
    with callback.PassiveForces(mine, 1, 0, law, native=True) as f:
        assert f.native and native.in_use() == 1
        mujoco.mj_forward(model, mine)
        mujoco.mj_forward(model, other)
        assert mine.qfrc_passive[0] == pytest.approx(-0.05 * 30.0 - 0.001 * (-5.0 * -20.0 - 2.0 * 50.0))
        assert not other.qfrc_passive.any()
    mujoco.mj_forward(model, mine)
    assert not mine.qfrc_passive.any() and native.in_use() == 0  # a finished simulation leaves nothing


@dataclasses.dataclass(frozen=True)
class _Failing(PaperLaw):
    name = "native-failing-test-law"

    @staticmethod
    def kernel(vx, vy, vz, wx, wy, wz, qw, qx, qy, qz, p):  # noqa: ANN001, ANN205
        if vz < -2.0:  # fails once gravity has pulled the ball down a little
            return (0.0, 0.0, vx / (vz - vz))  # ZeroDivisionError in Python and in numba alike
        return (0.0, 0.0, 0.0)


@dataclasses.dataclass(frozen=True)
class _Infinite(PaperLaw):
    name = "native-infinite-test-law"

    @staticmethod
    def kernel(vx, vy, vz, wx, wy, wz, qw, qx, qy, qz, p):  # noqa: ANN001, ANN205
        return (0.0, 0.0, 1e308 * 10.0 if vz < -2.0 else 0.0)


def _helper(x):  # noqa: ANN001, ANN202 - a plain Python function: numba cannot call it
    return x * 0.0


@dataclasses.dataclass(frozen=True)
class _Uncompilable(PaperLaw):
    name = "native-uncompilable-test-law"

    @staticmethod
    def kernel(vx, vy, vz, wx, wy, wz, qw, qx, qy, qz, p):  # noqa: ANN001, ANN205
        return (-p[0] * vx + _helper(vx), -p[0] * vy, -p[0] * vz)


@pytest.fixture
def extra_laws():
    for law in (_Failing, _Infinite, _Uncompilable):
        LAWS.add(law.name, law)
    yield
    for law in (_Failing, _Infinite, _Uncompilable):
        LAWS.remove(law.name)


def _pitch(law):  # noqa: ANN001, ANN202
    p = load_pitch("four-seam", [f"model.name='{law}'", "release.velocity=[0, -31, 0] m/s", "model.drag=0.01"])
    return dataclasses.replace(p, name="my-pitch")


def test_a_failing_law_fails_with_the_python_paths_error(extra_laws, monkeypatch):
    errors = []
    for on in (True, False):
        monkeypatch.setenv(native.ENV, "1" if on else "0")
        with pytest.raises(PhysicsError, match=r"^pitch 'my-pitch': the 'native-failing-test-law' force law failed "
                                               r"at t = \d\.\d{4} s \(ZeroDivisionError: float division by zero\)$") as e:  # fmt: skip
            simulate(_pitch(_Failing.name))
        errors.append(str(e.value))
    assert errors[0] == errors[1]  # the same step, the same words
    assert callback.active() == 0 and native.in_use() == 0
    assert np.isfinite(simulate(load_pitch("wild-wind")).position).all()  # the next run is unharmed


def test_a_non_finite_force_stops_the_run_with_one_line(extra_laws, monkeypatch):
    monkeypatch.setenv(native.ENV, "1")
    with pytest.raises(PhysicsError, match=r"^pitch 'my-pitch': the 'native-infinite-test-law' force law failed at "
                                           r"t = \d\.\d{4} s \(FloatingPointError: the force is not finite: \[0\.0, 0\.0, inf\] N "
                                           r"at velocity \[.*\] m/s, spin \[.*\] rad/s\)$"):  # fmt: skip
        simulate(_pitch(_Infinite.name))


def test_a_law_numba_cannot_compile_runs_as_python_and_says_why(extra_laws, monkeypatch):
    monkeypatch.setenv(native.ENV, "1")
    p = _pitch(_Uncompilable.name)
    with pytest.warns(native.NativeFallbackWarning, match=r"'native-uncompilable-test-law' force law runs as Python "
                                                          r"in the MuJoCo callback: numba could not compile it"):  # fmt: skip
        a = simulate(p)
    monkeypatch.setenv(native.ENV, "0")
    b = simulate(p)
    assert np.array_equal(a.position, b.position) and a.velocity[-1, 1] > -30.9  # the same run; the drag acted
    forces = callback.PassiveForces(mujoco.MjData(mujoco.MjModel.from_xml_string(FREE_BALL)), 1, 0, law_for(p), native=True)
    assert not forces.native and "numba could not compile it" in forces.why_python


@pytest.mark.parametrize("value", ["yes", "2", "native"])
def test_a_bad_switch_is_one_line_naming_it(value, monkeypatch):
    monkeypatch.setenv(native.ENV, value)
    with pytest.raises(InputError, match=rf"^BALLTHROW_NATIVE_CALLBACK: '{value}' is not 0 .* or 1 .*$"):
        simulate(load_pitch("wild-wind"))


class _Interrupter(Controller):
    """Sends this process Ctrl-C from another thread once the run is past its 100th step."""

    def __init__(self):
        self.steps, self.started = 0, threading.Event()
        self.sender = threading.Thread(target=self._send, daemon=True)
        self.sender.start()

    def _send(self) -> None:
        self.started.wait()
        os.kill(os.getpid(), signal.SIGINT)

    def act(self, model, data):  # noqa: ANN001, ANN201
        self.steps += 1
        if self.steps == 100:
            self.started.set()


def test_ctrl_c_stops_a_native_run(monkeypatch):
    """The signal lands while MuJoCo steps (native code, no GIL held) or between steps: either way
    the run stops with KeyboardInterrupt within a few steps, not at its end."""
    monkeypatch.setenv(native.ENV, "1")
    p = load_pitch("wild-wind", ["sim.duration=20 s", "sim.timestep=0.1 ms"])  # 200,000 steps
    old = signal.signal(signal.SIGINT, interrupts.handler(KeyboardInterrupt))
    interrupter = _Interrupter()
    try:
        with pytest.raises(KeyboardInterrupt):
            simulate(p, controllers=[interrupter], stop_at_events=False)
    finally:
        signal.signal(signal.SIGINT, old)
        interrupts.pending.clear()
    assert 100 <= interrupter.steps < 100_000
    assert callback.active() == 0 and native.in_use() == 0


CACHED = """
import json, sys, time
t0 = time.perf_counter()
from ballthrow import load_pitch, simulate
from ballthrow.physics import native
p = load_pitch(sys.argv[1])
tr = simulate(p)
mod = [m for n, m in sys.modules.items() if n.startswith("_ballthrow_kernels.passive_")][0]
print(json.dumps({"hits": mod.apply_native.cache_hits, "table": int(native.TABLE.ctypes.data), "end": tr.position[-1].tolist(),
                  "seconds": time.perf_counter() - t0}))
"""


def test_the_compiled_law_is_cached_for_the_next_process_with_no_address_in_it(tmp_path):
    env = {**os.environ, "BALLTHROW_CACHE_DIR": str(tmp_path), "BALLTHROW_NATIVE_CALLBACK": "1"}
    runs = [json.loads(subprocess.run([sys.executable, "-c", CACHED, "knuckleball"], env=env, capture_output=True,
                                      text=True, check=True).stdout.strip().splitlines()[-1]) for _ in range(2)]  # fmt: skip
    assert runs[0]["hits"] == 0 and runs[1]["hits"] == 1  # compiled by the first, loaded by the second
    assert runs[0]["end"] == runs[1]["end"]
    assert list((tmp_path / "kernels").glob("passive_soccer_*.py"))


def _progress_while_the_gil_is_held(native_on: bool, cap_ms: int, target: float = 0.02) -> float:
    """Seconds of simulated time another thread steps (one ``mj_step`` call of many steps, which
    releases the GIL) while this thread holds the GIL in C calls that keep it (ctypes.PyDLL)."""
    model = mujoco.MjModel.from_xml_string(FREE_BALL)
    model.opt.integrator = mujoco.mjtIntegrator.mjINT_RK4
    data = mujoco.MjData(model)
    data.qvel[:6] = (30.0, -5.0, 2.0, 100.0, 50.0, -20.0)
    hold = ctypes.PyDLL(None).usleep
    with callback.PassiveForces(data, 1, 0, PaperLaw(0.05, 0.001, 1e-5), native=native_on):
        stepper = threading.Thread(target=mujoco.mj_step, args=(model, data), kwargs={"nstep": 100_000})
        stepper.start()
        while data.time == 0.0 and stepper.is_alive():  # until it is inside mj_step
            os.sched_yield()
        interval = sys.getswitchinterval()
        sys.setswitchinterval(100.0)  # this thread keeps the GIL between the calls below
        try:
            t0, waited = data.time, 0
            while data.time < t0 + target and waited < cap_ms:  # the target's steps, or the cap
                hold(1000)  # 1 ms with the GIL held
                waited += 1
            progress = data.time - t0
        finally:
            sys.setswitchinterval(interval)
    stepper.join()  # its last steps without the law (taken out of the table above): quick
    return progress


def test_a_native_law_steps_on_while_another_thread_holds_the_gil():
    """What lets threads step in parallel (benchmarks/run_all.py --only threads measures the gain):
    MuJoCo runs the native law with no GIL, so a step never waits for Python; the Python law
    waits for the GIL at every call, four times a step."""
    assert _progress_while_the_gil_is_held(True, cap_ms=5000) >= 0.02
    # the same 300 ms of held GIL: the Python law is (nearly) stuck meanwhile, the native one steps
    # on; compared in one run, as the machine's load slows both alike
    native_on = _progress_while_the_gil_is_held(True, cap_ms=300, target=1e9)
    python = _progress_while_the_gil_is_held(False, cap_ms=300, target=1e9)
    assert native_on > 3 * python, (native_on, python)
