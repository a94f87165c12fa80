//! One run of the work-precision benchmark (benchmarks/work_precision.py)
//! on the native model: a case, an integrator and its step, the yaw rate,
//! lateral displacement, roll angle and smallest normal load at every 1 ms
//! communication point as CSV on stdout.
//!
//! ```text
//! cargo run --release --example work_precision -- CASE [--integrator split|coupled-heun|coupled-rk3|coupled-wide-rk2|coupled-rk4]
//!     [--step-s 0.001] [--steering-substep-s 0.00025]
//! ```
//!
//! CASE is `paper:N` (the paper's firing case N = 0..7 in the paper's
//! order: trigger at 1.5 s held for one 1 ms communication step, 5 s),
//! `step-steer` (ISO 7401: 80 km/h, the wheel turned at 400 deg/s to 40 deg
//! at 0.5 s, 4 s) or `sine-dwell` (FMVSS 126: 80 km/h, 0.7 Hz sine of
//! 40 deg amplitude from 0.5 s with a 0.5 s dwell at its second peak, 4 s).
//! The inputs are held over each communication step at their value at its
//! start, as an FMI importer holds them. The stepping is in
//! `work_precision_simulate`, which callgrind's `--toggle-collect` counts
//! alone.

use armoured_vehicle::model::{Inputs, Integrator, Vehicle, VehicleParams};
use armoured_vehicle::study::{paper_cases, DURATION_S, FIRE_TIME_S};
use std::process::ExitCode;

/// Communication step, s.
const COMM_S: f64 = 1e-3;

#[derive(Clone, Copy)]
enum Case {
    Paper(usize),
    StepSteer,
    SineDwell,
}

/// Steering-wheel angle of the manoeuvres at time `t_s`, rad.
fn steering_wheel_angle_rad(case: Case, t_s: f64) -> f64 {
    let amplitude = 40f64.to_radians();
    let start = 0.5;
    match case {
        Case::Paper(_) => 0.0,
        Case::StepSteer => {
            let rate = 400f64.to_radians();
            ((t_s - start) * rate).clamp(0.0, amplitude)
        }
        Case::SineDwell => {
            let f = 0.7;
            let w = 2.0 * std::f64::consts::PI * f;
            let dwell = 0.5;
            let t = t_s - start;
            let peak2 = 0.75 / f;
            if t < 0.0 {
                0.0
            } else if t < peak2 {
                amplitude * (w * t).sin()
            } else if t < peak2 + dwell {
                -amplitude
            } else if t < 1.0 / f + dwell {
                amplitude * (w * (t - dwell)).sin()
            } else {
                0.0
            }
        }
    }
}

/// Steps the vehicle over the case's communication points into `rows`
/// (time, yaw rate, lateral displacement, roll angle, the smallest of the
/// four normal loads).
#[inline(never)]
fn work_precision_simulate(
    vehicle: &mut Vehicle,
    case: Case,
    inputs: &mut Inputs,
    stop_s: f64,
    rows: &mut Vec<[f64; 5]>,
) -> Result<(), String> {
    let n = (stop_s / COMM_S).round() as usize;
    for k in 0..n {
        let t = k as f64 * COMM_S;
        inputs.steering_wheel_angle_rad = steering_wheel_angle_rad(case, t);
        inputs.fire_trigger =
            matches!(case, Case::Paper(_)) && k == (FIRE_TIME_S / COMM_S).round() as usize;
        vehicle
            .advance_to((k + 1) as f64 * COMM_S, inputs)
            .map_err(|e| e.to_string())?;
        let o = vehicle.outputs();
        rows.push([
            o.time_s,
            o.yaw_rate_rad_s,
            o.lateral_displacement_m,
            o.roll_angle_rad,
            o.normal_load_n
                .iter()
                .copied()
                .fold(f64::INFINITY, f64::min),
        ]);
    }
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(case_arg) = args.first() else {
        eprintln!("work_precision: CASE (paper:N, step-steer, sine-dwell) is required");
        return ExitCode::FAILURE;
    };
    let case = match case_arg.as_str() {
        "step-steer" => Case::StepSteer,
        "sine-dwell" => Case::SineDwell,
        other => match other.strip_prefix("paper:").and_then(|n| n.parse().ok()) {
            Some(n) if n < 8 => Case::Paper(n),
            _ => {
                eprintln!("work_precision: unknown case {other}");
                return ExitCode::FAILURE;
            }
        },
    };
    let mut params = VehicleParams::default();
    let mut inputs = Inputs::default();
    let stop_s = match case {
        Case::Paper(n) => {
            let (c, _) = paper_cases()[n];
            params.gun.ammunition = c.ammunition;
            params.sim.initial_speed_m_s = c.speed_km_h / 3.6;
            inputs.turret_bearing_rad = c.bearing_deg.to_radians();
            DURATION_S
        }
        Case::StepSteer | Case::SineDwell => {
            params.sim.initial_speed_m_s = 80.0 / 3.6;
            4.0
        }
    };
    let mut i = 1;
    while i < args.len() {
        let (a, v) = (args[i].as_str(), args.get(i + 1));
        let Some(v) = v else {
            eprintln!("work_precision: {a} needs a value");
            return ExitCode::FAILURE;
        };
        match a {
            "--integrator" => {
                params.sim.integrator = match v.as_str() {
                    "split" => Integrator::Split,
                    "coupled-heun" => Integrator::CoupledHeun,
                    "coupled-rk3" => Integrator::CoupledRk3,
                    "coupled-rk4" => Integrator::CoupledRk4,
                    "coupled-wide-rk2" => Integrator::CoupledWideRk2,
                    other => {
                        eprintln!("work_precision: unknown integrator {other}");
                        return ExitCode::FAILURE;
                    }
                }
            }
            "--step-s" | "--steering-substep-s" => {
                let Ok(x) = v.parse::<f64>() else {
                    eprintln!("work_precision: {a}: not a number: {v}");
                    return ExitCode::FAILURE;
                };
                if a == "--step-s" {
                    params.sim.step_s = x;
                } else {
                    params.steering.max_substep_s = x;
                }
            }
            _ => {
                eprintln!("work_precision: unknown argument {a}");
                return ExitCode::FAILURE;
            }
        }
        i += 2;
    }
    let mut vehicle = match Vehicle::new(params, &inputs) {
        Ok(v) => v,
        Err(e) => {
            eprintln!("work_precision: {e}");
            return ExitCode::FAILURE;
        }
    };
    let mut rows = Vec::with_capacity((stop_s / COMM_S).round() as usize);
    if let Err(e) = work_precision_simulate(&mut vehicle, case, &mut inputs, stop_s, &mut rows) {
        eprintln!("work_precision: {e}");
        return ExitCode::FAILURE;
    }
    println!("time_s,yaw_rate_rad_s,lateral_displacement_m,roll_angle_rad,min_normal_load_n");
    for r in rows {
        println!("{:.6},{:e},{:e},{:e},{:e}", r[0], r[1], r[2], r[3], r[4]);
    }
    ExitCode::SUCCESS
}
