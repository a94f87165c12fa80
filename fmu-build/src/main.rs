//! fmu-build: builds `target/fmu/ArmouredVehicle.fmu` from this repository.
//!
//! ```text
//! cargo run --release -p fmu-build [-- --no-build] [--native] [--all-platforms] | --print-model-description | --print-fmi3-model-description | --print-c-header
//! ```
//!
//! Without `--all-platforms` the FMUs carry the Linux x86-64 binary only;
//! with it also Windows x86-64 and Linux aarch64 (fmu_build::platforms;
//! the cross toolchains: `source scripts/setup-env.sh && ensure_cross`, as
//! ./run-tests does). Every binary is checked as in step 2 below, for its
//! own format: an aarch64 ELF against the same glibc 2.17 baseline, the
//! Windows DLL for its exports and for importing Windows' own DLLs only.
//! The Linux x86-64 build runs at the same time as the cross builds (which
//! follow one another in `target/cross/`): each is mostly one compiler
//! process, so two cores finish them in the time of the longer lane.
//!
//! 1. builds the release library for the glibc 2.17 baseline:
//!    `cargo zigbuild --release --lib -p armoured_vehicle --target
//!    x86_64-unknown-linux-gnu.2.17` (cargo-zigbuild and the `ziglang` PyPI
//!    package, which `scripts/setup-env.sh` installs; `zig` is looked up on
//!    PATH, then in the repository's `.venv`). `--native` builds with plain
//!    `cargo build` for this machine's glibc instead (development only: the
//!    portability check then only warns). `--no-build` takes the library
//!    already built (of the flavour `--native` selects);
//! 2. checks that the cdylib exports every FMI 2.0 common and Co-Simulation
//!    function and every FMI 3.0 function, and (portable build) that it links only glibc's libraries
//!    and needs no symbol version newer than GLIBC_2.17;
//! 3. checks `modelDescription.xml` against the variable table
//!    (`armoured_vehicle::fmi::variables`);
//! 4. sets the packed descriptions' `version` (fmu_build::version: the
//!    Cargo.toml version, `+g<commit>` off a release tag) and checks the
//!    packed copy against the table again;
//! 5. writes the FMU, a deterministic zip of `modelDescription.xml`,
//!    `binaries/linux64/ArmouredVehicle.so` and `documentation/` (index.html
//!    generated from the table, plus docs/model.md when it exists), and the
//!    FMI 3.0 FMU `ArmouredVehicle-fmi3.fmu`: `modelDescription-fmi3.xml`
//!    (checked to be what the table implies) as its `modelDescription.xml`,
//!    the same library as `binaries/x86_64-linux/ArmouredVehicle.so`, the
//!    same documentation.
//!
//! The target directory is `$CARGO_TARGET_DIR` when set, else `target/` in
//! the repository; the FMU goes to `<target dir>/fmu/`. Any failed check
//! prints every difference found and exits with status 1.

use armoured_vehicle::fmi::variables::MODEL_IDENTIFIER;
use fmu_build::platforms::{binary_problems, Platform, Toolchain, LINUX_X86_64, PLATFORMS};
use fmu_build::portability::GLIBC_BASELINE;
use fmu_build::zip::{read_stored_zip, write_zip, Entry};
use fmu_build::{check_model_description, docs, portability_problems};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fmu-build lives in a subdirectory of the repository")
        .to_path_buf()
}

fn target_dir(root: &Path) -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) if !d.is_empty() => {
            let d = PathBuf::from(d);
            if d.is_absolute() {
                d
            } else {
                root.join(d)
            }
        }
        _ => root.join("target"),
    }
}

/// The cross builds' own target directory under the target directory:
/// another compiler (Debian's rustc-web), so its artifacts, the standard
/// library built per target among them, are kept apart and reused.
const CROSS_TARGET_DIR: &str = "cross";

/// Debian's rustc-web and cargo-web (rust-web-src provides the standard
/// library's sources for `-Zbuild-std`); `$FMU_BUILD_CROSS_CARGO` and
/// `$FMU_BUILD_CROSS_RUSTC` override them.
fn cross_tool(var: &str, default: &str) -> PathBuf {
    std::env::var_os(var)
        .filter(|v| !v.is_empty())
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(default))
}

