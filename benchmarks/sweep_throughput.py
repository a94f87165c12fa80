#!/usr/bin/env python3
"""Sweep throughput: the sweep CLI end to end, and the FMU alone under it.

cli: ``python -m sweep run sweep/examples/bench.toml --workers N`` itself, as
a user runs it (Dask LocalCluster, Parquet output), under a parent that is
the child subreaper of its whole process tree (Linux prctl), so that the
CPU time of every process of the tree, the CLI, its scheduler and workers
and whatever they start, is in the parent's RUSAGE_CHILDREN when they have
ended. Printed per worker count (best of --repeat runs by the run's CPU):
the cases per CPU second of the process tree while running the cases (the
CLI's own psutil reading of the tree at the run's start and end), the CPU
to start (Python, imports, cluster, shipping the FMU) and the whole
process's CPU from exec to exit, and the cases per wall second while
running, whose ratio between 2 workers and 1 is the speed-up (meaningful on
idle cores only: the load average is printed). And what bounds that ratio
whatever the load: the CLI's reading of the CPU its worker threads spent
inside fmi2DoStep, where ctypes has released the GIL; the rest of the
process's CPU while running (its Python per case, the event loop of the
scheduler, worker and client, writing the rows) may hold the GIL, a
fraction f of the whole, and Amdahl's law bounds two workers at 2/(1+f)
times one (gil_held_fraction, amdahl_2_bound).

model: each worker process extracts nothing (the FMU is extracted once), loads the
FMU's binary with fmpy's FMU2Slave once and runs its share of the cases one
after the other, fmi2Reset between them: the paper's 5 s firing case (75 mm
round, one shot at 1.5 s, 1 ms internal steps) at bearings 0-345 deg in
15 deg steps and 40 and 60 km/h (48 cases, as sweep/examples/bench.toml).
Two ways to drive a case:

  stepwise  5000 fmi2DoStep calls of 1 ms, the 9 outputs a sweep keeps read
            after each (bare ctypes calls, preallocated buffers), peaks taken
            from the series: what a sweep does when it needs time series
  summary   3 fmi2DoStep calls (to the shot, the shot's 1 ms, to 5 s) and
            one fmi2GetReal of the FMU's running summary outputs at the end

and 1 and 2 worker processes (a multiprocessing pool, not the CLI: the
floor under the CLI's figures). Prints cases/s, cases/s per worker and CPU
time per case, one line per (mode, workers):

    .venv/bin/python benchmarks/sweep_throughput.py [--cases N] [--fmu FILE] [--modes cli summary ...]

Figures only; the summary mode is skipped (with a note) for an FMU without
the summary outputs.
"""

import argparse
import ctypes
import math
import resource
import multiprocessing as mp
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DURATION_S = 5.0
FIRE_S = 1.5
STEP_S = 1e-3
SERIES = ["yaw_rate", "yaw_angle", "sideslip_angle", "lateral_acceleration", "lateral_displacement",
          "normal_load_fl", "normal_load_fr", "normal_load_rl", "normal_load_rr"]
SUMMARY = ["peak_abs_yaw_rate", "peak_abs_yaw_angle", "peak_abs_roll_angle", "min_normal_load",
           "first_lift_off_time", "lift_off_duration", "lateral_displacement"]


def default_fmu() -> Path:
    t = Path(os.environ.get("CARGO_TARGET_DIR") or ROOT / "target")
    t = t if t.is_absolute() else ROOT / t
    return t / "fmu" / "ArmouredVehicle.fmu"


def cases(n: int) -> list:
    grid = [(speed, bearing) for speed in (40.0, 60.0) for bearing in range(0, 360, 15)]
    return [grid[k % len(grid)] for k in range(n)]


