"""Tests of the Dask sweep (python -m sweep): Dask rows equal serial rows, a
case that rolls over is a row with its outcome and the sweep goes on, resume
skips finished cases, malformed descriptions and values outside the FMU's
ranges are rejected before anything runs with a message naming the problem,
plots.

The FMU is $ARMOURED_VEHICLE_FMU or target/fmu/ArmouredVehicle.fmu (under
$CARGO_TARGET_DIR when set); a missing FMU is an error, never a skip.
"""

import sys
import textwrap
import tomllib
from pathlib import Path

import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from sweep import spec as specmod  # noqa: E402
from sweep import store  # noqa: E402
from sweep.__main__ import main  # noqa: E402
from avfmu import default_fmu_path  # noqa: E402
from sweep.fmu import model_variables  # noqa: E402
from sweep.runner import run_sweep, worker_stats  # noqa: E402

# Columns that differ between runs of the same case (wall time, process).
VOLATILE = ["elapsed_s", "cpu_s", "worker"]

SMALL = """
name = "small"
[simulation]
duration_s = 1.0
fire_times_s = [0.3]
[fixed]
speed_kmh = 60
[grid]
bearing_deg = [0, 60, 90, 200, 270]
ammunition = ["57mm", "75mm"]
"""

# 20 and 25 kg projectiles at 925 m/s broadside roll the vehicle over
ROLLING = """
name = "rolling"
[simulation]
duration_s = 0.8
fire_times_s = [0.2]
[fixed]
bearing_deg = 90
speed_kmh = 60
ammunition = "custom"
[grid]
custom_projectile_mass = [5.0, 20.0, 6.8, 25.0, 4.0]
"""


@pytest.fixture(scope="session")
def sweep_fmu() -> Path:
    p = default_fmu_path()
    if not p.is_file():
        pytest.fail(f"{p} not found: build it with `cargo run --release -p fmu-build`", pytrace=False)
    return p


@pytest.fixture(scope="session")
def variables(sweep_fmu):
    return model_variables(sweep_fmu)


@pytest.fixture(scope="module")
def client():
    from distributed import Client, LocalCluster
    import logging
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                           dashboard_address=None, silence_logs=logging.ERROR)
    c = Client(cluster)
    yield c
    c.close()
    cluster.close()


def write(tmp_path, text, name="sweep.toml") -> Path:
    p = tmp_path / name
    p.write_text(textwrap.dedent(text))
    return p


def rows(path) -> pd.DataFrame:
    return store.read_result(path).drop(columns=VOLATILE)


def test_dask_two_workers_rows_equal_serial_rows(tmp_path, sweep_fmu, capsys):
    """The CLI on a LocalCluster of 2 workers and --serial give the same rows."""
    desc = write(tmp_path, SMALL)
    dask_out, serial_out = tmp_path / "dask.parquet", tmp_path / "serial.parquet"
    assert main(["run", str(desc), "-o", str(dask_out), "--fmu", str(sweep_fmu), "--workers", "2",
                 "--no-progress"]) == 0
    assert main(["run", str(desc), "-o", str(serial_out), "--fmu", str(sweep_fmu), "--serial",
                 "--no-progress"]) == 0
    d, s = store.read_result(dask_out), store.read_result(serial_out)
    assert len(d) == 10 and (d["outcome"] == "completed").all()
    assert d["worker"].nunique() == 2, "both workers ran cases"
    pd.testing.assert_frame_equal(d.drop(columns=VOLATILE), s.drop(columns=VOLATILE), check_exact=True)
    assert list(d["case_index"]) == list(range(10))
    # the shots did something: a lateral response at 90 deg, none straight ahead
    at = d.set_index(["bearing_deg", "ammunition"])
    assert abs(at.loc[(90.0, "75mm"), "peak_abs_yaw_rate_rad_s"]) > 1e-3
    assert abs(at.loc[(0.0, "75mm"), "peak_abs_yaw_rate_rad_s"]) < 1e-9
    out = capsys.readouterr().out
    assert "wrote 10 rows" in out and "cases/s per worker" in out


