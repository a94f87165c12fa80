//! The gun's aim error in the paper's eight firing cases (section 4.2, the
//! steering wheel held) on the native model: the peak |error| in azimuth
//! and in elevation against the commanded line of fire (docs/model.md,
//! "Gun aim"), and the errors one functional cycle after the shot, when a
//! burst's next round would leave.
//!
//! `cargo run --release --example gun_aim` prints the table of
//! docs/model.md, "Gun aim".
use std::process::ExitCode;

use armoured_vehicle::model::gun::Ammunition;
use armoured_vehicle::model::VehicleParams;
use armoured_vehicle::study::{paper_cases, run_case};

fn main() -> ExitCode {
    let params = VehicleParams::default();
    println!("speed km/h | round | bearing deg | peak azimuth error mrad | peak elevation error mrad | at the next round (t + t_FC): azimuth, elevation mrad");
    for (case, _) in paper_cases() {
        let r = match run_case(&case, &params) {
            Ok(r) => r,
            Err(e) => {
                eprintln!("gun_aim: case failed: {e}");
                return ExitCode::FAILURE;
            }
        };
        let round = if case.ammunition == Ammunition::KWK42_75MM {
            "75 mm"
        } else {
            "57 mm"
        };
        let (az, el) = r.aim_error_at_next_round_rad;
        println!(
            "{:>10} | {round} | {:>11} | {:>23.2} | {:>25.2} | {:+.2}, {:+.2}",
            case.speed_km_h,
            case.bearing_deg,
            1e3 * r.peak_aim_error_azimuth_rad,
            1e3 * r.peak_aim_error_elevation_rad,
            1e3 * az,
            1e3 * el
        );
    }
    ExitCode::SUCCESS
}
