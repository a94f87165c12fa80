//! Whether a vehicle state restored from bytes (an FMU state, a checkpoint)
//! is one the model can reach by stepping: a buffer with a valid checksum
//! may still hold a centre of gravity past the contact line with no
//! tip-over recorded,
//! a speed no drive train gives, a shot that starts in the future or
//! extremes smaller than the present values. [`Vehicle::check_reachable`]
//! names the first such quantity.
//!
//! The bounds are the model's own: the step's tip-over criterion (the
//! gravity levers about the contact lines, [`Vehicle::stability`], with a
//! roll or pitch of 90 deg as the end of the upright hull it describes),
//! the travel stops short of solid for the body's attitude over its
//! wheels, the declared range of the initial speed (for the body and for
//! each wheel's rolling speed), the track width for the vertical motions
//! about static equilibrium (a larger one would tip the hull first), a
//! steer angle of 45 deg (beyond any lock; the AFS input adds at most its
//! declared range to the driver's), the declared ranges of the inputs the
//! state stores, the firing memory (a shot start needs a shot fired), and
//! the running summary's definitions.

use crate::model::rollover::STOP_SOLID_COMPRESSION_M;
use crate::model::signals::INPUTS;
use crate::model::vehicle::{idx, State, Vehicle};

/// A quantity of a state the model cannot reach, and why.
#[derive(Clone, Debug, PartialEq)]
pub struct Unreachable {
    pub quantity: &'static str,
    pub value: f64,
    pub why: String,
}

impl std::fmt::Display for Unreachable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} = {}: {}", self.quantity, self.value, self.why)
    }
}

/// A steer angle no steering system of the model reaches, rad (45 deg).
const MAX_ROAD_WHEEL_ANGLE_RAD: f64 = std::f64::consts::FRAC_PI_4;
/// The largest body roll or pitch of a hull standing on its wheels, rad
/// (90 deg: see [`Vehicle::check_reachable`]).
const MAX_UPRIGHT_ANGLE_RAD: f64 = std::f64::consts::FRAC_PI_2;
/// Margin on the declared speed range: the drive torque may push the
/// vehicle somewhat past the fastest start speed, never by half of it.
const SPEED_MARGIN: f64 = 1.5;

/// The body's roll angle, or its pitch angle, as a refusal names it.
fn attitude(x: &State, roll: bool) -> (&'static str, f64) {
    if roll {
        ("roll angle (rad)", x[idx::ROLL])
    } else {
        ("pitch angle (rad)", x[idx::PITCH])
    }
}

fn refuse(quantity: &'static str, value: f64, why: String) -> Result<(), Unreachable> {
    Err(Unreachable {
        quantity,
        value,
        why,
    })
}

