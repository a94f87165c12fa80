"""The engineering vehicle's tyre: open data for the 37x12.5R16.5 tyre of a
4x4 light tactical vehicle, and the model's Magic Formula 1987 tyre fitted to
it, with the fit's residual.

    .venv/bin/python scripts/engineering_tyre.py            # prints sources, fit, residuals
    .venv/bin/python scripts/engineering_tyre.py --plots docs/figures
    .venv/bin/python scripts/engineering_tyre.py --markdown      # the residual table of docs/model.md

The model's tyre is the 1987 coefficient set (SAE 870421) carried to another
tyre by Pacejka's similarity method: the force at load Fz is lambda times the
1987 tyre's at Fz / lambda, with lambda = tyre.rated_load / (1000 N * 2.805)
(the 1987 tyre's reference load), and the user scaling factors of Pacejka's
later Magic Formulas on top (lambda_Ky on the cornering and aligning
stiffness, lambda_Kx on the longitudinal slip stiffness, lambda_mu on the
peak factors, a length scale on the trail). The fit chooses those factors,
not the coefficients a1-a8, so that the vehicle file stays a set of FMU
parameters. This script re-implements the model's formula (src/model/tyre,
pure slip) to fit and plot it; tests/vehicles.rs checks the Rust model at the
fitted values against the source data within the residuals printed here.

Sources (files of Project Chrono, github.com/projectchrono/chrono, BSD-3):

* TMeasy: data/vehicle/hmmwv/tire/HMMWV_TMeasyTire.json -- characteristic
  values at the nominal load 8 562.8 N and twice it, carcass stiffnesses and
  damping, vertical stiffness 411 121 N/m, damping 3 900 N s/m.
* PAC2002: data/vehicle/hmmwv/tire/HMMWV_Pac02Tire.tir -- "HMMWV tire
  37x12.5R-16.5 load class E", MF 5.2 coefficients (scaled by its authors
  from a 315/80 R 22.5 truck tyre), FNOMIN 35 000 N, LFZO 0.5809.
* Fiala: data/vehicle/hmmwv/tire/HMMWV_FialaTire.json -- CALPHA 50 000 N/rad,
  UMIN/UMAX 0.5568/0.9835, vertical stiffness 326 332 N/m, damping 7 500 N s/m.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np
from scipy.optimize import least_squares

CHRONO = "github.com/projectchrono/chrono"
TMEASY_FILE = "data/vehicle/hmmwv/tire/HMMWV_TMeasyTire.json"
PAC2002_FILE = "data/vehicle/hmmwv/tire/HMMWV_Pac02Tire.tir"
FIALA_FILE = "data/vehicle/hmmwv/tire/HMMWV_FialaTire.json"

# --- TMeasy (Rill), values at [Fz_N, 2 Fz_N] -----------------------------------
TMEASY = {
    "fz_nom_n": 8562.8266,
    "unloaded_radius_m": 0.4699,
    "vertical_stiffness_n_m": 411121.0,
    "vertical_damping_n_s_m": 3900.0,
    "longitudinal_stiffness_n_m": 185004.42,
    "lateral_stiffness_n_m": 164448.37,
    "longitudinal_damping_n_s_m": 3700.0,
    "lateral_damping_n_s_m": 3488.0,
    "dfx0": (151447.29, 236412.79),
    "fxm": (7575.3614, 12808.276),
    "fxs": (4657.9208, 8625.3352),
    "sxm": (0.12, 0.15),
    "sxs": (0.9, 0.95),
    "dfy0": (50931.693, 94293.847),
    "fym": (6615.0404, 12509.947),
    "fys": (6091.5092, 11443.875),
    "sym": (0.38786, 0.38786),
    "sys": (0.82534, 0.91309),
    "trail_n0": (0.178, 0.19),
}

# --- PAC2002 (MF 5.2), pure slip, zero camber ------------------------------------
PAC = {
    "FNOMIN": 35000.0, "LFZO": 0.580904846, "R0": 0.4699,
    "PCY1": 1.5874, "PDY1": 0.73957, "PDY2": -0.075004, "PEY1": 0.37562, "PEY2": -0.069325,
    "PEY3": 0.29168, "PKY1": -10.289, "PKY2": 3.3343,
    "PCX1": 1.7204, "PDX1": 0.77751, "PDX2": -0.24431, "PEX1": 0.46659, "PEX2": 0.393,
    "PEX3": 0.076024, "PKX1": 14.848, "PKX2": -9.8161, "PKX3": 0.15818,
    "PTY1": 1.2, "PTY2": 2.5, "PTX1": 1.5, "PTX2": 1.4, "PTX3": 1.0,
    "VERTICAL_STIFFNESS": 1e6, "LCZ": 0.4419, "VERTICAL_DAMPING": 500.0,
}

FIALA = {"CALPHA": 50000.0, "CSLIP": 193929.0, "UMIN": 0.5568, "UMAX": 0.9835,
         "vertical_stiffness_n_m": 326332.0, "vertical_damping_n_s_m": 7500.0,
         "relaxation_m": 2.0}


def tmeasy_value(pair, fz):
    """TMeasy's load law (Rill, Road Vehicle Dynamics, 2011, section 3.7):
    quadratic through zero and the two given loads, for dF0, F_M, F_S."""
    x_n, x_2n = pair
    r = fz / TMEASY["fz_nom_n"]
    return r * (2 * x_n - 0.5 * x_2n - (x_n - 0.5 * x_2n) * r)


def tmeasy_slip(pair, fz):
    """TMeasy's slips s_M, s_S: linear in load."""
    x_n, x_2n = pair
    return x_n + (x_2n - x_n) * (fz / TMEASY["fz_nom_n"] - 1.0)


