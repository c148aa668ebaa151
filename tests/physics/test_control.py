"""The stepper's controller hook: called before every step, its control held over the
sub-steps near a contact, its randomness apart from the pitch's own."""

import numpy as np

from ballthrow import load_pitch, simulate
from ballthrow.physics.control import Controller, controller_rngs


class Counting(Controller):
    def __init__(self):
        self.started, self.calls, self.times = 0, 0, []

    def start(self, model, data):
        self.started += 1

    def act(self, model, data):
        self.calls += 1
        self.times.append(data.time)


def test_controller_acts_once_per_step_even_when_sub_stepping():
    p = load_pitch("four-seam", ["release.velocity=['4 mph', '-80 mph', '-30 mph']"])  # into the dirt
    c = Counting()
    tr = simulate(p, controllers=[c])
    assert tr.event("ground") is not None  # it bounced: sub-steps happened
    steps = int(round(tr.t[-1] / p.sim.timestep))
    assert c.started == 1 and c.calls == steps
    assert np.allclose(np.diff(c.times), p.sim.timestep)  # at the controller's rate, not the sub-steps'
    assert len(tr) > steps + 1


def test_robots_leave_the_pitch_and_its_noise_alone():
    """A catcher in the scene changes nothing about the pitch until it reaches the mitt: the
    tracker's noise comes from its own stream, the wind's draws are the same."""
    alone = simulate(load_pitch("wild-wind"), seed=4)
    with_catcher = simulate(load_pitch("wild-wind", ["robots.use=['catcher']"]), seed=4)
    k = int(np.searchsorted(alone.t, 0.3))
    assert alone.position[:k].tobytes() == with_catcher.position[:k].tobytes()
    assert [e.kind for e in alone.events][:1] == [e.kind for e in with_catcher.events][:1] == ["passed_plate"]


def test_controller_streams_are_reproducible_and_distinct():
    rng = np.random.Generator(np.random.SFC64(np.random.SeedSequence(9)))
    a = [g.standard_normal(3) for g in controller_rngs(rng, 2)]
    b = [g.standard_normal(3) for g in controller_rngs(rng, 2)]
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1]) and not np.array_equal(a[0], a[1])
    fresh = np.random.Generator(np.random.SFC64(np.random.SeedSequence(9)))
    assert np.array_equal(rng.standard_normal(4), fresh.standard_normal(4))  # the pitch's own stream untouched
