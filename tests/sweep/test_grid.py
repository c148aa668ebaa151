"""Sweep grids: keys with units through the --set machinery, the points' pitches, bad grids."""

import math

import pytest

from ballthrow import InputError, load_pitch, preset_names
from ballthrow.pitch import from_dict
from ballthrow.sweep import Grid, parse_grid, parse_values
from ballthrow.sweep.grid import si_raw
from ballthrow.units import FT, MPH


@pytest.mark.parametrize("preset", preset_names())
def test_si_raw_gives_back_the_same_pitch(preset):
    p = load_pitch(preset)
    assert from_dict(si_raw(p), name=p.name) == p


def test_grid_values_in_the_unit_typed_and_in_si():
    ax = parse_grid("release.spin_rate=1800rpm:2800rpm:11")
    assert ax.shown == pytest.approx(tuple(range(1800, 2801, 100)), abs=1e-9)
    assert ax.shown[3] == 2100.0  # evenly spaced in rpm, not in rad/s
    assert ax.values == pytest.approx(tuple(x * 2 * math.pi / 60 for x in range(1800, 2801, 100)), rel=1e-15)
    assert ax.unit == "rpm" and ax.si_unit == "rad/s" and ax.label == "release.spin_rate [rpm]"
    # STOP without a unit takes START's; plain numbers are SI
    ax = parse_grid("model.elevation=0:5200ft:3")
    assert ax.values == pytest.approx((0.0, 2600 * FT, 5200 * FT))
    assert parse_grid("model.drag=0:0.1:2").values == (0.0, 0.1) and not parse_grid("model.drag=0:0.1:2").has_own_unit
    # STOP in another unit of the same dimension is converted to START's
    assert parse_grid("release.position[2]=5ft:72in:2").shown == pytest.approx((5.0, 6.0))
    assert parse_grid("zone.top=1m:1m:1").values == (1.0,)


def test_values_quantities_and_names():
    ax = parse_values("model.elevation=0ft,1 km,5200ft")
    assert ax.values == pytest.approx((0.0, 1000.0, 5200 * FT))
    assert ax.shown == pytest.approx((0.0, 1000 / FT, 5200.0))
    ax = parse_values("sim.integrator=RK4,Euler")
    assert ax.names and ax.values == ("RK4", "Euler") and ax.label == "sim.integrator"


def test_each_point_is_the_pitch_the_same_set_overrides_give():
    base = load_pitch("four-seam", ["model.noise=0.1 N*s^(1/2)"])
    axes = [parse_grid("release.spin_rate=1800rpm:2800rpm:3"), parse_grid("model.wind[1]=-10mph:10mph:2"),
            parse_values("model.lift_model=nathan,sawicki"), parse_grid("release.speed=85mph:95mph:2")]  # fmt: skip
    grid = Grid(base, axes)
    assert grid.shape == (3, 2, 2, 2) and len(grid) == 24
    i = 2 * 8 + 1 * 4 + 1 * 2 + 0  # first axis slowest
    assert grid.index(i) == (2, 1, 1, 0)
    speed = 85 * MPH
    v = base.release.velocity
    scale = speed / math.sqrt(sum(x * x for x in v))
    expected = load_pitch("four-seam", ["model.noise=0.1 N*s^(1/2)", "release.spin_rate=2800 rpm", "model.wind=[0, 10, 0] mph",
                                        "model.lift_model=sawicki",
                                        f"release.velocity=[{v[0] * scale}, {v[1] * scale}, {v[2] * scale}]"])  # fmt: skip
    p = grid.pitch(i)
    assert p.release.spin_rate == pytest.approx(expected.release.spin_rate, rel=1e-15)
    assert p.model.wind == pytest.approx(expected.model.wind, rel=1e-15)
    assert p.model.lift_model == "sawicki"
    assert p.release.velocity == pytest.approx(expected.release.velocity, rel=1e-12)
    assert math.hypot(*p.release.velocity) == pytest.approx(speed, rel=1e-12)
    assert p.release.spin == pytest.approx(expected.release.spin, rel=1e-12)  # the spin follows the new velocity
    assert grid.values(i)[0] == pytest.approx(2800 * 2 * math.pi / 60) and grid.shown(i)[0] == 2800.0


def test_a_vector_component_keeps_the_others():
    base = load_pitch("four-seam")
    grid = Grid(base, [parse_grid("release.position[2]=5ft:7ft:3")])
    p = grid.pitch(2)
    assert p.release.position == pytest.approx((base.release.position[0], base.release.position[1], 7 * FT))