def tmeasy_force(s, fz, axis):
    """TMeasy's pure-slip force characteristic F(s), s >= 0 (s = tan alpha
    laterally, the slip ratio longitudinally)."""
    k = "y" if axis == "lat" else "x"
    df0 = tmeasy_value(TMEASY[f"df{k}0"], fz)
    fm = tmeasy_value(TMEASY[f"f{k}m"], fz)
    fs = tmeasy_value(TMEASY[f"f{k}s"], fz)
    sm = tmeasy_slip(TMEASY[f"s{k}m"], fz)
    ss = tmeasy_slip(TMEASY[f"s{k}s"], fz)
    s = np.abs(np.asarray(s, float))
    out = np.empty_like(s)
    a = s <= sm
    sig = s[a] / sm
    out[a] = df0 * s[a] / (1 + sig * (sig + df0 * sm / fm - 2))
    b = (s > sm) & (s < ss)
    sig = (s[b] - sm) / (ss - sm)
    out[b] = fm - (fm - fs) * sig * sig * (3 - 2 * sig)
    out[s >= ss] = fs
    return out


def pac_lateral(alpha_rad, fz):
    """PAC2002 pure lateral force magnitude (shifts left out: the model is
    symmetric)."""
    p = PAC
    fz0 = p["FNOMIN"] * p["LFZO"]
    dfz = (fz - fz0) / fz0
    c = p["PCY1"]
    mu = p["PDY1"] + p["PDY2"] * dfz
    d = mu * fz
    ky = abs(p["PKY1"]) * fz0 * math.sin(2 * math.atan(fz / (p["PKY2"] * fz0)))
    b = ky / (c * d)
    a = np.abs(np.asarray(alpha_rad, float))
    e = (p["PEY1"] + p["PEY2"] * dfz) * (1 - p["PEY3"])
    e = min(e, 1.0)
    return d * np.sin(c * np.arctan(b * a - e * (b * a - np.arctan(b * a))))


def pac_cornering_stiffness(fz):
    p = PAC
    fz0 = p["FNOMIN"] * p["LFZO"]
    return abs(p["PKY1"]) * fz0 * math.sin(2 * math.atan(fz / (p["PKY2"] * fz0)))


def pac_peak_mu_lat(fz):
    fz0 = PAC["FNOMIN"] * PAC["LFZO"]
    return PAC["PDY1"] + PAC["PDY2"] * (fz - fz0) / fz0


