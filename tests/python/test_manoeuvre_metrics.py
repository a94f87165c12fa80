"""The standards' metrics (study/manoeuvres/metrics.py), the ISO 3888-2
track (study/manoeuvres/track.py) and the ISO 8608 road generator
(avfmu/road.py) on synthetic signals whose answers are known in closed
form: no FMU."""

import math

import numpy as np
import pytest

from avfmu import road
from study.manoeuvres import metrics as mm
from study.manoeuvres.track import (CONE_RADIUS_M, LaneChangeTrack, cone_contacts, missed_gates,
                                    rectangle_circle_contact)

H = 1e-4


def ramp_step(t, t_start, t_ramp, amplitude):
    return amplitude * np.clip((t - t_start) / t_ramp, 0.0, 1.0)


def test_understeer_gradient_recovers_the_linear_law():
    # delta = L kappa + U a_y exactly, both test methods (constant radius, constant steer)
    L, U = 3.3, 0.0025
    ay = np.linspace(0.5, 4.0, 8)
    kappa_r = np.full_like(ay, 1 / 40.0)
    assert mm.understeer_gradient(ay, L * kappa_r + U * ay, kappa_r, L) == pytest.approx(U, rel=1e-12)
    delta = 0.05
    kappa_s = (delta - U * ay) / L
    assert mm.understeer_gradient(ay, np.full_like(ay, delta), kappa_s, L) == pytest.approx(U, rel=1e-12)
    # the range limit keeps only the low-a_y points of a curving law
    bent = L * kappa_r + U * ay + 0.01 * np.maximum(ay - 2.0, 0) ** 2
    assert mm.understeer_gradient(ay, bent, kappa_r, L, 2.0) == pytest.approx(U, rel=1e-9)
    with pytest.raises(ValueError):
        mm.understeer_gradient(ay, bent, kappa_r, L, 0.1)
    # the local gradient of a quadratic law: U + 2 c a_y, exact at any a_y
    quad = L * kappa_r + U * ay + 3e-4 * ay ** 2
    assert mm.understeer_gradient(ay, quad, kappa_r, L, at_m_s2=0.0) == pytest.approx(U, rel=1e-9)
    assert mm.understeer_gradient(ay, quad, kappa_r, L, at_m_s2=2.0) == pytest.approx(U + 1.2e-3, rel=1e-9)
    # a cubic law (tyre curvature, load transfer): the cubic fit is exact, the quadratic's
    # slope at 0 is biased low, as docs/manoeuvres.md says
    cub = L * kappa_r + U * ay + 4e-5 * ay ** 3
    assert mm.understeer_gradient(ay, cub, kappa_r, L, at_m_s2=0.0, degree=3) == pytest.approx(U, rel=1e-9)
    assert mm.understeer_gradient(ay, cub, kappa_r, L, at_m_s2=0.0) < 0.99 * U
    with pytest.raises(ValueError, match="degree 4"):
        mm.understeer_gradient(ay, cub, kappa_r, L, at_m_s2=0.0, degree=4)


def test_step_response_of_a_first_order_lag():
    # steer ramps 0 -> 1 over [1, 1.1] s: 50 % at 1.05 s. Response: a lag of
    # tau from the 50 % instant: 90 % after tau ln 10, 10 -> 90 % in tau ln 9.
    tau = 0.12
    t = np.arange(0, 6, H)
    sw = ramp_step(t, 1.0, 0.1, 0.05)
    r = 0.2 * np.where(t > 1.05, 1 - np.exp(-(t - 1.05) / tau), 0.0)
    m = mm.step_response(t, sw, r, steady_from_s=5.0)
    assert m["t0_s"] == pytest.approx(1.05, abs=1e-9)
    assert m["response_time_s"] == pytest.approx(tau * math.log(10), abs=2e-4)
    assert m["rise_time_s"] == pytest.approx(tau * math.log(9), abs=2e-4)
    assert m["overshoot"] == pytest.approx(0.0, abs=1e-6)
    assert m["steady"] == pytest.approx(0.2, rel=1e-6)


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_step_response_of_an_underdamped_second_order(sign):
    # unit step at t0 = 1: overshoot exp(-zeta pi / sqrt(1 - zeta^2)) at the
    # peak time pi / omega_d, whatever the step's sign
    zeta, wn = 0.4, 12.0
    wd = wn * math.sqrt(1 - zeta ** 2)
    t = np.arange(0, 5, H)
    tau = np.maximum(t - 1.0, 0)
    y = 1 - np.exp(-zeta * wn * tau) * (np.cos(wd * tau) + zeta / math.sqrt(1 - zeta ** 2) * np.sin(wd * tau))
    sw = sign * np.where(t >= 1.0, 1.0, 0.0)
    m = mm.step_response(t, sw, sign * 0.3 * y, steady_from_s=4.0)
    assert m["overshoot"] == pytest.approx(math.exp(-zeta * math.pi / math.sqrt(1 - zeta ** 2)), abs=1e-4)
    assert m["peak_response_time_s"] == pytest.approx(math.pi / wd, abs=2 * H)
    assert m["peak"] == pytest.approx(sign * 0.3 * (1 + m["overshoot"]), rel=1e-6)