/// cargo-zigbuild looks for `zig` on PATH, then runs `python -m ziglang`
/// with `$CARGO_ZIGBUILD_PYTHON_PATH`: point that at the repository's
/// `.venv`, where requirements.txt installs the `ziglang` package.
fn zig_python(root: &Path) -> Option<PathBuf> {
    let py = root.join(".venv").join("bin").join("python3");
    (std::env::var_os("CARGO_ZIGBUILD_PYTHON_PATH").is_none() && py.is_file()).then_some(py)
}

fn fail(msg: impl std::fmt::Display) -> ExitCode {
    eprintln!("fmu-build: error: {msg}");
    ExitCode::FAILURE
}

/// rustc flags that replace the build machine's paths in the cross
/// binaries (panic locations of the standard library, built here from
/// source, and of the crates.io crates it depends on) by fixed ones, so that
/// the same commit gives the same bytes whoever builds it and wherever:
/// `$CARGO_HOME` becomes `/cargo`, the compiler's sysroot `/rustc-sysroot`,
/// the repository `/build`. (rustup's prebuilt standard library, in the
/// Linux x86-64 binary, is remapped to `/rustc/<commit>` already.)
fn remap_flags(root: &Path, rustc: &Path) -> String {
    let cargo_home = std::env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cargo")));
    let sysroot = Command::new(rustc)
        .args(["--print", "sysroot"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| PathBuf::from(String::from_utf8_lossy(&o.stdout).trim()));
    let mut flags = Vec::new();
    for (from, to) in [
        (cargo_home, "/cargo"),
        (sysroot, "/rustc-sysroot"),
        (Some(root.to_path_buf()), "/build"),
    ] {
        if let Some(from) = from {
            flags.push(format!("--remap-path-prefix={}={to}", from.display()));
        }
    }
    // CARGO_ENCODED_RUSTFLAGS separates flags by 0x1f.
    flags.join("\u{1f}")
}

/// The cargo command that builds `platform`'s library.
fn build_command(root: &Path, target: &Path, platform: &Platform, native: bool) -> Command {
    let lib_args = ["--release", "--lib", "-p", "armoured_vehicle"];
    let mut cmd;
    match platform.toolchain {
        Toolchain::Host if native => {
            cmd = Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()));
            cmd.arg("build").args(lib_args);
        }
        Toolchain::Host => {
            cmd = Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()));
            cmd.arg("zigbuild")
                .args(lib_args)
                .args(["--target", platform.cargo_target]);
        }
        Toolchain::CrossZig | Toolchain::CrossMingw => {
            let cargo = cross_tool("FMU_BUILD_CROSS_CARGO", "/usr/bin/cargo");
            let rustc = cross_tool("FMU_BUILD_CROSS_RUSTC", "/usr/bin/rustc");
            if platform.toolchain == Toolchain::CrossZig {
                // cargo-zigbuild runs the cargo that $CARGO names.
                cmd = Command::new("cargo-zigbuild");
                cmd.arg("zigbuild").env("CARGO", &cargo);
            } else {
                cmd = Command::new(&cargo);
                cmd.arg("build").env(
                    "CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER",
                    "x86_64-w64-mingw32-gcc",
                );
            }
            // -Zbuild-std is unstable: RUSTC_BOOTSTRAP lets Debian's stable
            // compiler build its own standard library for the target.
            cmd.env("CARGO_ENCODED_RUSTFLAGS", remap_flags(root, &rustc))
                .args(lib_args)
                .args([
                    "-Zbuild-std=std,panic_unwind",
                    "--target",
                    platform.cargo_target,
                ])
                .arg("--target-dir")
                .arg(target.join(CROSS_TARGET_DIR))
                .env("RUSTC", rustc)
                .env("RUSTC_BOOTSTRAP", "1")
                // the rustup toolchain of `cargo run` must not leak in
                .env_remove("RUSTUP_TOOLCHAIN")
                .env_remove("RUSTDOC");
        }
    }
    if platform.toolchain != Toolchain::CrossMingw && !native {
        if let Some(py) = zig_python(root) {
            cmd.env("CARGO_ZIGBUILD_PYTHON_PATH", py);
        }
    }
    cmd.current_dir(root);
    cmd
}

/// Where cargo writes `platform`'s library.
fn library_path(target: &Path, platform: &Platform, native: bool) -> PathBuf {
    let dir = match platform.toolchain {
        Toolchain::Host if native => target.join("release"),
        Toolchain::Host => target.join(platform.rust_target).join("release"),
        _ => target
            .join(CROSS_TARGET_DIR)
            .join(platform.rust_target)
            .join("release"),
    };
    dir.join(platform.cargo_file)
}

