"""The ground inputs from Python: the road under the four wheels
(avfmu.road.WheelRoad) and the firing case on an ISO 8608 class C road
(study/scenarios/road/), through the packaged FMU.

The ride's response to the road is checked against a quarter car the test
writes from first principles (sprung share of each corner, wheel, spring,
damper, tyre spring and damper) driven by the class's displacement PSD at
the run's speed: the tyre load's standard deviation is
sigma_F^2 = integral |H_F(2 pi n v)|^2 G_d(n) dn over the generated band.
A missing FMU fails, never skips.
"""

import dataclasses
import math
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from avfmu.instance import Fmu  # noqa: E402
from avfmu.road import (N_MAX_CYCLES_M, N_MIN_CYCLES_M, displacement_psd,  # noqa: E402
                        iso8608_profile, wheel_road)
from study.scenario import load  # noqa: E402
from study.simulate import Runner  # noqa: E402

SCENARIO = ROOT / "study" / "scenarios" / "road" / "40kmh-75mm-90deg-class-C-road.toml"
WHEELS = ("fl", "fr", "rl", "rr")


def test_the_rate_is_the_exact_derivative_and_the_rear_follows_the_front():
    road = wheel_road("C", 3, 120.0, 1.07, 2.23)
    v = 11.0
    for s in (0.0, 7.3, 41.0):
        h, rate = road.wheel_inputs(s, v)
        hp, _ = road.wheel_inputs(s + 1e-6, v)
        hm, _ = road.wheel_inputs(s - 1e-6, v)
        for i in range(4):
            assert rate[i] == pytest.approx(v * (hp[i] - hm[i]) / 2e-6, rel=1e-6, abs=1e-9)
    # each rear wheel meets its front wheel's road one wheelbase later
    for s in (0.0, 5.0, 30.0):
        front = np.array(road.wheel_inputs(s, 1.0)[0][:2]) + road._start[:2]
        rear = np.array(road.wheel_inputs(s + 3.3, 1.0)[0][2:]) + road._start[2:]
        assert rear == pytest.approx(front, abs=1e-12)
    # the vehicle starts on the road at rest: zero heights under every wheel
    assert road.wheel_inputs(0.0, v)[0] == [0.0] * 4
    # the exact sum of cosines is the generated record at its samples
    p = iso8608_profile("D", 50.0, seed=5)
    h, _ = p.exact_height_and_slope(p.x_m[:200])
    assert h == pytest.approx(p.height_m[:200], abs=1e-12)


def test_the_tracks_are_independent_or_the_same():
    ind = wheel_road("C", 1, 100.0, 1.0, 2.0)
    same = wheel_road("C", 1, 100.0, 1.0, 2.0, tracks="same")
    assert not np.allclose(ind.left.height_m, ind.right.height_m)
    assert np.array_equal(same.left.height_m, same.right.height_m)
    # one seed, one road
    again = wheel_road("C", 1, 100.0, 1.0, 2.0)
    assert np.array_equal(ind.right.height_m, again.right.height_m)
    with pytest.raises(ValueError, match="tracks"):
        wheel_road("C", 1, 100.0, 1.0, 2.0, tracks="coherent")


def quarter_car_tyre_load_sigma_n(sprung_kg, wheel_kg, ks, cs, kt, ct, road_class, speed_m_s):
    n = np.geomspace(N_MIN_CYCLES_M, N_MAX_CYCLES_M, 20000)
    s = 2j * math.pi * n * speed_m_s
    suspension = ks + cs * s
    tyre = kt + ct * s
    # sprung: M s^2 zs = -susp (zs - zu); wheel: m s^2 zu = susp (zs - zu) + tyre (zr - zu)
    zs_over_zu = suspension / (sprung_kg * s**2 + suspension)
    zu_over_zr = tyre / (wheel_kg * s**2 + suspension * (1 - zs_over_zu) + tyre)
    h_force = tyre * (1 - zu_over_zr)
    integrand = np.abs(h_force) ** 2 * displacement_psd(road_class, n)
    return math.sqrt(np.trapezoid(integrand, n))


