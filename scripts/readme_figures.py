#!/usr/bin/env python3
"""The figures of the README and the docs, from the commands that print them.

Two kinds of generated text live in the Markdown files of DOCUMENTS:

- an example: ``<!-- example: NAME -->`` before a fenced ``python`` block,
  followed by a fenced ``text`` block that is exactly what the code prints
  when run as printed (from the repository root, with the FMU built);
- a printed region: ``<!-- printed-by: COMMAND -->`` ... ``<!-- end
  printed-by -->``, whose lines are exactly what COMMAND prints (run from the
  repository root; a leading ``python`` is this interpreter). Options follow
  the command, each after `` ; ``: ``lines "FIRST" .. "LAST"`` keeps only the
  printed lines from the first starting with FIRST to the next starting with
  LAST; ``fenced`` puts them in a ``text`` code block; ``slow`` marks a
  region whose figures come from an expensive run (the study, the
  manoeuvres, the calibration, the benchmarks): its command is
  ``python scripts/readme_figures.py cached FILE`` and prints the output that
  ``scripts/regenerate_figures.sh`` saved from that run, so only ``--slow``
  (which the script passes) regenerates or checks it.

``--check`` runs everything and fails (exit 1, with a diff) where a document
differs from what its command prints; ``--write`` rewrites the documents;
``--figure`` draws ``docs/figures/readme_overview.png`` (the README's figure).
``headline`` and ``io-table`` print the README's headline result and its
table of inputs and outputs (both from the built FMU); ``cached FILE``
prints a saved output (``out/figures/``) or says which run makes it;
``study-table`` and ``study-summary`` print docs/validation.md's table of
the study and of its summary lines from the study's saved ``table.csv`` and
``table.md``, ``study-vehicles`` its table of each vehicle against the
paper (from the saved ``vehicles.md``), ``study-road`` docs/model.md's
table of the road case.
After a change of the physics run ``scripts/regenerate_figures.sh`` (every
figure, docs/architecture.md says what each step regenerates); after a
change of the variable table or of an example, ``--write``.
"""

from __future__ import annotations

import argparse
import difflib
import functools
import math
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

#: the documents whose examples and printed regions are generated
DOCUMENTS = ("README.md", "examples/control/README.md", "docs/control.md", "docs/model.md",
             "docs/validation.md", "docs/manoeuvres.md", "docs/hardening.md")
#: where scripts/regenerate_figures.sh saves what the expensive runs print
CACHE = ROOT / "out" / "figures"
FIGURE = ROOT / "docs" / "figures" / "readme_overview.png"

_LINES = r"(?:(?!```).*\n)*?"      # whole lines, none a fence
EXAMPLE = re.compile(r"<!-- example: (?P<name>[\w-]+) -->\n```python\n(?P<code>" + _LINES + r")```\n"
                     r"(?P<between>" + _LINES + r")```text\n(?P<out>" + _LINES + r")```\n")
PRINTED = re.compile(r"(?P<head><!-- printed-by: (?P<directive>.*?) -->\n)(?P<body>(?:.*\n)*?)"
                     r"(?P<tail><!-- end printed-by -->)")
LINES = re.compile(r'^lines "(?P<first>[^"]*)" \.\. "(?P<last>[^"]*)"$')


class CommandFailed(RuntimeError):
    pass


def _run(argv: list[str], code: str | None = None) -> str:
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]),
               MPLBACKEND="Agg")
    p = subprocess.run(argv, cwd=ROOT, input=code, capture_output=True, text=True, env=env)
    if p.returncode != 0:
        raise CommandFailed(f"{' '.join(argv)} exited {p.returncode}:\n{p.stdout}{p.stderr}")
    return p.stdout


def run_example(code: str) -> str:
    """What the example prints, run as printed."""
    return _run([sys.executable, "-"], code)


@functools.lru_cache(maxsize=None)
def _printed(cmd: str) -> str:
    """What CMD prints (once per process: two documents may show one command)."""
    argv = shlex.split(cmd)
    if argv[0] == "python":
        argv[0] = sys.executable
    return _run(_without_cargo(argv))