def pac_lateral_relaxation_m(fz):
    """MF 5.2 (Pacejka 2006): sigma_alpha = pTy1 sin(2 atan(Fz / (pTy2 F'z0))) R0 lambda_Fz0."""
    p = PAC
    fz0 = p["FNOMIN"] * p["LFZO"]
    return p["PTY1"] * math.sin(2 * math.atan(fz / (p["PTY2"] * fz0))) * p["R0"] * p["LFZO"]


def fiala_lateral(alpha_rad, fz):
    """Fiala's brush tyre (as in MSC Adams and Chrono), pure lateral slip."""
    f = FIALA
    t = np.tan(np.abs(np.asarray(alpha_rad, float)))
    mu = f["UMAX"] - (f["UMAX"] - f["UMIN"]) * t
    h = 1 - f["CALPHA"] * t / (3 * mu * fz)
    return np.where(h > 0, mu * fz * (1 - h ** 3), mu * fz)


# --- The model's tyre, pure slip (src/model/tyre: eqs. 8-13, similarity) ---------
LAT_A = [-22.1, 1011.0, 1078.0, 1.82, 0.208, 0.000, -0.354, 0.707]
LON_A = [-21.3, 1144.0, 49.6, 226.0, 0.069, -0.006, 0.056, 0.486]
ALI_A = [-2.72, -2.28, -1.86, -2.73, 0.110, -0.070, 0.643, -4.04]
C_LAT, C_LON, C_ALI = 1.30, 1.65, 2.40
REFERENCE_LOAD_KN = 2.805
MAX_FIT_LOAD_KN = 8.0

PAPER_TYRE = {  # FMU start values (the paper vehicle)
    "tyre.rated_load": 14500.0, "tyre.cornering_stiffness_scale": 0.476, "tyre.trail_scale": 1.5,
    "tyre.lateral_friction_scale": 1.0, "tyre.longitudinal_friction_scale": 1.0,
    "tyre.longitudinal_stiffness_scale": 1.0,
}


def _factors(a, c, fz_kn, mu, k, law):
    d = (a[0] * fz_kn ** 2 + a[1] * fz_kn) * mu
    if law == "lat":
        bcd = k * a[2] * math.sin(a[3] * math.atan(a[4] * fz_kn))
    else:
        bcd = k * (a[2] * fz_kn ** 2 + a[3] * fz_kn) * math.exp(-a[4] * fz_kn)
    e = a[5] * fz_kn ** 2 + a[6] * fz_kn + a[7]
    return bcd / (c * d), c, d, e


def _mf(x, b, c, d, e):
    bx = b * x
    return d * np.sin(c * np.arctan(bx - e * (bx - np.arctan(bx))))


def model_channel(tyre, fz_n, channel):
    """(B, C, D, E, load_scale) of a channel at a vehicle load, the 1987
    units (slip in deg or %, force in N)."""
    lam = tyre["tyre.rated_load"] * 1e-3 / REFERENCE_LOAD_KN
    fz_kn = min(fz_n * 1e-3 / lam, MAX_FIT_LOAD_KN)
    scale = fz_n * 1e-3 / fz_kn
    if channel == "lat":
        f = _factors(LAT_A, C_LAT, fz_kn, tyre["tyre.lateral_friction_scale"],
                     tyre["tyre.cornering_stiffness_scale"], "lat")
    elif channel == "lon":
        f = _factors(LON_A, C_LON, fz_kn, tyre["tyre.longitudinal_friction_scale"],
                     tyre["tyre.longitudinal_stiffness_scale"], "exp")
    else:
        f = _factors(ALI_A, C_ALI, fz_kn, tyre["tyre.lateral_friction_scale"],
                     tyre["tyre.cornering_stiffness_scale"], "exp")
    return (*f, scale)


def model_lateral(tyre, alpha_rad, fz_n):
    b, c, d, e, s = model_channel(tyre, fz_n, "lat")
    return s * _mf(np.degrees(np.abs(np.asarray(alpha_rad, float))), b, c, d, e)