def test_rolled_over_case_is_recorded_not_fatal(tmp_path, sweep_fmu, variables, client):
    """Two cases roll over: their rows carry the outcome, the time, the FMU's
    reason and the metrics up to then; the others (on the same, reset
    instances) equal a serial run's. On worker processes (the client
    fixture), which get the code shipped."""
    sw = specmod.parse(tomllib.loads(ROLLING), variables)
    r = run_sweep(sw, sweep_fmu, tmp_path / "f.parquet", client=client, progress=False, flush_every=2)
    assert r.complete and r.ok == 3 and r.failed == 2
    df = store.read_result(tmp_path / "f.parquet")
    assert len(df) == 5
    bad = df[df["outcome"] != "completed"]
    assert list(bad["custom_projectile_mass"]) == [20.0, 25.0]
    assert (bad["outcome"] == "rolled_over").all()
    assert all("turns over" in m or "tip" in m for m in bad["outcome_reason"])
    assert ((bad["outcome_time_s"] > 0.2) & (bad["outcome_time_s"] < 0.8)).all()
    # the tip-over ends the step after the last completed one
    lag = bad["outcome_time_s"] - bad["end_time_s"]
    assert ((lag > 0) & (lag <= 1e-3 + 1e-9)).all()
    # the metrics up to the end are kept: the roll that turned it over is there
    assert (bad["peak_abs_roll_angle_rad"] > 0.3).all() and (bad["shots_fired"] == 1).all()
    assert bad["wheel_lift_off"].all() and (bad["min_normal_load_n"] == 0).all()
    good = df[df["outcome"] == "completed"]
    assert good["peak_abs_yaw_rate_rad_s"].notna().all() and (good["outcome_reason"] == "").all()
    assert (good["outcome_time_s"] == 0.8).all()

    r2 = run_sweep(sw, sweep_fmu, tmp_path / "s.parquet", serial=True, progress=False)
    assert r2.complete
    pd.testing.assert_frame_equal(rows(tmp_path / "f.parquet"), rows(tmp_path / "s.parquet"), check_exact=True)

    # each worker loaded the FMU once and reused its instance (fmi2Reset)
    stats = client.run(worker_stats)
    per_worker = [[x for x in v["runners"]] for v in stats.values()]
    assert all(len(runners) <= 1 for runners in per_worker)
    assert all(inst == 1 for runners in per_worker for (_, inst, _) in runners)
    assert sum(n for runners in per_worker for (_, _, n) in runners) >= 5


@pytest.mark.parametrize("cases_per_task", [1, 5])
def test_batched_tasks_equal_one_case_tasks_and_serial(tmp_path, sweep_fmu, variables, cases_per_task):
    """All five ROLLING cases in one task, or one case per task, on the
    embedded cluster's thread worker: the same rows as a serial run, bit
    for bit; the cases after the two roll-overs in the batch complete on the
    same (reset) instance."""
    sw = specmod.parse(tomllib.loads(ROLLING), variables)
    out = tmp_path / f"batch{cases_per_task}.parquet"
    r = run_sweep(sw, sweep_fmu, out, workers=1, cases_per_task=cases_per_task, progress=False)
    assert r.complete and r.ok == 3 and r.failed == 2
    assert r.cpu_run_s is not None and r.cpu_startup_s is not None
    serial = tmp_path / "serial.parquet"
    assert run_sweep(sw, sweep_fmu, serial, serial=True, progress=False).complete
    pd.testing.assert_frame_equal(rows(out), rows(serial), check_exact=True)
    assert list(store.read_result(out)["outcome"]) == ["completed", "rolled_over", "completed", "rolled_over",
                                                       "completed"]


def test_the_cpu_inside_the_fmu_is_part_of_the_cases_cpu(tmp_path, sweep_fmu, variables):
    """The GIL figure's parts: the CPU inside fmi2DoStep (summary stepping,
    GIL released) is part of the process's CPU while running and of the
    cases' own CPU, serially and on thread workers; with worker processes it
    is not claimed (their GIL is not this process's)."""
    sw = specmod.parse(tomllib.loads(SMALL), variables)
    for kw in ({"serial": True}, {"workers": 2}):
        out = tmp_path / f"gil{len(kw)}{kw.get('workers', 0)}.parquet"
        r = run_sweep(sw, sweep_fmu, out, progress=False, **kw)
        cases_cpu = store.read_result(out)["cpu_s"].sum()
        assert r.complete and 0.0 < r.step_cpu_s <= cases_cpu <= r.cpu_run_s, (kw, r.step_cpu_s, cases_cpu, r.cpu_run_s)