fn build(root: &Path, target: &Path, platform: &Platform, native: bool) -> Result<(), String> {
    let mut cmd = build_command(root, target, platform, native);
    eprintln!("fmu-build: {}: {:?}", platform.name, cmd);
    let t0 = std::time::Instant::now();
    let status = cmd.status().map_err(|e| {
        format!(
            "cannot run {:?} for {}: {e} (install the toolchains: \
             `source scripts/setup-env.sh && ensure_zigbuild && ensure_venv && ensure_cross`, which ./run-tests does)",
            cmd.get_program(),
            platform.name
        )
    })?;
    if !status.success() {
        return Err(format!(
            "the build for {} failed ({status}); it needs cargo-zigbuild and zig for Linux, \
             Debian's rustc-web, cargo-web, rust-web-src and gcc-mingw-w64-x86-64 for the cross \
             builds (`source scripts/setup-env.sh && ensure_zigbuild && ensure_venv && ensure_cross`), \
             or build for this machine only with --native",
            platform.name
        ));
    }
    eprintln!(
        "fmu-build: {}: built in {:.0} s",
        platform.name,
        t0.elapsed().as_secs_f64()
    );
    Ok(())
}

/// Builds every platform's library: the host build (in the target
/// directory) and the cross builds (one after another: they share
/// `target/cross/`) at the same time, as two lanes of one-core compiler
/// work (`codegen-units = 1`), so a second core does not sit idle.
/// The first error in platform order is returned after both lanes end.
fn build_all(
    root: &Path,
    target: &Path,
    platforms: &[Platform],
    native: bool,
) -> Result<(), String> {
    let (host, cross): (Vec<&Platform>, Vec<&Platform>) = platforms
        .iter()
        .partition(|p| p.toolchain == Toolchain::Host);
    let lane = |lane: Vec<&Platform>| -> Result<(), String> {
        lane.into_iter()
            .try_for_each(|p| build(root, target, p, native))
    };
    let (host_result, cross_result) = std::thread::scope(|s| {
        let cross_lane = s.spawn(|| lane(cross));
        let host_result = lane(host);
        let cross_result = cross_lane
            .join()
            .unwrap_or_else(|_| Err("the cross builds' thread panicked".to_string()));
        (host_result, cross_result)
    });
    host_result.and(cross_result)
}

/// Reads and checks one platform's library; prints what it found.
fn checked_library(target: &Path, platform: &Platform, native: bool) -> Result<Vec<u8>, ExitCode> {
    let path = library_path(target, platform, native);
    let lib =
        std::fs::read(&path).map_err(|e| fail(format!("cannot read {}: {e}", path.display())))?;
    let (bm, bn) = GLIBC_BASELINE;
    let problems = if native {
        // A development build for this machine's glibc: its portability only
        // warns; the exports are checked all the same.
        if let Ok(p) = portability_problems(&lib) {
            for m in &p {
                eprintln!(
                    "fmu-build: warning: {} would not load on glibc {bm}.{bn}: {m}",
                    path.display()
                );
            }
        }
        binary_problems(platform, &lib).map(|p| {
            let portability = portability_problems(&lib).unwrap_or_default();
            p.into_iter()
                .filter(|m| !portability.contains(m))
                .collect::<Vec<_>>()
        })
    } else {
        binary_problems(platform, &lib)
    };
    match problems {
        Err(e) => Err(fail(format!("{}: {e}", path.display()))),
        Ok(p) if !p.is_empty() => {
            eprintln!(
                "fmu-build: error: {} ({}) is not fit to ship:",
                path.display(),
                platform.name
            );
            for m in &p {
                eprintln!("  {m}");
            }
            Err(ExitCode::FAILURE)
        }
        Ok(_) => {
            let system = match platform.format {
                fmu_build::platforms::Format::Pe => "imports Windows system DLLs only".to_string(),
                _ if native => "links glibc only (this machine's glibc)".to_string(),
                _ => format!("loads on glibc {bm}.{bn} and later"),
            };
            eprintln!(
                "fmu-build: {}: all {} FMI 2.0 and {} FMI 3.0 functions exported; {system}",
                platform.name,
                fmu_build::REQUIRED_FMI2_CS_SYMBOLS.len(),
                fmu_build::REQUIRED_FMI3_SYMBOLS.len(),
            );
            Ok(lib)
        }
    }
}