@pytest.mark.parametrize(
    "make, needle",
    [
        (lambda: parse_grid("release.spinrate=1:2:3"), "valid: active_spin"),
        (lambda: parse_grid("relase.spin_rate=1:2:3"), "unknown section for --grid 'relase'; valid: ball, "),
        (lambda: parse_grid("release.spin_rate=1800rpm:2800rpm:0"), "COUNT must be at least 1"),
        (lambda: parse_grid("release.spin_rate=1800rpm:2800rpm:2.5"), "COUNT must be a whole number"),
        (lambda: parse_grid("release.spin_rate=1800ft:2800rpm:3"), "wrong dimension"),
        (lambda: parse_grid("release.spin_rate=1800rpm:2800 bananas:3"), "cannot read"),
        (lambda: parse_grid("release.spin_rate=1800rpm:2800rpm"), "START:STOP:COUNT"),
        (lambda: parse_grid("release.spin_rate=nan:1:2"), "not a finite number"),
        (lambda: parse_grid("model.wind=0:1:2"), "sweep one component"),
        (lambda: parse_grid("model.wind[3]=0:1:2"), "components are [0], [1], [2]"),
        (lambda: parse_grid("release.aim[2]=0:1:2"), "components are [0], [1]"),
        (lambda: parse_values("robots.use=catcher"), "flies balls alone"),
        (lambda: parse_values("release.spin_tilt=12:00,1:30"), "sweep release.spin_axis instead"),
        (lambda: Grid(load_pitch("four-seam"), [parse_grid("release.aim[0]=0:0.2:2")]).pitch(0), "--set release.aim"),
        (lambda: Grid(load_pitch("four-seam"), [parse_grid("model.noise=0:1:2"),
                                                parse_values("model.noise_scaling=wiener,paper")]), "unit depends on"),
        (lambda: Grid(load_pitch("four-seam", ["model.noise_scaling='paper'"]), [parse_grid("model.noise=0:1N*s^(1/2):2")]),
         "model.noise is in N (noise_spectrum is 'white', noise_scaling is 'paper')"),
        (lambda: parse_grid("model.noise=0.1N:0.2N:2", load_pitch("four-seam")), "N*s^(1/2)"),
        (lambda: parse_grid("model.drag[1]=0:1:2"), "not a vector"),
        (lambda: parse_grid("sim.integrator=0:1:2"), "--values sim.integrator"),
        (lambda: parse_grid("sim.seed=0:1:2"), "--seed"),
        (lambda: parse_grid("spin_rate=1:2:3"), "section.key"),
        (lambda: parse_values("sim.integrator=RK4,Verlet"), "valid: Euler, RK4"),
        (lambda: parse_values("model.elevation=0ft,,3ft"), "empty value"),
        (lambda: Grid(load_pitch("four-seam"), []), "at least one --grid"),
        (lambda: Grid(load_pitch("four-seam"), [parse_grid("model.drag=0:1:1001"), parse_grid("model.noise=0:1:1000")]),
         "1,001,000 grid points is over 1,000,000; pass --force"),
        (lambda: Grid(load_pitch("four-seam"), [parse_grid("release.speed=80mph:90mph:2"),
                                                parse_grid("release.velocity[1]=-40:-30:2")]), "both change"),
        (lambda: Grid(load_pitch("four-seam"), [parse_grid("ball.mass=-1:1:3")]).check(), "ball.mass: must be positive"),
        (lambda: Grid(load_pitch("four-seam"), [parse_grid("zone.top=0.2:1:2")]).check(), "zone.top"),
    ],
)
def test_bad_grids_say_what_is_wrong(make, needle):
    with pytest.raises(InputError) as e:
        make()
    assert needle in str(e.value) and "\n" not in str(e.value)


def test_force_allows_a_big_grid_and_combinations_are_checked():
    grid = Grid(load_pitch("four-seam"), [parse_grid("model.drag=0:1:1001"), parse_grid("model.noise=0:1:1000")],
                force=True)  # fmt: skip
    assert len(grid) == 1_001_000
    # each end is valid on its own; the combination is not: zone.bottom above zone.top
    grid = Grid(load_pitch("four-seam"), [parse_grid("zone.bottom=0.3:1.0:4"), parse_grid("zone.top=0.9:1.3:2")])
    with pytest.raises(InputError, match="at zone.bottom=1 m, zone.top=0.9 m: zone.top"):
        grid.check()


def test_a_key_whose_unit_depends_on_another_takes_the_pitchs():
    """model.noise is in N s^(1/2) under Wiener scaling (the default) and in N under the paper's."""
    paper = load_pitch("four-seam", ["model.noise_scaling='paper'"])
    ax = parse_grid("model.noise=0.1N:0.2N:2", paper)
    assert ax.si_unit == "N" and Grid(paper, [ax]).pitch(1).model.noise == pytest.approx(0.2)
    plain = Grid(paper, [parse_grid("model.noise=0.1:0.2:2")])  # plain numbers: SI in the pitch's unit
    assert plain.axes[0].si_unit == "N" and plain.pitch(0).model.noise == 0.1
    wiener = parse_grid("model.noise=0.1N*s^(1/2):0.2N*s^(1/2):2", load_pitch("four-seam"))
    assert wiener.si_unit == "N*s^(1/2)" and Grid(load_pitch("four-seam"), [wiener]).pitch(1).model.noise == 0.2


def test_an_aimed_release_keeps_its_aim_as_its_speed_is_swept():
    base = load_pitch("penalty-top-corner")
    grid = Grid(base, [parse_grid("release.speed=80km/h:110km/h:2"), parse_values("release.aim[1]=1.0,2.2")])
    for i, (kmh, z) in enumerate([(80, 1.0), (80, 2.2), (110, 1.0), (110, 2.2)]):
        p = grid.pitch(i)
        assert p.release.aim == (base.release.aim[0], z) and p.release.speed == pytest.approx(kmh / 3.6)
        assert math.hypot(*p.release.velocity) == pytest.approx(kmh / 3.6, rel=1e-12)