def test_thread_workers_get_one_task_each_and_share_the_cases(tmp_path, sweep_fmu, variables):
    """On thread workers the scheduler sees one task per worker thread,
    however many cases (each pulls them from this process's queue), and
    both threads run cases; the rows are a serial run's."""
    from distributed import Client, LocalCluster
    sw = specmod.parse(tomllib.loads(SMALL), variables)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None,
                      scheduler_kwargs={"dashboard_address": "127.0.0.1:0"}) as cluster, Client(cluster) as c:
        out = tmp_path / "threads.parquet"
        r = run_sweep(sw, sweep_fmu, out, client=c, progress=False, cases_per_task=1)
        tasks = c.run_on_scheduler(lambda dask_scheduler: sorted(
            k for k in dask_scheduler.task_prefixes if k.startswith("sweep")))
        # (a prefix's counts are of the states its tasks passed through)
        processed = c.run_on_scheduler(lambda dask_scheduler: {
            k: v.state_counts["processing"] for k, v in dask_scheduler.task_prefixes.items()})
    assert r.complete and r.ok == 10
    assert tasks == ["sweep-drain"] and processed["sweep-drain"] == 2, (tasks, processed)
    df = store.read_result(out)
    assert df["worker"].nunique() == 2
    serial = tmp_path / "serial.parquet"
    assert run_sweep(sw, sweep_fmu, serial, serial=True, progress=False).complete
    pd.testing.assert_frame_equal(rows(out), rows(serial), check_exact=True)


def test_a_chunk_whose_task_code_raises_is_failed_rows_not_a_hang(tmp_path, sweep_fmu, variables, monkeypatch):
    """Beyond a case (which run_cases makes its own failed row): when the
    code around the cases raises, the chunk's cases are failed rows saying
    so, the other chunks run, and the sweep ends complete."""
    from sweep import runner
    real = runner.run_cases

    def broken(digest, chunk, simulation):
        if any(p.get("custom_projectile_mass") == 6.8 for _, _, p in chunk):
            raise RuntimeError("stand-in fault around the cases")
        return real(digest, chunk, simulation)

    monkeypatch.setattr(runner, "run_cases", broken)
    sw = specmod.parse(tomllib.loads(ROLLING), variables)
    out = tmp_path / "broken.parquet"
    r = run_sweep(sw, sweep_fmu, out, workers=2, cases_per_task=1, progress=False)
    assert r.complete and r.ok == 2 and r.failed == 3
    df = store.read_result(out)
    bad = df["custom_projectile_mass"] == 6.8
    assert df.loc[bad, "outcome"].tolist() == ["failed"]
    assert "the task failed: RuntimeError: stand-in fault" in df.loc[bad, "outcome_reason"].iloc[0]
    assert df.loc[~bad, "outcome"].tolist() == ["completed", "rolled_over", "rolled_over", "completed"]


def test_a_case_that_raises_fails_alone_in_its_batch(tmp_path, sweep_fmu, variables, monkeypatch):
    """A case whose run raises (here a stand-in fault in the runner) is a
    failed row naming the exception; the other cases of its task run on and
    equal a serial run's rows."""
    from sweep import fmu as fmumod
    real_run = fmumod.CaseRunner.run

    def flaky(self, params, simulation):
        if params.get("custom_projectile_mass") == 6.8:
            raise RuntimeError("stand-in fault")
        return real_run(self, params, simulation)

    sw = specmod.parse(tomllib.loads(ROLLING), variables)
    serial = tmp_path / "serial.parquet"
    assert run_sweep(sw, sweep_fmu, serial, serial=True, progress=False).complete
    monkeypatch.setattr(fmumod.CaseRunner, "run", flaky)  # the workers are threads of this process
    out = tmp_path / "flaky.parquet"
    r = run_sweep(sw, sweep_fmu, out, workers=1, cases_per_task=5, progress=False)
    assert r.complete and r.ok == 2 and r.failed == 3
    df, ref = rows(out), rows(serial)
    bad = df["custom_projectile_mass"] == 6.8
    assert df.loc[bad, "outcome"].tolist() == ["failed"]
    assert "RuntimeError: stand-in fault" in df.loc[bad, "outcome_reason"].iloc[0]
    # (a null in the failed row makes a Boolean column nullable: values compared, not dtypes)
    pd.testing.assert_frame_equal(df[~bad], ref[~bad], check_exact=True, check_dtype=False)


