"""The study's outputs: the table (Markdown and CSV), the agreement with the
paper per steering condition and the time series (CSV); the figures are in
study/figures.py, the report page in study/page.py."""

from __future__ import annotations

import csv
import math
import statistics
from collections import OrderedDict
from pathlib import Path

import numpy as np

from avfmu import metrics as M
from avfmu.units import header, parse_header, split_name, user_unit, write_series_csv

from .scenario import AMMUNITION_LABELS
from .simulate import CONDITIONS, CaseResult

#: (metric = paper key, heading, unit a user reads, format in that unit): the paper's three figures
COMPARED = (
    ("peak_abs_yaw_rate_rad_s", "peak yaw rate", "deg/s", "{:.3f}"),
    ("peak_abs_yaw_angle_rad", "peak yaw angle", "deg", "{:.3f}"),
    ("peak_abs_lateral_displacement_m", "peak lateral displacement", "m", "{:.3f}"),
)

def rel_diff(model, paper):
    if paper is None or paper == 0 or model is None or (isinstance(model, float) and math.isnan(model)):
        return None
    return (model - paper) / paper


def shown(key: str, value):
    """VALUE of the metric KEY (SI) in the unit a user reads (avfmu.units);
    None and NaN stay as they are."""
    if value is None:
        return None
    return value * user_unit(M.UNITS[key])[1]


#: table columns that hold names, not numbers: they have no unit
TEXT_COLUMNS = ("case", "steering", "title", "ammunition", "outcome", "outcome_reason")
#: units of the table's columns that are not metrics (values in these units)
OTHER_UNITS = {"speed_kmh": "km/h", "bearing_deg": "deg", "outcome_time_s": "s",
               "peak_abs_steering_wheel_angle_rad": "rad"}


def table_keys() -> list[str]:
    """The keys of a table row, in column order (the same for every row)."""
    keys = ["case", "steering", "title", "speed_kmh", "ammunition", "bearing_deg", "outcome",
            "outcome_time_s", "outcome_reason"]
    for key, *_ in COMPARED:
        keys += [key, f"paper_{key}", f"rel_diff_{key}"]
    keys += [n for n in M.NAMES if n not in keys]
    return keys + ["peak_abs_steering_wheel_angle_rad"]


def _key_unit(key: str) -> str:
    """The unit of a row value (SI, as computed), "bool" or "1"."""
    if key.startswith("rel_diff_"):
        return "1"
    base = key[len("paper_"):] if key.startswith("paper_") else key
    if base in M.BOOLEAN:
        return "bool"
    if base in M.UNITS:
        return M.UNITS[base] or "1"
    return OTHER_UNITS[base]


def table_column(key: str) -> tuple[str, float]:
    """(CSV header cell, factor from the row value to the written one) of
    a table key: names carry no unit, numbers their user unit
    (``peak_abs_yaw_rate [deg/s]``, ``speed [km/h]``, ``rel_diff_... [1]``)."""
    if key in TEXT_COLUMNS:
        return key, 1.0
    unit = _key_unit(key)
    shown_unit, factor = ("bool", 1.0) if unit == "bool" else user_unit(unit)
    return header(split_name(key), shown_unit), factor


def rows(results: list[CaseResult]) -> list[dict]:
    """One dict per case and condition, keys table_keys(), values SI (the
    metrics' units; speed in km/h and bearing in deg as the scenario gives them)."""
    out = []
    for r in results:
        sc, m, o = r.scenario, r.metrics, r.outcome
        row = OrderedDict(case=sc.name, steering=r.condition, title=sc.title, speed_kmh=sc.speed_kmh,
                          ammunition=sc.ammunition, bearing_deg=sc.bearing_deg, outcome=o.kind,
                          outcome_time_s=o.time_s, outcome_reason=o.reason)
        for key, *_ in COMPARED:
            paper = sc.paper.get(key)
            row[key] = m[key]
            row[f"paper_{key}"] = paper
            row[f"rel_diff_{key}"] = rel_diff(m[key], paper)
        for name in M.NAMES:
            if name not in row:
                row[name] = m[name]
        row["peak_abs_steering_wheel_angle_rad"] = (
            r.result.driver_info["peak_abs_steering_wheel_angle_rad"]
            if r.result.driver_info else
            math.radians(max(abs(v) for _, v in sc.steering_wheel_angle_deg)))
        assert list(row) == table_keys()
        out.append(row)
    return out


def _cell(v, factor=1.0):
    if v is None:
        return ""
    if isinstance(v, bool):
        return str(v).lower()
    if isinstance(v, float):
        return "" if math.isnan(v) else repr(float(v * factor))
    if isinstance(v, int) and factor != 1.0:
        return repr(float(v * factor))
    return v