def model_longitudinal(tyre, kappa, fz_n):
    b, c, d, e, s = model_channel(tyre, fz_n, "lon")
    return s * _mf(100 * np.abs(np.asarray(kappa, float)), b, c, d, e)


def model_cornering_stiffness(tyre, fz_n):
    """N/rad."""
    b, c, d, _, s = model_channel(tyre, fz_n, "lat")
    return b * c * d * s * 180 / math.pi


def model_longitudinal_stiffness(tyre, fz_n):
    """N per unit slip ratio."""
    b, c, d, _, s = model_channel(tyre, fz_n, "lon")
    return b * c * d * s * 100


def model_trail_m(tyre, fz_n):
    """Pneumatic trail at zero slip, m: Mz / Fy as the slip goes to zero."""
    bz, cz, dz, _, _ = model_channel(tyre, fz_n, "ali")
    by, cy, dy, _, _ = model_channel(tyre, fz_n, "lat")
    return abs(bz * cz * dz) / (by * cy * dy) * tyre["tyre.trail_scale"]


def peak(f, xs):
    return float(np.max(f(xs)))


ALPHA = np.radians(np.linspace(0.0, 30.0, 601))
KAPPA = np.linspace(0.0, 1.0, 1001)
FIT_LOADS_N = [TMEASY["fz_nom_n"], 1.5 * TMEASY["fz_nom_n"], 2 * TMEASY["fz_nom_n"]]


def tmeasy_targets(fz):
    return {
        "ky": tmeasy_value(TMEASY["dfy0"], fz),
        "muy": tmeasy_value(TMEASY["fym"], fz) / fz,
        "kx": tmeasy_value(TMEASY["dfx0"], fz),
        "mux": tmeasy_value(TMEASY["fxm"], fz) / fz,
    }


def contact_length_m(fz):
    """2 sqrt(R0 dz) with dz = Fz / c_z: the contact length TMeasy's
    normalised trail refers to."""
    dz = fz / TMEASY["vertical_stiffness_n_m"]
    return 2 * math.sqrt(TMEASY["unloaded_radius_m"] * dz)


def fit():
    """The scaling factors fitted to TMeasy's characteristic values at three
    loads (cornering and longitudinal stiffness, peak friction), then the
    trail; returns (tyre, residual table)."""
    tyre = dict(PAPER_TYRE)

    def lat_res(x):
        t = dict(tyre, **{"tyre.rated_load": x[0] * 1e4, "tyre.cornering_stiffness_scale": x[1],
                          "tyre.lateral_friction_scale": x[2]})
        r = []
        for fz in FIT_LOADS_N:
            tg = tmeasy_targets(fz)
            r.append(model_cornering_stiffness(t, fz) / tg["ky"] - 1)
            r.append(peak(lambda a: model_lateral(t, a, fz), ALPHA) / fz / tg["muy"] - 1)
        return r

    s = least_squares(lat_res, [1.45, 0.476, 1.0], bounds=([0.1, 0.05, 0.05], [10, 20, 1.5]))
    tyre["tyre.rated_load"] = round(float(s.x[0]) * 1e4, 1)
    tyre["tyre.cornering_stiffness_scale"] = round(float(s.x[1]), 4)
    tyre["tyre.lateral_friction_scale"] = round(float(s.x[2]), 4)

    def lon_res(x):
        t = dict(tyre, **{"tyre.longitudinal_stiffness_scale": x[0],
                          "tyre.longitudinal_friction_scale": x[1]})
        r = []
        for fz in FIT_LOADS_N:
            tg = tmeasy_targets(fz)
            r.append(model_longitudinal_stiffness(t, fz) / tg["kx"] - 1)
            r.append(peak(lambda k: model_longitudinal(t, k, fz), KAPPA) / fz / tg["mux"] - 1)
        return r

    s = least_squares(lon_res, [1.0, 1.0], bounds=([0.05, 0.05], [20, 1.5]))
    tyre["tyre.longitudinal_stiffness_scale"] = round(float(s.x[0]), 4)
    tyre["tyre.longitudinal_friction_scale"] = round(float(s.x[1]), 4)

    # Trail: one length scale against TMeasy's n0 L at the two given loads.
    base = dict(tyre, **{"tyre.trail_scale": 1.0})
    num = den = 0.0
    for fz, n0 in zip((TMEASY["fz_nom_n"], 2 * TMEASY["fz_nom_n"]), TMEASY["trail_n0"]):
        t_data = n0 * contact_length_m(fz)
        t_mod = model_trail_m(base, fz)
        num += t_mod * t_data
        den += t_mod * t_mod
    tyre["tyre.trail_scale"] = round(num / den, 3)

    rows = []
    for fz in FIT_LOADS_N:
        tg = tmeasy_targets(fz)
        rows.append({
            "fz": fz,
            "ky": (model_cornering_stiffness(tyre, fz), tg["ky"]),
            "muy": (peak(lambda a: model_lateral(tyre, a, fz), ALPHA) / fz, tg["muy"]),
            "kx": (model_longitudinal_stiffness(tyre, fz), tg["kx"]),
            "mux": (peak(lambda k: model_longitudinal(tyre, k, fz), KAPPA) / fz, tg["mux"]),
        })
    # Curve residual: RMS over 0-20 deg of (model - TMeasy) / (peak of TMeasy).
    curve = []
    for fz in FIT_LOADS_N:
        a = np.radians(np.linspace(0, 20, 81))
        data = tmeasy_force(np.tan(a), fz, "lat")
        curve.append(float(np.sqrt(np.mean((model_lateral(tyre, a, fz) - data) ** 2)) / data.max()))
    return tyre, rows, curve


