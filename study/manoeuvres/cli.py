"""`python -m study manoeuvres`: the standard manoeuvres through the FMU,
one scenario file each (study/manoeuvres/scenarios/), their metrics
printed and written (metrics.md, metrics.json) with a figure each."""

from __future__ import annotations

import json
import math
import sys
import time
import tomllib
from pathlib import Path

from .runs import MANOEUVRES

SCENARIO_DIR = Path(__file__).resolve().parent / "scenarios"
EXIT_OK, EXIT_ENDED_EARLY, EXIT_USAGE, EXIT_SCENARIO, EXIT_FMU = 0, 1, 2, 3, 4


class ManoeuvreError(Exception):
    """A manoeuvre scenario file that cannot be used."""


def builtin() -> list[Path]:
    return sorted(SCENARIO_DIR.glob("*.toml"), key=lambda f: (int(f.name.split("-", 1)[0]), f.name))


def load(path: Path) -> dict:
    try:
        data = tomllib.loads(Path(path).read_text())
    except OSError as e:
        raise ManoeuvreError(f"{path}: cannot read: {e}") from e
    except tomllib.TOMLDecodeError as e:
        raise ManoeuvreError(f"{path}: not valid TOML: {e}") from e
    kind = data.get("manoeuvre")
    if kind not in MANOEUVRES:
        raise ManoeuvreError(f"{path}: key 'manoeuvre': expected one of {', '.join(MANOEUVRES)}, got {kind!r}")
    sv = data.get("start_values", {})
    if not isinstance(sv, dict):
        raise ManoeuvreError(f"{path}: [start_values] must be a table of FMU parameter names and values")
    data.setdefault("name", Path(path).stem.split("-", 1)[1] if Path(path).stem[:1].isdigit() else Path(path).stem)
    data.setdefault("title", data["name"])
    data["path"] = str(path)
    return data


def parser():
    from ..common import OneLineParser
    p = OneLineParser(prog="python -m study manoeuvres",
                      description="Runs the standard manoeuvres (ISO 4138, ISO 7401, ISO 3888-2, FMVSS 126, "
                                  "NHTSA fishhook) through the FMU and prints each standard's metrics.",
                      epilog=f"built-in scenarios: {SCENARIO_DIR} (format: study/README.md); "
                             "metrics defined in docs/manoeuvres.md")
    p.add_argument("--fmu", type=Path, default=None, metavar="PATH", help="the FMU (default as `python -m study`)")
    p.add_argument("--out", type=Path, default=Path("out/manoeuvres"), metavar="DIR",
                   help="output folder (default: out/manoeuvres)")
    p.add_argument("--cases", default=None, metavar="LIST",
                   help="built-in scenarios by number or name, comma-separated (default: all)")
    p.add_argument("--scenario", type=Path, action="append", default=[], metavar="FILE",
                   help="also run this manoeuvre scenario file (repeatable)")
    p.add_argument("--list", action="store_true", help="list the built-in scenarios and exit")
    p.add_argument("--vehicle", default="paper,engineering", metavar="LIST",
                   help="vehicles to run each scenario on, comma-separated names of vehicles/ or parameter files "
                        "(default: paper,engineering); a scenario's own [start_values] apply on top")
    p.add_argument("--dpi", type=int, default=100, help="figure resolution (default: 100)")
    return p


def _fmt(v, unit):
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return "n/a" if math.isnan(v) else f"{v:.4g} {unit}".strip()
    return f"{v} {unit}".strip()


