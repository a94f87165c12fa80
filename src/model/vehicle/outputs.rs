//! What the model reports, declared once: one entry per output gives the
//! field of [`Outputs`], its unit, its description and how it is computed,
//! and generates the field, its [`OutputSpec`] (module [`output`], listed
//! in [`OUTPUTS`]) and its computation in [`Vehicle::outputs`]. The FMI
//! layer maps its variables to these specs and takes unit and description
//! from them.
//!
//! Reading the outputs does not run the derivative: the tyres are those
//! the step left at the state (when the road-wheel angle is theirs), and the
//! forces on the vehicle (eqs. 14-17) are computed by the same function
//! the derivative uses (`Vehicle::forces_with`), so they are the same bits.

use super::derivative::{Forces, StepInputs};
use super::evaluation as kernels;
use super::{idx, RunningSummary, State, Vehicle, NO_TIP_OVER_S};
use crate::model::aim::{self, BodyHeights, GunAim, HullPose};
use crate::model::handling::YawMoments;
use crate::model::params::Unit;
use crate::model::rollover;

/// How an output is read, in its own type.
#[derive(Clone, Copy)]
pub enum OutputAccess {
    Real(fn(&Outputs) -> f64),
    /// An instant on the model's clock (0 at the start), or a negative
    /// value for "not yet": an importer sees it on its own clock.
    Instant(fn(&Outputs) -> f64),
    Flag(fn(&Outputs) -> bool),
    Count(fn(&Outputs) -> u32),
}

/// One output of the model.
#[derive(Clone, Copy)]
pub struct OutputSpec {
    /// Field of [`Outputs`], e.g. `normal_load_n[FL]`.
    pub path: &'static str,
    pub unit: Unit,
    pub description: &'static str,
    pub access: OutputAccess,
}

impl std::fmt::Debug for OutputSpec {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "OutputSpec({})", self.path)
    }
}

/// What an output's computation reads: the vehicle, its state and the
/// forces at it.
pub(super) struct At<'a> {
    pub(super) v: &'a Vehicle,
    pub(super) x: &'a State,
    pub(super) f: &'a Forces,
    pub(super) road_wheel_angle_rad: f64,
}