@pytest.fixture(scope="module")
def runs(fmu):
    """The scenario as it is and on the flat road (the paper's case 2); and
    without its shot on its road, on that road with both tracks the same,
    and on the flat road."""
    f = Fmu(fmu)
    runner = Runner(f)
    sc = load(SCENARIO)
    sv = sc.start_values(f.vars)
    out = {"scenario": runner.run(sc, "held", sv),
           "paper_case": runner.run(dataclasses.replace(sc, road_class=None), "held", sv)}
    quiet = dataclasses.replace(sc, fire_times_s=[])
    out["rough"] = runner.run(quiet, "held", sv)
    out["flat"] = runner.run(dataclasses.replace(quiet, road_class=None), "held", sv)
    length = runner.road_for(sc, sv).left.x_m[-1]
    runner.road_for = lambda *_: wheel_road(
        sc.road_class, sc.road_seed, length, float(f.vars["cg_to_front_axle"].start),
        float(f.vars["cg_to_rear_axle"].start), tracks="same")
    out["same"] = runner.run(quiet, "held", sv)
    runner.close()
    return sc, f, out


def road_part_sigma_n(out, key, w):
    """The tyre load's standard deviation from the road: the run on it less
    the flat run, past the start's transient (the rates at t = 0)."""
    t = out[key].series["time"]
    d = out[key].series[f"normal_load_{w}"] - out["flat"].series[f"normal_load_{w}"]
    return d[t >= 0.5].std()


def test_the_ride_on_the_class_c_road_has_the_quarter_car_tyre_loads(runs):
    sc, f, out = runs

    def par(name):
        return float(f.vars[name].start)

    ms, mw = par("sprung_mass"), par("wheel_mass")
    lf, lr = par("cg_to_front_axle"), par("cg_to_rear_axle")
    ks, cs, kt = par("suspension_stiffness"), par("suspension_damping"), par("tyre_stiffness")
    ct = par("limits.tyre_damping")
    v = sc.speed_kmh / 3.6
    share = {"f": ms * lr / (2 * (lf + lr)), "r": ms * lf / (2 * (lf + lr))}
    for w in WHEELS:
        expected = quarter_car_tyre_load_sigma_n(share[w[0]], mw, ks, cs, kt, ct, sc.road_class, v)
        same = road_part_sigma_n(out, "same", w)
        rough = road_part_sigma_n(out, "rough", w)
        print(f"{w}: tyre load sigma {same:.0f} N on one track (quarter car {expected:.0f} N), "
              f"{rough:.0f} N on independent tracks")
        # both tracks the same: no roll input, each corner a quarter car
        # (one 55 m record of the class: its sigma is a sample's, hence 10 %)
        assert same == pytest.approx(expected, rel=0.10), (w, same, expected)
        if w[0] == "f":
            # independent tracks roll the front axle against its stiff
            # anti-roll bar: its tyres see more than the quarter car
            assert rough > 1.2 * same
        else:
            # the rear axle has no bar: roll and heave inputs load it alike
            assert rough == pytest.approx(same, rel=0.15)


def test_the_class_c_firing_case_runs_and_fires(runs):
    sc, _, out = runs
    assert sc.road_class == "C" and sc.road_seed == 1
    r = out["scenario"]
    assert not r.outcome.ended_early, r.outcome
    # the shot still dominates the yaw: its peaks as on the flat road within
    # what the road adds
    paper = out["paper_case"].metrics
    for m in ("peak_abs_yaw_rate_rad_s", "peak_abs_yaw_angle_rad", "peak_abs_lateral_displacement_m"):
        print(f"{m}: {r.metrics[m]:.4g} on the class C road, {paper[m]:.4g} on the flat one")
        assert r.metrics[m] == pytest.approx(paper[m], rel=0.3), m
    # and the road rolls the body where the flat road does not before the shot
    t = r.series["time"]
    before = (t > 0.5) & (t < 1.5)
    assert np.abs(r.series["roll_angle"][before]).max() > 10 * np.abs(
        out["paper_case"].series["roll_angle"][before]).max()