impl Vehicle {
    /// Checks a restored state against what stepping can produce.
    pub fn check_reachable(&self) -> Result<(), Unreachable> {
        let p = self.params();
        let x = self.state();
        let o = self.outputs();
        let t = self.time_s();
        let snap = 1e-9 * p.sim.step_s;
        // The held torque is a trim's (within the engine's range, which
        // the trim never leaves) or the static start's estimate.
        let cruise = self.cruise_torque_nm();
        let max = p.powertrain.max_drive_torque_nm;
        if !(-crate::model::powertrain::ENGINE_BRAKE_FRACTION * max..=max).contains(&cruise) {
            return refuse(
                "held drive torque (N m)",
                cruise,
                format!(
                    "outside the engine's range [-{}, {max}] N m",
                    crate::model::powertrain::ENGINE_BRAKE_FRACTION * max
                ),
            );
        }
        let (residual, rounding) = self.trim_residual_is_rounding();
        if !rounding {
            return refuse(
                "trim residual (scaled)",
                residual,
                "larger than a trim leaves (its tolerance), or nonzero in dX/dt or dY/dt".into(),
            );
        }
        if !o.tipped_over {
            // The step's own criterion (its tip-over test, through the same
            // derived geometry): a state whose whole centre of gravity is
            // on or past the line of the outer contact points was the end
            // of a run, so it must carry a tip-over.
            let (lever_m, edge) = self.stability().margin();
            if lever_m <= 0.0 {
                let (quantity, value) = attitude(x, edge.is_roll());
                return refuse(
                    quantity,
                    value,
                    format!(
                        "the centre of gravity is {:.4} m past the contact line ({}) with no tip-over recorded",
                        -lever_m,
                        edge.name()
                    ),
                );
            }
            // The lever test sees the angles through their sines, which
            // fall again past 90 deg: a hull on its side or upside down
            // (its side below the road, its wheels in the air) can show
            // positive levers. Stepping never gets there without crossing
            // the contact line first.
            for (quantity, angle) in [
                ("roll angle (rad)", x[idx::ROLL]),
                ("pitch angle (rad)", x[idx::PITCH]),
            ] {
                if angle.abs() >= MAX_UPRIGHT_ANGLE_RAD {
                    return refuse(
                        quantity,
                        angle,
                        "at or past 90 deg, a hull on its side, with no tip-over recorded".into(),
                    );
                }
            }
        } else if o.tip_over_time_s > t + p.sim.step_s {
            return refuse(
                "tip-over time (s)",
                o.tip_over_time_s,
                format!("after the state's time {t} s"),
            );
        }
        let v_max = SPEED_MARGIN * 40.0; // initial_speed_m_s: Between(0, 40)
        for (quantity, v) in [
            ("longitudinal speed vx (m/s)", x[idx::VX]),
            ("lateral speed vy (m/s)", x[idx::VY]),
        ] {
            if v.abs() > v_max {
                return refuse(
                    quantity,
                    v,
                    format!(
                        "beyond {v_max} m/s, {SPEED_MARGIN} times the fastest declared start speed"
                    ),
                );
            }
        }
        // A wheel spinning in the air keeps about its rolling speed: its
        // circumferential speed stays within the same margin.
        let radius_m = p.handling.tyre_radius_m;
        for k in 0..4 {
            let omega = x[idx::OMEGA + k];
            if (omega * radius_m).abs() > v_max {
                return refuse(
                    "wheel spin speed (rad/s)",
                    omega,
                    format!("its circumferential speed is beyond {v_max} m/s"),
                );
            }
        }
        let firing = self.firing();
        if firing.shots_fired == 0 && firing.last_shot_start_s.is_finite() {
            return refuse(
                "last shot start (s)",
                firing.last_shot_start_s,
                "a shot start with no shot fired".into(),
            );
        }
        if firing.shots_fired > 0 && !firing.last_shot_start_s.is_finite() {
            return refuse(
                "shots fired",
                f64::from(firing.shots_fired),
                "shots counted with no shot start".into(),
            );
        }
        // A lifted wheel travels (0.56 m after a heavy broadside shot), but
        // a vertical motion as large as the track would tip the hull first.
        let travel = p.ride.track_width_m;
        if x[idx::HEAVE].abs() > travel {
            return refuse(
                "heave (m)",
                x[idx::HEAVE],
                format!("more than the track width ({travel} m) from static equilibrium"),
            );
        }
        for k in 0..4 {
            let z = x[idx::WHEEL_Z + k];
            if z.abs() > travel {
                return refuse(
                    "wheel vertical displacement (m)",
                    z,
                    format!("more than the track width ({travel} m) from static equilibrium"),
                );
            }
        }
        // The stops hold each corner's travel short of solid
        // (STOP_SOLID_COMPRESSION_M; tests/rollover.rs shows that no case
        // gets there): a body rolled or pitched far from its axles is not
        // a state of the model. Named a roll when the corner's travel
        // differs more from the other side's than from the other axle's.
        let travel_m = self.suspension_travel_m();
        for (k, &travel) in travel_m.iter().enumerate() {
            if p.limits.stop_compression_m(travel) < STOP_SOLID_COMPRESSION_M {
                continue;
            }
            let across = (travel - travel_m[k ^ 1]).abs();
            let along = (travel - travel_m[k ^ 2]).abs();
            let (quantity, value) = attitude(x, across >= along);
            return refuse(
                quantity,
                value,
                format!(
                    "the suspension of wheel {} would travel {travel:.3} m, its stop compressed past solid ({STOP_SOLID_COMPRESSION_M} m)",
                    ["FL", "FR", "RL", "RR"][k]
                ),
            );
        }
        if o.road_wheel_angle_rad.abs() > MAX_ROAD_WHEEL_ANGLE_RAD {
            return refuse(
                "road wheel angle (rad)",
                o.road_wheel_angle_rad,
                "beyond 45 deg, more than any steering lock and AFS input give".into(),
            );
        }
        // The inputs the state stores were accepted by the step (its
        // check_inputs): each within its declared range. After the
        // road-wheel angle, which names what an AFS input out of range did.
        let last = self.last_inputs();
        for spec in INPUTS {
            let v = spec.value(last);
            if !spec.range.contains(v) {
                return refuse(
                    spec.path,
                    v,
                    "a stored input outside its declared range".into(),
                );
            }
        }
        let cycle_s = p.gun.ammunition.cycle_time_s;
        if let Some(end) = self.recoil_cycle_end_s() {
            if end - cycle_s > t + snap {
                return refuse(
                    "recoil pulse start (s)",
                    end - cycle_s,
                    format!("in the future of the state's time {t} s"),
                );
            }
        }
        let s = &o.summary;
        let checks = [
            (
                "peak |yaw rate| (rad/s)",
                s.peak_abs_yaw_rate_rad_s,
                x[idx::YAW_RATE].abs(),
            ),
            (
                "peak |yaw angle| (rad)",
                s.peak_abs_yaw_angle_rad,
                x[idx::YAW].abs(),
            ),
            (
                "peak |roll angle| (rad)",
                s.peak_abs_roll_angle_rad,
                x[idx::ROLL].abs(),
            ),
        ];
        for (quantity, peak, now) in checks {
            // The summary is taken after every internal step, the present
            // state's included.
            if peak < now * (1.0 - 1e-12) {
                return refuse(quantity, peak, format!("below the present value {now}"));
            }
        }
        let min_load = o
            .normal_load_n
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min);
        if s.min_normal_load_n > min_load * (1.0 + 1e-12) + 1e-9 {
            return refuse(
                "smallest normal load of the run (N)",
                s.min_normal_load_n,
                format!("above the present smallest load {min_load} N"),
            );
        }
        if s.lift_off_duration_s > t + snap || s.first_lift_off_time_s > t + snap {
            return refuse(
                "wheel lift-off time (s)",
                s.lift_off_duration_s.max(s.first_lift_off_time_s),
                format!("after the state's time {t} s"),
            );
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::steering::STEERING_STATE_LEN;
    use crate::model::vehicle::StepError;
    use crate::model::vehicle::SERIAL_STATE_LEN;
    use crate::model::{Inputs, VehicleParams};

    /// Serial positions after the vehicle and steering states
    /// (`Vehicle::write_state`): last shot start, shots fired, recoil force,
    /// held drive torque, AFS angle, turret bearing, four brake torques.
    const FIRING: usize = 1 + idx::LEN + STEERING_STATE_LEN;
    const CRUISE: usize = FIRING + 3;
    const BEARING: usize = FIRING + 5;
    const BRAKE_FL: usize = FIRING + 6;

    fn running_vehicle() -> (Vehicle, [f64; SERIAL_STATE_LEN]) {
        let mut v = Vehicle::new(VehicleParams::default(), &Inputs::default()).unwrap();
        v.advance_to(0.2, &Inputs::default()).unwrap();
        let mut s = [0.0; SERIAL_STATE_LEN];
        v.write_state(&mut s);
        (v, s)
    }

    fn refused(edit: impl Fn(&mut [f64; SERIAL_STATE_LEN])) -> Unreachable {
        let (mut v, mut s) = running_vehicle();
        edit(&mut s);
        v.read_state(&s).unwrap();
        v.check_reachable().unwrap_err()
    }

    #[test]
    fn a_state_the_model_reached_is_reachable() {
        let (mut v, s) = running_vehicle();
        v.read_state(&s).unwrap();
        assert_eq!(v.check_reachable(), Ok(()));
    }

    #[test]
    fn stored_inputs_outside_their_ranges_are_refused() {
        assert_eq!(
            refused(|s| s[BEARING] = 100.0).quantity,
            "turret_bearing_rad"
        );
        assert!(refused(|s| s[BRAKE_FL] = -5000.0)
            .quantity
            .starts_with("brake_torque_nm"));
    }

    #[test]
    fn a_held_torque_beyond_the_engine_is_refused() {
        assert_eq!(
            refused(|s| s[CRUISE] = 1e5).quantity,
            "held drive torque (N m)"
        );
    }

    #[test]
    fn a_shot_start_needs_a_shot_fired_and_the_reverse() {
        assert_eq!(refused(|s| s[FIRING] = 0.1).quantity, "last shot start (s)");
        assert_eq!(refused(|s| s[FIRING + 1] = 2.0).quantity, "shots fired");
    }

    /// A held broadside burst until the step that tips the vehicle over:
    /// the vehicle (the tip-over recorded, the state of the last good step
    /// kept) and that last good state, as written before the crossing step.
    fn burst_to_tip_over(u: &Inputs) -> (Vehicle, [f64; SERIAL_STATE_LEN]) {
        let mut v = Vehicle::new(VehicleParams::default(), u).unwrap();
        let mut s = [0.0; SERIAL_STATE_LEN];
        loop {
            v.write_state(&mut s);
            match v.advance_to(v.time_s() + 1e-3, u) {
                Ok(()) => assert!(v.time_s() < 5.0, "the burst must turn the vehicle over"),
                Err(StepError::RolledOver { .. }) => return (v, s),
                Err(e) => panic!("{e:?}"),
            }
        }
    }

    #[test]
    fn states_either_side_of_the_contact_line_follow_the_steps_tip_over_criterion() {
        let u = Inputs {
            turret_bearing_rad: std::f64::consts::FRAC_PI_2,
            fire_trigger: true,
            ..Default::default()
        };
        let (tipped, last) = burst_to_tip_over(&u);
        assert_eq!(tipped.check_reachable(), Ok(()));
        let restored = |s: &[f64; SERIAL_STATE_LEN]| {
            let mut v = Vehicle::new(VehicleParams::default(), &u).unwrap();
            v.read_state(s).unwrap();
            v
        };
        // The last state the step accepted, without the tip-over record:
        // positive levers, reachable.
        let (lever_m, edge) = restored(&last).stability().margin();
        assert!(lever_m > 0.0, "{lever_m}");
        assert!(edge.is_roll(), "{edge:?}");
        assert_eq!(restored(&last).check_reachable(), Ok(()));
        // The wheels' displacements scaled by 1 + s tilt the axles further:
        // bisect s to the state where the lever reaches zero.
        let scaled = |s: f64| {
            let mut b = last;
            for k in 0..4 {
                b[1 + idx::WHEEL_Z + k] *= 1.0 + s;
            }
            restored(&b)
        };
        let margin = |s: f64| scaled(s).stability().margin().0;
        let (mut inside, mut outside) = (0.0, 0.01);
        while margin(outside) > 0.0 {
            outside *= 2.0;
            assert!(
                outside < 100.0,
                "scaling the wheel displacements never tips"
            );
        }
        for _ in 0..80 {
            let mid = 0.5 * (inside + outside);
            if margin(mid) > 0.0 {
                inside = mid;
            } else {
                outside = mid;
            }
        }
        assert!(margin(inside) > 0.0 && margin(outside) <= 0.0);
        assert!(margin(inside) < 1e-9, "{}", margin(inside));
        assert_eq!(scaled(inside).check_reachable(), Ok(()));
        let refused = scaled(outside).check_reachable().unwrap_err();
        assert_eq!(refused.quantity, "roll angle (rad)");
        assert!(refused.why.contains(edge.name()), "{refused}");
        assert_eq!(scaled(outside).stability().margin().1, edge);
    }

    #[test]
    fn a_wheel_spinning_faster_than_any_drive_is_refused() {
        assert_eq!(
            refused(|s| s[1 + idx::OMEGA + 2] = 1e4).quantity,
            "wheel spin speed (rad/s)"
        );
    }
}