class Runner:
    """One FMU instance in one process, reset between cases."""

    def __init__(self, unzipdir: str):
        from fmpy import read_model_description
        from fmpy.fmi2 import FMU2Slave
        md = read_model_description(unzipdir)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.s = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                           modelIdentifier=md.coSimulation.modelIdentifier, instanceName="sweep_bench")
        self.s.instantiate()
        self.has_summary = all(n in self.vr for n in SUMMARY)
        dll, self.c = self.s.dll, self.s.component
        self.do_step, self.get_real, self.set_boolean = dll.fmi2DoStep, dll.fmi2GetReal, dll.fmi2SetBoolean
        self.do_step.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
        self.get_real.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p]
        self.set_boolean.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p]
        self.trigger = (ctypes.c_uint * 1)(self.vr["fire_trigger"])
        self.on, self.off = (ctypes.c_int * 1)(1), (ctypes.c_int * 1)(0)
        self.series_vr = (ctypes.c_uint * len(SERIES))(*[self.vr[n] for n in SERIES])
        self.series_buf = (ctypes.c_double * len(SERIES))()
        if self.has_summary:
            self.summary_vr = (ctypes.c_uint * len(SUMMARY))(*[self.vr[n] for n in SUMMARY])
            self.summary_buf = (ctypes.c_double * len(SUMMARY))()
        self.first = True

    def start(self, speed_kmh: float, bearing_deg: float):
        if not self.first:
            self.s.reset()
        self.first = False
        self.s.setupExperiment(startTime=0.0, stopTime=DURATION_S)
        self.s.enterInitializationMode()
        self.s.setReal([self.vr["initial_speed"], self.vr["turret_bearing"]],
                       [speed_kmh / 3.6, math.radians(bearing_deg)])
        self.s.exitInitializationMode()

    def step(self, t: float, h: float):
        if self.do_step(self.c, t, h, 1) > 1:
            raise RuntimeError(f"fmi2DoStep({t}, {h}) failed")

    def stepwise(self, speed_kmh: float, bearing_deg: float) -> float:
        self.start(speed_kmh, bearing_deg)
        n, fire = round(DURATION_S / STEP_S), round(FIRE_S / STEP_S)
        peak = 0.0
        buf, vr, m = self.series_buf, self.series_vr, len(SERIES)
        for k in range(n):
            if k == fire or k == fire + 1:
                self.set_boolean(self.c, self.trigger, 1, self.on if k == fire else self.off)
            self.step(k * STEP_S, STEP_S)
            self.get_real(self.c, vr, m, buf)
            peak = max(peak, abs(buf[0]))
        return peak

    def summary(self, speed_kmh: float, bearing_deg: float) -> float:
        self.start(speed_kmh, bearing_deg)
        self.step(0.0, FIRE_S)
        self.set_boolean(self.c, self.trigger, 1, self.on)
        self.step(FIRE_S, STEP_S)
        self.set_boolean(self.c, self.trigger, 1, self.off)
        self.step(FIRE_S + STEP_S, DURATION_S - FIRE_S - STEP_S)
        self.get_real(self.c, self.summary_vr, len(SUMMARY), self.summary_buf)
        return self.summary_buf[0]


def work(args) -> tuple:
    unzipdir, mode, share = args
    r = Runner(unzipdir)
    run = getattr(r, mode)
    run(*share[0])  # warm-up: page in the library
    cpu0, wall0 = time.process_time(), time.perf_counter()
    peaks = [run(*c) for c in share]
    return time.perf_counter() - wall0, time.process_time() - cpu0, peaks


def measure(unzipdir: str, mode: str, workers: int, all_cases: list) -> dict:
    shares = [all_cases[w::workers] for w in range(workers)]
    ctx = mp.get_context("spawn")
    with ctx.Pool(workers) as pool:
        t0 = time.perf_counter()
        results = pool.map(work, [(unzipdir, mode, s) for s in shares])
        wall = time.perf_counter() - t0
    busy = max(r[0] for r in results)  # the slowest worker's stepping time
    cpu = sum(r[1] for r in results)
    n = len(all_cases)
    return {"mode": mode, "workers": workers, "cases": n, "cases_per_s": n / busy,
            "cases_per_s_per_worker": n / busy / workers, "cpu_s_per_case": cpu / n,
            "wall_s_with_startup": wall, "peak_yaw_rate_max": max(max(r[2]) for r in results)}


BENCH_TOML = ROOT / "sweep" / "examples" / "bench.toml"


def bench_description(n: int, work_dir: str) -> Path:
    """bench.toml (48 cases), or for N = 12 the same grid at 60 deg steps."""
    if n == 48:
        return BENCH_TOML
    if n != 12:
        raise SystemExit("sweep_throughput.py: the cli mode runs 48 (bench.toml) or 12 cases")
    text = BENCH_TOML.read_text().replace("step = 15", "step = 60")
    path = Path(work_dir) / "bench12.toml"
    path.write_text(text)
    return path


def _subreaper() -> None:
    """Make this process the reaper of its orphaned descendants (Linux), so
    that their CPU time reaches its RUSAGE_CHILDREN."""
    libc = ctypes.CDLL(None, use_errno=True)
    PR_SET_CHILD_SUBREAPER = 36
    if libc.prctl(PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0) != 0:
        raise OSError(ctypes.get_errno(), "prctl(PR_SET_CHILD_SUBREAPER)")


def _reap_all() -> None:
    while True:
        try:
            os.waitpid(-1, 0)
        except ChildProcessError:
            return


CLI_RUN = re.compile(r"after start-up ([0-9.]+) s: ")
CLI_CPU = re.compile(r"process-tree CPU .*?: ([0-9.]+) s starting, ([0-9.]+) s running the cases")
CLI_GIL = re.compile(r"GIL: ([0-9.]+) s of the ([0-9.]+) s inside fmi2DoStep .*?, the rest, ([0-9.]+) of it")


