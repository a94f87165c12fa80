"""The standards' metrics, computed from time series by each standard's own
definition. Pure functions of numpy arrays (no FMU), so each is tested on
synthetic signals with a known answer (tests/python/test_manoeuvre_metrics.py).

Sources (definitions restated in docs/manoeuvres.md):

- ISO 4138:2021 Passenger cars, steady-state circular driving behaviour:
  understeer gradient = d(mean front road-wheel angle)/d(a_y) minus the
  gradient of the Ackermann angle (wheelbase x path curvature).
- ISO 7401:2011 Lateral transient response test methods (step steer): the
  time origin is the instant the steering-wheel angle passes 50 % of its
  change; response time = from that origin to the response's first passage
  of 90 % of its steady-state change; rise time = from 10 % to 90 % of it;
  peak response time = from the origin to the response's peak; overshoot =
  (peak - steady state) / steady state.
- FMVSS No. 126 (49 CFR 571.126, S5.2): yaw-rate ratios at 1.0 s and
  1.75 s after completion of steer (COS), each the yaw rate then over the
  first yaw-rate peak after the steering angle changes sign (limits 35 % and
  20 %); lateral displacement of the centre of gravity at 1.07 s after the
  beginning of steer (BOS), limit 1.83 m (GVWR <= 3 500 kg) or 1.52 m
  (heavier).
- NHTSA fishhook (roll-rate feedback, NCAP dynamic rollover): a tip-up is
  both wheels of one side at least 2 in (50.8 mm) off the ground at once.
"""

from __future__ import annotations

import math

import numpy as np

G_M_S2 = 9.80665  # standard gravity, m/s^2

FMVSS126_YRR_1S_LIMIT = 0.35
FMVSS126_YRR_175S_LIMIT = 0.20
FMVSS126_LATERAL_DISPLACEMENT_LIGHT_M = 1.83   # GVWR <= 3 500 kg
FMVSS126_LATERAL_DISPLACEMENT_HEAVY_M = 1.52   # GVWR > 3 500 kg
FMVSS126_HEAVY_GVWR_KG = 3500.0
NHTSA_TWO_WHEEL_LIFT_M = 0.0508                # 2 in


# ---------------------------------------------------------------- ISO 4138

def understeer_gradient(lateral_acceleration_m_s2, road_wheel_angle_rad, curvature_1_m, wheelbase_m,
                        max_lateral_acceleration_m_s2=None, at_m_s2=None, degree=2):
    """ISO 4138 understeer gradient (rad per m/s^2) from steady-state points:
    the slope of (delta - L kappa) against a_y over the points with |a_y| up
    to MAX (all when None). delta is the mean front road-wheel angle, kappa
    the path curvature, L the wheelbase; for a constant radius L kappa is
    constant and the gradient is that of delta alone. The standard's
    gradient is local (a derivative at a lateral acceleration): with AT
    given, a polynomial of DEGREE (2 or 3) is fitted and its derivative at
    AT returned (e.g. AT = 0: the gradient at low lateral acceleration);
    otherwise the least-squares straight line's slope. The tyres' own
    curvature and the lateral load transfer on load-sensitive tyres add a
    cubic term to the steer excess: a quadratic fitted over a range that
    the cubic bends underestimates the slope at 0 (docs/manoeuvres.md)."""
    ay = np.asarray(lateral_acceleration_m_s2, float)
    excess = np.asarray(road_wheel_angle_rad, float) - wheelbase_m * np.asarray(curvature_1_m, float)
    keep = np.ones(ay.shape, bool) if max_lateral_acceleration_m_s2 is None else \
        np.abs(ay) <= max_lateral_acceleration_m_s2
    if degree not in (2, 3):
        raise ValueError(f"understeer gradient: fit degree {degree}: expected 2 or 3")
    need = 2 if at_m_s2 is None else degree + 1
    if keep.sum() < need:
        raise ValueError(f"understeer gradient: need at least {need} steady-state points in the range")
    if at_m_s2 is None:
        return float(np.polyfit(ay[keep], excess[keep], 1)[0])
    c = np.polyfit(ay[keep], excess[keep], degree)
    return float(np.polyval(np.polyder(c), at_m_s2))