def test_sine_with_dwell_steering_shape():
    f, A = 0.7, 1.0
    t = np.arange(0, 3, H)
    sw = mm.sine_with_dwell_steering(t, A, f, 0.5, start_s=0.2)
    assert np.max(sw) == pytest.approx(A, abs=1e-6)
    t_peak = 0.2 + 0.25 / f
    assert sw[int(round(t_peak / H))] == pytest.approx(A, abs=1e-6)
    dwell = (t >= 0.2 + 0.75 / f + 1e-6) & (t < 0.2 + 0.75 / f + 0.5)
    assert np.all(sw[dwell] == -A)
    cos = 0.2 + 1 / f + 0.5
    assert np.all(sw[t >= cos] == 0.0)
    assert np.all(np.abs(np.diff(sw)) < 2 * math.pi * f * A * H * 1.001)  # continuous


def test_sine_with_dwell_metrics_on_a_constructed_response():
    f, A, bos = 0.7, 1.0, 0.5
    cos = bos + 1 / f + 0.5
    t = np.arange(0, cos + 3, H)
    sw = mm.sine_with_dwell_steering(t, A, f, 0.5, bos)
    k = 0.4                           # yaw rate = k * steering until COS, then a decay
    r = k * sw
    tail = t >= cos
    r[tail] = -0.3 * k * A * np.exp(-(t[tail] - cos) / 0.8)
    y = 1.5 * np.maximum(t - bos, 0) ** 2
    m = mm.sine_with_dwell_metrics(t, sw, r, y, bos, cos, gvwr_kg=5000)
    assert m["first_yaw_rate_peak_rad_s"] == pytest.approx(-k * A)
    assert m["yaw_rate_ratio_1s"] == pytest.approx(0.3 * math.exp(-1 / 0.8), rel=1e-3)
    assert m["yaw_rate_ratio_1_75s"] == pytest.approx(0.3 * math.exp(-1.75 / 0.8), rel=1e-3)
    assert m["lateral_displacement_1_07s_m"] == pytest.approx(1.5 * 1.07 ** 2, rel=1e-6)
    assert m["lateral_displacement_limit_m"] == 1.52
    assert m["passes_yaw_stability"] and m["passes_responsiveness"]
    light = mm.sine_with_dwell_metrics(t, sw, r, 0.5 * y, bos, cos, gvwr_kg=2000)
    assert light["lateral_displacement_limit_m"] == 1.83 and not light["passes_responsiveness"]


def test_slowly_increasing_steer_reference():
    ay = np.linspace(0, 5, 200)
    sw = 0.02 + 0.015 * ay
    assert mm.steering_at_lateral_acceleration(sw, ay) == pytest.approx(0.02 + 0.015 * 0.3 * mm.G_M_S2)


def test_fishhook_steering_shape():
    t = np.arange(0, 8, H)
    A, rate = 4.0, math.radians(720)
    sw = mm.fishhook_steering(t, A, rate, reverse_at_s=1.5, hold_s=3.0, start_s=0.5)
    assert sw[int(round(1.4 / H))] == pytest.approx(A)
    t_neg = 1.5 + 2 * A / rate
    assert sw[int(round((t_neg + 0.1) / H))] == pytest.approx(-A)
    assert sw[-1] == 0.0 and sw[0] == 0.0
    assert np.max(np.abs(np.diff(sw))) <= rate * H * 1.0001