def relaxation(tyre):
    """Relaxation lengths at the rated load, m: Pacejka's sigma = K / c with
    TMeasy's carcass stiffnesses and the fitted tyre's slip stiffnesses."""
    fr = tyre["tyre.rated_load"]
    ky, kx = model_cornering_stiffness(tyre, fr), model_longitudinal_stiffness(tyre, fr)
    return (round(ky / TMEASY["lateral_stiffness_n_m"], 3),
            round(kx / TMEASY["longitudinal_stiffness_n_m"], 3))


def report():
    tyre, rows, curve = fit()
    sy, sx = relaxation(tyre)
    print(f"Sources ({CHRONO}): TMeasy {TMEASY_FILE}, PAC2002 {PAC2002_FILE}, Fiala {FIALA_FILE}")
    print("\nFitted scaling of the 1987 set (FMU parameters of vehicles/engineering.toml):")
    for k, v in tyre.items():
        print(f"  {k} = {v}")
    print(f"  tyre.lateral_relaxation_length = {sy}  (K_y(F_rated) / c_y, c_y = "
          f"{TMEASY['lateral_stiffness_n_m']:.0f} N/m)")
    print(f"  tyre.longitudinal_relaxation_length = {sx}  (K_x(F_rated) / c_x, c_x = "
          f"{TMEASY['longitudinal_stiffness_n_m']:.0f} N/m)")
    print("\nResidual against TMeasy (model / data - 1):")
    print("  load kN | K_y kN/rad model/data | mu_y model/data | K_x kN model/data | mu_x model/data")
    worst = {"ky": 0.0, "muy": 0.0, "kx": 0.0, "mux": 0.0}
    for r in rows:
        cells = []
        for k in ("ky", "muy", "kx", "mux"):
            m, d = r[k]
            worst[k] = max(worst[k], abs(m / d - 1))
            scale = 1e-3 if k in ("ky", "kx") else 1.0
            cells.append(f"{m * scale:8.3f}/{d * scale:8.3f} ({100 * (m / d - 1):+5.1f} %)")
        print(f"  {r['fz'] / 1e3:7.2f} | " + " | ".join(cells))
    print("  worst: " + ", ".join(f"{k} {100 * v:.1f} %" for k, v in worst.items()))
    print("  lateral curve 0-20 deg, RMS / TMeasy peak: " + ", ".join(f"{100 * c:.1f} %" for c in curve))
    print("\nOther sources at the same loads (cornering stiffness per load, 1/deg; peak mu_y):")
    for fz in FIT_LOADS_N:
        print(f"  {fz / 1e3:6.2f} kN: model {model_cornering_stiffness(tyre, fz) / fz * math.pi / 180:.4f} "
              f"TMeasy {tmeasy_targets(fz)['ky'] / fz * math.pi / 180:.4f} "
              f"PAC2002 {pac_cornering_stiffness(fz) / fz * math.pi / 180:.4f} "
              f"Fiala {FIALA['CALPHA'] / fz * math.pi / 180:.4f} | mu_y model "
              f"{peak(lambda a: model_lateral(tyre, a, fz), ALPHA) / fz:.3f} TMeasy "
              f"{tmeasy_targets(fz)['muy']:.3f} PAC2002 {pac_peak_mu_lat(fz):.3f}")
    print("\nRelaxation length, lateral (m): model sigma(F) = sigma_r K(F)/K(F_r) | TMeasy dF0/c_y | "
          "PAC2002 (MF 5.2) | Fiala")
    for fz in FIT_LOADS_N:
        m = sy * model_cornering_stiffness(tyre, fz) / model_cornering_stiffness(tyre, tyre["tyre.rated_load"])
        print(f"  {fz / 1e3:6.2f} kN: {m:.3f} | {tmeasy_targets(fz)['ky'] / TMEASY['lateral_stiffness_n_m']:.3f} | "
              f"{pac_lateral_relaxation_m(fz):.3f} | {FIALA['relaxation_m']:.1f}")
    print(f"\nVertical stiffness N/m: TMeasy {TMEASY['vertical_stiffness_n_m']:.0f}, Fiala "
          f"{FIALA['vertical_stiffness_n_m']:.0f}, PAC2002 {PAC['VERTICAL_STIFFNESS'] * PAC['LCZ']:.0f}; "
          f"damping N s/m: TMeasy {TMEASY['vertical_damping_n_s_m']:.0f}, Fiala "
          f"{FIALA['vertical_damping_n_s_m']:.0f}, PAC2002 {PAC['VERTICAL_DAMPING']:.0f}")
    return tyre, (sy, sx), rows, curve