fn main() -> ExitCode {
    let mut build_libs = true;
    let mut native = false;
    let mut all_platforms = false;
    for a in std::env::args().skip(1) {
        match a.as_str() {
            "--no-build" => build_libs = false,
            "--native" => native = true,
            "--all-platforms" => all_platforms = true,
            "--print-model-description" => {
                print!(
                    "{}",
                    armoured_vehicle::fmi::model_description::model_description_xml()
                );
                return ExitCode::SUCCESS;
            }
            "--print-fmi3-model-description" => {
                print!(
                    "{}",
                    armoured_vehicle::fmi3::model_description::model_description_xml()
                );
                return ExitCode::SUCCESS;
            }
            "--print-c-header" => {
                print!("{}", fmu_build::c_header::c_header());
                return ExitCode::SUCCESS;
            }
            "-h" | "--help" => {
                println!("usage: cargo run --release -p fmu-build [-- --no-build] [--native] [--all-platforms] | --print-model-description | --print-fmi3-model-description | --print-c-header\n\nBuilds <target dir>/fmu/{MODEL_IDENTIFIER}.fmu and {MODEL_IDENTIFIER}-fmi3.fmu; see fmu-build/src/main.rs.");
                return ExitCode::SUCCESS;
            }
            other => return fail(format!("unknown argument {other:?} (try --help)")),
        }
    }
    if native && all_platforms {
        return fail("--native builds for this machine only: drop it for --all-platforms");
    }
    let root = repo_root();
    let target = target_dir(&root);
    let platforms: Vec<Platform> = if all_platforms {
        PLATFORMS.to_vec()
    } else {
        vec![LINUX_X86_64]
    };

    let mut libs = Vec::new();
    if build_libs {
        if let Err(e) = build_all(&root, &target, &platforms, native) {
            return fail(e);
        }
    }
    for p in &platforms {
        match checked_library(&target, p, native) {
            Ok(lib) => libs.push((*p, lib)),
            Err(code) => return code,
        }
    }

    let md_path = root.join("modelDescription.xml");
    let md = match std::fs::read_to_string(&md_path) {
        Ok(s) => s,
        Err(e) => return fail(format!("cannot read {}: {e}", md_path.display())),
    };
    if let Err(diffs) = check_model_description(&md) {
        eprintln!(
            "fmu-build: error: modelDescription.xml differs from the variable table (src/fmi/variables.rs) in {} place(s):",
            diffs.len()
        );
        for d in &diffs {
            eprintln!("  {d}");
        }
        return ExitCode::FAILURE;
    }
    eprintln!("fmu-build: modelDescription.xml matches the variable table");

    // The FMI 3.0 description is generated from the same table: the
    // committed file must be exactly what the table implies.
    let md3_path = root.join("modelDescription-fmi3.xml");
    let md3 = match std::fs::read_to_string(&md3_path) {
        Ok(s) => s,
        Err(e) => return fail(format!("cannot read {}: {e}", md3_path.display())),
    };
    if md3 != armoured_vehicle::fmi3::model_description::model_description_xml() {
        return fail(
            "modelDescription-fmi3.xml is not the one the variable table implies: regenerate it with \
             `cargo test --lib write_fmi3_model_description -- --ignored`",
        );
    }
    eprintln!("fmu-build: modelDescription-fmi3.xml matches the variable table");

    // The packed descriptions carry the release's version and the
    // generation date; only those two attributes differ from the committed
    // (checked) files, which the re-check of the packed FMI 2.0 copy and
    // the comparison of the FMI 3.0 copy below make sure of.
    let version = match fmu_build::version::fmu_version(&root, env!("CARGO_PKG_VERSION")) {
        Ok(v) => v,
        Err(e) => return fail(e),
    };
    eprintln!("fmu-build: version {version}");
    let date = fmu_build::date::generation_date(&root);
    match &date {
        Some(d) => eprintln!("fmu-build: generationDateAndTime {d}"),
        None => eprintln!("fmu-build: warning: no SOURCE_DATE_EPOCH and no git commit date: no generationDateAndTime"),
    }
    let pack = |xml: &str| -> Result<String, String> {
        let x = fmu_build::version::with_version(xml, &version)?;
        Ok(match &date {
            Some(d) => fmu_build::date::with_generation_date(&x, d),
            None => x,
        })
    };
    let (md, md3) = match (pack(&md), pack(&md3)) {
        (Ok(a), Ok(b)) => (a, b),
        (Err(e), _) | (_, Err(e)) => return fail(e),
    };
    if let Err(diffs) = check_model_description(&md) {
        return fail(format!(
            "the packed modelDescription.xml no longer matches the table: {diffs:?}"
        ));
    }
    let unpack = |x: &str| {
        let x = fmu_build::version::with_version(x, env!("CARGO_PKG_VERSION")).unwrap_or_default();
        match x.find(" generationDateAndTime=\"") {
            Some(a) => {
                let b = a + 24 + x[a + 24..].find('"').unwrap_or(0) + 1;
                format!("{}{}", &x[..a], &x[b..])
            }
            None => x,
        }
    };
    if unpack(&md3) != armoured_vehicle::fmi3::model_description::model_description_xml() {
        return fail(
            "the packed FMI 3.0 description differs from the table's in more than version and date",
        );
    }

    let model_md = std::fs::read(root.join("docs").join("model.md")).ok();
    let license = match std::fs::read(root.join("LICENSE")) {
        Ok(l) => l,
        Err(e) => return fail(format!("cannot read LICENSE: {e}")),
    };
    // Each FMU carries the page of its own API and platform folders.
    let documentation = |entries: &mut Vec<Entry>, fmi: docs::Fmi, platforms: &[docs::Platform]| {
        entries.push(Entry::file(
            "documentation/index.html",
            docs::index_html(fmi, platforms, model_md.is_some()).into_bytes(),
        ));
        if let Some(m) = &model_md {
            entries.push(Entry::file("documentation/model.md", m.clone()));
        }
        // FMI 3.0 (section 2.5.1) names this folder for the licenses;
        // FMI 2.0 leaves documentation/ free: the same file in both.
        entries.push(Entry::file(
            "documentation/licenses/LICENSE.txt",
            license.clone(),
        ));
    };
    // One binary per platform, both APIs: FMI 2.0 names its platform
    // folders linux64/win64 (aarch64-linux by the FMI 3.0 tuple), FMI 3.0
    // by the platform tuple.
    let mut fmi2 = vec![Entry::file("modelDescription.xml", md.into_bytes())];
    let mut fmi3 = vec![Entry::file("modelDescription.xml", md3.into_bytes())];
    for (p, lib) in &libs {
        let file = format!("{MODEL_IDENTIFIER}.{}", p.extension);
        fmi2.push(Entry::executable(
            &format!("binaries/{}/{file}", p.fmi2_folder),
            lib.clone(),
        ));
        fmi3.push(Entry::executable(
            &format!("binaries/{}/{file}", p.fmi3_folder),
            lib.clone(),
        ));
    }
    let fmi2_platforms: Vec<docs::Platform> = libs
        .iter()
        .map(|(p, _)| (p.fmi2_folder, p.runs_on))
        .collect();
    let fmi3_platforms: Vec<docs::Platform> = libs
        .iter()
        .map(|(p, _)| (p.fmi3_folder, p.runs_on))
        .collect();
    documentation(&mut fmi2, docs::Fmi::V2, &fmi2_platforms);
    documentation(&mut fmi3, docs::Fmi::V3, &fmi3_platforms);
    let out_dir = target.join("fmu");
    for (entries, file) in [
        (fmi2, format!("{MODEL_IDENTIFIER}.fmu")),
        (fmi3, format!("{MODEL_IDENTIFIER}-fmi3.fmu")),
    ] {
        if let Err(e) = write_fmu(&entries, &out_dir, &file) {
            return fail(e);
        }
    }
    ExitCode::SUCCESS
}

/// Writes one FMU: a deterministic zip, read back, renamed into place.
fn write_fmu(entries: &[Entry], out_dir: &Path, file: &str) -> Result<(), String> {
    let zip = write_zip(entries)?;
    read_stored_zip(&zip).map_err(|e| format!("the written zip does not read back: {e}"))?;
    let out = out_dir.join(file);
    let tmp = out_dir.join(format!(".{file}.tmp"));
    std::fs::create_dir_all(out_dir)
        .and_then(|_| std::fs::write(&tmp, &zip))
        .and_then(|_| std::fs::rename(&tmp, &out))
        .map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    println!(
        "fmu-build: wrote {} ({} bytes, CRC-32 {:08x})",
        out.display(),
        zip.len(),
        fmu_build::zip::crc32(&zip)
    );
    Ok(())
}