def _loads(t, lift_left_from=None, lift_right_only_front=False):
    s = {"time": t}
    for w in ("fl", "fr", "rl", "rr"):
        s[f"normal_load_{w}"] = np.full_like(t, 10e3)
    if lift_left_from is not None:
        for w in ("fl", "rl"):
            s[f"normal_load_{w}"][t >= lift_left_from] = 0.0
    if lift_right_only_front:
        s["normal_load_fr"][:] = 0.0
    return s


def test_two_wheel_lift_needs_both_wheels_of_one_side():
    t = np.arange(0, 2, 1e-3)
    none = mm.two_wheel_lift(_loads(t, lift_right_only_front=True))
    assert not none["lift"] and none["criterion"] == "normal_load"
    s = _loads(t, lift_left_from=1.2)
    got = mm.two_wheel_lift(s)
    assert got["lift"] and got["side"] == "left" and got["time_s"] == pytest.approx(1.2)
    assert got["duration_s"] == pytest.approx(0.8, abs=2e-3)
    # with the FMU's lift heights the 50.8 mm criterion decides, not the loads
    for w in ("fl", "fr", "rl", "rr"):
        s[f"wheel_lift_{w}"] = np.zeros_like(t)
    s["wheel_lift_fr"][t >= 1.5] = 0.06
    s["wheel_lift_rr"][t >= 1.6] = 0.0508
    s["wheel_lift_fl"][t >= 1.0] = 0.05   # one side below 2 in: no lift
    s["wheel_lift_rl"][t >= 1.0] = 0.05
    got = mm.two_wheel_lift(s)
    assert got["criterion"] == "height" and got["side"] == "right" and got["time_s"] == pytest.approx(1.6)
    assert got["duration_s"] == pytest.approx(0.4, abs=2e-3)
    # the FMU's own flag, when recorded, is the verdict; checked against the heights
    s["two_wheel_lift"] = (t >= 1.6).astype(np.int32)
    got = mm.two_wheel_lift(s)
    assert got["lift"] and got["time_s"] == pytest.approx(1.6) and got["flag_agrees"] is True
    assert got["criterion"].startswith("FMU two_wheel_lift")
    s["two_wheel_lift"][:] = 0
    got = mm.two_wheel_lift(s)
    assert not got["lift"] and got["flag_agrees"] is False


def test_lane_change_track_follows_the_standards_widths():
    b = 2.0
    tr = LaneChangeTrack(b)
    assert tr.widths_m == pytest.approx((2.45, 3.0, 3.0))     # 1.3 b + 0.25 = 2.85 < 3 m minimum
    assert LaneChangeTrack(2.6).widths_m[2] == pytest.approx(1.3 * 2.6 + 0.25)
    g1, g3, g5 = tr.gates
    assert g1[0] == 0 and g5[1] == pytest.approx(61.0)
    assert g3[2] - g1[3] == pytest.approx(1.0)                # the 1 m offset
    assert g5[2] == g1[2]                                      # exit's right edge in line with the entry's
    cones = tr.cones()
    # every cone's base is tangent to its gate's limit, outside it
    for (x0, x1, yr, yl) in tr.gates:
        on = (cones[:, 0] >= x0) & (cones[:, 0] <= x1)
        ys = cones[on, 1]
        assert np.all(np.isclose(ys, yr - CONE_RADIUS_M) | np.isclose(ys, yl + CONE_RADIUS_M))


def test_cone_contact_of_the_vehicle_outline():
    assert rectangle_circle_contact(0.0, 0.0, 0.0, 2.0, 1.0, 1.0, 2.1, 0.0, 0.15)   # 0.1 m ahead of the nose
    assert not rectangle_circle_contact(0.0, 0.0, 0.0, 2.0, 1.0, 1.0, 2.2, 0.0, 0.15)
    corner = 2.0 + 0.1 / math.sqrt(2), 1.0 + 0.1 / math.sqrt(2)
    assert rectangle_circle_contact(0.0, 0.0, 0.0, 2.0, 1.0, 1.0, *corner, 0.1000001)
    assert not rectangle_circle_contact(0.0, 0.0, 0.0, 2.0, 1.0, 1.0, *corner, 0.0999)
    # rotated 90 deg: the nose points along +y
    assert rectangle_circle_contact(0.0, 0.0, math.pi / 2, 2.0, 1.0, 1.0, 0.0, 2.1, 0.15)
    tr = LaneChangeTrack(2.0)
    x = np.linspace(-10, 80, 901)
    zero = np.zeros_like(x)
    # driving straight on touches no cone but misses the side lane (section 3)
    assert not cone_contacts(tr, x, zero, zero, 2.0, 2.0)
    assert missed_gates(tr, x, zero) == [1]
    # a short car on the centre line touches none and misses none
    px, py = tr.centre_path()
    assert not cone_contacts(tr, px, py, np.arctan(np.gradient(py, px)), 0.2, 0.2)
    assert not missed_gates(tr, px, py)
    # an outline 0.5 m wider than the b the lanes were sized for overlaps the entry lane's cones
    # (2.5 m against 1.1 b + 0.25 = 2.45 m, less the cones' base radius on each side)
    assert cone_contacts(tr, x, zero, zero, 2.0, 2.0, half_width_m=1.25)