def run_cli(desc: Path, fmu: Path, workers: int, work_dir: str) -> dict:
    """One ``python -m sweep run`` with a fresh output; its figures."""
    out = Path(work_dir) / f"bench-{workers}.parquet"
    cmd = [sys.executable, "-m", "sweep", "run", str(desc), "-o", str(out), "--fmu", str(fmu),
           "--workers", str(workers), "--no-progress"]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    _reap_all()  # the tree's orphans, if any
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        raise SystemExit(f"sweep_throughput.py: {' '.join(cmd)} failed ({p.returncode}):\n{p.stdout}{p.stderr}")
    run_wall, cpu, gil = CLI_RUN.search(p.stdout), CLI_CPU.search(p.stdout), CLI_GIL.search(p.stdout)
    if not (run_wall and cpu and gil):
        raise SystemExit(f"sweep_throughput.py: no figures in the CLI's output:\n{p.stdout}")
    n = int(re.search(r"(\d+) run \(", p.stdout).group(1))
    total_cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    run_cpu, run_s = float(cpu.group(2)), float(run_wall.group(1))
    for f in (out, out.with_name(out.name + ".parts")):
        if f.is_dir():
            import shutil
            shutil.rmtree(f)
        else:
            f.unlink(missing_ok=True)
    return {"workers": workers, "cases": n, "cases_per_cpu_s": n / run_cpu, "cpu_ms_per_case": run_cpu / n * 1e3,
            "cases_per_s": n / run_s, "startup_cpu_s": float(cpu.group(1)), "process_cpu_s": total_cpu,
            "process_cases_per_cpu_s": n / total_cpu, "fixed_cpu_s": total_cpu - run_cpu, "process_wall_s": wall,
            "step_ms_per_case": float(gil.group(1)) / n * 1e3, "gil_held_fraction": float(gil.group(3)),
            "amdahl_2_bound": 2 / (1 + float(gil.group(3)))}


def measure_cli(fmu: Path, workers: list, n: int, repeat: int) -> None:
    _subreaper()
    with tempfile.TemporaryDirectory() as work_dir:
        desc = bench_description(n, work_dir)
        best = {}
        for w in workers:
            runs = [run_cli(desc, fmu, w, work_dir) for _ in range(repeat)]
            best[w] = min(runs, key=lambda r: r["cpu_ms_per_case"])
            best[w]["cases_per_s"] = max(r["cases_per_s"] for r in runs)
            print("sweep-cli " + " ".join(f"{k}={v:.4g}" if isinstance(v, float) else f"{k}={v}"
                                          for k, v in best[w].items()), flush=True)
        if 1 in best and 2 in best:
            print(f"sweep-cli speedup_2_over_1={best[2]['cases_per_s'] / best[1]['cases_per_s']:.3g} "
                  f"load_average={os.getloadavg()[0]:.2f}")


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--cases", type=int, default=48, help="cases per measurement (default 48)")
    p.add_argument("--fmu", type=Path, default=default_fmu(), help="the FMU (default: the built one)")
    p.add_argument("--workers", type=int, nargs="+", default=[1, 2], help="worker counts (default 1 2)")
    p.add_argument("--modes", nargs="+", default=["cli", "stepwise", "summary"],
                   choices=["cli", "stepwise", "summary"])
    p.add_argument("--repeat", type=int, default=3, help="CLI runs per worker count, best taken (default 3)")
    a = p.parse_args()
    if not a.fmu.is_file():
        subprocess.run(["cargo", "run", "--quiet", "--release", "-p", "fmu-build"], cwd=ROOT, check=True)
    if "cli" in a.modes:
        measure_cli(a.fmu, a.workers, a.cases, a.repeat)
    from fmpy import extract, read_model_description
    names = {v.name for v in read_model_description(str(a.fmu)).modelVariables}
    with tempfile.TemporaryDirectory() as work_dir:
        unzipdir = extract(str(a.fmu), unzipdir=os.path.join(work_dir, "fmu"))
        all_cases = cases(a.cases)
        for mode in (m for m in a.modes if m != "cli"):
            if mode == "summary" and not all(n in names for n in SUMMARY):
                print(f"sweep mode=summary skipped: the FMU lacks {sorted(set(SUMMARY) - names)}")
                continue
            for w in a.workers:
                r = measure(unzipdir, mode, w, all_cases)
                print("sweep " + " ".join(f"{k}={v:.4g}" if isinstance(v, float) else f"{k}={v}"
                                          for k, v in r.items()))
    print(f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} CPUs")
    return 0


if __name__ == "__main__":
    sys.exit(main())