def _without_cargo(argv: list[str]) -> list[str]:
    """`cargo run --release --example NAME -- ARGS` as the built example
    itself (tests/python/cargo_binaries.py: under ./run-tests it exists and a
    cargo call would wait for the lock of the other steps' builds), any
    other command as it is."""
    head = [a for a in argv[:argv.index("--")] if a != "--quiet"] if "--" in argv else \
        [a for a in argv if a != "--quiet"]
    if len(head) != 5 or head[:4] != ["cargo", "run", "--release", "--example"]:
        return argv
    sys.path.insert(0, str(ROOT / "tests" / "python"))
    import cargo_binaries
    rest = argv[argv.index("--") + 1:] if "--" in argv else []
    return [str(cargo_binaries.binary(head[4]))] + rest


def run_printed(cmd: str, first: str | None, last: str | None) -> str:
    out = _printed(cmd)
    if first is None:
        return out
    lines = out.splitlines(keepends=True)
    try:
        i = next(k for k, s in enumerate(lines) if s.startswith(first))
        j = next(k for k in range(i, len(lines)) if lines[k].startswith(last))
    except StopIteration:
        raise CommandFailed(f"{cmd}: no printed lines from {first!r} to {last!r} in:\n{out}") from None
    return "".join(lines[i:j + 1])


def regenerate(text: str, slow: bool = False) -> str:
    """TEXT with every example's output and every printed region as printed
    now; the regions marked ``slow`` only with SLOW (they read the saved
    output of an expensive run), else as they stand."""
    def example(m):
        out = run_example(m["code"])
        return m[0][:m.start("out") - m.start()] + out + "```\n"
    text = EXAMPLE.sub(example, text)

    def printed(m):
        cmd, *options = m["directive"].split(" ; ")
        first = last = None
        fenced = is_slow = False
        for o in options:
            if o == "fenced":
                fenced = True
            elif o == "slow":
                is_slow = True
            elif (lm := LINES.match(o)):
                first, last = lm["first"], lm["last"]
            else:
                raise CommandFailed(f"printed-by: unknown option {o!r} in {m['directive']!r}")
        if is_slow and not slow:
            return m[0]
        out = run_printed(cmd, first, last)
        return m["head"] + ("```text\n" + out + "```\n" if fenced else out) + m["tail"]
    return PRINTED.sub(printed, text)


def regions(text: str) -> list[tuple[str, list[str]]]:
    """(command, options) of every printed region of TEXT."""
    return [(d.split(" ; ")[0], d.split(" ; ")[1:]) for d in (m["directive"] for m in PRINTED.finditer(text))]


def cached(name: str) -> None:
    """Print out/figures/NAME ($FIGURES_CACHE/NAME), the saved output of an
    expensive run."""
    path = Path(os.environ.get("FIGURES_CACHE", CACHE)) / name
    if not path.is_file():
        print(f"readme_figures: {path} is missing: scripts/regenerate_figures.sh "
              f"saves it from the run that prints it", file=sys.stderr)
        sys.exit(1)
    sys.stdout.write(path.read_text())


def examples(text: str) -> dict[str, tuple[str, str]]:
    """name -> (code, stated output) of the examples in TEXT."""
    return {m["name"]: (m["code"], m["out"]) for m in EXAMPLE.finditer(text)}


# --- the README's headline and its table of inputs and outputs -------------

PAPER_KEYS = (("peak_abs_yaw_rate_rad_s", "peak yaw rate"), ("peak_abs_yaw_angle_rad", "peak yaw angle"),
              ("peak_abs_lateral_displacement_m", "peak lateral displacement"))