def steady_value(t, y, t_from_s, t_to_s=None):
    """Mean of Y over [t_from, t_to] (the steady state of a held condition)."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    sel = (t >= t_from_s) & (t <= (t[-1] if t_to_s is None else t_to_s))
    if not sel.any():
        raise ValueError(f"no samples between {t_from_s} s and {t_to_s} s")
    return float(np.mean(y[sel]))


# ---------------------------------------------------------------- ISO 7401

def _crossing_time(t, y, level, start_index, rising=True):
    """First time at or after START_INDEX where Y reaches LEVEL, linearly
    interpolated between samples; NaN if it never does."""
    s = y[start_index:] - level
    hit = np.nonzero(s >= 0 if rising else s <= 0)[0]
    if hit.size == 0:
        return math.nan
    k = start_index + int(hit[0])
    if k == 0 or y[k] == y[k - 1]:
        return float(t[k])
    return float(t[k - 1] + (level - y[k - 1]) * (t[k] - t[k - 1]) / (y[k] - y[k - 1]))


def step_response(t, steering, response, steady_from_s, initial_to_s=None):
    """ISO 7401 step-steer metrics of RESPONSE (yaw rate or lateral
    acceleration) to STEERING: dict with the time origin t0 (50 % of the
    steering change), response_time_s (T_R90: t0 to 90 % of the response's
    steady change), rise_time_s (10 % to 90 %), peak_response_time_s (t0 to
    the peak), overshoot (peak / steady - 1, 0 when the response never
    exceeds its steady state) and steady (the steady state: mean from
    STEADY_FROM). The initial values are the first sample's (the mean up to
    INITIAL_TO when given)."""
    t, sw, r = (np.asarray(a, float) for a in (t, steering, response))
    if initial_to_s is None:
        sw0, r0 = sw[0], r[0]
    else:
        sw0, r0 = steady_value(t, sw, t[0], initial_to_s), steady_value(t, r, t[0], initial_to_s)
    sw1 = steady_value(t, sw, steady_from_s)
    r1 = steady_value(t, r, steady_from_s)
    dsw, dr = sw1 - sw0, r1 - r0
    if dsw == 0 or dr == 0:
        raise ValueError("step response: the steering or the response does not change")
    # normalised to a rising 0 -> 1 step whatever the signs
    u = (sw - sw0) / dsw
    v = (r - r0) / dr
    t0 = _crossing_time(t, u, 0.5, 0)
    i0 = int(np.searchsorted(t, t0))
    i_start = int(np.searchsorted(t, _crossing_time(t, u, 0.0 + 1e-12, 0)))
    t10 = _crossing_time(t, v, 0.1, i_start)
    t90 = _crossing_time(t, v, 0.9, max(i_start, 0))
    after = slice(i0, None)
    k_peak = i0 + int(np.argmax(v[after]))
    peak = float(v[k_peak])
    return {
        "t0_s": t0,
        "response_time_s": t90 - t0,
        "rise_time_s": t90 - t10,
        "peak_response_time_s": float(t[k_peak]) - t0,
        "overshoot": max(peak - 1.0, 0.0),
        "steady": r1,
        "peak": r0 + peak * dr,
    }


# ---------------------------------------------------------------- FMVSS 126

def sine_with_dwell_steering(t, amplitude_rad, frequency_hz=0.7, dwell_s=0.5, start_s=0.0):
    """The FMVSS 126 steering-wheel angle (rad) at T: a sine of FREQUENCY
    whose second (negative) peak is held for DWELL, from START (BOS). The
    steer completes (COS) at START + 1/FREQUENCY + DWELL."""
    t = np.asarray(t, float) - start_s
    w = 2 * math.pi * frequency_hz
    t_peak2 = 0.75 / frequency_hz
    out = np.where(t < 0, 0.0, amplitude_rad * np.sin(w * t))
    out = np.where((t >= t_peak2) & (t < t_peak2 + dwell_s), -amplitude_rad, out)
    tail = t >= t_peak2 + dwell_s
    out = np.where(tail, amplitude_rad * np.sin(w * (t - dwell_s)), out)
    return np.where(t >= 1.0 / frequency_hz + dwell_s, 0.0, out)


def sine_with_dwell_metrics(t, steering, yaw_rate, lateral_displacement, bos_s, cos_s,
                            gvwr_kg=None):
    """FMVSS 126 S5.2: the first yaw-rate peak after the steering changes
    sign (between the steering's first and second peaks, taken as the
    largest |yaw rate| of that sign from the sign change to COS), the
    yaw-rate ratios at COS + 1.0 s and COS + 1.75 s, the lateral
    displacement at BOS + 1.07 s (from its value at BOS), and pass/fail
    against the limits (the displacement limit by GVWR when given)."""
    t, sw, r, y = (np.asarray(a, float) for a in (t, steering, yaw_rate, lateral_displacement))
    i_bos = int(np.searchsorted(t, bos_s))
    first_sign = np.sign(sw[i_bos:][np.nonzero(sw[i_bos:])[0][0]])
    change = i_bos + int(np.nonzero(np.sign(sw[i_bos:]) == -first_sign)[0][0])
    i_cos = int(np.searchsorted(t, cos_s))
    seg = -first_sign * r[change:i_cos + 1]
    k = change + int(np.argmax(seg))
    peak = float(r[k])
    at = lambda x: float(np.interp(x, t, r))  # noqa: E731
    yrr1 = at(cos_s + 1.0) / peak
    yrr175 = at(cos_s + 1.75) / peak
    disp = float(np.interp(bos_s + 1.07, t, y) - np.interp(bos_s, t, y))
    limit = (FMVSS126_LATERAL_DISPLACEMENT_HEAVY_M if gvwr_kg is not None and gvwr_kg > FMVSS126_HEAVY_GVWR_KG
             else FMVSS126_LATERAL_DISPLACEMENT_LIGHT_M)
    return {
        "first_yaw_rate_peak_rad_s": peak,
        "first_yaw_rate_peak_time_s": float(t[k]),
        "yaw_rate_ratio_1s": yrr1,
        "yaw_rate_ratio_1_75s": yrr175,
        "lateral_displacement_1_07s_m": disp,
        "lateral_displacement_limit_m": limit,
        "passes_yaw_stability": abs(yrr1) <= FMVSS126_YRR_1S_LIMIT and abs(yrr175) <= FMVSS126_YRR_175S_LIMIT,
        "passes_responsiveness": abs(disp) >= limit,
    }


def steering_at_lateral_acceleration(steering, lateral_acceleration, target_m_s2=0.3 * G_M_S2):
    """The slowly-increasing-steer reference A: the steering angle at which
    a linear fit of steering against lateral acceleration (points up to
    1.5 x TARGET) reaches TARGET (FMVSS 126 S7.6 uses the regression at 0.3 g)."""
    sw, ay = np.asarray(steering, float), np.asarray(lateral_acceleration, float)
    keep = (np.abs(ay) > 0.1 * target_m_s2) & (np.abs(ay) <= 1.5 * target_m_s2)
    if keep.sum() < 2:
        raise ValueError("the lateral acceleration never reached the regression range")
    slope, icpt = np.polyfit(np.abs(ay[keep]), np.abs(sw[keep]), 1)
    return float(slope * target_m_s2 + icpt)


# ---------------------------------------------------------------- NHTSA fishhook

SIDES = {"left": ("fl", "rl"), "right": ("fr", "rr")}


def lift_signals(series: dict):
    """Per wheel, a boolean series 'off the ground by the criterion': the
    FMU's own lift height ``wheel_lift_<wheel>`` (m, the height of the
    tyre's contact point above the road, 0 on the ground) at least 50.8 mm.
    An FMU older than those outputs is judged by the normal load at zero
    (a wheel with no load is off the ground, its height unknown: the
    lift-off, not the 2-in criterion). Returns ({wheel: bool array},
    'height' or 'normal_load')."""
    wheels = ("fl", "fr", "rl", "rr")
    if all(f"wheel_lift_{w}" in series for w in wheels):
        return {w: np.asarray(series[f"wheel_lift_{w}"], float) >= NHTSA_TWO_WHEEL_LIFT_M for w in wheels}, "height"
    return {w: np.asarray(series[f"normal_load_{w}"], float) <= 0.0 for w in wheels}, "normal_load"


def two_wheel_lift(series: dict):
    """NHTSA two-wheel lift: the first time both wheels of one side are at
    least 50.8 mm off the ground together (by :func:`lift_signals`), which
    side, and the total time with a side lifted. Where the series carries
    the FMU's own flag ``two_wheel_lift`` (the same criterion, evaluated in
    the model at every step), the lift and its first time are the flag's
    and ``flag_agrees`` says whether the heights give the same first
    sample. {'lift': bool, 'time_s', 'side', 'duration_s', 'criterion',
    'flag_agrees'}."""
    t = np.asarray(series["time"], float)
    lifted, how = lift_signals(series)
    best = None
    dt = np.diff(t, prepend=t[0])
    any_side = np.zeros(t.shape, bool)
    for side, (a, b) in SIDES.items():
        both = lifted[a] & lifted[b]
        any_side |= both
        if both.any():
            k = int(np.argmax(both))
            if best is None or t[k] < best[0]:
                best = (float(t[k]), side)
    out = {"lift": best is not None, "time_s": best[0] if best else math.nan,
           "side": best[1] if best else "", "duration_s": float(np.sum(dt[any_side])), "criterion": how,
           "flag_agrees": None}
    if "two_wheel_lift" in series:
        flag = np.asarray(series["two_wheel_lift"]) != 0
        out["criterion"] = "FMU two_wheel_lift" + (" and wheel_lift heights" if how == "height" else "")
        out["flag_agrees"] = bool(np.array_equal(flag, any_side)) if how == "height" else None
        out["lift"] = bool(flag.any())
        out["time_s"] = float(t[int(np.argmax(flag))]) if flag.any() else math.nan
        out["duration_s"] = float(np.sum(dt[flag]))
        if not out["lift"]:
            out["side"] = ""
    return out


def fishhook_steering(t, amplitude_rad, rate_rad_s, reverse_at_s, hold_s=3.0, start_s=0.0):
    """The fishhook's steering (rad) at T: from START to +A at RATE, held to
    REVERSE_AT (the roll-rate feedback instant), to -A at RATE, held HOLD s,
    back to 0 at RATE."""
    t = np.asarray(t, float)
    ramp = amplitude_rad / rate_rad_s
    t_rev_end = reverse_at_s + 2 * ramp
    t_back = t_rev_end + hold_s
    out = np.zeros_like(t)
    a = (t >= start_s) & (t < reverse_at_s)
    out[a] = np.minimum(rate_rad_s * (t[a] - start_s), amplitude_rad)
    b = (t >= reverse_at_s) & (t < t_back)
    out[b] = np.maximum(amplitude_rad - rate_rad_s * (t[b] - reverse_at_s), -amplitude_rad)
    c = t >= t_back
    out[c] = np.minimum(-amplitude_rad + rate_rad_s * (t[c] - t_back), 0.0)
    return out
