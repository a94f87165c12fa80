//! Where the yaw of each paper case comes from: the hull's yaw moment split
//! by source (front tyres' lateral forces, rear tyres', aligning moments,
//! longitudinal tyre forces, recoil, turret reaction), each integrated twice
//! over the hull's yaw inertia into its contribution to the yaw rate and the
//! heading.
//!
//! `cargo run --release --example yaw_decomposition` prints, per case, the
//! contributions to the yaw rate at its peak and to the heading at 5 s, and
//! the speed lost to the shot; `-- --governor` runs the same with the
//! optional PI speed governor (3 000 N m per m/s, 1 500 N m per m) in place
//! of the held throttle; `-- --markdown` prints the same, rounded, as the
//! table of docs/validation.md ("Where the yaw comes from").
use std::process::ExitCode;

use armoured_vehicle::model::gun::Ammunition;
use armoured_vehicle::model::vehicle::YawMoments;
use armoured_vehicle::model::{Inputs, Vehicle, VehicleParams};
use armoured_vehicle::study::{paper_cases, DURATION_S, FIRE_TIME_S, SAMPLE_STEP_S};

fn parts(m: &YawMoments) -> [f64; 6] {
    [
        m.front_tyres_nm,
        m.rear_tyres_nm,
        m.aligning_nm,
        m.longitudinal_nm,
        m.recoil_nm,
        m.turret_reaction_nm,
    ]
}

fn main() -> ExitCode {
    let (mut governor, mut markdown) = (false, false);
    for arg in std::env::args().skip(1) {
        match arg.as_str() {
            "--governor" => governor = true,
            "--markdown" => markdown = true,
            other => {
                eprintln!(
                    "yaw_decomposition: unknown argument {other:?} (expected --governor, --markdown)"
                );
                return ExitCode::from(2);
            }
        }
    }
    if markdown {
        println!("| case | peak yaw rate rad/s (at s) | its contributions, rad/s | heading at 5 s, rad | its contributions, rad | speed change km/h |");
        println!("|---|---|---|---|---|---|");
    } else {
        println!("contributions [front tyres, rear tyres, aligning, longitudinal, recoil, turret] in rad/s (yaw rate at its peak) and rad (heading at 5 s)");
        println!("case | peak yaw rate at t | its contributions | heading at 5 s | its contributions (sum) | speed change km/h");
    }
    for (case, _) in paper_cases() {
        let mut p = VehicleParams::default();
        p.sim.initial_speed_m_s = case.speed_km_h / 3.6;
        p.gun.ammunition = case.ammunition;
        if governor {
            p.powertrain.speed_gain_nm_per_m_s = 3000.0;
            p.powertrain.speed_integral_gain_nm_per_m = 1500.0;
        }
        let mut u = Inputs {
            turret_bearing_rad: case.bearing_deg.to_radians(),
            ..Default::default()
        };
        let mut v = match Vehicle::new(p, &u) {
            Ok(v) => v,
            Err(e) => {
                eprintln!("yaw_decomposition: {e}");
                return ExitCode::FAILURE;
            }
        };
        let inertia = v.hull_yaw_inertia_kg_m2();
        let n = (DURATION_S / SAMPLE_STEP_S).round() as usize;
        let fire_step = (FIRE_TIME_S / SAMPLE_STEP_S).round() as usize;
        let dt = SAMPLE_STEP_S;
        // Trapezoidal integration of each source's yaw acceleration.
        let mut rate = [0.0; 6];
        let mut heading = [0.0; 6];
        let mut prev = parts(&v.yaw_moments());
        let mut peak = (0.0_f64, 0.0, [0.0; 6]);
        for k in 0..n {
            u.fire_trigger = k == fire_step;
            if let Err(e) = v.advance_to((k + 1) as f64 * dt, &u) {
                eprintln!("yaw_decomposition: {e}");
                return ExitCode::FAILURE;
            }
            let now = parts(&v.yaw_moments());
            for j in 0..6 {
                let before = rate[j];
                rate[j] += 0.5 * (prev[j] + now[j]) / inertia * dt;
                heading[j] += 0.5 * (before + rate[j]) * dt;
            }
            prev = now;
            let r = v.outputs().yaw_rate_rad_s;
            if r.abs() > peak.0.abs() {
                peak = (r, v.time_s(), rate);
            }
        }
        let o = v.outputs();
        let round = if case.ammunition == Ammunition::KWK42_75MM {
            "75 mm"
        } else {
            "57 mm"
        };
        let fmt = |x: &[f64; 6], digits: usize| {
            x.iter()
                .map(|c| format!("{c:+.digits$}"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let speed_change_km_h = (o.longitudinal_speed_m_s - case.speed_km_h / 3.6) * 3.6;
        if markdown {
            println!(
                "| {}, {round}, {} | {:+.4} ({:.2}) | {} | {:+.3} | {} | {:+.1} |",
                case.speed_km_h,
                case.bearing_deg,
                peak.0,
                peak.1,
                fmt(&peak.2, 3),
                o.yaw_angle_rad,
                fmt(&heading, 2),
                speed_change_km_h
            );
            continue;
        }
        println!(
            "{} km/h {round} {} deg | {:+.4} at {:.2} s | [{}] | {:+.4} | [{}] ({:+.4}) | {:+.2}",
            case.speed_km_h,
            case.bearing_deg,
            peak.0,
            peak.1,
            fmt(&peak.2, 4),
            o.yaw_angle_rad,
            fmt(&heading, 3),
            heading.iter().sum::<f64>(),
            speed_change_km_h
        );
    }
    ExitCode::SUCCESS
}
