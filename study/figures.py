"""The study's figures (PNG), in the units a user reads (avfmu.units: deg,
deg/s, km/h, kN).

- ``overview.png``: every paper figure as model / paper, with the 15 % and
  30 % bands, one panel per vehicle and steering condition;
- per quantity and speed, one panel per steering condition with every case
  as a curve (colour: bearing; line style: calibre); where the paper gives
  the figure, its value is a marker at the right edge in the case's colour,
  shaped by calibre (legend: "paper"), at the sign the case's peak has with
  the wheel held (the paper's condition) in every panel;
- the recoil figure shows the lateral component of the recoil force on the
  hull, -F sin(turret angle) (eq. 16), with the paper's Fig. 13 peaks;
- the X-Y trajectory, a zoom on the first second after the shots (every
  recoil pulse of a burst shaded), the gun's aim (turret angle on the hull
  and the aim error in azimuth and elevation), the wheel lift (when each wheel is off the
  ground) per speed; the wheel loads per case.

A case that ended early ends in an X.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from pathlib import Path

import numpy as np

from avfmu.units import user_unit

from .scenario import BUILTIN_CYCLE_TIME_S
from .simulate import CONDITIONS, CaseResult

#: (quantity, title): the time-series figures, one per speed
FIGURES = (
    ("yaw_rate", "Yaw rate"),
    ("yaw_angle", "Yaw angle"),
    ("lateral_acceleration", "Lateral acceleration"),
    ("lateral_displacement", "Lateral displacement"),
    ("sideslip_angle", "Sideslip angle"),
    ("roll_angle", "Roll angle of the body"),
    ("road_wheel_angle", "Front road-wheel angle"),
    ("recoil_force", "Lateral component of the recoil force on the hull, -F sin(turret angle) (eq. 16)"),
)
#: quantity -> the compared metric whose paper value is marked on its figure
PAPER_MARK = {"yaw_rate": "peak_abs_yaw_rate_rad_s", "yaw_angle": "peak_abs_yaw_angle_rad",
              "lateral_displacement": "peak_abs_lateral_displacement_m"}
#: the paper's peak lateral recoil force, N, by (round, bearing deg): section 4, Fig. 13
#: ("41 kN at 90 deg and 29 kN at 45 deg" for 75 mm, "21 kN at 90 deg and at 45 deg, 15 kN" for 57 mm)
PAPER_RECOIL_LATERAL_N = {("75mm", 90.0): 41e3, ("75mm", 45.0): 29e3, ("57mm", 90.0): 21e3, ("57mm", 45.0): 15e3}
#: (metric, label, marker) of the overview
OVERVIEW = (("peak_abs_yaw_rate_rad_s", "peak yaw rate", "o"), ("peak_abs_yaw_angle_rad", "peak yaw angle", "s"),
            ("peak_abs_lateral_displacement_m", "peak lateral displacement", "^"))
WHEEL_NAMES = {"fl": "front left", "fr": "front right", "rl": "rear left", "rr": "rear right"}
BEARING_COLOURS = {45.0: "tab:blue", 90.0: "tab:red"}
CALIBRE_LINES = {"75mm": "-", "57mm": "--", "custom": ":"}
CALIBRE_MARKERS = {"75mm": "D", "57mm": "o", "custom": "v"}


def vehicle_of(r: CaseResult) -> str:
    """The named vehicle a run used (CaseResult.vehicle), else "default"."""
    return r.vehicle or "default"


def cycle_time_s(sc) -> float:
    """The recoil pulse length (the functional cycle) of the scenario's round, s."""
    if sc.ammunition == "custom":
        return float(sc.custom["cycle_time_s"])
    return BUILTIN_CYCLE_TIME_S[sc.ammunition]


def quantity(r: CaseResult, col: str, variables) -> tuple[np.ndarray, str]:
    """(the series of COL in the unit a user reads, that unit). recoil_force
    is its lateral component on the hull, -F sin(turret angle), eq. 16."""
    s = r.series
    if col == "recoil_force":
        si, unit = -np.asarray(s["recoil_force"]) * np.sin(np.asarray(s["turret_angle"])), "N"
    else:
        si, unit = np.asarray(s[col], dtype=float), variables[col].unit
    shown, f = user_unit(unit)
    return si * f, shown