@pytest.mark.parametrize("cls", list("ABCDEFGH"))
def test_iso8608_profile_has_the_class_psd(cls):
    p = road.iso8608_profile(cls, 2000.0, 0.05, seed=7)
    n, g = road.one_sided_psd(p.height_m, 0.05)
    band = (n >= road.N_MIN_CYCLES_M) & (n <= road.N_MAX_CYCLES_M)
    # each frequency of the record carries exactly the class's G_d(n)
    np.testing.assert_allclose(g[band], road.displacement_psd(cls, n[band]), rtol=1e-9)
    assert np.all(g[~band] < 1e-20)
    # the variance is the integral of G_d over the band: G_d(n0) n0^2 (1/n_min - 1/n_max)
    gd0 = road.class_gd_n0(cls)
    var = gd0 * road.N0_CYCLES_M ** 2 * (1 / road.N_MIN_CYCLES_M - 1 / road.N_MAX_CYCLES_M)
    assert np.var(p.height_m) == pytest.approx(var, rel=0.03)
    assert gd0 == pytest.approx(16e-6 * 4 ** "ABCDEFGH".index(cls))


def test_iso8608_profile_seed_and_errors():
    a = road.iso8608_profile("C", 500.0, seed=3)
    b = road.iso8608_profile("C", 500.0, seed=3)
    c = road.iso8608_profile("C", 500.0, seed=4)
    assert np.array_equal(a.height_m, b.height_m) and not np.array_equal(a.height_m, c.height_m)
    assert a.height_at(-1.0) == 0.0 and a.height_at(0.0) == a.height_m[0]
    # classes scale the amplitude by 2 each for the same seed
    d = road.iso8608_profile("D", 500.0, seed=3)
    np.testing.assert_allclose(d.height_m, 2 * a.height_m, rtol=1e-12, atol=1e-15)
    for bad in ({"road_class": "I"}, {"road_class": "C", "length_m": -1.0},
                {"road_class": "C", "dx_m": 0.5}):
        kw = {"length_m": 100.0, **bad}
        with pytest.raises(ValueError):
            road.iso8608_profile(**kw)


def test_least_curvature_line_clears_every_cone_and_needs_less_than_the_centre_line():
    from study.manoeuvres.track import cone_contacts, missed_gates, smoothest_line
    tr = LaneChangeTrack(2.3, start_x_m=20.0)
    front, rear = 1.54, 2.70
    x, y = smoothest_line(tr, front, rear, 0.03, lead_in_m=20.0, curvature_rate_weight_m=0.0)
    psi = np.arctan(np.gradient(y, x))
    assert np.max(np.abs(psi)) < 0.35
    # the vehicle's rectangle along the line, heading along it: no cone, no lane missed
    assert cone_contacts(tr, x, y, psi, front, rear) == [] and missed_gates(tr, x, y) == []
    # straight on the entry lane before the track, and on the exit lane's centre line after it
    (_, _, r1, l1), _, (_, _, r5, l5) = tr.gates
    assert np.allclose(y[x <= tr.start_x_m], (r1 + l1) / 2) and y[-1] == pytest.approx((r5 + l5) / 2)
    kappa = np.max(np.abs(np.gradient(np.gradient(y, x), x)))
    cx, cy = tr.centre_path(lead_in_m=20.0)
    assert kappa < 0.5 * np.max(np.abs(np.gradient(np.gradient(cy, cx), cx)))
    with pytest.raises(ValueError, match="no line"):
        smoothest_line(tr, front, rear, 0.5)      # wider than the entry lane's slack