def plots(out_dir: Path, tyre):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    paper = dict(PAPER_TYRE)
    out_dir.mkdir(parents=True, exist_ok=True)
    a_deg = np.linspace(0, 25, 251)
    a = np.radians(a_deg)
    loads = [7.2e3, 11.0e3, 14.4e3]
    fig, axes = plt.subplots(1, 3, figsize=(13, 4), sharey=True)
    for ax, fz in zip(axes, loads):
        ax.plot(a_deg, model_lateral(paper, a, fz) / 1e3, label="paper vehicle (1987 set, scaled)")
        ax.plot(a_deg, model_lateral(tyre, a, fz) / 1e3, label="engineering vehicle (fitted)")
        ax.plot(a_deg, tmeasy_force(np.tan(a), fz, "lat") / 1e3, "--", label="TMeasy data")
        ax.plot(a_deg, pac_lateral(a, fz) / 1e3, ":", label="PAC2002 data")
        ax.plot(a_deg, fiala_lateral(a, fz) / 1e3, "-.", label="Fiala data")
        ax.set_title(f"normal load {fz / 1e3:.1f} kN")
        ax.set_xlabel("slip angle (deg)")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("lateral force (kN)")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out_dir / "tyre_lateral_force.png", dpi=70)
    plt.close(fig)

    fz = np.linspace(2e3, 20e3, 91)
    fig, ax = plt.subplots(figsize=(6, 4))
    per_deg = math.pi / 180 / 1e3
    ax.plot(fz / 1e3, [model_cornering_stiffness(paper, f) * math.pi / 180 / 1e3 for f in fz],
            label="paper vehicle")
    ax.plot(fz / 1e3, [model_cornering_stiffness(tyre, f) * per_deg for f in fz], label="engineering vehicle")
    ax.plot(fz / 1e3, [tmeasy_value(TMEASY["dfy0"], f) * per_deg for f in fz], "--", label="TMeasy data")
    ax.plot(fz / 1e3, [pac_cornering_stiffness(f) * per_deg for f in fz], ":", label="PAC2002 data")
    ax.plot(fz / 1e3, [FIALA["CALPHA"] * per_deg for _ in fz], "-.", label="Fiala data")
    ax.set_xlabel("normal load (kN)")
    ax.set_ylabel("cornering stiffness (kN/deg)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out_dir / "tyre_cornering_stiffness.png", dpi=70)
    plt.close(fig)

    # Step response: a 1 deg slip-angle step at 40 km/h, the lagged force
    # (first-order lag in distance, linear range) against the distance rolled.
    sy, _ = relaxation(tyre)
    v = 40 / 3.6
    x = np.linspace(0, 2.0, 201)
    fig, ax = plt.subplots(figsize=(6, 4))
    for name, t, sig_r, style in (("paper vehicle (no relaxation)", paper, 0.0, "-"),
                                  ("engineering vehicle", tyre, sy, "-")):
        for fzl in (7.2e3, 14.4e3):
            f_ss = float(model_lateral(t, math.radians(1.0), fzl))
            if sig_r == 0.0:
                y = np.where(x > 0, f_ss, 0.0)
                lbl = f"{name}, {fzl / 1e3:.1f} kN"
            else:
                sig = sig_r * model_cornering_stiffness(t, fzl) / model_cornering_stiffness(t, t["tyre.rated_load"])
                y = f_ss * (1 - np.exp(-x / sig))
                lbl = f"{name}, {fzl / 1e3:.1f} kN, sigma {sig:.2f} m"
            ax.plot(x, y / 1e3, style, label=lbl)
    for fzl in (7.2e3, 14.4e3):
        sig = tmeasy_targets(fzl)["ky"] / TMEASY["lateral_stiffness_n_m"]
        f_ss = float(tmeasy_force(math.tan(math.radians(1.0)), fzl, "lat")[()])
        ax.plot(x, f_ss * (1 - np.exp(-x / sig)) / 1e3, "--", label=f"TMeasy, {fzl / 1e3:.1f} kN, sigma {sig:.2f} m")
    ax.set_xlabel(f"distance rolled after the step (m; {v:.1f} m/s: {1000 / v:.0f} ms per m)")
    ax.set_ylabel("lateral force (kN)")
    ax.set_title("1 deg slip-angle step")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out_dir / "tyre_relaxation_step.png", dpi=70)
    plt.close(fig)
    print(f"\nwrote {out_dir}/tyre_lateral_force.png, tyre_cornering_stiffness.png, tyre_relaxation_step.png")