def paper_value(r: CaseResult, col: str):
    """The paper's peak magnitude for COL in this case, SI, or None."""
    sc = r.scenario
    if col == "recoil_force":
        return PAPER_RECOIL_LATERAL_N.get((sc.ammunition, float(sc.bearing_deg)))
    key = PAPER_MARK.get(col)
    return sc.paper.get(key) if key else None


def _style(sc, i):
    """Colour by bearing, line style by calibre, as the paper's four curves."""
    return dict(color=BEARING_COLOURS.get(float(sc.bearing_deg), f"C{(i + 2) % 10}"),
                linestyle=CALIBRE_LINES[sc.ammunition])


def _labels(rs) -> dict:
    short = {r.scenario.name: f"{r.scenario.ammunition_label}, {r.scenario.bearing_deg:g} deg" for r in rs}
    if len(set(short.values())) < len(short):
        return {r.scenario.name: r.scenario.title for r in rs}
    return short


def _label(r: CaseResult, labels: dict) -> str:
    lab = labels[r.scenario.name]
    o = r.outcome
    if o.ended_early:
        lab += f" ({o.kind.replace('_', ' ')} at {o.time_s:.2f} s)"
    return lab


def _mark_end(ax, r, x, y, style):
    if r.outcome.ended_early and len(x):
        ax.plot([x[-1]], [y[-1]], marker="X", markersize=9, color=style["color"], linestyle="none")


def _peak_sign(y) -> float:
    return 1.0 if len(y) == 0 or y[int(np.argmax(np.abs(y)))] >= 0 else -1.0


def paper_signs(results, variables) -> dict:
    """{(case, quantity): sign} of each case's peak under the held condition
    (the paper's), else its first condition: the paper gives magnitudes,
    drawn at this one sign in every panel."""
    out = {}
    for r in sorted(results, key=lambda r: r.condition != "held"):
        for col, _ in FIGURES:
            out.setdefault((r.scenario.name, col), _peak_sign(quantity(r, col, variables)[0]))
    return out


def _figure_legend(fig, ax, calibres=()):
    """One legend for the figure, below its panels (the curves of AX, then
    a "paper" entry per calibre), so that it hides no curve or marker."""
    from matplotlib.lines import Line2D
    handles, labels = ax.get_legend_handles_labels()
    for a in calibres:
        handles.append(Line2D([], [], marker=CALIBRE_MARKERS[a], color="0.3", markeredgecolor="k", linestyle="none"))
        labels.append(f"paper, {a.replace('mm', ' mm')} (colour: bearing)")
    if handles:
        fig.legend(handles, labels, loc="lower center", ncol=min(len(handles), 4), fontsize="small", frameon=False)
    return max(1, math.ceil(len(handles) / 4))


def _tight(fig, legend_rows: int, height_in: float):
    fig.tight_layout(rect=(0, min(0.45, (0.1 + 0.22 * legend_rows) / height_in), 1, 1))


def overview(results: list[CaseResult], path: Path, dpi: int = 100) -> Path | None:
    """Every paper figure as model / paper, with the 15 % and 30 % bands,
    one panel per vehicle and steering condition; None without paper figures."""
    import matplotlib.pyplot as plt
    panels = OrderedDict()
    for r in results:
        if any(r.scenario.paper.get(k) for k, *_ in OVERVIEW):
            panels.setdefault((vehicle_of(r), r.condition), []).append(r)
    if not panels:
        return None
    fig, axes = plt.subplots(len(panels), 1, figsize=(10, 2.9 * len(panels) + 0.6), squeeze=False)
    for ax, ((vehicle, cond), rs) in zip(axes[:, 0], panels.items()):
        ax.axhspan(0.7, 1.3, color="tab:green", alpha=0.12, linewidth=0, label="within 30 %")
        ax.axhspan(0.85, 1.15, color="tab:green", alpha=0.25, linewidth=0, label="within 15 %")
        ax.axhline(1.0, color="k", linewidth=0.8)
        names = list(OrderedDict.fromkeys(r.scenario.name for r in rs))
        for j, (key, label, marker) in enumerate(OVERVIEW):
            xs, ys, early = [], [], []
            for r in rs:
                p = r.scenario.paper.get(key)
                v = r.metrics.get(key)
                if not p or v is None or math.isnan(v):
                    continue
                xs.append(names.index(r.scenario.name) + (j - 1) * 0.22)
                ys.append(v / p)
                early.append(r.outcome.ended_early)
            ax.plot(xs, ys, marker=marker, linestyle="none", color=f"C{j}", label=label, markersize=6)
            for x, y, e in zip(xs, ys, early):
                if e:
                    ax.plot([x], [y], marker="x", color="k", markersize=9, linestyle="none")
        titles = {r.scenario.name: r.scenario.title.replace(", ", "\n", 1) for r in rs}
        ax.set_xticks(range(len(names)), [titles[n] for n in names], fontsize=8)
        ax.set_ylabel("model / paper")
        ax.set_ylim(bottom=0)
        ax.set_title(f"vehicle: {vehicle}, {CONDITIONS[cond]}", fontsize=10)
        ax.grid(True, axis="y", alpha=0.3)
    fig.suptitle("Model / paper for each of the paper's figures (green: within 15 % and 30 %; x: ended early)",
                 fontsize=10)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=5, fontsize="small", frameon=False)
    _tight(fig, 1, fig.get_figheight())
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path


