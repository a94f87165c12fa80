//! The paper's firing study (section 4.2) on the native model: one case is
//! a speed, a round and a turret bearing, with the trigger pulled at 1.5 s.

use crate::model::gun::Ammunition;
use crate::model::{Inputs, Vehicle, VehicleParams};

/// One case of the study.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FiringCase {
    pub speed_km_h: f64,
    pub ammunition: Ammunition,
    pub bearing_deg: f64,
}

/// The paper's published figures for a case (section 4.2, notes table).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaperFigures {
    pub peak_yaw_rate_rad_s: f64,
    pub peak_yaw_angle_rad: f64,
    pub lateral_displacement_m: f64,
}

/// Trigger time of the study, s.
pub const FIRE_TIME_S: f64 = 1.5;
/// Duration of the study, s.
pub const DURATION_S: f64 = 5.0;
/// Communication step at which peaks are sampled, s (the paper's 1 ms).
pub const SAMPLE_STEP_S: f64 = 1e-3;

/// The eight cases with the paper's figures, in the paper's order.
pub fn paper_cases() -> [(FiringCase, PaperFigures); 8] {
    let c = |speed_km_h, ammunition, bearing_deg, r, psi, y| {
        (
            FiringCase {
                speed_km_h,
                ammunition,
                bearing_deg,
            },
            PaperFigures {
                peak_yaw_rate_rad_s: r,
                peak_yaw_angle_rad: psi,
                lateral_displacement_m: y,
            },
        )
    };
    let (a75, a57) = (Ammunition::KWK42_75MM, Ammunition::S60_57MM);
    [
        c(40.0, a75, 45.0, 0.085, 0.026, 1.10),
        c(40.0, a75, 90.0, 0.135, 0.041, 1.30),
        c(40.0, a57, 45.0, 0.045, 0.020, 0.47),
        c(40.0, a57, 90.0, 0.050, 0.025, 0.48),
        c(60.0, a75, 45.0, 0.110, 0.040, 1.35),
        c(60.0, a75, 90.0, 0.180, 0.061, 1.43),
        c(60.0, a57, 45.0, 0.051, 0.028, 0.49),
        c(60.0, a57, 90.0, 0.075, 0.039, 0.49),
    ]
}

/// What the study reports for one case.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CaseResult {
    /// max |yaw rate|, rad/s.
    pub peak_yaw_rate_rad_s: f64,
    /// max |yaw angle|, rad.
    pub peak_yaw_angle_rad: f64,
    /// max |sideslip|, rad.
    pub peak_sideslip_rad: f64,
    /// max |lateral acceleration|, m/s^2.
    pub peak_lateral_acceleration_m_s2: f64,
    /// |lateral displacement| at the end, m.
    pub lateral_displacement_m: f64,
    /// Smallest tyre normal load seen, N.
    pub min_normal_load_n: f64,
    /// Whether any wheel lifted off.
    pub wheel_lifted: bool,
    /// Largest |roll angle|, rad.
    pub peak_roll_rad: f64,
    /// Forward speed at the end, m/s.
    pub final_speed_m_s: f64,
    /// Largest |aim error| in azimuth and in elevation, rad (model::aim).
    pub peak_aim_error_azimuth_rad: f64,
    pub peak_aim_error_elevation_rad: f64,
    /// The aim errors (azimuth, elevation) one functional cycle after the
    /// shot, when a burst's next round would leave, rad.
    pub aim_error_at_next_round_rad: (f64, f64),
}

/// Runs a case with the default parameters otherwise; the trigger is held
/// from [`FIRE_TIME_S`] for one sample step, so exactly one shot is fired.
pub fn run_case(case: &FiringCase, base: &VehicleParams) -> Result<CaseResult, String> {
    let mut p = base.clone();
    p.sim.initial_speed_m_s = case.speed_km_h / 3.6;
    p.gun.ammunition = case.ammunition;
    let mut u = Inputs {
        turret_bearing_rad: case.bearing_deg.to_radians(),
        ..Default::default()
    };
    let mut v = Vehicle::new(p, &u).map_err(|e| e.to_string())?;
    let mut r = CaseResult {
        min_normal_load_n: f64::INFINITY,
        ..Default::default()
    };
    let n = (DURATION_S / SAMPLE_STEP_S).round() as usize;
    let fire_step = (FIRE_TIME_S / SAMPLE_STEP_S).round() as usize;
    let next_round_step =
        ((FIRE_TIME_S + case.ammunition.cycle_time_s) / SAMPLE_STEP_S).round() as usize;
    for k in 0..n {
        u.fire_trigger = k == fire_step;
        v.advance_to((k + 1) as f64 * SAMPLE_STEP_S, &u)
            .map_err(|e| e.to_string())?;
        let o = v.outputs();
        r.peak_yaw_rate_rad_s = r.peak_yaw_rate_rad_s.max(o.yaw_rate_rad_s.abs());
        r.peak_yaw_angle_rad = r.peak_yaw_angle_rad.max(o.yaw_angle_rad.abs());
        r.peak_sideslip_rad = r.peak_sideslip_rad.max(o.sideslip_angle_rad.abs());
        r.peak_lateral_acceleration_m_s2 = r
            .peak_lateral_acceleration_m_s2
            .max(o.lateral_acceleration_m_s2.abs());
        r.peak_roll_rad = r.peak_roll_rad.max(o.roll_angle_rad.abs());
        r.peak_aim_error_azimuth_rad = r
            .peak_aim_error_azimuth_rad
            .max(o.aim.aim_error_azimuth_rad.abs());
        r.peak_aim_error_elevation_rad = r
            .peak_aim_error_elevation_rad
            .max(o.aim.aim_error_elevation_rad.abs());
        // The state after step k is at (k + 1) sample steps.
        if k + 1 == next_round_step {
            r.aim_error_at_next_round_rad =
                (o.aim.aim_error_azimuth_rad, o.aim.aim_error_elevation_rad);
        }
        for (fz, lifted) in o.normal_load_n.iter().zip(o.wheel_lift_off) {
            r.min_normal_load_n = r.min_normal_load_n.min(*fz);
            r.wheel_lifted |= lifted;
        }
    }
    let o = v.outputs();
    r.lateral_displacement_m = o.lateral_displacement_m.abs();
    r.final_speed_m_s = o.longitudinal_speed_m_s;
    Ok(r)
}
