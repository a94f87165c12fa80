//! Cornering stiffness and peak forces of the tyre against its normal load:
//! the load-scaled 1987 set (the model's tyre) beside the set as published.
//!
//! `cargo run --release --example tyre_load` prints a table from 0 to twice
//! the static front load; `-- --csv` prints the same at 0.5 kN steps for
//! `scripts/plot_tyre_load.py` (docs/figures/tyre_load.png); `-- --markdown`
//! prints the table as docs/model.md shows it.
use std::process::ExitCode;

use armoured_vehicle::model::tyre::{cornering_stiffness_n_rad, factors, TyreParams};
use armoured_vehicle::model::{Vehicle, VehicleParams};

fn main() -> ExitCode {
    let (csv, markdown) = match std::env::args().nth(1).as_deref() {
        None => (false, false),
        Some("--csv") => (true, false),
        Some("--markdown") => (false, true),
        Some(other) => {
            eprintln!(
                "tyre_load: unknown argument {other:?} (expected nothing, --csv or --markdown)"
            );
            return ExitCode::from(2);
        }
    };
    let vehicle = match Vehicle::new(VehicleParams::default(), &Default::default()) {
        Ok(v) => v,
        Err(e) => {
            eprintln!("tyre_load: {e}");
            return ExitCode::FAILURE;
        }
    };
    let statics = vehicle.static_tyre_loads_n();
    let model = TyreParams::default();
    let published = TyreParams::sae_870421();
    let row = |fz: f64| {
        let [lat, lon, _] = factors(&model, fz);
        let [lat87, ..] = factors(&published, fz);
        (
            cornering_stiffness_n_rad(&model, fz),
            lat.d,
            lon.d,
            cornering_stiffness_n_rad(&published, fz),
            lat87.d,
        )
    };
    if csv {
        println!("load_n,cornering_stiffness_n_rad,peak_lateral_n,peak_longitudinal_n,sae870421_cornering_stiffness_n_rad,sae870421_peak_lateral_n");
        let top = 2.0 * statics[0];
        let mut fz: f64 = 500.0;
        while fz <= top + 1e-9 {
            let (k, dy, dx, k87, dy87) = row(fz);
            println!("{fz},{k},{dy},{dx},{k87},{dy87}");
            fz += 500.0;
        }
        return ExitCode::SUCCESS;
    }
    let loads = [
        (2000.0, ""),
        (statics[2], " (rear static)"),
        (10_000.0, ""),
        (statics[0], " (front static)"),
        (20_000.0, ""),
        (25_000.0, ""),
        (2.0 * statics[0], " (2x front static)"),
    ];
    // one row in the printed units: load kN, C_alpha kN/rad, C_alpha / Fz per deg, peak F_y kN,
    // mu_y, peak F_x kN, the published set's C_alpha kN/rad and peak F_y kN
    let shown = |fz: f64| {
        let (k, dy, dx, k87, dy87) = row(fz);
        [
            fz * 1e-3,
            k * 1e-3,
            (k / fz).to_radians(),
            dy * 1e-3,
            dy / fz,
            dx * 1e-3,
            k87 * 1e-3,
            dy87 * 1e-3,
        ]
    };
    if markdown {
        println!("| load kN | C_alpha kN/rad | C_alpha / Fz per deg | peak F_y kN (mu_y) | peak F_x kN | 1987 set as published: C_alpha kN/rad, peak F_y kN |");
        println!("|---|---|---|---|---|---|");
        for (fz, label) in loads {
            let [l, k, kf, dy, mu, dx, k87, dy87] = shown(fz);
            println!("| {l:.2}{label} | {k:.1} | {kf:.3} | {dy:.2} ({mu:.2}) | {dx:.2} | {k87:.1}, {dy87:.2} |");
        }
        return ExitCode::SUCCESS;
    }
    println!(
        "static loads: front {:.0} N, rear {:.0} N; load scale lambda = {:.3}; rated load {:.0} N",
        statics[0],
        statics[2],
        model.load_scale(),
        model.rated_load_n
    );
    println!("load kN | C_alpha kN/rad | C_alpha/Fz 1/deg | peak Fy kN | mu_y | peak Fx kN | 1987 set as published: C_alpha kN/rad, peak Fy kN");
    for (fz, _) in loads {
        let [l, k, kf, dy, mu, dx, k87, dy87] = shown(fz);
        println!("{l:7.2} | {k:14.1} | {kf:16.3} | {dy:10.2} | {mu:4.2} | {dx:10.2} | {k87:.1}, {dy87:.2}");
    }
    ExitCode::SUCCESS
}