# the hull's outputs (the turret's own, and aim outputs, depend on the bearing by definition)
HULL_OUTPUTS = ["yaw_rate", "lateral_displacement", "yaw_angle", "sideslip_angle", "lateral_acceleration",
                "longitudinal_speed", "longitudinal_position", "roll_angle", "pitch_angle", "heave",
                "normal_load_fl", "normal_load_fr", "normal_load_rl", "normal_load_rr", "drive_torque",
                "wheel_speed_fl", "wheel_speed_rr", "slip_angle_fl", "slip_ratio_rr", "peak_abs_yaw_rate",
                "peak_abs_roll_angle", "min_normal_load"]


def test_the_run_before_the_shot_differs_between_bearings_only_in_the_turret(sweep_fmu):
    """Why the sweep shares no pre-shot prefix between the bearings of the
    paper's grid: before the shot the hull runs the same at every bearing,
    bit for bit (no recoil, the turret at rest on its command), but the
    turret is laid at t = 0, so the FMU state at the shot differs in the
    turret's angle, which no FMI call can set."""
    import math
    import struct

    from avfmu.instance import Fmu
    with Fmu(sweep_fmu) as fmu:
        at_shot = {}
        for bearing_deg in (0.0, 90.0, 200.0):
            inst = fmu.instance(f"prefix-{bearing_deg:g}")
            try:
                inst.initialize({"initial_speed": 60 / 3.6, "turret_bearing": math.radians(bearing_deg)},
                                stop_time_s=5.0)
                assert inst.do_step(inst.c, 0.0, 1.5, 1) == 0
                at_shot[bearing_deg] = dict(zip(HULL_OUTPUTS + ["turret_angle"],
                                                inst.get(*HULL_OUTPUTS, "turret_angle")))
            finally:
                inst.close()
    ref = at_shot[0.0]
    assert abs(ref["longitudinal_position"] - 1.5 * 60 / 3.6) < 1.0  # it did run 1.5 s
    for bearing_deg, values in at_shot.items():
        assert values["turret_angle"] == pytest.approx(math.radians(bearing_deg), abs=1e-12)
        for name in HULL_OUTPUTS:  # bit for bit (a -0.0 against a 0.0 too)
            assert struct.pack("<d", values[name]) == struct.pack("<d", ref[name]), \
                (bearing_deg, name, values[name], ref[name])


def test_chunk_size_keeps_a_few_tasks_per_thread():
    from sweep.runner import chunk_size
    assert chunk_size(48, 1, {}) == 24 and chunk_size(48, 2, {}) == 12   # 2 tasks per thread
    assert chunk_size(5, 2, {}) == 2 and chunk_size(3, 2, {}) == 1 and chunk_size(10_000, 2, {}) == 32
    assert chunk_size(48, 2, {}, cases_per_task=48) == 48


def test_cli_exit_status_when_cases_end_early(tmp_path, sweep_fmu, capsys):
    """Exit 1 when cases end early; here on a worker process (--processes),
    which gives a serial run's rows."""
    desc = write(tmp_path, ROLLING)
    out, serial = tmp_path / "r.parquet", tmp_path / "s.parquet"
    assert main(["run", str(desc), "-o", str(out), "--fmu", str(sweep_fmu), "--workers", "1", "--processes",
                 "--no-progress"]) == 1
    captured = capsys.readouterr()
    assert "2 of 5 cases ended early (2 rolled_over)" in captured.err
    assert "process-tree CPU" in captured.out
    assert len(store.read_result(out)) == 5
    import os
    pids = {w.split("/")[0].rsplit(":", 1)[1] for w in store.read_result(out)["worker"]}
    assert len(pids) == 1 and str(os.getpid()) not in pids, "a worker process ran the cases"
    assert main(["run", str(desc), "-o", str(serial), "--fmu", str(sweep_fmu), "--serial", "--no-progress"]) == 1
    pd.testing.assert_frame_equal(rows(out), rows(serial), check_exact=True)


OUT_OF_RANGE = [
    ("[grid]\nspeed_kmh = [40, 400]\n",
     "grid.speed_kmh: speed_kmh = 400: initial_speed = 111.111 m/s (400 km/h) is outside its range [0, 40] m/s ([0, 144] km/h)"),
    ("[fixed]\nsprung_mass = -1\n[grid]\nbearing_deg = [0]\n",
     "fixed.sprung_mass: sprung_mass = -1 kg is outside its range [100, 20000] kg"),
    ("[grid]\nroad_friction = [1.0, 5.0]\n", "grid.road_friction: road_friction = 5 is outside its range [0.05, 1.5]"),
    ("[random]\nn = 50\nseed = 1\n[random.distributions]\nroad_friction = { normal = [1.0, 0.5] }\n",
     "a drawn value; clip the distribution"),
]