def write_csv(results: list[CaseResult], path: Path) -> None:
    """table.csv: one row per case and condition, every number in the unit
    its header names (avfmu.units), at full precision."""
    rs = rows(results)
    cols = [table_column(k) for k in table_keys()]
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow([h for h, _ in cols])
        for row in rs:
            w.writerow([_cell(v, fac) for v, (_, fac) in zip(row.values(), cols)])


def read_csv(path: Path) -> list[dict]:
    """The rows of a table.csv written by write_csv, keyed as rows() and
    back in its units: numbers as float (shots_fired as int), booleans as
    bool, an empty cell as None, names as str."""
    cols = {table_column(k)[0]: (k, table_column(k)[1]) for k in table_keys()}
    with open(path, newline="") as f:
        reader = csv.reader(f)
        head = next(reader)
        unknown = [h for h in head if h not in cols]
        if unknown:
            raise ValueError(f"{path}: unknown columns {unknown} (not a study table of this version)")
        out = []
        for cells in reader:
            row = OrderedDict()
            for h, cell in zip(head, cells):
                key, factor = cols[h]
                if key in TEXT_COLUMNS:
                    row[key] = cell
                elif cell == "":
                    row[key] = None
                elif parse_header(h)[1] == "bool":
                    row[key] = cell == "true"
                elif key in M.INTEGER:
                    row[key] = int(cell)
                else:
                    row[key] = float(cell) / factor
            out.append(row)
    return out


def _pct(x) -> str:
    return "—" if x is None else f"{x * 100:+.0f} %"


def _outcome_cell(r: CaseResult) -> str:
    o = r.outcome
    if o.kind == "completed":
        return "completed"
    return {"rolled_over": "**rolled over**", "refused": "**refused**", "failed": "**failed**"}[o.kind] + \
        f" at {o.time_s:.3f} s"


def table_cells(results: list[CaseResult]) -> tuple[list[str], list[list[str]]]:
    """(heading, rows of cells) of the summary table, in the units a user
    reads; the outcome cell marks an early end in **bold** (Markdown)."""
    head = ["case", "steering", "outcome"]
    for _, h, unit, _ in COMPARED:
        head += [f"{h} {unit}", "paper", "diff"]
    head += ["peak roll deg", "min normal load kN", "lift-off s"]
    body = []
    for r in results:
        sc, m = r.scenario, r.metrics
        cells = [sc.name, CONDITIONS[r.condition], _outcome_cell(r)]
        for key, _, _, fmt in COMPARED:
            v, p = m[key], sc.paper.get(key)
            cells += ["—" if v is None or math.isnan(v) else fmt.format(shown(key, v)),
                      "—" if p is None else f"{shown(key, p):.3g}", _pct(rel_diff(v, p))]
        roll = m["peak_abs_roll_angle_rad"]
        cells += ["—" if math.isnan(roll) else f"{math.degrees(roll):.1f}",
                  "—" if math.isnan(m["min_normal_load_n"]) else f"{shown('min_normal_load_n', m['min_normal_load_n']):.1f}",
                  "—" if math.isnan(m["lift_off_duration_s"]) else f"{m['lift_off_duration_s']:.3f}"]
        body.append(cells)
    return head, body


def markdown_table(results: list[CaseResult]) -> str:
    head, body = table_cells(results)
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(cells) + " |" for cells in body]
    return "\n".join(lines) + "\n"


# --- agreement with the paper -------------------------------------------------------
def errors(results: list[CaseResult], condition: str) -> list[tuple[str, str, float]]:
    """(case, metric, (model - paper) / paper) for every paper figure of a
    case run to its end under CONDITION."""
    out = []
    for r in results:
        if r.condition != condition or r.outcome.ended_early:
            continue
        for key, *_ in COMPARED:
            d = rel_diff(r.metrics[key], r.scenario.paper.get(key))
            if d is not None:
                out.append((r.scenario.name, key, d))
    return out


def agreement(results: list[CaseResult], condition: str) -> dict | None:
    e = errors(results, condition)
    if not e:
        return None
    a = [abs(d) for _, _, d in e]
    worst = max(e, key=lambda x: abs(x[2]))
    return {"n": len(e), "median_abs_rel_error": statistics.median(a), "worst": worst,
            "within_15": sum(x <= 0.15 for x in a), "within_30": sum(x <= 0.30 for x in a),
            "within_factor_2": sum(0.5 <= 1 + d <= 2.0 for _, _, d in e)}