def headline() -> None:
    from avfmu.instance import Fmu
    from study.cli import builtin_scenarios
    from study.scenario import load
    from study.simulate import Runner

    fmu = Fmu(None)
    runner = Runner(fmu)
    try:
        results = {}
        for f in builtin_scenarios():
            sc = load(f)
            results[sc.name] = (sc, runner.run(sc, "held", sc.start_values(fmu.vars)).metrics)
    finally:
        runner.close()
        fmu.close()
    errors = {key: sorted(abs(m[key] - sc.paper[key]) / sc.paper[key] for sc, m in results.values())
              for key, _ in PAPER_KEYS}

    def median(xs):
        n = len(xs)
        return xs[n // 2] if n % 2 else (xs[n // 2 - 1] + xs[n // 2]) / 2

    print(f"Against the paper's eight firing cases (40 and 60 km/h, 57 and 75 mm, turret at 45 and 90 deg, "
          f"steering wheel held), the model's median and worst differences are:")
    print()
    print("| figure | median | worst | within 15 % | within 30 % |")
    print("|---|---|---|---|---|")
    for key, label in PAPER_KEYS:
        e = errors[key]
        print(f"| {label} | {100 * median(e):.0f} % | {100 * e[-1]:.0f} % | "
              f"{sum(x <= 0.15 for x in e)} of {len(e)} | {sum(x <= 0.30 for x in e)} of {len(e)} |")
    print()
    _, m = results["60kmh-75mm-90deg"]
    _, m45 = results["60kmh-75mm-45deg"]
    _, m57 = results["60kmh-57mm-90deg"]
    print(f"One 75 mm round fired broadside (turret at 90 deg, to the left) at 60 km/h, steering wheel held, "
          f"yaws the hull at up to {math.degrees(m['peak_abs_yaw_rate_rad_s']):.1f} deg/s, rolls it "
          f"{math.degrees(m['peak_abs_roll_angle_rad']):.1f} deg, lifts a wheel off the ground for "
          f"{m['lift_off_duration_s']:.2f} s in all and leaves it "
          f"{m['peak_abs_lateral_displacement_m']:.2f} m off its path at 5 s; fired at 45 deg the same round "
          f"gives {math.degrees(m45['peak_abs_yaw_rate_rad_s']):.1f} deg/s, a 57 mm round broadside "
          f"{math.degrees(m57['peak_abs_yaw_rate_rad_s']):.1f} deg/s.")


WHEELS = ("fl", "fr", "rl", "rr")
#: positive direction by name (ISO 8855, docs/model.md section 1), first match wins
SIGNS = (("peak_abs", "-"), ("sideslip", "velocity left of the heading"), ("slip_angle", "sliding left"),
         ("slip_ratio", "driving"), ("yaw", "turning left"), ("roll", "right side down"), ("pitch", "nose down"),
         ("turret", "left of ahead"), ("steering_wheel_angle", "turned left"), ("road_wheel", "steered left"),
         ("afs_", "steered left"), ("steering_wheel", "turning it left"), ("lateral", "left"),
         ("longitudinal", "forward"), ("heave", "up"), ("drive_torque", "driving"))


def positive(name: str, unit: str | None) -> str:
    if not unit or unit == "1" and "slip" not in name:
        return "-"
    return next((text for key, text in SIGNS if key in name), "-")


def io_table() -> None:
    from avfmu.variables import ModelVariables
    from avfmu.locate import require_fmu

    mv = ModelVariables.of(require_fmu())
    print("| name | causality | type | unit (display) | positive | start | description |")
    print("|---|---|---|---|---|---|---|")
    done = set()
    for v in mv.by_name.values():
        if v.causality not in ("input", "output") or v.name in done:
            continue
        name, desc = v.name, v.description
        stem, _, wheel = v.name.rpartition("_")
        if wheel in WHEELS and all(f"{stem}_{w}" in mv.by_name for w in WHEELS):
            done.update(f"{stem}_{w}" for w in WHEELS)
            name = f"{stem}_fl, _fr, _rl, _rr"
            desc = re.sub(r",? (?:on the )?(?:front|rear)[ -](?:left|right)(?: wheel)?", "", desc, count=1)
            desc += " (one per wheel: front left, front right, rear left, rear right)"
        unit = v.unit or "-"
        if v.display_unit:
            unit += f" ({v.display_unit})"
        start = "-" if v.start is None else _start(v)
        print(f"| `{name}` | {v.causality} | {v.type} | {unit} | {positive(v.name, v.unit)} | {start} | "
              f"{desc.replace('|', chr(92) + '|')} |")


def _start(v) -> str:
    if v.type != "Real" or v.display_unit is None:
        return str(v.start).lower() if isinstance(v.start, bool) else f"{v.start:g}"
    return f"{v.start * v.display_factor + v.display_offset:g} {v.display_unit}"


# --- docs/validation.md's table, from the study's table.csv -------------------

def _saved_rows(name: str) -> list[dict]:
    """The rows of a table.csv of the study that scripts/regenerate_figures.sh
    saved in out/figures/ ($FIGURES_CACHE)."""
    import csv
    import io

    path = Path(os.environ.get("FIGURES_CACHE", CACHE)) / name
    if not path.is_file():
        print(f"readme_figures: {path} is missing: scripts/regenerate_figures.sh saves it from "
              f"python -m study", file=sys.stderr)
        sys.exit(1)
    return list(csv.DictReader(io.StringIO(path.read_text())))


def _num(text: str) -> float:
    return float(text) if text not in ("", "nan") else math.nan


#: (saved vehicles.md, the label of its rows: None for the vehicle's own name)
VEHICLE_SUMMARIES = (("study/vehicles.md", None), ("study-no-relaxation/vehicles.md", "engineering without relaxation"))


def study_vehicles() -> None:
    """docs/validation.md's table of each vehicle against the paper, from the
    vehicles.md of the study and of the engineering vehicle's run without
    relaxation that scripts/regenerate_figures.sh saved in out/figures/."""
    print("| vehicle | steering | median error | worst | within 15 % | within 30 % | paper's trends that hold |")
    print("|---|---|---|---|---|---|---|")
    for name, label in VEHICLE_SUMMARIES:
        path = Path(os.environ.get("FIGURES_CACHE", CACHE)) / name
        if not path.is_file():
            print(f"readme_figures: {path} is missing: scripts/regenerate_figures.sh saves it from "
                  f"python -m study", file=sys.stderr)
            sys.exit(1)
        vehicle = None
        for line in path.read_text().splitlines():
            if line.startswith("## "):
                vehicle = line[3:].split(" (")[0]
            elif (m := SUMMARY_LINE.match(line)) and vehicle is not None:
                c = CASE_NAME.match(m["case"])
                case = f"{c['speed']} km/h {c['round']} mm {c['bearing']} deg" if c else m["case"]
                steering = "held" if m["cond"] == "steering wheel held" else m["cond"]
                print(f"| {label or vehicle} | {steering} | {m['median']} | {m['worst']} ({m['what']}, {case}) "
                      f"| {m['w15']} of {m['n']} | {m['w30']} of {m['n']} | {m['trends'] or '-'} |")


def study_road(name: str = "road/table.csv") -> None:
    """docs/model.md's table of the paper's case 2 on a flat and on a class C
    road (section "Ground"), from the study's saved table.csv, in the
    study's display units."""
    print("| case (the scenario's title), steering wheel held | peak yaw rate, deg/s | peak yaw angle, deg "
          "| peak lateral displacement, m | peak roll, deg | lift-off, s |")
    print("|---|---|---|---|---|---|")
    for r in _saved_rows(name):
        v = [_num(r[k]) for k in ("peak_abs_yaw_rate [deg/s]", "peak_abs_yaw_angle [deg]",
                                  "peak_abs_lateral_displacement [m]", "peak_abs_roll_angle [deg]",
                                  "lift_off_duration [s]")]
        print(f"| {r['title']} | {v[0]:.3f} | {v[1]:.3f} | {v[2]:.3f} | {v[3]:.1f} | {v[4]:.3f} |")


def study_table(name: str = "study/table.csv") -> None:
    """docs/validation.md's table of the study (python -m study), in SI units
    (rad/s, rad, m, N), from the table.csv scripts/regenerate_figures.sh
    saved in out/figures/ (the study's own table.md is in display units)."""
    from study.simulate import CONDITIONS

    rows = _saved_rows(name)
    print("| case | steering | outcome | peak yaw rate rad/s | paper | diff | peak yaw angle rad | paper | diff "
          "| peak lateral displacement m | paper | diff | peak roll deg | min normal load N | lift-off s |")
    print("|" + "---|" * 15)

    num = _num
    for r in rows:
        outcome = r["outcome"] if r["outcome"] == "completed" else \
            f"**{r['outcome'].replace('_', ' ')}** at {num(r['outcome_time [s]']):.3f} s"
        cells = [r["case"], CONDITIONS.get(r["steering"], r["steering"]), outcome]
        for key, to_si, digits in (("peak_abs_yaw_rate [deg/s]", math.radians, 4),
                                   ("peak_abs_yaw_angle [deg]", math.radians, 4),
                                   ("peak_abs_lateral_displacement [m]", float, 3)):
            stem = key.split(" ")[0]
            v, paper = num(r[key]), num(r[f"paper_{key}"])
            diff = num(r[f"rel_diff_{stem} [1]"])
            cells += ["—" if math.isnan(v) else f"{to_si(v):.{digits}f}",
                      "—" if math.isnan(paper) else f"{to_si(paper):.3g}",
                      "—" if math.isnan(diff) else f"{100 * diff:+.0f} %"]
        roll, load, lift = (num(r[k]) for k in ("peak_abs_roll_angle [deg]", "min_normal_load [kN]",
                                                 "lift_off_duration [s]"))
        cells += ["—" if math.isnan(roll) else f"{roll:.1f}", "—" if math.isnan(load) else f"{1e3 * load:.0f}",
                  "—" if math.isnan(lift) else f"{lift:.3f}"]
        print("| " + " | ".join(cells) + " |")


SUMMARY_LINE = re.compile(
    r"^- (?P<cond>[^:]+): over (?P<n>\d+) figures, median error (?P<median>\d+ %), worst (?P<worst>[+-]\d+ %) "
    r"\((?P<what>[^,]+), (?P<case>[^)]+)\); (?P<w15>\d+) within 15 %, (?P<w30>\d+) within 30 %, "
    r"(?P<w2>\d+) within a factor of 2(?:; (?P<trends>\d+ of \d+) of the paper's trends hold)?")
CASE_NAME = re.compile(r"^(?P<speed>\d+)kmh-(?P<round>\d+)mm-(?P<bearing>\d+)deg$")


def study_summary(name: str = "study/table.md") -> None:
    """docs/validation.md's table of the study's summary lines (one per
    steering condition), from the table.md scripts/regenerate_figures.sh
    saved in out/figures/."""
    path = Path(os.environ.get("FIGURES_CACHE", CACHE)) / name
    if not path.is_file():
        print(f"readme_figures: {path} is missing: scripts/regenerate_figures.sh saves it from "
              f"python -m study", file=sys.stderr)
        sys.exit(1)
    lines = [m for line in path.read_text().splitlines() if (m := SUMMARY_LINE.match(line))]
    if not lines:
        print(f"readme_figures: {path} has no summary line", file=sys.stderr)
        sys.exit(1)
    figures = {m["n"] for m in lines}
    print(f"| condition | median \\|error\\| ({' / '.join(sorted(figures))} figures) | worst | within 15 % "
          f"| within 30 % | within a factor of 2 | the paper's trends holding |")
    print("|---|---|---|---|---|---|---|")
    for m in lines:
        c = CASE_NAME.match(m["case"])
        case = f"{c['speed']} km/h, {c['round']} mm, {c['bearing']} deg" if c else m["case"]
        print(f"| {m['cond']} | {m['median']} | {m['worst']} ({m['what']}, {case}) | {m['w15']} | {m['w30']} "
              f"| {m['w2']} | {m['trends'] or '-'} |")


# --- the overview figure ----------------------------------------------------

def figure() -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    from fmpy import simulate_fmu

    from avfmu.locate import require_fmu

    fmu = str(require_fmu())
    runs = [("75 mm, 90 deg", {"ammunition": 2, "turret_bearing": (90, "deg")}, 0.18, "C3"),
            ("75 mm, 45 deg", {"ammunition": 2, "turret_bearing": (45, "deg")}, None, "C1"),
            ("57 mm, 90 deg", {"ammunition": 1, "turret_bearing": (90, "deg")}, None, "C0")]
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6), layout="constrained")
    for label, sv, _, colour in runs:
        r = simulate_fmu(fmu, stop_time=5.0, output_interval=1e-3,
                         start_values={"initial_speed": (60, "km/h"), **sv})
        t = r["time"]
        axes[0].plot(t, np.degrees(r["yaw_rate"]), colour, label=label)
        axes[1].plot(t, np.degrees(r["roll_angle"]), colour)
        axes[2].plot(r["longitudinal_position"], r["lateral_displacement"], colour)
    for sign in (1, -1):   # the paper gives the peak of |yaw rate|
        axes[0].axhline(sign * math.degrees(0.18), color="C3", ls=":", lw=1,
                        label="paper's peak |yaw rate|, 75 mm, 90 deg" if sign > 0 else None)
    axes[0].set(xlabel="time, s", ylabel="yaw rate, deg/s (+ left)")
    axes[1].set(xlabel="time, s", ylabel="roll angle, deg (+ right side down)")
    axes[2].set(xlabel="X, m", ylabel="Y, m (+ left)")
    axes[0].legend(fontsize=8)
    fig.suptitle("One shot at 1.5 s, 60 km/h, steering wheel held (scripts/readme_figures.py --figure)", fontsize=10)
    FIGURE.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(FIGURE, dpi=90)
    print(f"wrote {FIGURE.relative_to(ROOT)}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--check", action="store_true", help="fail where a document differs from what is printed")
    g.add_argument("--write", action="store_true", help="rewrite the documents with what is printed")
    g.add_argument("--figure", action="store_true", help="draw docs/figures/readme_overview.png")
    ap.add_argument("--slow", action="store_true",
                    help="with --check or --write: also the regions marked slow (from out/figures/)")
    printers = {"headline": headline, "io-table": io_table, "cached": None, "study-table": study_table,
                "study-summary": study_summary, "study-road": study_road, "study-vehicles": study_vehicles}
    ap.add_argument("what", nargs="?", choices=tuple(printers), help="print one generated part")
    ap.add_argument("file", nargs="?", help="with cached: the saved output's name in out/figures/")
    a = ap.parse_args(argv)
    if sum((a.check, a.write, a.figure, a.what is not None)) != 1:
        ap.error(f"expected one of --check, --write, --figure, {', '.join(printers)} (cached FILE)")
    if (a.what == "cached") != (a.file is not None):
        ap.error("cached takes one FILE, and only cached does")
    if a.slow and not (a.check or a.write):
        ap.error("--slow goes with --check or --write")
    if a.what == "cached":
        cached(a.file)
        return 0
    if a.what is not None:
        printers[a.what]()
        return 0
    if a.figure:
        figure()
        return 0
    stale = 0
    for doc in DOCUMENTS:
        path = ROOT / doc
        text = path.read_text()
        try:
            new = regenerate(text, slow=a.slow)
        except CommandFailed as e:
            print(f"{doc}: {e}", file=sys.stderr)
            return 1
        if new == text:
            print(f"{doc}: as printed")
            continue
        if a.write:
            path.write_text(new)
            print(f"{doc}: rewritten")
        else:
            stale += 1
            sys.stdout.writelines(difflib.unified_diff(text.splitlines(True), new.splitlines(True),
                                                       f"{doc} (as written)", f"{doc} (as printed)"))
    if stale:
        print(f"readme_figures: {stale} document(s) differ from what their commands print; "
              f"rerun `python scripts/readme_figures.py --write`", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