@pytest.mark.parametrize("text,expected", OUT_OF_RANGE, ids=[m[1][:30] for m in OUT_OF_RANGE])
def test_out_of_range_values_are_rejected_before_anything_runs(tmp_path, sweep_fmu, text, expected, capsys):
    """The ranges are the FMU's (modelDescription.xml): check and run exit 2,
    one line, and nothing is run."""
    p = write(tmp_path, text)
    assert main(["check", str(p), "--fmu", str(sweep_fmu)]) == 2
    err = capsys.readouterr().err
    assert expected in err and err.count("\n") == 1 and "Traceback" not in err
    out = tmp_path / "never.parquet"
    assert main(["run", str(p), "-o", str(out), "--fmu", str(sweep_fmu), "--serial"]) == 2
    assert expected in capsys.readouterr().err
    assert not out.exists() and not store.parts_dir(out).exists()


@pytest.mark.parametrize("opt", [["--limit", "-1"], ["--limit", "0"], ["--workers", "0"], ["--flush-every", "0"],
                                 ["--cases-per-task", "0"]])
def test_non_positive_counts_are_usage_errors(tmp_path, sweep_fmu, opt, capsys):
    p = write(tmp_path, SMALL)
    with pytest.raises(SystemExit) as e:
        main(["run", str(p), "-o", str(tmp_path / "x.parquet"), "--fmu", str(sweep_fmu), *opt])
    assert e.value.code == 2
    err = capsys.readouterr().err
    assert "expected a whole number > 0" in err and err.count("\n") == 1
    assert not (tmp_path / "x.parquet").exists()


@pytest.mark.parametrize("opt", [["--serial"], ["--scheduler", "tcp://127.0.0.1:1"]])
def test_processes_without_the_embedded_cluster_is_a_usage_error(tmp_path, sweep_fmu, opt, capsys):
    p = write(tmp_path, SMALL)
    assert main(["run", str(p), "-o", str(tmp_path / "x.parquet"), "--fmu", str(sweep_fmu), "--processes",
                 *opt]) == 2
    err = capsys.readouterr().err
    assert "--processes is for the embedded LocalCluster" in err and err.count("\n") == 1
    assert not (tmp_path / "x.parquet").exists()


