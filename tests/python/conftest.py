"""Shared fixtures of the fmpy tests.

The FMU is target/fmu/ArmouredVehicle.fmu (under $CARGO_TARGET_DIR when set),
or $ARMOURED_VEHICLE_FMU; the FMI 3.0 FMU ArmouredVehicle-fmi3.fmu beside it,
or $ARMOURED_VEHICLE_FMU3. It is built by `cargo run --release -p fmu-build`
(./run-tests does that first). A missing FMU is an error, never a skip.

Parallel safety: ./run-tests runs this suite with two pytest-xdist workers
(`pytest -n 2 --dist loadscope`, two processes that share the checkout, the
target directory and the machine; a module's tests run in one of them). Every test must pass in either worker, in any order,
beside any other test. The rules:

1. Write only below `tmp_path` / `tmp_path_factory` (unique per worker and
   test). Never write into the checkout: no fixed output folder (pass
   `--out tmp_path / ...` to the study, sweep and calibrate commands), no
   generated file beside the sources, no fixed name in /tmp.
2. Unpack an FMU with the `unzipdir` fixture or into `tmp_path`, never into
   a shared folder; never modify the FMUs in target/fmu/ (read them).
3. Servers bind port 0 on 127.0.0.1 (the system picks a free port; read it
   back from the socket); Dask clusters get `scheduler_port=0` (the
   LocalCluster default) and `dashboard_address=":0"`. No fixed port.
4. The examples and fmu-build are run through `cargo_binaries.binary()` /
   `cargo_binaries.run()` (cargo_binaries.py): ./run-tests builds them
   before pytest, so no test waits for cargo's lock on target/release
   while other steps compile; outside run-tests they are built on first
   use. A fixture that must build with cargo itself (test_panic_guard.py)
   names its own `--target-dir` under target/: cargo's lock on a target
   directory makes a second worker wait for the first build and then
   reuse it, so a build happens once.
5. Session fixtures run once per worker, not once per run: they must not
   assume they are alone (rules 1-4 apply to them too).
6. Environment variables through `monkeypatch` only; no test relies on
   another test's side effects or on running first.
7. Keep a test to one core: process pools (Dask, multiprocessing) start at
   most 2 workers, and only where the pool is what the test checks.

`pytest -n 0` (or without -n) runs the suite in one process, for debugging.
"""

import io
import os
import re
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))
sys.path.insert(0, str(ROOT))

from avfmu import default_fmu_path  # noqa: E402

import cargo_binaries  # noqa: E402  (the examples and fmu-build, built once by ./run-tests)


def fmu_path() -> Path:
    """The one rule of avfmu.locate: $ARMOURED_VEHICLE_FMU, else the target dir's FMU."""
    return default_fmu_path()


def table_constants():
    """GUID and model identifier from src/fmi_core/variables/mod.rs, the source of truth."""
    src = (ROOT / "src" / "fmi_core" / "variables" / "mod.rs").read_text()
    guid = re.search(r'pub const GUID: &str = "([^"]+)"', src).group(1)
    ident = re.search(r'pub const MODEL_IDENTIFIER: &str = "([^"]+)"', src).group(1)
    return guid, ident


@pytest.fixture(scope="session")
def fmu() -> Path:
    p = fmu_path()
    if not p.is_file():
        pytest.fail(f"{p} not found: build it with `cargo run --release -p fmu-build`", pytrace=False)
    return p


def fmu3_path() -> Path:
    """The FMI 3.0 FMU beside the FMI 2.0 one (or $ARMOURED_VEHICLE_FMU3)."""
    env = os.environ.get("ARMOURED_VEHICLE_FMU3")
    return Path(env) if env else fmu_path().with_name("ArmouredVehicle-fmi3.fmu")


@pytest.fixture(scope="session")
def fmu3() -> Path:
    p = fmu3_path()
    if not p.is_file():
        pytest.fail(f"{p} not found: build it with `cargo run --release -p fmu-build`", pytrace=False)
    return p


@pytest.fixture(scope="session")
def model_description(fmu):
    from fmpy import read_model_description
    return read_model_description(str(fmu))


@pytest.fixture(scope="session")
def unzipdir(fmu, tmp_path_factory):
    from fmpy import extract
    d = tmp_path_factory.mktemp("fmu")
    extract(str(fmu), unzipdir=str(d))
    return d


class Slave:
    """An FMU2Slave with variables addressed by name."""

    def __init__(self, md, unzipdir, instance_name="instance"):
        from fmpy.fmi2 import FMU2Slave
        self.md = md
        self.vars = {v.name: v for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=str(unzipdir),
                             modelIdentifier=md.coSimulation.modelIdentifier,
                             instanceName=instance_name)
        self.fmu.instantiate()
        self.t = 0.0

    def vr(self, name):
        return self.vars[name].valueReference

    def set(self, **values):
        for name, value in values.items():
            v = self.vars[name]
            if v.type == "Real":
                self.fmu.setReal([v.valueReference], [float(value)])
            elif v.type == "Boolean":
                self.fmu.setBoolean([v.valueReference], [bool(value)])
            else:
                self.fmu.setInteger([v.valueReference], [int(value)])

    def get(self, name):
        v = self.vars[name]
        if v.type == "Real":
            return self.fmu.getReal([v.valueReference])[0]
        if v.type == "Boolean":
            return self.fmu.getBoolean([v.valueReference])[0]
        return self.fmu.getInteger([v.valueReference])[0]

    def outputs(self):
        """All Real outputs, in ModelVariables order, as an array."""
        vrs = [v.valueReference for v in self.md.modelVariables if v.causality == "output" and v.type == "Real"]
        return np.array(self.fmu.getReal(vrs))

    def init(self, **start_values):
        # the tests fire their own shots: the FMU's scheduled one (where it has one) is off
        if "scheduled_shot_enabled" in self.vars:
            start_values.setdefault("scheduled_shot_enabled", False)
        self.fmu.setupExperiment(startTime=0.0)
        self.set(**start_values)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.t = 0.0

    def run(self, until, h, record=("yaw_rate", "lateral_displacement"), **inputs):
        """Steps from the current time to `until` with step h, at the
        communication points k * h (as fmpy computes them, not an accumulated
        sum); returns the recorded values after each step, one row per step."""
        rows = []
        k0, k1 = int(round(self.t / h)), int(round(until / h))
        self.set(**inputs)
        for k in range(k0, k1):
            self.fmu.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
            rows.append([self.get(r) for r in record])
        self.t = k1 * h
        return np.array(rows)

    def close(self):
        try:
            self.fmu.terminate()
        finally:
            self.fmu.freeInstance()


@pytest.fixture
def slave_factory(model_description, unzipdir):
    made = []

    def make(name="instance"):
        s = Slave(model_description, unzipdir, name)
        made.append(s)
        return s

    yield make
    for s in made:
        try:
            s.close()
        except Exception:
            pass


FIRING_CASE = dict(initial_speed=60 / 3.6, ammunition=2, turret_bearing=np.pi / 2)

_native_cache = {}


def native(*args):
    """The native model (examples/firing_case.rs) as a structured array."""
    key = tuple(args)
    if key not in _native_cache:
        p = cargo_binaries.run("firing_case", *args)
        assert p.returncode == 0, f"firing_case {' '.join(map(str, args))} failed:\n{p.stderr}"
        _native_cache[key] = np.genfromtxt(io.StringIO(p.stdout), delimiter=",", names=True)
    return _native_cache[key]