/// The entries, munched one by one into four lists (struct fields, spec
/// constants, the names in [`OUTPUTS`], the computations). Kinds:
/// `Real`/`Instant`/`Flag`/`Count` name: Unit = |at| value, "description";
/// `Wheels` name: Unit = ..., [spec names FL FR RL RR], "before", "after"
/// (one spec per wheel, the wheel named between the two parts);
/// `Summary` a struct field with one spec per member (the running summary,
/// the gun's aim); `Plain`/`AnyFlag` for the fields without a spec of their
/// own.
macro_rules! outputs {
    (@emit [$($fields:tt)*] [$($specs:tt)*] [$($names:ident)*] [$($ifield:ident $ic:tt)*]) => {
        /// Everything the model reports. All in SI units, ISO 8855 signs.
        #[derive(Clone, Debug, PartialEq, Default)]
        pub struct Outputs {
            $($fields)*
        }

        /// The outputs, one `const` each (wheel order FL, FR, RL, RR).
        #[allow(non_upper_case_globals)]
        pub mod output {
            use super::*;
            $($specs)*
        }

        /// Every output with a spec, in declaration order.
        pub const OUTPUTS: &[&OutputSpec] = &[$(output::$names),*];

        impl Vehicle {
            /// The outputs computed from `at`.
            fn outputs_at(at: &At) -> Outputs {
                Outputs { $($ifield: $ic(at),)* }
            }
        }
    };
    (@acc $f:tt $s:tt $n:tt $i:tt) => { outputs!(@emit $f $s $n $i); };
    (@acc [$($f:tt)*] [$($s:tt)*] [$($n:ident)*] [$($i:tt)*]
        Wheels $field:ident: $unit:ident = $c:expr,
        [$fl:ident $fr:ident $rl:ident $rr:ident], $pre:literal, $post:literal; $($rest:tt)*) => {
        outputs!(@acc
            [$($f)* #[doc = concat!($pre, ", per wheel (FL, FR, RL, RR)", $post)] pub $field: [f64; 4],]
            [$($s)*
                outputs!(@wheel $fl $field 0 "[FL]" $unit concat!($pre, ", front left", $post));
                outputs!(@wheel $fr $field 1 "[FR]" $unit concat!($pre, ", front right", $post));
                outputs!(@wheel $rl $field 2 "[RL]" $unit concat!($pre, ", rear left", $post));
                outputs!(@wheel $rr $field 3 "[RR]" $unit concat!($pre, ", rear right", $post));]
            [$($n)* $fl $fr $rl $rr]
            [$($i)* $field ($c)]
            $($rest)*);
    };
    (@acc [$($f:tt)*] [$($s:tt)*] [$($n:ident)*] [$($i:tt)*]
        Summary $field:ident: $ty:ty = $c:expr, $desc:literal {
            $($kind:ident $sub:ident: $unit:ident, $subdesc:literal;)*
        } $($rest:tt)*) => {
        outputs!(@acc
            [$($f)* #[doc = $desc] pub $field: $ty,]
            [$($s)* $(#[doc = $subdesc] pub const $sub: &OutputSpec = &OutputSpec {
                path: concat!(stringify!($field), ".", stringify!($sub)),
                unit: Unit::$unit,
                description: $subdesc,
                access: OutputAccess::$kind(|o: &Outputs| o.$field.$sub),
            };)*]
            [$($n)* $($sub)*]
            [$($i)* $field ($c)]
            $($rest)*);
    };
    (@acc [$($f:tt)*] [$($s:tt)*] [$($n:ident)*] [$($i:tt)*]
        Plain $field:ident: $ty:ty = $c:expr, $desc:literal; $($rest:tt)*) => {
        outputs!(@acc
            [$($f)* #[doc = $desc] pub $field: $ty,]
            [$($s)*]
            [$($n)*]
            [$($i)* $field ($c)]
            $($rest)*);
    };
    (@acc [$($f:tt)*] [$($s:tt)*] [$($n:ident)*] [$($i:tt)*]
        AnyFlag $field:ident = $c:expr, $desc:literal,
        $spec:ident $path:literal $specdesc:literal; $($rest:tt)*) => {
        outputs!(@acc
            [$($f)* #[doc = $desc] pub $field: [bool; 4],]
            [$($s)* #[doc = $specdesc] pub const $spec: &OutputSpec = &OutputSpec {
                path: $path,
                unit: Unit::One,
                description: $specdesc,
                access: OutputAccess::Flag(|o: &Outputs| o.$field.iter().any(|&b| b)),
            };]
            [$($n)* $spec]
            [$($i)* $field ($c)]
            $($rest)*);
    };
    (@acc [$($f:tt)*] [$($s:tt)*] [$($n:ident)*] [$($i:tt)*]
        $kind:ident $field:ident: $unit:ident = $c:expr, $desc:literal; $($rest:tt)*) => {
        outputs!(@acc
            [$($f)* #[doc = $desc] pub $field: outputs!(@type $kind),]
            [$($s)* #[doc = $desc] pub const $field: &OutputSpec = &OutputSpec {
                path: stringify!($field),
                unit: Unit::$unit,
                description: $desc,
                access: OutputAccess::$kind(|o: &Outputs| o.$field),
            };]
            [$($n)* $field]
            [$($i)* $field ($c)]
            $($rest)*);
    };
    (@wheel $name:ident $field:ident $i:tt $suffix:literal $unit:ident $desc:expr) => {
        #[doc = $desc]
        pub const $name: &OutputSpec = &OutputSpec {
            path: concat!(stringify!($field), $suffix),
            unit: Unit::$unit,
            description: $desc,
            access: OutputAccess::Real(|o: &Outputs| o.$field[$i]),
        };
    };
    (@type Real) => { f64 };
    (@type Instant) => { f64 };
    (@type Flag) => { bool };
    (@type Count) => { u32 };
    ($($entries:tt)*) => { outputs!(@acc [] [] [] [] $($entries)*); };
}

outputs! {
    Plain time_s: f64 = |a: &At| a.v.time_s, "Model time, s";
    Real yaw_rate_rad_s: RadianPerSecond = |a: &At| a.x[idx::YAW_RATE],
        "Yaw rate r of the hull";
    Real yaw_angle_rad: Radian = |a: &At| a.x[idx::YAW], "Yaw (heading) angle psi of the hull";
    // eq. 19, as the angle of the velocity.
    Real sideslip_angle_rad: Radian = |a: &At| {
        let (vx, vy) = (a.x[idx::VX], a.x[idx::VY]);
        if vx == 0.0 && vy == 0.0 {
            0.0
        } else {
            vy.atan2(vx)
        }
    }, "Vehicle sideslip angle beta = atan2(v_y, v_x) at the centre of gravity";
    Real lateral_acceleration_m_s2: MetrePerSecondSquared =
        |a: &At| a.f.force_y_n / a.v.derived.total_mass_kg,
        "Lateral acceleration a_y of the centre of gravity, body y axis";
    Real longitudinal_acceleration_m_s2: MetrePerSecondSquared =
        |a: &At| a.f.force_x_n / a.v.derived.total_mass_kg,
        "Longitudinal acceleration a_x of the centre of gravity, body x axis";
    Real longitudinal_speed_m_s: MetrePerSecond = |a: &At| a.x[idx::VX],
        "Longitudinal speed v_x, body x axis";
    Real lateral_speed_m_s: MetrePerSecond = |a: &At| a.x[idx::VY],
        "Lateral speed v_y, body y axis";
    Real longitudinal_position_m: Metre = |a: &At| a.x[idx::X],
        "Earth-frame longitudinal position X of the centre of gravity";
    Real lateral_displacement_m: Metre = |a: &At| a.x[idx::Y],
        "Earth-frame lateral position Y of the centre of gravity (departure from the initial path)";
    Real roll_angle_rad: Radian = |a: &At| a.x[idx::ROLL], "Roll angle of the sprung body";
    Real pitch_angle_rad: Radian = |a: &At| a.x[idx::PITCH],
        "Pitch angle of the sprung body (positive nose down, ISO)";
    Real heave_m: Metre = |a: &At| a.x[idx::HEAVE],
        "Heave of the sprung body from its static equilibrium (positive up)";
    Real road_wheel_angle_rad: Radian = |a: &At| a.road_wheel_angle_rad,
        "Front road-wheel steer angle delta_f (steering linkage plus active front steering)";
    Real turret_angle_rad: Radian = |a: &At| a.x[idx::TURRET],
        "Actual turret angle relative to the hull's x axis";
    Real recoil_force_n: Newton = |a: &At| a.v.last_recoil_force_n,
        "Recoil force on the hull, mean over the last internal step";
    Count shots_fired: One = |a: &At| a.v.firing.shots_fired, "Number of shots fired since the start";
    Wheels normal_load_n: Newton = |a: &At| a.f.normal_load_n,
        [normal_load_fl_n normal_load_fr_n normal_load_rl_n normal_load_rr_n],
        "Tyre normal load", "";
    Wheels wheel_speed_rad_s: RadianPerSecond = |a: &At| std::array::from_fn(|i| a.x[idx::OMEGA + i]),
        [wheel_speed_fl_rad_s wheel_speed_fr_rad_s wheel_speed_rl_rad_s wheel_speed_rr_rad_s],
        "Wheel spin speed", "";
    Wheels slip_angle_rad: Radian = |a: &At| a.f.slip_angle_rad,
        [slip_angle_fl_rad slip_angle_fr_rad slip_angle_rl_rad slip_angle_rr_rad],
        "Tyre slip angle alpha (eq. 22)",
        ": the angle of the wheel centre's velocity from the wheel heading, positive sliding to the left";
    Wheels slip_ratio: One = |a: &At| a.f.slip_ratio,
        [slip_ratio_fl slip_ratio_fr slip_ratio_rl slip_ratio_rr],
        "Longitudinal slip ratio kappa (eq. 23)", ": positive when driving";
    AnyFlag wheel_lift_off = |a: &At| a.f.normal_load_n.map(|fz| fz <= 0.0),
        "Whether each tyre's normal load is zero (the wheel has left the ground), FL FR RL RR",
        any_wheel_lift_off "wheel_lift_off (any)"
        "True while any tyre's normal load is zero (a wheel has left the ground)";
    Wheels wheel_lift_m: Metre =
        |a: &At| rollover::lift_heights_m(&a.v.derived.tyre_deflections_m(a.x, &a.v.ground)),
        [wheel_lift_fl_m wheel_lift_fr_m wheel_lift_rl_m wheel_lift_rr_m],
        "Height above the road of the contact point of the tyre", " (0 on the ground)";
    Flag two_wheel_lift: One = |a: &At| {
        rollover::two_wheel_lift(&rollover::lift_heights_m(&a.v.derived.tyre_deflections_m(a.x, &a.v.ground)))
    }, "True while both wheels of one side are at least 50.8 mm off the road (NHTSA's two-wheel lift)";
    Real stability_margin_m: Metre =
        |a: &At| a.v.derived.stability(&a.v.params, a.x, &a.v.ground).margin().0,
        "Stability margin: the smallest gravity lever of the whole vehicle about the lines of its left, right, front and rear contact points (the vehicle tips over where it crosses zero moving out)";
    Plain tyre_lateral_force_n: [f64; 4] = |a: &At| a.f.tyre_lateral_force_n,
        "Lateral force of each tyre in its wheel's frame, N (+ = to the left), FL FR RL RR";
    Real drive_torque_nm: NewtonMetre = |a: &At| a.f.drive_torque_nm,
        "Total drive torque on the front axle (held throttle, plus the optional governor)";
    Flag tipped_over: One = |a: &At| a.v.tip_over_time_s.is_some(),
        "True once a step has taken the whole centre of gravity over the line of the outer contact points, moving out (in roll or pitch): the vehicle turns over and the simulation has ended (the step was discarded)";
    Instant tip_over_time_s: Second = |a: &At| a.v.tip_over_time_s.unwrap_or(NO_TIP_OVER_S),
        "Time at which the vehicle tipped over (the end of the step whose centre of gravity crossed the outer contact line); -1 while it has not";
    Real steering_wheel_angle_rad: Radian = |a: &At| a.v.steering.steering_wheel_angle_rad(),
        "Steering-wheel angle: the held input, or the free wheel's angle in hands-off mode";
    Real steering_wheel_reaction_torque_nm: NewtonMetre =
        |a: &At| a.v.steering.steering_wheel_reaction_torque_nm(&a.v.params.steering),
        "Reaction torque of the steering system on the steering wheel, K_sc (theta_sc - theta_sw), positive turning it left: the driver's feel, for force feedback";
    Summary summary: RunningSummary = |a: &At| a.v.summary,
        "Extremes of the run so far, at internal-step resolution" {
        Real peak_abs_yaw_rate_rad_s: RadianPerSecond,
            "Largest |yaw rate| since the start, over every internal step";
        Real peak_abs_yaw_angle_rad: Radian,
            "Largest |yaw angle| since the start, over every internal step";
        Real peak_abs_roll_angle_rad: Radian,
            "Largest |roll angle| since the start, over every internal step";
        Real min_normal_load_n: Newton,
            "Smallest normal load of the four tyres since the start, over every internal step";
        // An instant, like tip_over_time: on the importer's clock.
        Instant first_lift_off_time_s: Second,
            "End of the first internal step with a wheel off the ground; -1 before any";
        Real lift_off_duration_s: Second,
            "Total time with any wheel off the ground since the start (internal steps ending lifted)";
    }
    // Where the gun points (aim.rs; docs/model.md, "Gun aim").
    Summary aim: GunAim = gun_aim_at, "Where the gun points: earth-frame barrel angles, their rates, the aim error and the muzzle" {
        Real azimuth_rad: Radian,
            "Earth-frame azimuth of the gun barrel from the X axis (the hull's initial heading), positive to the left; continuous (yaw + turret angle on a level hull, not wrapped)";
        Real elevation_rad: Radian,
            "Earth-frame elevation of the gun barrel above the horizontal, positive up (the barrel is level in the hull: the hull's roll and pitch tilt it)";
        Real azimuth_rate_rad_s: RadianPerSecond,
            "Rate of the barrel's earth-frame azimuth, from the hull's yaw, roll and pitch rates and the turret rate";
        Real elevation_rate_rad_s: RadianPerSecond,
            "Rate of the barrel's earth-frame elevation, from the hull's yaw, roll and pitch rates and the turret rate";
        Real aim_error_azimuth_rad: Radian,
            "Aim error in azimuth: barrel azimuth less that of the commanded line of fire (the commanded turret bearing laid from the hull's initial heading), wrapped to (-pi, pi], positive to the left";
        Real aim_error_elevation_rad: Radian,
            "Aim error in elevation: barrel elevation less that of the commanded line of fire (level), positive up";
        Real muzzle_x_m: Metre, "Earth-frame position X of the muzzle";
        Real muzzle_y_m: Metre, "Earth-frame position Y of the muzzle";
        Real muzzle_z_m: Metre, "Height of the muzzle above the road plane (earth Z, up)";
    }
}

/// The gun's aim at the state (aim.rs): the hull's attitude and rates, the
/// turret's, and the commanded bearing of the last step.
fn gun_aim_at(a: &At) -> GunAim {
    let (x, p) = (a.x, &a.v.params);
    let pose = HullPose {
        yaw_rad: x[idx::YAW],
        roll_rad: x[idx::ROLL],
        pitch_rad: x[idx::PITCH],
        yaw_rate_rad_s: x[idx::YAW_RATE],
        roll_rate_rad_s: x[idx::ROLL_RATE],
        pitch_rate_rad_s: x[idx::PITCH_RATE],
        turret_rad: x[idx::TURRET],
        turret_rate_rad_s: x[idx::TURRET_RATE],
        frame_x_m: x[idx::X],
        frame_y_m: x[idx::Y],
        heave_m: x[idx::HEAVE],
        road_bank_rad: a.v.ground.bank_rad,
        road_grade_rad: a.v.ground.grade_rad,
    };
    let body = BodyHeights {
        cg_height_m: p.ride.cg_height_m,
        roll_arm_m: a.v.derived.ride.roll_arm_m,
    };
    let bearing = a.v.last_inputs.turret_bearing_rad;
    let bearing = if bearing.is_finite() { bearing } else { 0.0 };
    aim::gun_aim(&p.gun, &body, &pose, bearing)
}

impl Vehicle {
    /// Outputs at the current time.
    pub fn outputs(&self) -> Outputs {
        let u = self.inputs_at_state();
        let f = self.forces_at_state(&u);
        Self::outputs_at(&At {
            v: self,
            x: &self.x,
            f: &f,
            road_wheel_angle_rad: u.road_wheel_angle_rad,
        })
    }

    /// The inputs the state was reached with, frozen as over a step: what
    /// the outputs at the state depend on.
    fn inputs_at_state(&self) -> StepInputs {
        let li = &self.last_inputs;
        StepInputs {
            road_wheel_angle_rad: self.road_wheel_angle_rad(li),
            recoil_force_n: self.last_recoil_force_n,
            turret_bearing_rad: li.turret_bearing_rad,
            brake_torque_nm: li.brake_torque_nm,
        }
    }

    /// The forces at the current state (the part of the derivative the
    /// outputs read).
    pub(super) fn forces_at_state(&self, u: &StepInputs) -> Forces {
        kernels::forces_at_state::evaluate(
            self.params.sim.evaluation,
            self.derived.use_avx2,
            self,
            u,
        )
    }

    /// The yaw moment on the hull at the current time, by source (as
    /// [`Vehicle::outputs`], from the forces at the state).
    pub fn yaw_moments(&self) -> YawMoments {
        self.forces_at_state(&self.inputs_at_state()).yaw_moments
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Inputs, VehicleParams};

    /// The value printed for `key` in a `Debug` text (`key: value` after
    /// `{ ` or `, `), up to the next top-level `,` or `}`.
    fn debug_value<'a>(text: &'a str, key: &str) -> &'a str {
        let at = [format!("{{ {key}: "), format!(", {key}: ")]
            .iter()
            .find_map(|k| text.find(k.as_str()).map(|i| i + k.len()))
            .unwrap_or_else(|| panic!("{key} not in {text}"));
        let rest = &text[at..];
        let mut depth = 0;
        for (i, c) in rest.char_indices() {
            match c {
                '[' | '{' => depth += 1,
                ']' | '}' if depth > 0 => depth -= 1,
                ',' | '}' if depth == 0 => return rest[..i].trim(),
                _ => {}
            }
        }
        rest.trim()
    }

    #[test]
    fn every_spec_reads_the_field_its_path_names() {
        // A shot at 90 deg: left and right wheels, and every signal, differ.
        let mut v = Vehicle::new(
            VehicleParams::default(),
            &Inputs {
                turret_bearing_rad: std::f64::consts::FRAC_PI_2,
                ..Default::default()
            },
        )
        .expect("valid parameters");
        let mut u = Inputs {
            turret_bearing_rad: std::f64::consts::FRAC_PI_2,
            steering_wheel_angle_rad: 0.3,
            ..Default::default()
        };
        v.advance_to(0.1, &u).expect("step");
        u.fire_trigger = true;
        v.advance_to(0.2, &u).expect("step");
        let o = v.outputs();
        // The derived Debug prints the struct's fields, independently of
        // the specs' accessors.
        let text = format!("{o:?}");
        let wheels = ["FL", "FR", "RL", "RR"];
        let mut paths = std::collections::BTreeSet::new();
        for spec in OUTPUTS {
            assert!(paths.insert(spec.path), "{} twice", spec.path);
            let printed = match spec.access {
                OutputAccess::Real(get) | OutputAccess::Instant(get) => format!("{:?}", get(&o)),
                OutputAccess::Flag(get) => format!("{:?}", get(&o)),
                OutputAccess::Count(get) => format!("{:?}", get(&o)),
            };
            let expected = if let Some(field) = spec.path.strip_suffix(" (any)") {
                let flags = debug_value(&text, field);
                format!("{:?}", flags.contains("true"))
            } else if let Some((field, wheel)) = spec.path.split_once('[') {
                let i = wheels
                    .iter()
                    .position(|w| format!("{w}]") == wheel)
                    .unwrap_or_else(|| panic!("wheel of {}", spec.path));
                let list = debug_value(&text, field);
                let items: Vec<&str> = list
                    .trim_matches(['[', ']'])
                    .split(',')
                    .map(str::trim)
                    .collect();
                items[i].to_string()
            } else if let Some((outer, inner)) = spec.path.split_once('.') {
                debug_value(debug_value(&text, outer), inner).to_string()
            } else {
                debug_value(&text, spec.path).to_string()
            };
            assert_eq!(printed, expected, "{}", spec.path);
        }
        // Every per-wheel spec names its wheel in its description.
        for (spec, wheel) in [
            (output::normal_load_rl_n, "rear left"),
            (output::slip_angle_fr_rad, "front right"),
        ] {
            assert!(spec.description.contains(wheel), "{}", spec.description);
        }
    }
}