def _standard(r: CaseResult) -> bool:
    s = r.scenario
    return (s.steering_wheel_angle_deg == [(0.0, 0.0)] and s.road_friction == 1.0
            and s.road_class is None
            and s.fire_times_s == [1.5] and s.duration_s == 5.0 and not r.outcome.ended_early)


def trend_checks(results: list[CaseResult], condition: str) -> list[tuple[str, bool]]:
    """The trends the paper states and physics dictates, for every matched
    pair of cases run to their end under CONDITION with the paper's set-up
    (straight, friction 1, one shot at 1.5 s, 5 s): 75 mm above 57 mm in all
    three figures; a larger peak yaw rate at 90 deg than at 45 deg, and at
    60 km/h than at 40 km/h, for the same round."""
    by = {(r.scenario.speed_kmh, r.scenario.ammunition, r.scenario.bearing_deg): r
          for r in results if r.condition == condition and _standard(r)}
    checks = []
    yr = "peak_abs_yaw_rate_rad_s"
    for (v, a, b), r75 in by.items():
        if a == "75mm" and (v, "57mm", b) in by:
            for key, h, _, _ in COMPARED:
                checks.append((f"{h}: 75 mm > 57 mm at {v:g} km/h, {b:g} deg",
                               r75.metrics[key] > by[(v, "57mm", b)].metrics[key]))
    for (v, a, b), r in by.items():
        if b == 90.0 and (v, a, 45.0) in by:
            checks.append((f"peak yaw rate: 90 deg > 45 deg, {AMMUNITION_LABELS[a]}, {v:g} km/h",
                           r.metrics[yr] > by[(v, a, 45.0)].metrics[yr]))
        if v == 60.0 and (40.0, a, b) in by:
            checks.append((f"peak yaw rate: 60 km/h > 40 km/h, {AMMUNITION_LABELS[a]}, {b:g} deg",
                           r.metrics[yr] > by[(40.0, a, b)].metrics[yr]))
    return checks


NICE = {"peak_abs_yaw_rate_rad_s": "peak yaw rate", "peak_abs_yaw_angle_rad": "peak yaw angle",
        "peak_abs_lateral_displacement_m": "peak lateral displacement"}


def summary_lines(results: list[CaseResult]) -> list[str]:
    """One sentence per steering condition comparing the model with the paper."""
    out = []
    for cond in CONDITIONS:
        runs = [r for r in results if r.condition == cond]
        if not runs:
            continue
        a = agreement(results, cond)
        early = sum(r.outcome.ended_early for r in runs)
        note = f" ({early} case(s) ended early and are left out)" if early else ""
        if a is None:
            if any(r.scenario.paper for r in runs):
                out.append(f"{CONDITIONS[cond]}: no case with the paper's figures ran to its end{note}.")
            else:
                out.append(f"{CONDITIONS[cond]}: no case run has the paper's figures to compare with "
                           f"(no [paper] table){note}.")
            continue
        case, key, d = a["worst"]
        checks = trend_checks(results, cond)
        ok = sum(c for _, c in checks)
        trend = f"; {ok} of {len(checks)} of the paper's trends hold" if checks else ""
        out.append(f"{CONDITIONS[cond]}: over {a['n']} figures, median error {100 * a['median_abs_rel_error']:.0f} %, "
                   f"worst {100 * d:+.0f} % ({NICE[key]}, {case}); {a['within_15']} within 15 %, "
                   f"{a['within_30']} within 30 %, {a['within_factor_2']} within a factor of 2{trend}{note}.")
    if not out:
        out.append("None of the cases run has the paper's figures to compare with (no [paper] table).")
    return out


def summary(results: list[CaseResult]) -> str:
    return " ".join(summary_lines(results))


def write_markdown(results: list[CaseResult], path: Path, lines: list[str]) -> None:
    path.write_text(
        "# Firing study: model (through the FMU) against the paper\n\n"
        "Peaks are max |.| over the 1 ms samples up to the end of the case; diff = (model - paper) / paper. "
        "The paper's lateral displacement is how far the vehicle \"deviates from its initial position\" "
        "(section 4.2), compared with the peak |Y|. Steering: *steering wheel held* is the paper's stated "
        "condition (no driver input); *preview driver* is a single-point preview driver (MacAdam 1981) that "
        "steers back onto the initial path.\n\n"
        + markdown_table(results) + "\n" + "\n".join(f"- {l}" for l in lines) + "\n")


# --- series ---------------------------------------------------------------------------
def write_series(r: CaseResult, path: Path, variables) -> None:
    """One row per communication point, in the units a user reads, named in
    the header (avfmu.units)."""
    write_series_csv(path, r.series, variables)