def figures(results: list[CaseResult], out: Path, variables, dpi: int = 100) -> list[Path]:
    """Every figure of the study into OUT; the paths written, the overview first."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    groups: OrderedDict[float, list[CaseResult]] = OrderedDict()
    for r in results:
        groups.setdefault(r.scenario.speed_kmh, []).append(r)
    conds = [c for c in CONDITIONS if any(r.condition == c for r in results)]
    signs = paper_signs(results, variables)
    written = []
    ov = overview(results, out / "overview.png", dpi)
    if ov is not None:
        written.append(ov)

    def save(fig, name):
        p = out / name
        fig.savefig(p, dpi=dpi)
        plt.close(fig)
        written.append(p)

    def panels(n_rows=1, height=4.2):
        return plt.subplots(n_rows, len(conds), figsize=(6.0 * len(conds), height * n_rows), sharey="row",
                            squeeze=False)

    for speed, rs in groups.items():
        labels = _labels(rs)
        shots = sorted({t for r in rs for t in r.scenario.fire_times_s})
        for col, title in FIGURES:
            fig, axes = panels()
            calibres, unit = [], ""
            for ax, cond in zip(axes[0], conds):
                for i, r in enumerate(x for x in rs if x.condition == cond):
                    st = _style(r.scenario, i)
                    t = r.series["time"]
                    y, unit = quantity(r, col, variables)
                    ax.plot(t, y, label=_label(r, labels), linewidth=1.2, **st)
                    _mark_end(ax, r, t, y, st)
                    p = paper_value(r, col)
                    if p is not None:
                        f = user_unit("N" if col == "recoil_force" else variables[col].unit)[1]
                        level = signs[(r.scenario.name, col)] * p * f
                        ax.plot([r.scenario.duration_s], [level], marker=CALIBRE_MARKERS[r.scenario.ammunition],
                                markersize=7, color=st["color"], markeredgecolor="k", linestyle="none",
                                clip_on=False, zorder=5)
                        ax.axhline(level, color=st["color"], linewidth=0.6, linestyle=(0, (1, 3)), alpha=0.8)
                        if r.scenario.ammunition not in calibres:
                            calibres.append(r.scenario.ammunition)
                for tf in shots:
                    ax.axvline(tf, color="0.6", linewidth=0.8, linestyle=":")
                ax.set_title(f"{CONDITIONS[cond]}")
                ax.set_xlabel("time t [s]")
                ax.grid(True, alpha=0.3)
            name = "lateral recoil force" if col == "recoil_force" else col.replace("_", " ")
            axes[0][0].set_ylabel(f"{name} [{unit}]")
            marks = "markers at the right edge: the paper's peak; " if calibres else ""
            fig.suptitle(f"{title}, {speed:g} km/h ({marks}dotted vertical: shot; X: ended early)", fontsize=10)
            _tight(fig, _figure_legend(fig, axes[0][0], calibres), fig.get_figheight())
            save(fig, f"{col}_{speed:g}kmh.png")

        # trajectory
        fig, axes = panels()
        for ax, cond in zip(axes[0], conds):
            for i, r in enumerate(x for x in rs if x.condition == cond):
                st = _style(r.scenario, i)
                x, y = r.series["longitudinal_position"], r.series["lateral_displacement"]
                ax.plot(x, y, label=_label(r, labels), linewidth=1.2, **st)
                _mark_end(ax, r, x, y, st)
                for tf in r.scenario.fire_times_s:
                    k = min(int(round(tf / r.scenario.step_s)), len(x) - 1)
                    ax.plot([x[k]], [y[k]], marker="o", markersize=4, color=st["color"])
            ax.set_title(CONDITIONS[cond])
            ax.set_xlabel("X, along the initial path [m]")
            ax.grid(True, alpha=0.3)
        axes[0][0].set_ylabel("Y, lateral displacement [m] (+ left)")
        fig.suptitle(f"Trajectory of the centre of gravity, {speed:g} km/h (dot: shot; X: ended early)", fontsize=10)
        _tight(fig, _figure_legend(fig, axes[0][0]), fig.get_figheight())
        save(fig, f"trajectory_{speed:g}kmh.png")

        if shots:
            _zoom(rs, conds, shots, labels, speed, variables, save, plt)
        _gun_aim(rs, conds, labels, speed, panels, save)
        _wheel_lift(rs, conds, speed, panels, save)

    _wheel_loads(results, variables, save, plt)
    return written


def pulse_spans(rs) -> list[tuple[float, float]]:
    """(start, end) of every recoil pulse of the runs, s: one per shot, each
    one functional cycle of its round long."""
    return sorted({(tf, tf + cycle_time_s(r.scenario)) for r in rs for tf in r.scenario.fire_times_s})


def _zoom(rs, conds, shots, labels, speed, variables, save, plt):
    """The first second after the shots, every recoil pulse shaded."""
    t0, t1 = shots[0], shots[-1] + 1.0
    pulses = pulse_spans(rs)
    cols = ("yaw_rate", "roll_angle", "lateral_acceleration", "road_wheel_angle")
    for cond in conds:
        fig, axes = plt.subplots(2, 2, figsize=(10, 6.4), sharex=True)
        for ax, col in zip(axes.flat, cols):
            unit = ""
            for i, r in enumerate(x for x in rs if x.condition == cond):
                st = _style(r.scenario, i)
                t = r.series["time"]
                y, unit = quantity(r, col, variables)
                w = (t >= t0 - 0.05) & (t <= t1)
                ax.plot(t[w], y[w], label=_label(r, labels), linewidth=1.2, **st)
            for a, b in pulses:
                ax.axvspan(a, b, color="0.88", zorder=0, linewidth=0)
            ax.set_ylabel(f"{col.replace('_', ' ')} [{unit}]")
            ax.grid(True, alpha=0.3)
        for ax in axes[-1]:
            ax.set_xlabel("time t [s]")
        when = f"the shot at {t0:g} s" if len(shots) == 1 else f"the shots at {', '.join(f'{t:g}' for t in shots)} s"
        fig.suptitle(f"First second after {when}, {speed:g} km/h, {CONDITIONS[cond]} "
                     f"(grey: each recoil pulse, one functional cycle long)", fontsize=10)
        _tight(fig, _figure_legend(fig, axes[0][0]), fig.get_figheight())
        save(fig, f"zoom_{speed:g}kmh_{cond}.png")


def _gun_aim(rs, conds, labels, speed, panels, save):
    """Where the gun points: the turret angle on the hull (against the
    commanded bearing), and the FMU's aim error in azimuth and in elevation
    against the commanded line of fire (the bearing laid from the initial
    heading, level: docs/model.md, "Gun aim"): the shot's yaw carries the
    barrel off the line in azimuth, the hull's roll and pitch tilt it."""
    fig, axes = panels(3, 3.2)
    for j, cond in enumerate(conds):
        top, middle, bottom = axes[0][j], axes[1][j], axes[2][j]
        for i, r in enumerate(x for x in rs if x.condition == cond):
            st = _style(r.scenario, i)
            t = r.series["time"]
            turret = np.degrees(np.asarray(r.series["turret_angle"]))
            top.plot(t, turret, label=_label(r, labels), linewidth=1.2, **st)
            top.axhline(r.scenario.bearing_deg, color=st["color"], linewidth=0.6, linestyle=(0, (1, 3)))
            for ax, name in ((middle, "aim_error_azimuth"), (bottom, "aim_error_elevation")):
                err = np.degrees(np.asarray(r.series[name]))
                ax.plot(t, err, linewidth=1.2, **st)
                _mark_end(ax, r, t, err, st)
        top.set_title(CONDITIONS[cond])
        bottom.set_xlabel("time t [s]")
        for ax in (top, middle, bottom):
            ax.grid(True, alpha=0.3)
    axes[0][0].set_ylabel("turret angle on the hull [deg]")
    axes[1][0].set_ylabel("aim error, azimuth [deg]\n(+ left of the line)")
    axes[2][0].set_ylabel("aim error, elevation [deg]\n(+ above the line)")
    fig.suptitle(f"Gun aim, {speed:g} km/h (top, dotted: the commanded bearing; error against the commanded "
                 f"line of fire, laid from the initial heading, level; X: ended early)", fontsize=10)
    _tight(fig, _figure_legend(fig, axes[0][0]), fig.get_figheight())
    save(fig, f"gun_aim_{speed:g}kmh.png")