def residual_markdown():
    """The fit's residual against TMeasy as docs/model.md's table ("The fit")."""
    _, rows, _ = fit()
    print("| load kN | K_y kN/rad model / TMeasy | peak mu_y model / TMeasy | K_x kN model / TMeasy "
          "| peak mu_x model / TMeasy |")
    print("|---|---|---|---|---|")
    for r in rows:
        cells = []
        for k, digits, scale in (("ky", 1, 1e-3), ("muy", 3, 1.0), ("kx", 0, 1e-3), ("mux", 3, 1.0)):
            m, d = r[k]
            cells.append(f"{m * scale:.{digits}f} / {d * scale:.{digits}f} ({100 * (m / d - 1):+.1f} %)")
        print(f"| {r['fz'] / 1e3:.2f} | " + " | ".join(cells) + " |")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--plots", metavar="DIR", help="write the tyre figures into DIR")
    ap.add_argument("--markdown", action="store_true", help="print only the residual table of docs/model.md")
    args = ap.parse_args(argv)
    if args.markdown:
        if args.plots:
            ap.error("--markdown prints the table only: no --plots with it")
        residual_markdown()
        return 0
    tyre, *_ = report()
    if args.plots:
        plots(Path(args.plots), tyre)


if __name__ == "__main__":
    sys.exit(main())
