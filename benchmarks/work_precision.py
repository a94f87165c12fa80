#!/usr/bin/env python3
"""Work-precision of the integration options on the native model.

    benchmarks/work_precision.py [--quick] [--plot docs/figures/work_precision.png]

For the paper's eight firing cases (one shot at 1.5 s, 5 s) and two
manoeuvres (an ISO 7401 step steer and an FMVSS 126 sine with dwell at
80 km/h, 4 s; examples/work_precision.rs), each integration option (the
coupled steps and the split scheme, at several steps) is run and compared
with a converged reference: the coupled RK4 + ROS2 scheme at 1/32 ms, checked against
the coupled three-stage RK2 at 1/32 ms (a different method at the same step:
the check is printed and bounds the reference's own error).

Errors are fractions of the reference's peak: the series error is the largest
difference over the 1 ms communication points, the summary metrics are the
peak |yaw rate| and the final lateral displacement. Work is instructions per
simulated second, counted by callgrind inside the stepping function alone
(`--toggle-collect=*work_precision_simulate*`: the steps and one evaluation
of the outputs per 1 ms, which an FMI importer's fmi2GetReal also pays), on
the 60 km/h, 75 mm, 90 deg firing case and on the step steer. Instruction
counts do not depend on the machine's load.

Prints a Markdown table (the rows of docs/performance.md's work-precision
section) and with --plot writes the diagram.
"""

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
COMM_S = 1e-3
SIGNALS = ["yaw rate", "lateral displacement", "roll"]
PAPER = [f"paper:{n}" for n in range(8)]
MANOEUVRES = ["step-steer", "sine-dwell"]
# (label, integrator, step s, steering substep s); the first is the default.
OPTIONS = [
    ("coupled wide RK2 + ROS2, 1 ms (default)", "coupled-wide-rk2", 1e-3, None),
    ("coupled wide RK2 + ROS2, 0.5 ms", "coupled-wide-rk2", 5e-4, None),
    ("coupled RK4 + ROS2, 1 ms", "coupled-rk4", 1e-3, None),
    ("coupled RK3 + ROS2, 1 ms", "coupled-rk3", 1e-3, None),
    ("coupled ROS2 (Heun), 1 ms", "coupled-heun", 1e-3, None),
    ("coupled ROS2 (Heun), 0.5 ms", "coupled-heun", 5e-4, None),
    ("split, 1 ms, steering 4 x 0.25 ms", "split", 1e-3, 2.5e-4),
    ("split, 1 ms, steering 1 x 1 ms", "split", 1e-3, 1e-3),
    ("split, 0.5 ms, steering 2 x 0.25 ms", "split", 5e-4, 2.5e-4),
]
REFERENCE = ("coupled-rk4", COMM_S / 32, None)
REFERENCE_CHECK = ("coupled-wide-rk2", COMM_S / 32, None)
WORK_CASES = ["paper:5", "step-steer"]


def target_dir() -> Path:
    t = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    return t if t.is_absolute() else ROOT / t


def binary() -> Path:
    subprocess.run(["cargo", "build", "--quiet", "--release", "--example", "work_precision"],
                   cwd=ROOT, check=True)
    return target_dir() / "release" / "examples" / "work_precision"


def args_of(case, integrator, step_s, substep_s):
    a = [case, "--integrator", integrator, "--step-s", repr(step_s)]
    if substep_s is not None:
        a += ["--steering-substep-s", repr(substep_s)]
    return a


def series(exe, case, integrator, step_s, substep_s):
    out = subprocess.run([str(exe)] + args_of(case, integrator, step_s, substep_s),
                         capture_output=True, text=True, check=True).stdout
    data = np.loadtxt(out.splitlines()[1:], delimiter=",")
    return data[:, 1:4]


def errors(a, ref):
    """Series errors of the three signals and the two summary metrics, of peak."""
    peak = np.abs(ref).max(axis=0)
    err = list(np.abs(a - ref).max(axis=0) / peak)
    err.append(abs(np.abs(a[:, 0]).max() - peak[0]) / peak[0])
    err.append(abs(a[-1, 1] - ref[-1, 1]) / peak[1])
    return np.array(err)