def _wheel_lift(rs, conds, speed, panels, save):
    """When each wheel is off the ground (its normal load zero), per case:
    one bar per wheel."""
    n_cases = len({r.scenario.name for r in rs})
    fig, axes = panels(1, 0.5 + 0.75 * n_cases)
    for ax, cond in zip(axes[0], conds):
        ticks, names = [], []
        runs = [x for x in rs if x.condition == cond]
        for i, r in enumerate(runs):
            st = _style(r.scenario, i)
            t = np.asarray(r.series["time"])
            dt = r.scenario.step_s
            for k, w in enumerate(WHEEL_NAMES):
                row = (len(runs) - 1 - i) * 5 + (3 - k)
                off = np.asarray(r.series[f"normal_load_{w}"]) <= 0.0
                spans = _runs(t, off, dt)
                ax.broken_barh(spans, (row - 0.4, 0.8), color=st["color"], alpha=0.85)
                ticks.append(row)
                names.append(f"{r.scenario.ammunition_label}, {r.scenario.bearing_deg:g} deg: {w}")
            if r.outcome.ended_early:
                ax.plot([r.outcome.time_s], [(len(runs) - 1 - i) * 5 + 1.5], marker="X", color="k",
                        markersize=9, linestyle="none")
        ax.set_yticks(ticks, names, fontsize=6)
        ax.set_xlim(0, max(r.scenario.duration_s for r in rs))
        ax.set_xlabel("time t [s]")
        ax.set_title(CONDITIONS[cond])
        ax.grid(True, axis="x", alpha=0.3)
    fig.suptitle(f"Wheel lift, {speed:g} km/h: bars where a wheel is off the ground (normal load zero); "
                 f"fl, fr, rl, rr = front/rear left/right", fontsize=10)
    fig.tight_layout()
    save(fig, f"wheel_lift_{speed:g}kmh.png")


