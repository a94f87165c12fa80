"""The FMU file itself: fmpy's validation, the archive layout, the GUID and
the documentation, and that rebuilding gives the same bytes."""

import datetime
import os
import re
import subprocess
import zipfile

import pytest

import cargo_binaries
from conftest import ROOT, table_constants


def test_validate_fmu_reports_no_problem(fmu):
    from fmpy.validation import validate_fmu
    problems = validate_fmu(str(fmu))
    assert problems == [], "\n".join(problems)


DATE = re.compile(r' generationDateAndTime="([^"]*)"')


VERSION = re.compile(r'(<fmiModelDescription[^>]* version=")([^"]*)"')


def without_date(xml):
    return DATE.sub("", xml, count=1)


def project_version():
    text = (ROOT / "Cargo.toml").read_text()
    return re.search(r'^version = "([^"]+)"', text, re.M).group(1)


def without_release_version(xml):
    """The packed description with the committed file's version: fmu-build
    sets it to the Cargo.toml version, + the commit off a release tag."""
    return VERSION.sub(lambda m: m.group(1) + project_version() + '"', xml, count=1)


#: The binaries an FMU may hold (fmu_build::platforms), FMI 2.0 folder names.
PLATFORM_BINARIES = {
    "binaries/linux64/ArmouredVehicle.so",
    "binaries/win64/ArmouredVehicle.dll",
    "binaries/aarch64-linux/ArmouredVehicle.so",
}


def all_platforms(path):
    """Whether the FMU was built with --all-platforms (more than linux64)."""
    with zipfile.ZipFile(path) as z:
        return sum(n.startswith("binaries/") for n in z.namelist()) > 1


def expected_generation_date():
    """What fmu-build takes: $SOURCE_DATE_EPOCH, else HEAD's commit date."""
    epoch = os.environ.get("SOURCE_DATE_EPOCH") or subprocess.run(
        ["git", "log", "-1", "--format=%ct"], cwd=ROOT, capture_output=True, text=True, check=True).stdout
    return datetime.datetime.fromtimestamp(int(epoch), datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")


@pytest.mark.parametrize("which", ["fmi2", "fmi3"])
def test_descriptions_name_generation_date_author_and_licence(fmu, fmu3, which):
    """Issue 15, item 5: a deterministic generation date (the commit's),
    the author and the licence, in both FMUs."""
    from fmpy import read_model_description
    path = fmu if which == "fmi2" else fmu3
    md = read_model_description(str(path))
    assert md.generationDateAndTime == expected_generation_date()
    assert md.author and md.license == "MIT"


def test_archive_layout(fmu):
    with zipfile.ZipFile(fmu) as z:
        assert z.testzip() is None
        names = z.namelist()
        assert names[:2] == ["modelDescription.xml", "binaries/linux64/ArmouredVehicle.so"]
        binaries = [n for n in names if n.startswith("binaries/")]
        assert set(binaries) <= PLATFORM_BINARIES, binaries
        assert set(names) - set(binaries) == {"modelDescription.xml", "documentation/index.html",
                                              "documentation/model.md",
                                              "documentation/licenses/LICENSE.txt"}
        so = z.read("binaries/linux64/ArmouredVehicle.so")
        assert so[:4] == b"\x7fELF"
        for b in binaries:
            assert (z.getinfo(b).external_attr >> 16) & 0o111, b
        assert z.read("documentation/licenses/LICENSE.txt") == (ROOT / "LICENSE").read_bytes()
        packed = z.read("modelDescription.xml").decode()
        assert without_release_version(without_date(packed)) == (ROOT / "modelDescription.xml").read_text()


def test_model_description_identity(model_description):
    guid, ident = table_constants()
    md = model_description
    assert md.fmiVersion == "2.0"
    assert md.guid == guid
    assert md.coSimulation is not None and md.modelExchange is None
    assert md.coSimulation.modelIdentifier == ident
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    assert md.coSimulation.canGetAndSetFMUstate
    assert md.coSimulation.canSerializeFMUstate
    ex = md.defaultExperiment
    assert (float(ex.startTime), float(ex.stopTime), float(ex.stepSize)) == (0.0, 5.0, 0.001)


def test_variables_used_by_the_tests_exist(model_description):
    v = {x.name: x for x in model_description.modelVariables}
    for name, causality, type_ in [
        ("fire_trigger", "input", "Boolean"), ("turret_bearing", "input", "Real"),
        ("steering_wheel_angle", "input", "Real"), ("yaw_rate", "output", "Real"),
        ("lateral_displacement", "output", "Real"), ("shots_fired", "output", "Integer"),
        ("initial_speed", "parameter", "Real"), ("ammunition", "parameter", "Enumeration"),
    ]:
        assert v[name].causality == causality and v[name].type == type_, name


def test_documentation_lists_every_variable(fmu, model_description):
    with zipfile.ZipFile(fmu) as z:
        page = z.read("documentation/index.html").decode()
    for v in model_description.modelVariables:
        assert f"<code>{v.name}</code>" in page, v.name
    assert "Limits" in page


def test_rebuilding_gives_identical_bytes(fmu, tmp_path):
    """fmu-build --no-build packs the libraries already built into the same
    bytes again. It packs into a target directory of its own (the built
    libraries linked into it), never over target/fmu/, which the other
    pytest worker is reading (conftest.py, rule 2)."""
    before = fmu.read_bytes()
    before3 = fmu.with_name("ArmouredVehicle-fmi3.fmu").read_bytes()
    target = cargo_binaries.target_dir()
    fmu_build = cargo_binaries.binary("fmu-build")
    own = tmp_path / "target"
    own.mkdir()
    for libraries in ("x86_64-unknown-linux-gnu", "cross"):
        if (target / libraries).is_dir():
            (own / libraries).symlink_to(target / libraries)
    args = ["--no-build"] + (["--all-platforms"] if all_platforms(fmu) else [])
    subprocess.run([str(fmu_build), *args], cwd=ROOT, check=True,
                   capture_output=True, env={**os.environ, "CARGO_TARGET_DIR": str(own)})
    assert (own / "fmu" / "ArmouredVehicle.fmu").read_bytes() == before
    assert (own / "fmu" / "ArmouredVehicle-fmi3.fmu").read_bytes() == before3
