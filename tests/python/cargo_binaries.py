"""The native binaries the fmpy tests run: cargo examples and fmu-build.

`binary(name)` is the path of one of them under cargo's target directory
(``$CARGO_TARGET_DIR``, relative to the repository when relative, else
``target/``): ``release/examples/<name>`` for the examples in EXAMPLES,
``release/fmu-build`` for the FMU's builder.

./run-tests builds every one of them in its fmu-build step, in the same
``cargo build --release`` invocation as fmu-build itself (the arguments
printed by ``python3 tests/python/cargo_binaries.py --cargo-args``), so they
share its build of the library and cargo-test reuses them, and it sets
``RUN_TESTS_BINARIES_BUILT=1`` for pytest. The tests then run them directly:
a `cargo run` from a test would wait for cargo's lock on ``target/release``
for as long as cargo-test and the importer compile (six minutes in a
clean-clone run). Under run-tests a missing binary is an error that names
the list to add it to. Outside run-tests (a developer running one test
file) the first use of each binary in a process builds it with
``cargo build --release`` (a second or less when it is up to date), so that
a changed source is never tested through a stale binary.

A test that must exercise cargo itself keeps calling cargo (test_panic_guard.py
builds its hooked library into a target directory of its own).
"""

import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

#: the examples the tests run (examples/<name>.rs), test_docs.py's printed
#: regions among them (scripts/readme_figures.py runs a region's
#: `cargo run --release --example NAME` through `binary(NAME)`)
EXAMPLES = ("axle_stiffness", "firing_case", "paper_cases",
            "gun_aim", "ride_figures", "tyre_load", "yaw_decomposition")
#: the binaries of the workspace's other packages the tests run: {name: package}
BINS = {"fmu-build": "fmu-build"}
#: set by ./run-tests: every binary is built already, cargo is not called
PREBUILT_ENV = "RUN_TESTS_BINARIES_BUILT"

_checked = set()


def target_dir() -> Path:
    """Cargo's target directory, as fmu-build and avfmu.locate find it."""
    t = Path(os.environ.get("CARGO_TARGET_DIR") or "target")
    return t if t.is_absolute() else ROOT / t


def cargo_args() -> list:
    """What `cargo build --release` gets to build every binary of this list."""
    args = []
    for name, package in BINS.items():
        args += ["-p", package, "--bin", name]
    args += ["-p", "armoured_vehicle"]
    for name in EXAMPLES:
        args += ["--example", name]
    return args


def _fail(message: str):
    """A failed test with MESSAGE alone (no traceback), or RuntimeError outside pytest."""
    try:
        import pytest
    except ImportError:
        raise RuntimeError(message) from None
    pytest.fail(message, pytrace=False)


def binary(name: str) -> Path:
    """The path of binary NAME, built by cargo when not under ./run-tests."""
    if name in EXAMPLES:
        path, what = target_dir() / "release" / "examples" / name, ["-p", "armoured_vehicle", "--example", name]
    elif name in BINS:
        path, what = target_dir() / "release" / name, ["-p", BINS[name], "--bin", name]
    else:
        _fail(f"{name!r} is not a binary the tests may run: add it to EXAMPLES or BINS "
                          f"in {Path(__file__).relative_to(ROOT)}")
    if os.environ.get(PREBUILT_ENV) == "1":
        if not path.is_file():
            _fail(f"{path} not found although ${PREBUILT_ENV}=1 says the binaries are built: "
                              f"./run-tests's fmu-build step builds those {Path(__file__).relative_to(ROOT)} "
                              f"lists (`cargo build --release $(python3 {Path(__file__).relative_to(ROOT)} "
                              f"--cargo-args)`)")
        return path
    if name not in _checked:
        cargo = os.environ.get("CARGO") or shutil.which("cargo") or "cargo"
        cmd = [cargo, "build", "--quiet", "--release", *what]
        try:
            p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
        except OSError as e:
            _fail(f"cannot run {cmd[0]} to build {name} ({e}); build it with "
                              f"`cargo build --release {' '.join(what)}`")
        if p.returncode != 0:
            _fail(f"`{' '.join(cmd)}` failed (exit {p.returncode}):\n{p.stderr[-4000:]}")
        if not path.is_file():
            _fail(f"`{' '.join(cmd)}` succeeded but {path} does not exist")
        _checked.add(name)
    return path


def run(name: str, *args, **kwargs) -> subprocess.CompletedProcess:
    """Runs binary NAME with ARGS (subprocess.run's keywords; text output by default)."""
    kwargs.setdefault("text", True)
    kwargs.setdefault("capture_output", True)
    return subprocess.run([str(binary(name)), *map(str, args)], cwd=kwargs.pop("cwd", ROOT), **kwargs)


if __name__ == "__main__":
    if sys.argv[1:] != ["--cargo-args"]:
        sys.exit(f"usage: {sys.argv[0]} --cargo-args")
    print(" ".join(cargo_args()))