def _runs(t, mask, dt) -> list[tuple[float, float]]:
    """(start, length) of each run of True samples, each sample covering the
    step that ends at it."""
    out, start = [], None
    for ti, m in zip(t, mask):
        if m and start is None:
            start = ti - dt
        elif not m and start is not None:
            out.append((start, ti - dt - start))
            start = None
    if start is not None:
        out.append((start, t[-1] - start))
    return out


def _wheel_loads(results, variables, save, plt):
    """The four tyre loads, one figure per case with its conditions."""
    by_case: OrderedDict[str, list[CaseResult]] = OrderedDict()
    for r in results:
        by_case.setdefault(r.scenario.name, []).append(r)
    unit, f = user_unit(variables["normal_load_fl"].unit)
    for name, rs in by_case.items():
        fig, axes = plt.subplots(1, len(rs), figsize=(6.0 * len(rs), 4.0), sharey=True, squeeze=False)
        for ax, r in zip(axes[0], rs):
            t = r.series["time"]
            for j, w in enumerate(WHEEL_NAMES):
                ax.plot(t, np.asarray(r.series[f"normal_load_{w}"]) * f, label=WHEEL_NAMES[w], color=f"C{j}",
                        linewidth=1.1)
            lifted = np.asarray(r.series["wheel_lift_off"], dtype=bool)
            if lifted.any():
                ax.fill_between(t, 0, 1, where=lifted, transform=ax.get_xaxis_transform(), color="tab:red",
                                alpha=0.15, linewidth=0, label="a wheel off the ground")
            if r.outcome.ended_early:
                ax.axvline(r.outcome.time_s, color="k", linewidth=1.0, linestyle="--",
                           label=f"{r.outcome.kind.replace('_', ' ')} at {r.outcome.time_s:.2f} s")
            ax.set_title(f"{r.scenario.title}, {CONDITIONS[r.condition]}", fontsize=10)
            ax.set_xlabel("time t [s]")
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize="small")
        axes[0][0].set_ylabel(f"tyre normal load [{unit}]")
        fig.tight_layout()
        save(fig, f"wheel_loads_{name}.png")