def _jsonable(x):
    if isinstance(x, dict):
        return {k: _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if hasattr(x, "item"):
        return x.item()
    if isinstance(x, float) and math.isnan(x):
        return None
    return x


def main(argv=None) -> int:
    from ..common import open_fmu
    p = parser()
    a = p.parse_args(argv)
    files = builtin()
    if a.list:
        for i, f in enumerate(files, 1):
            d = load(f)
            print(f"{i}  {d['name']:32s} {d['title']}")
        return EXIT_OK
    if a.cases is None:
        chosen = [] if a.scenario else files
    else:
        by_name = {load(f)["name"]: f for f in files}
        chosen = []
        for item in (x.strip() for x in a.cases.split(",") if x.strip()):
            if item.isdigit() and 1 <= int(item) <= len(files):
                chosen.append(files[int(item) - 1])
            elif item in by_name:
                chosen.append(by_name[item])
            else:
                p.error(f"--cases: unknown scenario {item!r}; expected a number 1-{len(files)} or one of: "
                        f"{', '.join(by_name)}")
    try:
        scenarios = [load(f) for f in chosen + list(a.scenario)]
    except ManoeuvreError as e:
        print(f"study manoeuvres: error: {e}", file=sys.stderr)
        return EXIT_SCENARIO
    from avfmu import parameter_file, vehicles
    names = [v.strip() for v in a.vehicle.split(",") if v.strip()]
    if not names:
        p.error("--vehicle: expected at least one vehicle")
    try:
        fleet = [(vehicles.label(v), vehicles.load(v)) for v in names]
    except (parameter_file.ParameterFileError, OSError) as e:
        p.error(f"--vehicle: {e}")
    fmu = open_fmu(a.fmu)
    if fmu is None:
        return EXIT_FMU
    a.out.mkdir(parents=True, exist_ok=True)
    from . import figures
    inst = fmu.instance("manoeuvres")
    results, early, md = [], False, []
    summary = {}          # (scenario, metric label, unit) -> {vehicle: value}
    try:
        for sc in scenarios:
            bad = [k for k in sc.get("start_values", {}) if k not in fmu.vars]
            if bad:
                print(f"study manoeuvres: error: {sc['path']}: [start_values]: not FMU variables: {', '.join(bad)}",
                      file=sys.stderr)
                return EXIT_SCENARIO
            for veh, veh_values in fleet:
                t0 = time.perf_counter()
                run_sc = dict(sc, start_values={**veh_values, **sc.get("start_values", {})})
                out = MANOEUVRES[sc["manoeuvre"]](inst, run_sc)
                fig = figures.draw(out, a.out / f"{sc['name']}-{veh}.png", a.dpi)
                print(f"== {sc['name']} [{veh}]: {out.title} [{time.perf_counter() - t0:.1f} s]")
                md.append(f"## {sc['name']} [{veh}]: {out.title}\n")
                md.append("| metric | value |\n|---|---|")
                for label, v, unit in out.metrics:
                    print(f"  {label}: {_fmt(v, unit)}")
                    md.append(f"| {label} | {_fmt(v, unit)} |")
                    summary.setdefault((sc["name"], label, unit), {})[veh] = v
                for row in out.table:
                    if "outcome" in row and row["outcome"] != "completed":
                        early = True
                    shown = {k: (v.split(":")[0] if k == "outcome" else v) for k, v in row.items() if k != "completed"}
                    cells = ", ".join(f"{k} {_fmt(v, '')}" for k, v in shown.items())
                    print(f"    run: {cells}")
                for n in out.notes:
                    print(f"  note: {n}")
                    md.append(f"\nnote: {n}")
                md.append(f"\n![{sc['name']} [{veh}]]({fig.name})\n")
                results.append({"name": sc["name"], "vehicle": veh, "manoeuvre": sc["manoeuvre"], "title": out.title,
                                "metrics": [[lbl, v, u] for lbl, v, u in out.metrics], "runs": out.table,
                                "notes": out.notes})
    finally:
        inst.close()
        fmu.close()
    table = report_table(summary, [v for v, _ in fleet])
    print("\n== report: every standard's metrics per vehicle\n" + table)
    (a.out / "metrics.md").write_text("# Manoeuvre metrics (`python -m study manoeuvres`)\n\n## Report\n\n" + table
                                      + "\n\n" + "\n".join(md) + "\n")
    (a.out / "metrics.json").write_text(json.dumps(_jsonable(results), indent=1))
    print(f"wrote metrics.md, metrics.json and {len(results)} figures to {a.out.resolve()}")
    return EXIT_ENDED_EARLY if early else EXIT_OK


def report_table(summary: dict, vehicles: list) -> str:
    """One markdown table: a row per (scenario, metric), a column per vehicle."""
    lines = ["| manoeuvre | metric | " + " | ".join(vehicles) + " |",
             "|---|---|" + "---|" * len(vehicles)]
    for (name, label, unit), vals in summary.items():
        cells = [_fmt(vals[v], unit) if v in vals else "-" for v in vehicles]
        lines.append(f"| {name} | {label} | " + " | ".join(cells) + " |")
    return "\n".join(lines)