def instructions_per_s(exe, case, integrator, step_s, substep_s, duration_s):
    if shutil.which("valgrind") is None:
        return float("nan")
    with tempfile.TemporaryDirectory() as d:
        out = Path(d) / "cg.out"
        subprocess.run(["valgrind", "--tool=callgrind", "--toggle-collect=*work_precision_simulate*",
                        f"--callgrind-out-file={out}", str(exe)]
                       + args_of(case, integrator, step_s, substep_s),
                       capture_output=True, text=True, check=True)
        for line in out.read_text().splitlines():
            if line.startswith(("summary:", "totals:")):
                return int(line.split()[1]) / duration_s
    return float("nan")


def fmt(x):
    return "n/a" if not np.isfinite(x) else f"{x:.1e}"


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true", help="two paper cases and the step steer only")
    p.add_argument("--plot", type=Path, help="write the work-precision diagram to this PNG")
    a = p.parse_args()
    exe = binary()
    paper = PAPER[4:6] if a.quick else PAPER
    manoeuvres = MANOEUVRES[:1] if a.quick else MANOEUVRES
    cases = paper + manoeuvres
    worst = {o[0]: {"paper": np.zeros(5), "manoeuvres": np.zeros(5)} for o in OPTIONS}
    check = {"paper": np.zeros(5), "manoeuvres": np.zeros(5)}
    for case in cases:
        group = "paper" if case in paper else "manoeuvres"
        ref = series(exe, case, *REFERENCE)
        check[group] = np.maximum(check[group], errors(series(exe, case, *REFERENCE_CHECK), ref))
        for label, *opt in OPTIONS:
            worst[label][group] = np.maximum(worst[label][group], errors(series(exe, case, *opt), ref))
    work = {}
    for label, *opt in OPTIONS:
        work[label] = [instructions_per_s(exe, c, *opt, 5.0 if c.startswith("paper") else 4.0)
                       for c in WORK_CASES]
    n_paper, n_man = len(paper), len(manoeuvres)
    print(f"| integration option | instructions per simulated s, firing case / step steer | "
          f"largest series error of peak, yaw rate / lateral displacement / roll: {n_paper} paper cases | "
          f"{n_man} manoeuvres | peak yaw rate, final lateral displacement: paper cases | manoeuvres |")
    print("|---|---|---|---|---|---|")
    for label, *_ in OPTIONS:
        w = worst[label]
        print(f"| {label} | {' / '.join(fmt(x) if not np.isfinite(x) else f'{x / 1e6:.1f} M' for x in work[label])} | "
              f"{' / '.join(fmt(x) for x in w['paper'][:3])} | {' / '.join(fmt(x) for x in w['manoeuvres'][:3])} | "
              f"{' / '.join(fmt(x) for x in w['paper'][3:])} | {' / '.join(fmt(x) for x in w['manoeuvres'][3:])} |")
    print(f"| reference check: coupled wide RK2 against RK4, both at 1/32 ms | | "
          f"{' / '.join(fmt(x) for x in check['paper'][:3])} | {' / '.join(fmt(x) for x in check['manoeuvres'][:3])} | "
          f"{' / '.join(fmt(x) for x in check['paper'][3:])} | {' / '.join(fmt(x) for x in check['manoeuvres'][3:])} |")
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, 3, figsize=(13, 4.2), sharey=True)
        for j, (ax, name) in enumerate(zip(axes, SIGNALS)):
            for scheme, marker in (("coupled-wide-rk2", "o"), ("coupled-rk4", "D"), ("coupled-heun", "^"),
                                   ("split", "s")):
                for group, colour in (("paper", "tab:red"), ("manoeuvres", "tab:blue")):
                    pts = [(work[lab][0], worst[lab][group][j], lab) for lab, integ, *_ in OPTIONS if integ == scheme]
                    xs, ys = [p[0] for p in pts], [p[1] for p in pts]
                    ax.loglog(xs, ys, marker=marker, color=colour, linestyle="--" if scheme == "split" else "-",
                              label=f"{scheme}, {group}")
                    for x, y, lab in pts:
                        ax.annotate(lab.split(", ", 1)[1].split(" (")[0].split(",")[0], (x, y), fontsize=7,
                                    xytext=(3, 3), textcoords="offset points")
            ax.axhline(1e-4, color="grey", linewidth=0.8, linestyle=":")
            ax.set_title(f"{name}: largest series error")
            ax.set_xlabel("instructions per simulated second (firing case)")
            ax.grid(True, which="both", linewidth=0.3)
        axes[0].set_ylabel("error / peak of the converged reference")
        axes[0].legend(fontsize=7)
        fig.tight_layout()
        a.plot.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(a.plot, dpi=80)
        print(f"work_precision: wrote {a.plot}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