def test_plot_of_a_missing_file_is_one_line(tmp_path, capsys):
    missing = tmp_path / "missing.parquet"
    assert main(["plot", str(missing)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and str(missing) in err and "no such result file" in err


def test_check_without_the_fmu_is_a_clear_error(tmp_path, capsys):
    p = write(tmp_path, SMALL)
    assert main(["check", str(p), "--fmu", str(tmp_path / "none.fmu")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "cargo run --release -p fmu-build" in err


def test_resume_skips_finished_cases(tmp_path, sweep_fmu, variables, client):
    sw = specmod.parse(tomllib.loads(SMALL), variables)
    out = tmp_path / "r.parquet"
    # an interrupted run: 4 of 10 cases, written as parts, no output file yet
    r1 = run_sweep(sw, sweep_fmu, out, client=client, progress=False, flush_every=2, limit=4)
    assert not r1.complete and r1.run == 4
    assert not out.exists() and store.parts_dir(out).is_dir()
    first = store._read_all(out).set_index("case_id")
    # run again with the same output: the 4 are skipped, the 6 others run
    r2 = run_sweep(sw, sweep_fmu, out, client=client, progress=False)
    assert r2.complete and r2.skipped == 4 and r2.run == 6
    assert not store.parts_dir(out).exists()
    df = store.read_result(out)
    assert len(df) == 10 and df["case_id"].is_unique and list(df["case_index"]) == list(range(10))
    kept = df.set_index("case_id").loc[first.index]
    # the finished rows were not run again: same wall and CPU times, same worker
    assert (kept["elapsed_s"] == first["elapsed_s"]).all() and (kept["cpu_s"] == first["cpu_s"]).all()
    assert (kept["worker"] == first["worker"]).all()
    # and a third run has nothing to do
    r3 = run_sweep(sw, sweep_fmu, out, client=client, progress=False)
    assert r3.complete and r3.skipped == 10 and r3.run == 0
    assert len(store.read_result(out)) == 10


def test_resume_csv_and_retry_failed(tmp_path, sweep_fmu, variables):
    sw = specmod.parse(tomllib.loads(ROLLING), variables)
    out = tmp_path / "f.csv"
    r = run_sweep(sw, sweep_fmu, out, serial=True, progress=False, limit=2)
    assert not r.complete
    r = run_sweep(sw, sweep_fmu, out, serial=True, progress=False)
    assert r.complete and r.skipped == 2 and r.run == 3 and r.format == "csv"
    df = store.read_result(out)
    assert len(df) == 5 and (df["outcome"] == "completed").sum() == 3
    r = run_sweep(sw, sweep_fmu, out, serial=True, progress=False, retry_failed=True)
    assert r.skipped == 3 and r.run == 2 and r.failed == 2
    assert len(store.read_result(out)) == 5


def test_a_csv_result_names_its_units_and_reads_back_in_the_metrics_units(tmp_path, sweep_fmu, variables):
    """A CSV result is in the units a user reads (deg, deg/s, km/h, kN), each
    quantity's unit in its header; read_result gives the Parquet's values."""
    sw = specmod.parse(tomllib.loads(ROLLING), variables)
    pq_out, csv_out = tmp_path / "f.parquet", tmp_path / "f.csv"
    run_sweep(sw, sweep_fmu, pq_out, serial=True, progress=False)
    store.write_csv(store.read_result(pq_out), csv_out, store.column_units(sw, variables))
    head = csv_out.read_text().splitlines()[0].split(",")
    assert "peak_abs_yaw_rate [deg/s]" in head and "min_normal_load [kN]" in head
    assert "final_longitudinal_speed [km/h]" in head and "custom_projectile_mass [kg]" in head
    for h in head:
        name, unit = store.parse_header(h)
        assert unit is not None or name in store.UNITLESS, f"column {h!r} has no unit"
        assert unit not in ("rad", "rad/s", "m/s", "N"), h
    a, b = store.read_result(pq_out), store.read_result(csv_out)
    assert list(b.columns) == list(a.columns)
    for col in ("peak_abs_yaw_rate_rad_s", "min_normal_load_n", "final_longitudinal_speed_m_s", "custom_projectile_mass"):
        assert b[col].to_numpy() == pytest.approx(a[col].to_numpy(), rel=1e-12, nan_ok=True), col


MALFORMED = [
    ("[grid]\nbearing_deg = []\n", "grid.bearing_deg: the list of values of bearing_deg is empty"),
    ("[grid]\nbearing_deg = { start = 0, stop = 360, step = 0 }\n", "grid.bearing_deg.step must be a number > 0"),
    ("[grid]\nbearing_deg = { start = 0, stop = 360 }\n", "exactly one of 'step' or 'num'"),
    ("[grid]\nturret_speed = [1, 2]\n", "grid.turret_speed: unknown parameter 'turret_speed'"),
    ("[grid]\nyaw_rate = [1, 2]\n", "'yaw_rate' is an FMU output"),
    ("[grid]\nspeed_kmh = [40]\ninitial_speed = [10]\n", "both set the FMU variable 'initial_speed'"),
    ("[grid]\nammunition = ['57mm', '90mm']\n", "grid.ammunition[1]: ammunition must be one of"),
    ("[grid]\nbearing_deg = [0, 'ninety']\n", "grid.bearing_deg[1]: bearing_deg must be a number"),
    ("[grid]\nbearing_deg = [0, 90, 0]\n", "grid.bearing_deg[2]: the value 0 is listed twice"),
    ("[fixed]\nbearing_deg = 90\n[grid]\nbearing_deg = [0]\n", "'bearing_deg' is also given in fixed.bearing_deg"),
    ("[fixed]\nspeed_kmh = 40\n", "no design: give a [grid] or a [random] table"),
    ("[grid]\nbearing_deg = [0]\n[random]\nn = 3\nseed = 1\n", "either [grid] or [random], not both"),
    ("[random]\nn = 3\n[random.distributions]\nbearing_deg = { uniform = [0, 360] }\n", "random.seed is missing"),
    ("[random]\nn = 0\nseed = 1\n[random.distributions]\nbearing_deg = { uniform = [0, 360] }\n", "random.n must be a whole number >= 1"),
    ("[random]\nn = 3\nseed = 1\n[random.distributions]\nbearing_deg = { gauss = [0, 360] }\n", "random.distributions.bearing_deg: unknown key(s) ['gauss']"),
    ("[random]\nn = 3\nseed = 1\n[random.distributions]\nbearing_deg = { uniform = [360, 0] }\n", "upper bound 0 is below lower bound 360"),
    ("[simulation]\nduration_s = 5\nfire_times_s = [6]\n[grid]\nbearing_deg = [0]\n", "simulation.fire_times_s: 6 s must lie in [0, duration_s = 5 s)"),
    ("[simulation]\nstep_s = -0.001\n[grid]\nbearing_deg = [0]\n", "simulation.step_s must be > 0"),
    ("[simulation]\nsteering = 'wheel'\n[grid]\nbearing_deg = [0]\n", "simulation.steering must be one of held, driver"),
    ("[simulation]\ndt = 0.001\n[grid]\nbearing_deg = [0]\n", "simulation: unknown key(s) ['dt']"),
    ("[grid]\nbearing_deg = [0]\n[outputs]\nx = 1\n", "unknown top-level key(s) ['outputs']"),
    ("[grid\nbearing_deg = [0]\n", "not valid TOML"),
]


@pytest.mark.parametrize("text,expected", MALFORMED, ids=[m[1][:40] for m in MALFORMED])
def test_malformed_description_is_rejected_naming_the_problem(tmp_path, sweep_fmu, variables, text, expected, capsys):
    p = write(tmp_path, text)
    with pytest.raises(specmod.SpecError) as e:
        specmod.load(p, variables)
    assert expected in str(e.value)
    # the CLI says the same and runs nothing
    out = tmp_path / "never.parquet"
    assert main(["run", str(p), "-o", str(out), "--fmu", str(sweep_fmu), "--serial"]) == 2
    err = capsys.readouterr().err
    assert expected in err and str(p) in err
    assert not out.exists() and not store.parts_dir(out).exists()


def test_designs(variables):
    g = specmod.parse(tomllib.loads(textwrap.dedent("""
        [grid]
        bearing_deg = { start = 0, stop = 360, step = 15 }
        speed_kmh = { start = 40, stop = 60, num = 3 }
        ammunition = ["57mm", 75]
        """)), variables)
    bearings = sorted({c["bearing_deg"] for c in g.cases})
    assert bearings == [15.0 * i for i in range(24)]
    assert sorted({c["speed_kmh"] for c in g.cases}) == [40.0, 50.0, 60.0]
    assert {c["ammunition"] for c in g.cases} == {"57mm", "75mm"}
    assert len(g.cases) == 24 * 3 * 2 and len(set(g.case_ids)) == len(g.cases)
    # the last key varies fastest, like nested loops in the written order
    assert [c["ammunition"] for c in g.cases[:2]] == ["57mm", "75mm"]

    text = """
        [random]
        n = 50
        seed = 7
        [random.distributions]
        bearing_deg = { uniform = [0, 360] }
        speed_kmh = { choice = [40, 60] }
        road_friction = { normal = [0.8, 0.3], clip = [0.3, 1.2] }
        custom_projectile_mass = { loguniform = [2, 10] }
        """
    a = specmod.parse(tomllib.loads(textwrap.dedent(text)), variables)
    b = specmod.parse(tomllib.loads(textwrap.dedent(text)), variables)
    c = specmod.parse(tomllib.loads(textwrap.dedent(text).replace("seed = 7", "seed = 8")), variables)
    assert a.cases == b.cases and a.case_ids == b.case_ids and a.cases != c.cases
    assert len(a.cases) == 50 and len(set(a.case_ids)) == 50
    assert all(0 <= x["bearing_deg"] <= 360 and x["speed_kmh"] in (40.0, 60.0)
               and 0.3 <= x["road_friction"] <= 1.2 and 2 <= x["custom_projectile_mass"] <= 10 for x in a.cases)


@pytest.mark.parametrize("example", sorted((ROOT / "sweep" / "examples").glob("*.toml")), ids=lambda p: p.name)
def test_examples_are_valid(example, variables):
    sw = specmod.load(example, variables)
    assert sw.cases


def test_plots_from_a_result_file(tmp_path, sweep_fmu, variables):
    text = """
    [simulation]
    duration_s = 0.6
    fire_times_s = [0.1]
    [grid]
    bearing_deg = [0, 90, 180, 270]
    speed_kmh = [40, 60]
    ammunition = ["57mm", "75mm"]
    road_friction = [1.0, 0.5]
    """
    sw = specmod.parse(tomllib.loads(textwrap.dedent(text)), variables)
    out = tmp_path / "p.parquet"
    run_sweep(sw, sweep_fmu, out, serial=True, progress=False)
    pdir = tmp_path / "plots"
    assert main(["plot", str(out), "-o", str(pdir), "--where", "road_friction=1"]) == 0
    names = sorted(p.name for p in pdir.glob("*.png"))
    assert names == ["lateral_displacement_heatmap.png", "lateral_displacement_polar.png", "lift_off_map.png",
                     "roll_angle_heatmap.png", "roll_angle_polar.png", "rollover_map.png",
                     "yaw_rate_heatmap.png", "yaw_rate_polar.png"]
    assert all((pdir / n).stat().st_size > 10_000 for n in names)
    # without --where the friction values split the figures
    assert main(["plot", str(out), "-o", str(tmp_path / "all"), "--kind", "heatmap"]) == 0
    assert (tmp_path / "all" / "yaw_rate_heatmap_road_friction=0.5.png").is_file()
    assert main(["plot", str(out), "--where", "bogus=1"]) == 2


def test_existing_scheduler_same_rows_twice(tmp_path, sweep_fmu):
    """--scheduler ADDRESS: a separately started scheduler and 2 workers that
    cannot import this source tree (they get it, and the FMU, from the sweep);
    two sweeps in a row on the same cluster give the serial rows."""
    import json
    import os
    import subprocess
    import time

    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    cwd = tmp_path / "cluster"
    cwd.mkdir()
    sched_file = cwd / "scheduler.json"
    procs = []
    try:
        procs.append(subprocess.Popen(
            [sys.executable, "-m", "dask", "scheduler", "--host", "127.0.0.1", "--port", "0",
             "--no-dashboard", "--scheduler-file", str(sched_file)],
            cwd=cwd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        deadline = time.monotonic() + 60
        while not sched_file.is_file() and time.monotonic() < deadline:
            time.sleep(0.2)
        assert sched_file.is_file(), "the scheduler did not start"
        procs.append(subprocess.Popen(
            [sys.executable, "-m", "dask", "worker", "--scheduler-file", str(sched_file),
             "--nworkers", "2", "--nthreads", "1", "--no-dashboard", "--local-directory", str(cwd / "w")],
            cwd=cwd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        address = json.loads(sched_file.read_text())["address"]
        from distributed import Client
        with Client(address, timeout=60) as c:
            c.wait_for_workers(2, timeout=60)
            assert c.run(lambda: __import__("importlib").util.find_spec("sweep") is None) == \
                {w: True for w in c.scheduler_info()["workers"]}
        desc = write(tmp_path, SMALL)
        serial = tmp_path / "serial.parquet"
        assert main(["run", str(desc), "-o", str(serial), "--fmu", str(sweep_fmu), "--serial", "--no-progress"]) == 0
        for k in range(2):
            out = tmp_path / f"remote{k}.parquet"
            assert main(["run", str(desc), "-o", str(out), "--fmu", str(sweep_fmu), "--scheduler", address,
                         "--no-progress"]) == 0
            pd.testing.assert_frame_equal(rows(out), rows(serial), check_exact=True)
            assert store.read_result(out)["worker"].nunique() == 2
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()


def test_driver_steering_brings_the_vehicle_back(tmp_path, sweep_fmu, variables):
    """[simulation] steering = "driver": the shared preview driver closes the
    loop in every case; the vehicle ends nearer its path than with the wheel held."""
    text = textwrap.dedent("""
        [simulation]
        duration_s = 5.0
        fire_times_s = [1.5]
        steering = "{steering}"
        [fixed]
        speed_kmh = 60
        ammunition = "75mm"
        [grid]
        bearing_deg = [90, 270]
        """)
    out = {}
    for steering in ("held", "driver"):
        sw = specmod.parse(tomllib.loads(text.format(steering=steering)), variables)
        r = run_sweep(sw, sweep_fmu, tmp_path / f"{steering}.parquet", serial=True, progress=False)
        assert r.complete and r.ok == 2
        out[steering] = store.read_result(tmp_path / f"{steering}.parquet").set_index("bearing_deg")
    for b in (90.0, 270.0):
        held, drv = out["held"].loc[b], out["driver"].loc[b]
        assert abs(drv["final_lateral_displacement_m"]) < 0.2 * abs(held["final_lateral_displacement_m"])
    # mirror symmetry survives the driver: 270 deg is 90 deg seen in a mirror
    d = out["driver"]
    assert d.loc[270.0, "final_lateral_displacement_m"] == pytest.approx(-d.loc[90.0, "final_lateral_displacement_m"],
                                                                      rel=1e-6, abs=1e-9)
