//! Assembly of the subsystems into the 17-DOF vehicle, its state vector and
//! the fixed-step integration.

use nalgebra::SVector;

use crate::model::fastmath::{Fast, Libm, Math};
use crate::model::gun::{turret_drive_torque_nm, Ammunition, FiringState, GunParams};
use crate::model::handling::HandlingParams;
use crate::model::kingpin::{KingpinGeometry, KingpinParams};
use crate::model::lanes::Mask4;
use crate::model::params::{
    check_specs, param_struct, Expected, ParamError, ParamSpec, Range, Unit,
};
use crate::model::powertrain::{drive_torque_nm, PowertrainParams};
use crate::model::ride::RideParams;
use crate::model::signals::INPUTS;
use crate::model::slip;
use crate::model::steering::{Steering, SteeringConstants, SteeringParams, STEERING_STATE_LEN};
use crate::model::tyre::{Tyre, TyreForces4, TyreLoads4, TyreParams};
use crate::model::{all_finite, Wheel, GRAVITY_M_S2};

/// All parameters of the model, one typed struct per subsystem.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct VehicleParams {
    pub ride: RideParams,
    pub handling: HandlingParams,
    pub tyre: TyreParams,
    pub steering: SteeringParams,
    pub kingpin: KingpinParams,
    pub gun: GunParams,
    pub powertrain: PowertrainParams,
    pub sim: SimParams,
}

param_struct! {
    /// Initial condition and integration settings.
    #[derive(Clone, Debug, PartialEq)]
    pub struct SimParams in "sim", specs sim_param {
        plain {
            /// How the elementary functions and the tyres' peak slips are
            /// evaluated (not an FMU parameter: the FMU always runs `Fast`).
            evaluation: Evaluation = Evaluation::Fast
        }
        /// Initial forward speed, m/s: the throttle is held at its cruise
        /// torque (and the optional governor's set speed). Default 40 km/h,
        /// the paper's first case.
        initial_speed_m_s: MetrePerSecond = 40.0 / 3.6, Between(0.0, 40.0),
            "Initial forward speed; the throttle is held at its cruise torque, the set speed of the optional governor (paper: 40 or 60 km/h)";
        /// Internal fixed integration step, s (paper: 1 ms).
        step_s: Second = 1e-3, Between(1e-6, SimParams::MAX_STEP_S),
            "Fixed internal integration step (paper: 1 ms)";
    }
}

/// Evaluation of the model's elementary functions (atan, sin, cos, exp)
/// and of the tyres' peak slips.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Evaluation {
    /// Polynomial kernels of [`crate::model::fastmath`] (within 1.5 ulp of
    /// libm) and tabulated peak slips: the paper's cases stay within 1e-11
    /// relative of [`Evaluation::Reference`] (tests/paper_accuracy.rs).
    #[default]
    Fast,
    /// The platform's libm and Newton's method for the peak slips at every
    /// tyre evaluation: the model as first written, for accuracy checks.
    Reference,
    /// [`Evaluation::Fast`] compiled for the x86-64 baseline only (SSE2),
    /// never the AVX2 copy that `Fast` runs where the CPU has AVX2: the two
    /// give the same bits (no fused multiply-add in either), which
    /// tests/paper_accuracy.rs checks through this variant.
    FastBaseline,
}

impl SimParams {
    /// Largest internal step accepted, s: beyond it RK4 leaves the stability
    /// region of the wheel-hop and tyre-slip modes.
    pub const MAX_STEP_S: f64 = 1e-3;

    /// Checks every parameter against its declared range.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_specs(Self::SPECS, self)
    }
}

impl VehicleParams {
    /// Checks every parameter; the error names the first invalid one.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.ride.validate()?;
        self.handling.validate()?;
        self.tyre.validate()?;
        self.steering.validate()?;
        self.kingpin.validate()?;
        self.gun.validate()?;
        self.powertrain.validate()?;
        self.sim.validate()?;
        if self.gun.turret_inertia_kg_m2 >= self.handling.yaw_inertia_kg_m2 {
            return Err(ParamError {
                name: "gun.turret_inertia_kg_m2",
                value: self.gun.turret_inertia_kg_m2,
                expected: Expected::Condition(
                    "less than handling.yaw_inertia_kg_m2 (the turret is part of the vehicle)",
                ),
            });
        }
        Ok(())
    }
}

/// A parameter of [`VehicleParams`]: the spec of a field of one subsystem's
/// struct. `ModelParam::all()` lists every parameter of the model.
#[derive(Clone, Copy, Debug)]
pub enum ModelParam {
    Ride(&'static ParamSpec<RideParams>),
    Handling(&'static ParamSpec<HandlingParams>),
    Tyre(&'static ParamSpec<TyreParams>),
    Steering(&'static ParamSpec<SteeringParams>),
    Kingpin(&'static ParamSpec<KingpinParams>),
    Gun(&'static ParamSpec<GunParams>),
    /// A field of the round fired, `gun.ammunition`.
    Ammunition(&'static ParamSpec<Ammunition>),
    Powertrain(&'static ParamSpec<PowertrainParams>),
    Sim(&'static ParamSpec<SimParams>),
}

/// `$body` with `$s` bound to the spec, whatever its struct.
macro_rules! with_spec {
    ($param:expr, $s:ident => $body:expr) => {
        match $param {
            ModelParam::Ride($s) => $body,
            ModelParam::Handling($s) => $body,
            ModelParam::Tyre($s) => $body,
            ModelParam::Steering($s) => $body,
            ModelParam::Kingpin($s) => $body,
            ModelParam::Gun($s) => $body,
            ModelParam::Ammunition($s) => $body,
            ModelParam::Powertrain($s) => $body,
            ModelParam::Sim($s) => $body,
        }
    };
}

impl ModelParam {
    pub const fn path(self) -> &'static str {
        with_spec!(self, s => s.path)
    }
    pub const fn unit(self) -> Unit {
        with_spec!(self, s => s.unit)
    }
    pub const fn range(self) -> Range {
        with_spec!(self, s => s.range)
    }
    pub const fn default(self) -> f64 {
        with_spec!(self, s => s.default)
    }
    pub const fn description(self) -> &'static str {
        with_spec!(self, s => s.description)
    }

    pub fn get(self, p: &VehicleParams) -> f64 {
        match self {
            ModelParam::Ride(s) => (s.get)(&p.ride),
            ModelParam::Handling(s) => (s.get)(&p.handling),
            ModelParam::Tyre(s) => (s.get)(&p.tyre),
            ModelParam::Steering(s) => (s.get)(&p.steering),
            ModelParam::Kingpin(s) => (s.get)(&p.kingpin),
            ModelParam::Gun(s) => (s.get)(&p.gun),
            ModelParam::Ammunition(s) => (s.get)(&p.gun.ammunition),
            ModelParam::Powertrain(s) => (s.get)(&p.powertrain),
            ModelParam::Sim(s) => (s.get)(&p.sim),
        }
    }

    pub fn set(self, p: &mut VehicleParams, v: f64) {
        match self {
            ModelParam::Ride(s) => (s.set)(&mut p.ride, v),
            ModelParam::Handling(s) => (s.set)(&mut p.handling, v),
            ModelParam::Tyre(s) => (s.set)(&mut p.tyre, v),
            ModelParam::Steering(s) => (s.set)(&mut p.steering, v),
            ModelParam::Kingpin(s) => (s.set)(&mut p.kingpin, v),
            ModelParam::Gun(s) => (s.set)(&mut p.gun, v),
            ModelParam::Ammunition(s) => (s.set)(&mut p.gun.ammunition, v),
            ModelParam::Powertrain(s) => (s.set)(&mut p.powertrain, v),
            ModelParam::Sim(s) => (s.set)(&mut p.sim, v),
        }
    }

    /// Every parameter of the model, subsystem by subsystem.
    pub fn all() -> impl Iterator<Item = ModelParam> {
        let r = RideParams::SPECS.iter().map(|s| ModelParam::Ride(s));
        let h = HandlingParams::SPECS
            .iter()
            .map(|s| ModelParam::Handling(s));
        let t = TyreParams::SPECS.iter().map(|s| ModelParam::Tyre(s));
        let st = SteeringParams::SPECS
            .iter()
            .map(|s| ModelParam::Steering(s));
        let k = KingpinParams::SPECS.iter().map(|s| ModelParam::Kingpin(s));
        let g = GunParams::SPECS.iter().map(|s| ModelParam::Gun(s));
        let a = Ammunition::SPECS.iter().map(|s| ModelParam::Ammunition(s));
        let p = PowertrainParams::SPECS
            .iter()
            .map(|s| ModelParam::Powertrain(s));
        let si = SimParams::SPECS.iter().map(|s| ModelParam::Sim(s));
        r.chain(h)
            .chain(t)
            .chain(st)
            .chain(k)
            .chain(g)
            .chain(a)
            .chain(p)
            .chain(si)
    }

    /// The parameter at a dotted path, e.g. `ride.sprung_mass_kg`.
    pub fn by_path(path: &str) -> Option<ModelParam> {
        Self::all().find(|p| p.path() == path)
    }
}

/// Inputs, held constant over a step.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Inputs {
    /// Steering-wheel angle theta_sw, rad (+ = turn left), held by the
    /// driver (ignored in hands-off mode, `steering.hands_off`).
    pub steering_wheel_angle_rad: f64,
    /// The driver's hand torque on the free steering wheel in hands-off
    /// mode, N m (+ = turning it left; ignored when the angle is held).
    pub steering_wheel_torque_nm: f64,
    /// Fire trigger: a shot on the rising edge, a burst while held.
    pub fire_trigger: bool,
    /// Commanded turret bearing relative to the hull's x axis, rad (+ = to the left).
    pub turret_bearing_rad: f64,
    /// Additional road-wheel angle from an active front steering actuator, rad.
    pub afs_road_wheel_angle_rad: f64,
    /// Brake torque per wheel [FL, FR, RL, RR], N m (>= 0).
    pub brake_torque_nm: [f64; 4],
}

/// Everything the model reports. All in SI units, ISO 8855 signs.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Outputs {
    pub time_s: f64,
    pub yaw_rate_rad_s: f64,
    pub yaw_angle_rad: f64,
    pub sideslip_angle_rad: f64,
    pub lateral_acceleration_m_s2: f64,
    pub longitudinal_acceleration_m_s2: f64,
    pub longitudinal_speed_m_s: f64,
    pub lateral_speed_m_s: f64,
    pub longitudinal_position_m: f64,
    pub lateral_displacement_m: f64,
    pub roll_angle_rad: f64,
    pub pitch_angle_rad: f64,
    pub heave_m: f64,
    pub road_wheel_angle_rad: f64,
    pub turret_angle_rad: f64,
    pub recoil_force_n: f64,
    pub shots_fired: u32,
    pub normal_load_n: [f64; 4],
    pub wheel_speed_rad_s: [f64; 4],
    pub slip_angle_rad: [f64; 4],
    pub slip_ratio: [f64; 4],
    pub wheel_lift_off: [bool; 4],
    pub drive_torque_nm: f64,
    /// Whether a step crossed the static tip-over angle: the model has ended.
    pub tipped_over: bool,
    /// When it did, s; -1 while the vehicle has not tipped over.
    pub tip_over_time_s: f64,
    /// Steering-wheel angle, rad: the held input, or the free wheel's angle
    /// in hands-off mode.
    pub steering_wheel_angle_rad: f64,
    /// Reaction torque of the steering system on the steering wheel, N m
    /// (+ = turning it left): what the driver's hands feel.
    pub steering_wheel_reaction_torque_nm: f64,
    /// Extremes of the run so far, at internal-step resolution.
    pub summary: RunningSummary,
}
/// Extremes of the run since the start (or the last reset), updated after
/// every internal step from the state at its end, the start state included:
/// what a sweep keeps of a case, available without reading a time series.
/// Equal to the same metrics taken over the outputs sampled at every
/// internal step (tests/summary.rs), whatever the communication steps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunningSummary {
    /// max |yaw rate|, rad/s.
    pub peak_abs_yaw_rate_rad_s: f64,
    /// max |yaw angle|, rad.
    pub peak_abs_yaw_angle_rad: f64,
    /// max |roll angle|, rad.
    pub peak_abs_roll_angle_rad: f64,
    /// Smallest normal load of the four tyres, N.
    pub min_normal_load_n: f64,
    /// Time at the end of the first internal step that ended with a wheel
    /// off the ground (normal load zero), s; -1 before any.
    pub first_lift_off_time_s: f64,
    /// Total time of the internal steps that ended with any wheel off the
    /// ground, s.
    pub lift_off_duration_s: f64,
}

impl Default for RunningSummary {
    fn default() -> Self {
        Self {
            peak_abs_yaw_rate_rad_s: 0.0,
            peak_abs_yaw_angle_rad: 0.0,
            peak_abs_roll_angle_rad: 0.0,
            min_normal_load_n: f64::INFINITY,
            first_lift_off_time_s: -1.0,
            lift_off_duration_s: 0.0,
        }
    }
}

impl RunningSummary {
    /// Number of f64 values in the serialized summary.
    const LEN: usize = 6;

    /// Takes in the state `x` with tyre loads `loads_n` at time `time_s`,
    /// reached by a step of `dt_s` (0 for the start state).
    fn update(&mut self, x: &State, loads_n: &[f64; 4], time_s: f64, dt_s: f64) {
        self.peak_abs_yaw_rate_rad_s = self.peak_abs_yaw_rate_rad_s.max(x[idx::YAW_RATE].abs());
        self.peak_abs_yaw_angle_rad = self.peak_abs_yaw_angle_rad.max(x[idx::YAW].abs());
        self.peak_abs_roll_angle_rad = self.peak_abs_roll_angle_rad.max(x[idx::ROLL].abs());
        for &fz in loads_n {
            self.min_normal_load_n = self.min_normal_load_n.min(fz);
        }
        if loads_n.iter().any(|&fz| fz <= 0.0) {
            if self.first_lift_off_time_s < 0.0 {
                self.first_lift_off_time_s = time_s;
            }
            self.lift_off_duration_s += dt_s;
        }
    }

    fn values(&self) -> [f64; Self::LEN] {
        [
            self.peak_abs_yaw_rate_rad_s,
            self.peak_abs_yaw_angle_rad,
            self.peak_abs_roll_angle_rad,
            self.min_normal_load_n,
            self.first_lift_off_time_s,
            self.lift_off_duration_s,
        ]
    }

    fn from_values(v: &[f64; Self::LEN]) -> Result<Self, StepError> {
        let s = Self {
            peak_abs_yaw_rate_rad_s: v[0],
            peak_abs_yaw_angle_rad: v[1],
            peak_abs_roll_angle_rad: v[2],
            min_normal_load_n: v[3],
            first_lift_off_time_s: v[4],
            lift_off_duration_s: v[5],
        };
        let peaks_ok = v[..3].iter().all(|&p| p >= 0.0);
        let lift_ok = (s.first_lift_off_time_s == -1.0 && s.lift_off_duration_s == 0.0)
            || (s.first_lift_off_time_s >= 0.0 && s.lift_off_duration_s >= 0.0);
        if !(peaks_ok && s.min_normal_load_n >= 0.0 && lift_ok) {
            return Err(StepError::BadState("running summary out of its range"));
        }
        Ok(s)
    }
}

/// Errors while advancing.
#[derive(Clone, Debug, PartialEq)]
pub enum StepError {
    /// The requested end time is not finite or lies before the model time.
    BadTime { now_s: f64, requested_s: f64 },
    /// An input is NaN, infinite or out of its declared range
    /// ([`crate::model::signals::INPUTS`]): names it by its field of [`Inputs`].
    BadInput { input: &'static str, value: f64 },
    /// The state became non-finite (the model diverged): the state is left
    /// as it was before the step.
    Diverged { time_s: f64 },
    /// A serialized state is not acceptable.
    BadState(&'static str),
    /// The body rolled or pitched past its tip-over angle (the centre of
    /// gravity over the line of the contact patches): the vehicle turns over,
    /// which the small-angle ride model cannot follow. The state is left at
    /// the start of the step that would have crossed it.
    RolledOver {
        time_s: f64,
        roll_rad: f64,
        pitch_rad: f64,
        /// The angle that crossed its limit: roll, or pitch nose down / up.
        axis: TipAxis,
        /// The static tip-over angle it crossed, rad (positive).
        limit_rad: f64,
    },
}

/// The body angle that crossed its tip-over limit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TipAxis {
    Roll,
    PitchNoseDown,
    PitchNoseUp,
}

impl TipAxis {
    pub fn name(self) -> &'static str {
        match self {
            TipAxis::Roll => "roll",
            TipAxis::PitchNoseDown => "pitch (nose down)",
            TipAxis::PitchNoseUp => "pitch (nose up)",
        }
    }
}

impl StepError {
    /// The reason told with times on another clock: `time_offset_s` is
    /// added to every model time (the FMI layer's start time).
    pub fn describe(&self, time_offset_s: f64) -> String {
        let deg = |a: f64| a.to_degrees();
        match self {
            StepError::RolledOver {
                time_s,
                roll_rad,
                pitch_rad,
                axis,
                limit_rad,
            } => {
                let angle = if *axis == TipAxis::Roll {
                    *roll_rad
                } else {
                    *pitch_rad
                };
                format!(
                    "{} angle {:.3} rad ({:.1} deg) exceeds the static tip-over angle {:.3} rad ({:.1} deg) at t = {} s: the vehicle turns over, which the model cannot follow, so the simulation ends there (roll {:.3} rad, pitch {:.3} rad)",
                    axis.name(),
                    angle.abs(),
                    deg(angle.abs()),
                    limit_rad,
                    deg(*limit_rad),
                    time_s + time_offset_s,
                    roll_rad,
                    pitch_rad,
                )
            }
            StepError::Diverged { time_s } => format!(
                "the model state became non-finite at t = {} s",
                time_s + time_offset_s
            ),
            other => other.to_string(),
        }
    }
}

impl std::fmt::Display for StepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StepError::BadTime { now_s, requested_s } => write!(
                f,
                "cannot advance from t = {now_s} s to t = {requested_s} s"
            ),
            StepError::BadInput { input, value } => {
                write!(f, "input {input} = {value} is out of its range")
            }
            StepError::Diverged { time_s } => {
                write!(f, "the model state became non-finite at t = {time_s} s")
            }
            StepError::BadState(why) => write!(f, "invalid model state: {why}"),
            StepError::RolledOver { .. } => f.write_str(&self.describe(0.0)),
        }
    }
}

impl std::error::Error for StepError {}

/// Layout of the integrated state vector (indices into [`State`]).
pub mod idx {
    /// Sprung-mass heave from static equilibrium, m (+ up).
    pub const HEAVE: usize = 0;
    pub const HEAVE_RATE: usize = 1;
    /// Roll angle, rad (ISO: + = right side down).
    pub const ROLL: usize = 2;
    pub const ROLL_RATE: usize = 3;
    /// Pitch angle, rad (ISO: + = nose down).
    pub const PITCH: usize = 4;
    pub const PITCH_RATE: usize = 5;
    /// Wheel vertical displacements from static equilibrium, m, FL FR RL RR.
    pub const WHEEL_Z: usize = 6;
    pub const WHEEL_Z_RATE: usize = 10;
    /// Body-frame velocities, m/s, and yaw rate, rad/s.
    pub const VX: usize = 14;
    pub const VY: usize = 15;
    pub const YAW_RATE: usize = 16;
    /// Heading, rad, and earth-frame position, m.
    pub const YAW: usize = 17;
    pub const X: usize = 18;
    pub const Y: usize = 19;
    /// Wheel spin speeds, rad/s, FL FR RL RR.
    pub const OMEGA: usize = 20;
    /// Turret angle relative to the hull, rad, and its rate, rad/s.
    pub const TURRET: usize = 24;
    pub const TURRET_RATE: usize = 25;
    /// Integral of the speed governor's error, m.
    pub const SPEED_INTEGRAL: usize = 26;
    pub const LEN: usize = 27;
}

/// The integrated state vector.
pub type State = SVector<f64, { idx::LEN }>;

/// Number of f64 values in [`Vehicle::write_state`]: time, the integrated
/// state, the steering state, the firing memory and last recoil force (3),
/// the inputs of the last step that outputs depend on (6), the running
/// summary and the tip-over time (1).
pub const SERIAL_STATE_LEN: usize =
    1 + idx::LEN + STEERING_STATE_LEN + 3 + 6 + RunningSummary::LEN + 1;

/// [`Outputs::tip_over_time_s`] while the vehicle has not tipped over, s.
pub const NO_TIP_OVER_S: f64 = -1.0;

/// Inputs frozen over one integration step.
#[derive(Clone, Copy)]
struct StepInputs {
    road_wheel_angle_rad: f64,
    recoil_force_n: f64,
    turret_bearing_rad: f64,
    brake_torque_nm: [f64; 4],
}

/// Everything the derivative function computes besides the derivative.
#[derive(Clone, Copy, Default)]
struct Forces {
    normal_load_n: [f64; 4],
    tyre: TyreForces4,
    slip_angle_rad: [f64; 4],
    slip_ratio: [f64; 4],
    /// Resultant force on the vehicle in body axes, N.
    force_x_n: f64,
    force_y_n: f64,
    drive_torque_nm: f64,
    yaw_moments: YawMoments,
}

/// The yaw moment on the hull about the centre of gravity, by where it comes
/// from, N m (+ = turning left). Their sum over the hull's yaw inertia is
/// the yaw acceleration.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct YawMoments {
    /// Lateral (body-axis) forces of the front tyres times their lever l_f.
    pub front_tyres_nm: f64,
    /// Lateral forces of the rear tyres times their lever -l_r.
    pub rear_tyres_nm: f64,
    /// The four tyres' aligning moments.
    pub aligning_nm: f64,
    /// Longitudinal (body-axis) tyre forces times their lever -y: drive and
    /// braking forces that differ from left to right.
    pub longitudinal_nm: f64,
    /// The recoil at the trunnion, c_fire behind the centre of gravity.
    pub recoil_nm: f64,
    /// The reaction of the turret drive on the hull.
    pub turret_reaction_nm: f64,
}

impl YawMoments {
    pub fn total_nm(&self) -> f64 {
        self.front_tyres_nm
            + self.rear_tyres_nm
            + self.aligning_nm
            + self.longitudinal_nm
            + self.recoil_nm
            + self.turret_reaction_nm
    }
}

/// What the four tyres see and give, FL FR RL RR.
#[derive(Clone, Copy, Debug, Default)]
struct WheelForces {
    normal_load_n: [f64; 4],
    slip_angle_rad: [f64; 4],
    slip_ratio: [f64; 4],
    tyre: TyreForces4,
    /// Sine and cosine of the road-wheel angle the front wheels were
    /// steered by: the derivative resolves their forces with them.
    sin_cos_steer: (f64, f64),
}

/// Geometry, static loads and tyre tables derived once from the parameters.
#[derive(Clone, Debug)]
struct Derived {
    tyre: Tyre,
    kingpin: KingpinGeometry,
    steering: SteeringConstants,
    /// Whether the derivative runs its AVX2 copy: [`Evaluation::Fast`] on
    /// a CPU with AVX2.
    use_avx2: bool,
    total_mass_kg: f64,
    /// Hull yaw inertia without the turret, kg m^2.
    hull_yaw_inertia_kg_m2: f64,
    wheel_x_m: [f64; 4],
    wheel_y_m: [f64; 4],
    /// Static suspension force at each corner, N.
    static_spring_n: [f64; 4],
    /// Static tyre load at each wheel, N.
    static_tyre_n: [f64; 4],
    /// Steady-state drive torque at the initial speed, N m.
    cruise_torque_nm: f64,
    /// Height of the sprung centre of gravity above the roll axis, h', m.
    roll_arm_m: f64,
    /// Roll centre heights [front, rear], m.
    roll_centre_m: [f64; 2],
    /// Static sprung weight on each axle [front, rear], N.
    axle_sprung_weight_n: [f64; 2],
    /// Static tip-over angles, rad: the body angle that brings the centre
    /// of gravity (of the whole vehicle, height h) over the line of the
    /// outer contact patches, atan(t/2 / h) sideways, atan(l_f / h) nose
    /// down, atan(l_r / h) nose up.
    tip_over_roll_rad: f64,
    tip_over_pitch_forward_rad: f64,
    tip_over_pitch_backward_rad: f64,
    /// Reciprocals of the constant masses, inertias, lengths and
    /// determinants the derivative divides by: on the RK4 stages' chain a
    /// product takes 3-4 cycles where a division takes 13.
    inv: Reciprocals,
}

/// 1 / the constants of [`Vehicle::derivative_with`]'s divisions.
#[derive(Clone, Copy, Debug)]
struct Reciprocals {
    /// 1 / hull yaw inertia, 1/(kg m^2).
    hull_yaw_inertia_1_kg_m2: f64,
    /// 1 / turret inertia, 1/(kg m^2).
    turret_inertia_1_kg_m2: f64,
    /// 1 / track width, 1/m.
    track_1_m: f64,
    /// 1 / (2 wheelbase), 1/m.
    two_wheelbase_1_m: f64,
    /// 1 / wheel (unsprung corner) mass, 1/kg.
    wheel_mass_1_kg: f64,
    /// 1 / sprung mass, 1/kg.
    sprung_mass_1_kg: f64,
    /// 1 / wheel spin inertia, 1/(kg m^2).
    wheel_inertia_1_kg_m2: f64,
    /// sum over the axles of (h - h_rc) 2 m_u, kg m: the roll equation's
    /// coupling to the axles' lateral acceleration.
    roll_link_inertia_kg_m: f64,
    /// 1 / the determinant of the lateral-roll system, 1/(kg^2 m^2).
    lateral_det_1_kg2_m2: f64,
    /// 1 / the determinant of the longitudinal-pitch system, 1/(kg^2 m^2).
    longitudinal_det_1_kg2_m2: f64,
}

impl Reciprocals {
    fn new(p: &VehicleParams, total_mass_kg: f64, hull_yaw_inertia_kg_m2: f64) -> Self {
        let r = &p.ride;
        let (m, ms, h) = (total_mass_kg, r.sprung_mass_kg, r.cg_height_m);
        let unsprung_axle = 2.0 * r.wheel_mass_kg;
        let roll_arm = r.roll_arm_m();
        let roll_link_inertia_kg_m = r
            .roll_centre_heights_m()
            .iter()
            .map(|hrc| (h - hrc) * unsprung_axle)
            .sum::<f64>();
        let lateral_det = m * r.roll_inertia_kg_m2 + ms * roll_arm * roll_link_inertia_kg_m;
        let longitudinal_det = m * r.pitch_inertia_kg_m2 + ms * h * h * (2.0 * unsprung_axle);
        Self {
            hull_yaw_inertia_1_kg_m2: 1.0 / hull_yaw_inertia_kg_m2,
            turret_inertia_1_kg_m2: 1.0 / p.gun.turret_inertia_kg_m2,
            track_1_m: 1.0 / r.track_width_m,
            two_wheelbase_1_m: 1.0 / (2.0 * r.wheelbase_m()),
            wheel_mass_1_kg: 1.0 / r.wheel_mass_kg,
            sprung_mass_1_kg: 1.0 / ms,
            wheel_inertia_1_kg_m2: 1.0 / p.handling.wheel_inertia_kg_m2,
            roll_link_inertia_kg_m,
            lateral_det_1_kg2_m2: 1.0 / lateral_det,
            longitudinal_det_1_kg2_m2: 1.0 / longitudinal_det,
        }
    }
}

impl Derived {
    /// Tyre normal loads at state `x`, N: a tyre never pulls the road, so
    /// the load is clamped at zero.
    #[inline(always)]
    fn normal_loads_n(&self, p: &VehicleParams, x: &State) -> [f64; 4] {
        std::array::from_fn(|i| {
            (self.static_tyre_n[i] - p.ride.tyre_stiffness_n_m * x[idx::WHEEL_Z + i]).max(0.0)
        })
    }

    fn new(p: &VehicleParams) -> Self {
        let r = &p.ride;
        let g = GRAVITY_M_S2;
        let wheelbase = r.wheelbase_m();
        let front_spring = r.sprung_mass_kg * g * r.cg_to_rear_axle_m / (2.0 * wheelbase);
        let rear_spring = r.sprung_mass_kg * g * r.cg_to_front_axle_m / (2.0 * wheelbase);
        let static_spring_n = [front_spring, front_spring, rear_spring, rear_spring];
        let mut wheel_x_m = [0.0; 4];
        let mut wheel_y_m = [0.0; 4];
        let mut static_tyre_n = [0.0; 4];
        for w in Wheel::ALL {
            let i = w as usize;
            wheel_x_m[i] = if w.is_front() {
                r.cg_to_front_axle_m
            } else {
                -r.cg_to_rear_axle_m
            };
            wheel_y_m[i] = w.side_sign() * 0.5 * r.track_width_m;
            static_tyre_n[i] = static_spring_n[i] + r.wheel_mass_kg * g;
        }
        let total_mass_kg = r.total_mass_kg();
        let h = &p.handling;
        let v0 = p.sim.initial_speed_m_s;
        let resist = aero_drag_n(h, v0) + rolling_resistance_n(h, total_mass_kg, v0);
        let cruise_torque_nm =
            resist * h.tyre_radius_m + 4.0 * h.wheel_viscous_friction_n_m_s * v0 / h.tyre_radius_m;
        // Centre of gravity of the whole vehicle: body and wheels at hub height.
        let cg_height_m = (r.sprung_mass_kg * r.cg_height_m
            + 4.0 * r.wheel_mass_kg * h.tyre_radius_m)
            / total_mass_kg;
        let hull_yaw_inertia_kg_m2 = h.yaw_inertia_kg_m2 - p.gun.turret_inertia_kg_m2;
        Self {
            inv: Reciprocals::new(p, total_mass_kg, hull_yaw_inertia_kg_m2),
            tyre: Tyre::new(&p.tyre),
            kingpin: KingpinGeometry::new(&p.kingpin, h.tyre_radius_m),
            steering: SteeringConstants::new(&p.steering),
            use_avx2: p.sim.evaluation == Evaluation::Fast && cpu_has_avx2(),
            total_mass_kg,
            hull_yaw_inertia_kg_m2,
            wheel_x_m,
            wheel_y_m,
            static_spring_n,
            static_tyre_n,
            cruise_torque_nm,
            roll_arm_m: r.roll_arm_m(),
            roll_centre_m: r.roll_centre_heights_m(),
            axle_sprung_weight_n: r.axle_sprung_weight_n(),
            tip_over_roll_rad: (0.5 * r.track_width_m / cg_height_m).atan(),
            tip_over_pitch_forward_rad: (r.cg_to_front_axle_m / cg_height_m).atan(),
            tip_over_pitch_backward_rad: (r.cg_to_rear_axle_m / cg_height_m).atan(),
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline(never)]
unsafe fn advance_steering_fast_avx2(
    steering: &mut Steering,
    p: &SteeringParams,
    c: &SteeringConstants,
    dt_s: f64,
    driver_input: f64,
    aligning_nm: f64,
) {
    steering.advance_prepared::<Fast>(p, c, dt_s, driver_input, aligning_nm);
}

fn cpu_has_avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    return std::arch::is_x86_feature_detected!("avx2");
    #[cfg(not(target_arch = "x86_64"))]
    false
}

/// Aerodynamic drag of eq. 15, N, opposing the motion.
fn aero_drag_n(h: &HandlingParams, v_x: f64) -> f64 {
    0.5 * h.air_density_kg_m3 * h.frontal_area_m2 * h.drag_coefficient * v_x * v_x.abs()
}

/// Speed scale of the smoothed sign() in rolling resistance, m/s: makes the
/// force vanish continuously at a standstill instead of chattering.
const ROLLING_SIGN_SPEED_M_S: f64 = 0.1;
/// Wheel-speed scale of the smoothed sign() of the brake torque, rad/s:
/// large enough that a held brake at a standstill stays within RK4's
/// stability region at 1 ms (20 kN m / (15 kg m^2 * 1 rad/s) * 1 ms = 1.3).
const BRAKE_SIGN_SPEED_RAD_S: f64 = 1.0;

/// Rolling resistance of eq. 15, corrected to m g C_r sign(v_x), N.
fn rolling_resistance_n(h: &HandlingParams, mass_kg: f64, v_x: f64) -> f64 {
    mass_kg
        * GRAVITY_M_S2
        * h.rolling_resistance_coefficient
        * smooth_sign(v_x / ROLLING_SIGN_SPEED_M_S)
}

/// tanh(x), whose value is +-1 to the last bit beyond |x| = 22: returned
/// without calling libm there.
fn smooth_sign(x: f64) -> f64 {
    if x.abs() >= 22.0 {
        1.0f64.copysign(x)
    } else {
        x.tanh()
    }
}

/// The vehicle: parameters and the complete dynamic state.
#[derive(Clone, Debug)]
pub struct Vehicle {
    params: VehicleParams,
    derived: Derived,
    time_s: f64,
    x: State,
    steering: Steering,
    firing: FiringState,
    last_recoil_force_n: f64,
    /// Inputs of the last step, for outputs that depend on inputs.
    last_inputs: Inputs,
    /// When a step crossed the tip-over angle (the end of the model), s.
    tip_over_time_s: Option<f64>,
    summary: RunningSummary,
    /// The tyres at the current state, evaluated at the end of the last
    /// step: the outputs after it and the next step's start need them.
    tyres_now: TyresAtState,
    /// The inputs of the last [`Vehicle::advance_to`] that passed
    /// [`check_inputs`].
    checked_inputs: Option<Inputs>,
}

/// The four tyres at the vehicle's current state, the front wheels steered
/// by the road-wheel angle whose bits are `road_wheel_angle_bits`; invalid
/// until a step computes them and after the state is restored.
#[derive(Clone, Copy, Debug, Default)]
struct TyresAtState {
    valid: bool,
    road_wheel_angle_bits: u64,
    wheels: WheelForces,
    /// What the fast tyres take from the state's normal loads alone: the
    /// same at any road-wheel angle, so the next step's first RK4 stage
    /// reuses it.
    loads: Option<TyreLoads4>,
}

impl TyresAtState {
    /// The cached tyres if they were evaluated at `road_wheel_angle_rad`.
    fn at(&self, road_wheel_angle_rad: f64) -> Option<&WheelForces> {
        (self.valid && self.road_wheel_angle_bits == road_wheel_angle_rad.to_bits())
            .then_some(&self.wheels)
    }
}

impl Vehicle {
    /// A vehicle at static equilibrium, running straight at the initial speed,
    /// its turret already laid on the commanded bearing of `inputs`.
    pub fn new(params: VehicleParams, inputs: &Inputs) -> Result<Self, ParamError> {
        params.validate()?;
        let derived = Derived::new(&params);
        let mut x = State::zeros();
        let v0 = params.sim.initial_speed_m_s;
        x[idx::VX] = v0;
        for i in 0..4 {
            x[idx::OMEGA + i] = v0 / params.handling.tyre_radius_m;
        }
        let bearing = if inputs.turret_bearing_rad.is_finite() {
            inputs.turret_bearing_rad
        } else {
            0.0
        };
        x[idx::TURRET] = bearing;
        let mut summary = RunningSummary::default();
        summary.update(&x, &derived.normal_loads_n(&params, &x), 0.0, 0.0);
        Ok(Self {
            steering: Steering::new(&params.steering),
            params,
            derived,
            time_s: 0.0,
            x,
            firing: FiringState::default(),
            last_recoil_force_n: 0.0,
            last_inputs: *inputs,
            tip_over_time_s: None,
            summary,
            tyres_now: TyresAtState::default(),
            checked_inputs: None,
        })
    }

    /// The running summary of the run so far.
    pub fn summary(&self) -> &RunningSummary {
        &self.summary
    }

    pub fn params(&self) -> &VehicleParams {
        &self.params
    }

    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// The integrated state vector (layout in [`idx`]).
    pub fn state(&self) -> &State {
        &self.x
    }

    /// Static tyre loads FL, FR, RL, RR, N.
    pub fn static_tyre_loads_n(&self) -> [f64; 4] {
        self.derived.static_tyre_n
    }

    /// Total mass, kg.
    pub fn total_mass_kg(&self) -> f64 {
        self.derived.total_mass_kg
    }

    /// The end of the functional cycle in progress, s of model time, if a
    /// cycle is in progress: where the rectangular recoil pulse ends and,
    /// with the trigger still held, the next shot of a burst starts. The
    /// only instant, apart from a step where the trigger rises, at which
    /// the recoil force jumps.
    pub fn recoil_cycle_end_s(&self) -> Option<f64> {
        let end = self.firing.last_shot_start_s + self.params.gun.ammunition.cycle_time_s;
        (end > self.time_s).then_some(end)
    }

    /// Advances to `t_end_s` with internal fixed steps of `params.sim.step_s`,
    /// the last step shortened so that the model lands on `t_end_s` exactly.
    /// On error the vehicle is left at the last good state.
    pub fn advance_to(&mut self, t_end_s: f64, inputs: &Inputs) -> Result<(), StepError> {
        if !t_end_s.is_finite() || t_end_s < self.time_s {
            return Err(StepError::BadTime {
                now_s: self.time_s,
                requested_s: t_end_s,
            });
        }
        // The inputs of the last call passed the check: the same values
        // need no second one (a NaN never compares equal, so it is checked).
        if self.checked_inputs != Some(*inputs) {
            check_inputs(inputs)?;
            self.checked_inputs = Some(*inputs);
        }
        let h = self.params.sim.step_s;
        // Communication points carry float noise (start + n h): a remainder
        // below this is taken as landing on the point.
        let snap = 1e-9 * h;
        loop {
            let remaining = t_end_s - self.time_s;
            if remaining <= snap {
                self.time_s = t_end_s;
                return Ok(());
            }
            // A remainder within float noise of a full step is taken as one,
            // so that every communication step size sees the same internal
            // steps; a genuinely shorter remainder is a shortened step.
            let last = remaining <= h * (1.0 + 1e-9);
            let dt = if last && remaining < h * (1.0 - 1e-9) {
                remaining
            } else {
                h
            };
            // At a clock so large that a step no longer advances it, the
            // loop would never end: refuse instead.
            if self.time_s + dt <= self.time_s {
                return Err(StepError::BadTime {
                    now_s: self.time_s,
                    requested_s: t_end_s,
                });
            }
            self.step(dt, inputs)?;
            if last {
                self.time_s = t_end_s;
            }
        }
    }

    /// One integration step of `dt_s`: steering (its own stiff-aware scheme)
    /// with the aligning moment of the step start, then RK4 on the rest with
    /// the road-wheel angle and the recoil force held over the step.
    fn step(&mut self, dt_s: f64, inputs: &Inputs) -> Result<(), StepError> {
        match self.params.sim.evaluation {
            #[cfg(target_arch = "x86_64")]
            Evaluation::Fast if self.derived.use_avx2 => {
                // SAFETY: use_avx2 is set only when the CPU has AVX2.
                unsafe { self.step_fast_avx2(dt_s, inputs) }
            }
            Evaluation::Fast | Evaluation::FastBaseline => self.step_with::<Fast>(dt_s, inputs),
            Evaluation::Reference => self.step_with::<Libm>(dt_s, inputs),
        }
    }

    /// [`Vehicle::step_with`] for [`Fast`] in an AVX2 copy, as the
    /// derivative: the state arithmetic of RK4 in 256-bit vectors.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    #[inline(never)]
    unsafe fn step_fast_avx2(&mut self, dt_s: f64, inputs: &Inputs) -> Result<(), StepError> {
        self.step_with::<Fast>(dt_s, inputs)
    }

    /// The derivative of `M` (without the forces behind it, which the RK4
    /// stages do not use), for [`Fast`] in its AVX2 copy when the CPU has
    /// AVX2 and the evaluation is [`Evaluation::Fast`].
    /// `steer_sin_cos` is M's sine and cosine of `u`'s road-wheel angle,
    /// computed once per step.
    fn eval_derivative<M: Math>(
        &self,
        x: &State,
        u: &StepInputs,
        steer_sin_cos: (f64, f64),
    ) -> State {
        #[cfg(target_arch = "x86_64")]
        if !M::REFERENCE && self.derived.use_avx2 {
            // SAFETY: use_avx2 is set only when the CPU has AVX2.
            return unsafe { self.derivative_fast_avx2(x, u, steer_sin_cos) };
        }
        self.derivative_out_of_line::<M>(x, u, steer_sin_cos)
    }

    /// The four tyres' forces at state `x`, the front wheels steered by the
    /// road-wheel angle whose sine and cosine (by `M`) are `steer_sin_cos`,
    /// dispatched as [`Vehicle::eval_derivative`].
    fn eval_tyres<M: Math>(&self, x: &State, steer_sin_cos: (f64, f64)) -> WheelForces {
        self.eval_tyres_at::<M>(x, steer_sin_cos, None)
    }

    /// [`Vehicle::eval_tyres`] with the load-dependent part of the fast
    /// tyres from `loads`, as [`Vehicle::wheels_with`].
    fn eval_tyres_at<M: Math>(
        &self,
        x: &State,
        (s, c): (f64, f64),
        loads: Option<&TyreLoads4>,
    ) -> WheelForces {
        #[cfg(target_arch = "x86_64")]
        if !M::REFERENCE && self.derived.use_avx2 {
            // SAFETY: use_avx2 is set only when the CPU has AVX2.
            return unsafe { self.tyres_fast_avx2(x, (s, c), loads) };
        }
        self.wheels_with::<M>(x, s, c, loads).0
    }

    /// [`Vehicle::eval_tyres`] and the load-dependent part of the fast tyres.
    fn eval_tyres_and_loads<M: Math>(
        &self,
        x: &State,
        (s, c): (f64, f64),
    ) -> (WheelForces, Option<TyreLoads4>) {
        #[cfg(target_arch = "x86_64")]
        if !M::REFERENCE && self.derived.use_avx2 {
            // SAFETY: use_avx2 is set only when the CPU has AVX2.
            return unsafe { self.tyres_and_loads_fast_avx2(x, (s, c)) };
        }
        self.wheels_with::<M>(x, s, c, None)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    #[inline(never)]
    unsafe fn tyres_fast_avx2(
        &self,
        x: &State,
        (s, c): (f64, f64),
        loads: Option<&TyreLoads4>,
    ) -> WheelForces {
        self.wheels_with::<Fast>(x, s, c, loads).0
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    #[inline(never)]
    unsafe fn tyres_and_loads_fast_avx2(
        &self,
        x: &State,
        (s, c): (f64, f64),
    ) -> (WheelForces, Option<TyreLoads4>) {
        self.wheels_with::<Fast>(x, s, c, None)
    }

    #[inline(never)]
    fn derivative_out_of_line<M: Math>(
        &self,
        x: &State,
        u: &StepInputs,
        (s, c): (f64, f64),
    ) -> State {
        let wheels = self.wheels::<M>(x, s, c);
        self.derivative_with::<M>(x, u, Some(&wheels)).0
    }

    /// [`Vehicle::derivative_with`] for [`Fast`] with 256-bit vectors: the four
    /// tyres' lanes fit one register.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    #[inline(never)]
    unsafe fn derivative_fast_avx2(
        &self,
        x: &State,
        u: &StepInputs,
        steer_sin_cos: (f64, f64),
    ) -> State {
        // The tyres in their own function: there the compiler keeps the
        // four lanes in full-width registers, inlined into the scalar rest
        // it splits them into halves (a quarter more instructions).
        let wheels = self.tyres_fast_avx2(x, steer_sin_cos, None);
        self.derivative_with::<Fast>(x, u, Some(&wheels)).0
    }

    /// The first RK4 stage, at the state itself: the tyres' load-dependent
    /// part comes from the end of the last step when it is known there.
    fn eval_derivative_at_state<M: Math>(
        &self,
        u: &StepInputs,
        steer_sin_cos: (f64, f64),
    ) -> State {
        match (&self.tyres_now.loads, self.tyres_now.valid) {
            (Some(loads), true) if !M::REFERENCE => {
                let wheels = self.eval_tyres_at::<M>(&self.x, steer_sin_cos, Some(loads));
                self.rest_of_derivative::<M>(&self.x, u, &wheels)
            }
            _ => self.eval_derivative::<M>(&self.x, u, steer_sin_cos),
        }
    }

    /// [`Vehicle::derivative_with`] given the tyres, for [`Fast`] in the
    /// AVX2 copy as [`Vehicle::eval_derivative`].
    fn rest_of_derivative<M: Math>(
        &self,
        x: &State,
        u: &StepInputs,
        wheels: &WheelForces,
    ) -> State {
        #[cfg(target_arch = "x86_64")]
        if !M::REFERENCE && self.derived.use_avx2 {
            // SAFETY: use_avx2 is set only when the CPU has AVX2.
            return unsafe { self.rest_of_derivative_fast_avx2(x, u, wheels) };
        }
        self.rest_of_derivative_out_of_line::<M>(x, u, wheels)
    }

    #[inline(never)]
    fn rest_of_derivative_out_of_line<M: Math>(
        &self,
        x: &State,
        u: &StepInputs,
        wheels: &WheelForces,
    ) -> State {
        self.derivative_with::<M>(x, u, Some(wheels)).0
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    #[inline(never)]
    unsafe fn rest_of_derivative_fast_avx2(
        &self,
        x: &State,
        u: &StepInputs,
        wheels: &WheelForces,
    ) -> State {
        self.derivative_with::<Fast>(x, u, Some(wheels)).0
    }

    #[inline(always)]
    fn step_with<M: Math>(&mut self, dt_s: f64, inputs: &Inputs) -> Result<(), StepError> {
        let saved_steering = self.steering.clone();
        let saved_firing = self.firing.clone();

        let start = StepInputs {
            road_wheel_angle_rad: self.road_wheel_angle_rad(inputs),
            recoil_force_n: 0.0,
            turret_bearing_rad: inputs.turret_bearing_rad,
            brake_torque_nm: inputs.brake_torque_nm,
        };
        // Only the front tyres enter the steering: their loads and forces,
        // those the last step left if the road-wheel angle is theirs.
        let evaluated;
        let f0 = match self.tyres_now.at(start.road_wheel_angle_rad) {
            Some(w) => w,
            None => {
                evaluated = self.eval_tyres::<M>(&self.x, M::sin_cos(start.road_wheel_angle_rad));
                &evaluated
            }
        };
        // The road wheels feel the tyres' aligning moments and the moments
        // of caster and kingpin inclination about their steering axes.
        let front_aligning_nm = f0.tyre.mz_nm[0]
            + f0.tyre.mz_nm[1]
            + self.derived.kingpin.moment_nm(
                start.road_wheel_angle_rad,
                [f0.tyre.fy_n[0], f0.tyre.fy_n[1]],
                [f0.normal_load_n[0], f0.normal_load_n[1]],
            );
        let driver_input = if self.params.steering.is_hands_off() {
            inputs.steering_wheel_torque_nm
        } else {
            inputs.steering_wheel_angle_rad
        };
        self.advance_steering::<M>(dt_s, driver_input, front_aligning_nm);

        // The step-mean force delivers each shot's impulse exactly, wherever
        // the pulse's edges fall against the step.
        let impulse = self.firing.impulse_over_step_n_s(
            &self.params.gun.ammunition,
            inputs.fire_trigger,
            self.time_s,
            dt_s,
        );
        let u = StepInputs {
            road_wheel_angle_rad: self.road_wheel_angle_rad(inputs),
            recoil_force_n: impulse / dt_s,
            ..start
        };

        // The road-wheel angle is held over the step: one sine and cosine.
        let sc = M::sin_cos(u.road_wheel_angle_rad);
        let x0 = self.x;
        let k1 = self.eval_derivative_at_state::<M>(&u, sc);
        let k2 = self.eval_derivative::<M>(&(x0 + k1 * (0.5 * dt_s)), &u, sc);
        let k3 = self.eval_derivative::<M>(&(x0 + k2 * (0.5 * dt_s)), &u, sc);
        let k4 = self.eval_derivative::<M>(&(x0 + k3 * dt_s), &u, sc);
        let x1 = x0 + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt_s / 6.0);

        let steering_ok = all_finite(&self.steering.state());
        if !all_finite(x1.as_slice()) || !steering_ok {
            self.steering = saved_steering;
            self.firing = saved_firing;
            return Err(StepError::Diverged {
                time_s: self.time_s,
            });
        }
        let (roll, pitch) = (x1[idx::ROLL], x1[idx::PITCH]);
        let d = &self.derived;
        let pitch_limit = if pitch > 0.0 {
            d.tip_over_pitch_forward_rad
        } else {
            d.tip_over_pitch_backward_rad
        };
        let tipped = if roll.abs() > d.tip_over_roll_rad {
            Some((TipAxis::Roll, d.tip_over_roll_rad))
        } else if pitch.abs() > pitch_limit {
            let axis = if pitch > 0.0 {
                TipAxis::PitchNoseDown
            } else {
                TipAxis::PitchNoseUp
            };
            Some((axis, pitch_limit))
        } else {
            None
        };
        if let Some((axis, limit_rad)) = tipped {
            self.steering = saved_steering;
            self.firing = saved_firing;
            let time_s = self.time_s + dt_s;
            self.tip_over_time_s = Some(time_s);
            return Err(StepError::RolledOver {
                time_s,
                roll_rad: roll,
                pitch_rad: pitch,
                axis,
                limit_rad,
            });
        }
        self.x = x1;
        self.last_recoil_force_n = u.recoil_force_n;
        self.last_inputs = *inputs;
        self.time_s += dt_s;
        // The steering has not moved since u's angle was taken.
        let angle = u.road_wheel_angle_rad;
        let (wheels, loads) = self.eval_tyres_and_loads::<M>(&self.x, sc);
        self.tyres_now = TyresAtState {
            valid: true,
            road_wheel_angle_bits: angle.to_bits(),
            wheels,
            loads,
        };
        // The tyres just evaluated at the new state carry its normal loads.
        self.summary.update(
            &self.x,
            &self.tyres_now.wheels.normal_load_n,
            self.time_s,
            dt_s,
        );
        Ok(())
    }

    /// [`Steering::advance_with`], for [`Fast`] in an AVX2 copy as
    /// [`Vehicle::eval_derivative`]: its scalar code is shorter with the
    /// three-operand AVX forms.
    fn advance_steering<M: Math>(&mut self, dt_s: f64, driver_input: f64, aligning_nm: f64) {
        #[cfg(target_arch = "x86_64")]
        if !M::REFERENCE && self.derived.use_avx2 {
            // SAFETY: use_avx2 is set only when the CPU has AVX2.
            return unsafe {
                advance_steering_fast_avx2(
                    &mut self.steering,
                    &self.params.steering,
                    &self.derived.steering,
                    dt_s,
                    driver_input,
                    aligning_nm,
                )
            };
        }
        self.steering.advance_prepared::<M>(
            &self.params.steering,
            &self.derived.steering,
            dt_s,
            driver_input,
            aligning_nm,
        );
    }

    fn road_wheel_angle_rad(&self, inputs: &Inputs) -> f64 {
        self.steering.road_wheel_angle_rad() + inputs.afs_road_wheel_angle_rad
    }

    /// Normal loads, slips and tyre forces of the four wheels at state `x`,
    /// the front wheels steered by the angle whose sine and cosine are given.
    #[inline(always)]
    fn wheels<M: Math>(&self, x: &State, sin_steer: f64, cos_steer: f64) -> WheelForces {
        self.wheels_with::<M>(x, sin_steer, cos_steer, None).0
    }

    /// [`Vehicle::wheels`], the load-dependent part of the fast tyres taken
    /// from `loads` if given (they are those of `x`'s normal loads), and
    /// returned for [`Fast`].
    #[inline(always)]
    fn wheels_with<M: Math>(
        &self,
        x: &State,
        sin_steer: f64,
        cos_steer: f64,
        loads: Option<&TyreLoads4>,
    ) -> (WheelForces, Option<TyreLoads4>) {
        let d = &self.derived;
        let mut w = WheelForces {
            normal_load_n: d.normal_loads_n(&self.params, x),
            sin_cos_steer: (sin_steer, cos_steer),
            ..WheelForces::default()
        };
        if M::REFERENCE {
            for i in 0..4 {
                let (vcx, vcy) = slip::wheel_centre_velocity(
                    x[idx::VX],
                    x[idx::VY],
                    x[idx::YAW_RATE],
                    d.wheel_x_m[i],
                    d.wheel_y_m[i],
                );
                // Rear wheels are not steered: their frame is the body's.
                let (vwx, vwy) = if i < 2 {
                    slip::rotate_to_wheel_frame(vcx, vcy, sin_steer, cos_steer)
                } else {
                    (vcx, vcy)
                };
                w.slip_angle_rad[i] = slip::slip_angle_with::<M>(vwx, vwy);
                w.slip_ratio[i] =
                    slip::slip_ratio(vwx, x[idx::OMEGA + i], self.params.handling.tyre_radius_m);
            }
        } else {
            // The front wheels are steered, the rear ones keep the body's frame.
            (w.slip_angle_rad, w.slip_ratio) = slip::slips4(
                x[idx::VX],
                x[idx::VY],
                x[idx::YAW_RATE],
                &d.wheel_x_m,
                &d.wheel_y_m,
                Mask4([u64::MAX, u64::MAX, 0, 0]),
                sin_steer,
                cos_steer,
                &std::array::from_fn(|i| x[idx::OMEGA + i]),
                self.params.handling.tyre_radius_m,
            );
        }
        if M::REFERENCE {
            w.tyre = d
                .tyre
                .forces4_with::<M>(&w.normal_load_n, &w.slip_angle_rad, &w.slip_ratio);
            return (w, None);
        }
        let loads = match loads {
            Some(l) => *l,
            None => d.tyre.loads4(&w.normal_load_n),
        };
        w.tyre = d.tyre.forces4_at(&loads, &w.slip_angle_rad, &w.slip_ratio);
        (w, Some(loads))
    }

    /// The equations of motion: d(state)/dt and the forces behind it, with
    /// the tyres at `x` and the road-wheel angle of `u` taken from `tyres`
    /// if given.
    #[inline(always)]
    fn derivative_with<M: Math>(
        &self,
        x: &State,
        u: &StepInputs,
        tyres: Option<&WheelForces>,
    ) -> (State, Forces) {
        let p = &self.params;
        let d = &self.derived;
        let r = &p.ride;
        let hp = &p.handling;
        let g = GRAVITY_M_S2;
        let mut dx = State::zeros();
        let mut f = Forces::default();

        let vx = x[idx::VX];
        let vy = x[idx::VY];
        let yaw_rate = x[idx::YAW_RATE];
        let yaw = x[idx::YAW];
        let (roll, pitch) = (x[idx::ROLL], x[idx::PITCH]);
        let (roll_rate, pitch_rate) = (x[idx::ROLL_RATE], x[idx::PITCH_RATE]);

        // --- Ride (eqs. 1-5): suspension and tyre vertical forces ---------
        let mut spring_n = [0.0; 4];
        for i in 0..4 {
            let (xi, yi) = (d.wheel_x_m[i], d.wheel_y_m[i]);
            // Small-angle body displacement at the corner (ISO roll/pitch).
            let corner_z = x[idx::HEAVE] + yi * roll - xi * pitch;
            let corner_zd = x[idx::HEAVE_RATE] + yi * roll_rate - xi * pitch_rate;
            let zw = x[idx::WHEEL_Z + i];
            let zwd = x[idx::WHEEL_Z_RATE + i];
            spring_n[i] = d.static_spring_n[i]
                + r.suspension_stiffness_n_m * (zw - corner_z)
                + r.suspension_damping_n_s_m * (zwd - corner_zd);
        }

        // Anti-roll bars: a moment per axle proportional to the body's roll
        // relative to the axle, applied as equal and opposite corner forces.
        for (left, right, k_bar) in [
            (0, 1, r.anti_roll_front_nm_rad),
            (2, 3, r.anti_roll_rear_nm_rad),
        ] {
            // The wheels' lateral spacing is the track.
            let inv_t = d.inv.track_1_m;
            let axle_roll = (x[idx::WHEEL_Z + left] - x[idx::WHEEL_Z + right]) * inv_t;
            let bar_force = k_bar * (roll - axle_roll) * inv_t;
            spring_n[left] -= bar_force;
            spring_n[right] += bar_force;
        }

        // --- Slip (eqs. 22-23) and tyre forces (eqs. 6-13) ----------------
        let mut fx_body = 0.0;
        // Lateral tyre force of each axle in body axes [front, rear], N.
        let mut fy_axle = [0.0; 2];
        let mut moments = YawMoments::default();
        // Tyres given were evaluated at u's road-wheel angle with M's sine
        // and cosine: theirs are the same bits.
        let wheels = match tyres {
            Some(w) => *w,
            None => {
                let (sd, cd) = M::sin_cos(u.road_wheel_angle_rad);
                self.wheels::<M>(x, sd, cd)
            }
        };
        let (sd, cd) = wheels.sin_cos_steer;
        f.normal_load_n = wheels.normal_load_n;
        f.slip_angle_rad = wheels.slip_angle_rad;
        f.slip_ratio = wheels.slip_ratio;
        f.tyre = wheels.tyre;
        for w in Wheel::ALL {
            let i = w as usize;
            let t = wheels.tyre.wheel(i);
            // Wheel frame -> body frame (eqs. 14, 16, 17 with cos/sin delta).
            let (s, c) = if w.is_front() { (sd, cd) } else { (0.0, 1.0) };
            let fxb = t.fx_n * c - t.fy_n * s;
            let fyb = t.fx_n * s + t.fy_n * c;
            fx_body += fxb;
            fy_axle[usize::from(!w.is_front())] += fyb;
            let lateral = d.wheel_x_m[i] * fyb;
            if w.is_front() {
                moments.front_tyres_nm += lateral;
            } else {
                moments.rear_tyres_nm += lateral;
            }
            moments.longitudinal_nm -= d.wheel_y_m[i] * fxb;
            moments.aligning_nm += t.mz_nm;
        }
        let fy_body = fy_axle[0] + fy_axle[1];

        // --- Recoil (eqs. 14, 16, 17 corrected): opposite to the barrel ----
        let turret = x[idx::TURRET];
        let (st, ct) = M::sin_cos(turret);
        let recoil_x = -u.recoil_force_n * ct;
        let recoil_y = -u.recoil_force_n * st;
        let trunnion_x = -p.gun.trunnion_offset_m;
        let trunnion_dz = p.gun.trunnion_height_m - r.cg_height_m;

        // --- Handling (eqs. 14-19) -----------------------------------------
        let m = d.total_mass_kg;
        let aero = aero_drag_n(hp, vx);
        let rolling = rolling_resistance_n(hp, m, vx);
        let force_x = fx_body - aero - rolling + recoil_x;
        let force_y = fy_body + recoil_y;
        f.force_x_n = force_x;
        f.force_y_n = force_y;
        let turret_torque =
            turret_drive_torque_nm(&p.gun, u.turret_bearing_rad - turret, x[idx::TURRET_RATE]);
        moments.recoil_nm = trunnion_x * recoil_y;
        moments.turret_reaction_nm = -turret_torque;
        let yaw_acc = moments.total_nm() * d.inv.hull_yaw_inertia_1_kg_m2;
        f.yaw_moments = moments;

        // --- Ride body equations with the handling loads ------------------
        // The sprung mass rolls about the roll axis, h' below its centre of
        // gravity, and pitches about the ground (no anti-dive geometry): its
        // centre of gravity moves by -h' phi sideways and +h theta forwards
        // relative to the axles. That couples its roll and pitch to the
        // lateral and longitudinal accelerations of the axles (a_y, a_x), and
        // displaces its weight (the gravity moments).
        let h = r.cg_height_m;
        let ms = r.sprung_mass_kg;
        let unsprung_axle = 2.0 * r.wheel_mass_kg;
        let mut heave_force = -ms * g;
        let mut spring_roll = 0.0;
        let mut spring_pitch = 0.0;
        let mut spring_sum = 0.0;
        for ((fs, yi), xi) in spring_n.iter().zip(d.wheel_y_m).zip(d.wheel_x_m) {
            spring_sum += fs;
            spring_roll += yi * fs;
            spring_pitch -= xi * fs;
        }
        heave_force += spring_sum;
        // Roll about the sprung CG. The links pass each axle's lateral tyre
        // force, less what accelerates the wheels (m_u a_y), at the roll
        // centre; the recoil acts at the trunnion:
        //   m a_y - m_s h' phi''                         = F_y
        //   I_x phi'' + sum (h - h_rc,i) m_u,i a_y        = M_roll
        let roll_arm = d.roll_arm_m;
        let mut roll_moment = spring_roll - trunnion_dz * recoil_y + roll_arm * roll * spring_sum;
        for (fy, hrc) in fy_axle.iter().zip(d.roll_centre_m) {
            roll_moment += (h - hrc) * fy;
        }
        let link_inertia = d.inv.roll_link_inertia_kg_m;
        let ix = r.roll_inertia_kg_m2;
        let inv_det_y = d.inv.lateral_det_1_kg2_m2;
        let accel_y = (force_y * ix + ms * roll_arm * roll_moment) * inv_det_y;
        let roll_acc = (m * roll_moment - link_inertia * force_y) * inv_det_y;
        // Pitch about the sprung CG; the tyres' longitudinal forces (less the
        // wheels' inertia) reach the body at the ground, the recoil at the
        // trunnion; aerodynamic drag is taken at the CG:
        //   m a_x + m_s h theta''                        = F_x
        //   I_y theta'' - h m_u a_x                      = M_pitch
        let ground_x = fx_body - rolling;
        let pitch_moment =
            spring_pitch - h * ground_x + trunnion_dz * recoil_x + h * pitch * spring_sum;
        let unsprung = 2.0 * unsprung_axle;
        let iy = r.pitch_inertia_kg_m2;
        let inv_det_x = d.inv.longitudinal_det_1_kg2_m2;
        let accel_x = (force_x * iy - ms * h * pitch_moment) * inv_det_x;
        let pitch_acc = (m * pitch_moment + h * unsprung * force_x) * inv_det_x;

        // eq. 18 in a body frame: dv_x/dt = a_x + v_y r, dv_y/dt = a_y - v_x r.
        dx[idx::VX] = accel_x + vy * yaw_rate;
        dx[idx::VY] = accel_y - vx * yaw_rate;
        dx[idx::YAW_RATE] = yaw_acc;
        dx[idx::YAW] = yaw_rate;
        let (sy, cy) = M::sin_cos(yaw);
        dx[idx::X] = vx * cy - vy * sy;
        dx[idx::Y] = vx * sy + vy * cy;
        dx[idx::TURRET] = x[idx::TURRET_RATE];
        dx[idx::TURRET_RATE] = turret_torque * d.inv.turret_inertia_1_kg_m2 - yaw_acc;

        // Wheel hop: the links' vertical forces on each axle's wheels carry
        // the geometric load transfer h_rc (F_y - m_u a_y) / t and the
        // wheels' own inertia m_u a_y R_w / t; the body's weight, acting
        // through a roll centre that moves sideways as the axle rolls on its
        // tyres, adds W h_rc phi_axle / t. Longitudinally the wheels' inertia
        // m_u a_x R_w / L moves load between the axles.
        let inv_track = d.inv.track_1_m;
        let mut axle_pair_n = [0.0; 2];
        for (k, pair) in axle_pair_n.iter_mut().enumerate() {
            let (left, right) = (2 * k, 2 * k + 1);
            let axle_roll = (x[idx::WHEEL_Z + left] - x[idx::WHEEL_Z + right]) * inv_track;
            let hrc = d.roll_centre_m[k];
            let link = fy_axle[k] - unsprung_axle * accel_y;
            *pair = (hrc * link
                + unsprung_axle * accel_y * hp.tyre_radius_m
                + d.axle_sprung_weight_n[k] * hrc * axle_roll)
                * inv_track;
        }
        let pitch_pair_n = unsprung * accel_x * hp.tyre_radius_m * d.inv.two_wheelbase_1_m;
        for w in Wheel::ALL {
            let i = w as usize;
            let axle = usize::from(!w.is_front());
            let up = w.side_sign() * axle_pair_n[axle]
                + if w.is_front() {
                    pitch_pair_n
                } else {
                    -pitch_pair_n
                };
            dx[idx::WHEEL_Z + i] = x[idx::WHEEL_Z_RATE + i];
            dx[idx::WHEEL_Z_RATE + i] =
                (f.normal_load_n[i] - spring_n[i] + up) * d.inv.wheel_mass_1_kg - g;
        }
        dx[idx::HEAVE] = x[idx::HEAVE_RATE];
        dx[idx::HEAVE_RATE] = heave_force * d.inv.sprung_mass_1_kg;
        dx[idx::ROLL] = roll_rate;
        dx[idx::ROLL_RATE] = roll_acc;
        dx[idx::PITCH] = pitch_rate;
        dx[idx::PITCH_RATE] = pitch_acc;

        // --- Wheel spin (eqs. 20-21) and powertrain ------------------------
        let speed_error = p.sim.initial_speed_m_s - vx;
        let (drive, saturated) = drive_torque_nm(
            &p.powertrain,
            d.cruise_torque_nm,
            speed_error,
            x[idx::SPEED_INTEGRAL],
            vx,
            hp.tyre_radius_m,
        );
        f.drive_torque_nm = drive;
        dx[idx::SPEED_INTEGRAL] = if saturated { 0.0 } else { speed_error };
        for w in Wheel::ALL {
            let i = w as usize;
            let omega = x[idx::OMEGA + i];
            let engine = if w.is_front() { 0.5 * drive } else { 0.0 };
            let brake = if u.brake_torque_nm[i] == 0.0 {
                0.0
            } else {
                u.brake_torque_nm[i] * smooth_sign(omega / BRAKE_SIGN_SPEED_RAD_S)
            };
            let reaction = -f.tyre.fx_n[i] * hp.tyre_radius_m;
            let viscous = hp.wheel_viscous_friction_n_m_s * omega;
            dx[idx::OMEGA + i] =
                (engine + reaction - brake - viscous) * d.inv.wheel_inertia_1_kg_m2;
        }
        (dx, f)
    }

    /// Outputs at the current time (a derivative evaluation at the state).
    pub fn outputs(&self) -> Outputs {
        let li = &self.last_inputs;
        let inputs_free = StepInputs {
            road_wheel_angle_rad: self.road_wheel_angle_rad(li),
            recoil_force_n: self.last_recoil_force_n,
            turret_bearing_rad: li.turret_bearing_rad,
            brake_torque_nm: li.brake_torque_nm,
        };
        let f = self.forces_at_state(&inputs_free);
        let x = &self.x;
        let m = self.derived.total_mass_kg;
        let vx = x[idx::VX];
        let vy = x[idx::VY];
        let mut lift = [false; 4];
        for (l, fz) in lift.iter_mut().zip(f.normal_load_n) {
            *l = fz <= 0.0;
        }
        Outputs {
            time_s: self.time_s,
            yaw_rate_rad_s: x[idx::YAW_RATE],
            yaw_angle_rad: x[idx::YAW],
            sideslip_angle_rad: if vx == 0.0 && vy == 0.0 {
                0.0
            } else {
                vy.atan2(vx)
            },
            lateral_acceleration_m_s2: f.force_y_n / m,
            longitudinal_acceleration_m_s2: f.force_x_n / m,
            longitudinal_speed_m_s: vx,
            lateral_speed_m_s: vy,
            longitudinal_position_m: x[idx::X],
            lateral_displacement_m: x[idx::Y],
            roll_angle_rad: x[idx::ROLL],
            pitch_angle_rad: x[idx::PITCH],
            heave_m: x[idx::HEAVE],
            road_wheel_angle_rad: inputs_free.road_wheel_angle_rad,
            turret_angle_rad: x[idx::TURRET],
            recoil_force_n: self.last_recoil_force_n,
            shots_fired: self.firing.shots_fired,
            normal_load_n: f.normal_load_n,
            wheel_speed_rad_s: [
                x[idx::OMEGA],
                x[idx::OMEGA + 1],
                x[idx::OMEGA + 2],
                x[idx::OMEGA + 3],
            ],
            slip_angle_rad: f.slip_angle_rad,
            slip_ratio: f.slip_ratio,
            wheel_lift_off: lift,
            drive_torque_nm: f.drive_torque_nm,
            tipped_over: self.tip_over_time_s.is_some(),
            tip_over_time_s: self.tip_over_time_s.unwrap_or(NO_TIP_OVER_S),
            steering_wheel_angle_rad: self.steering.steering_wheel_angle_rad(),
            steering_wheel_reaction_torque_nm: self
                .steering
                .steering_wheel_reaction_torque_nm(&self.params.steering),
            summary: self.summary,
        }
    }

    /// The derivative at the current state with the evaluation of the
    /// parameters.
    /// The tyres of the last step's end are reused when they were evaluated
    /// at this road-wheel angle (the same bits as evaluating them again).
    fn forces_at_state(&self, u: &StepInputs) -> Forces {
        match self.params.sim.evaluation {
            Evaluation::Fast | Evaluation::FastBaseline => self.forces_at_state_with::<Fast>(u),
            Evaluation::Reference => self.forces_at_state_with::<Libm>(u),
        }
    }

    /// [`Vehicle::forces_at_state`] with the functions of `M`, for [`Fast`]
    /// in the AVX2 copy as [`Vehicle::eval_derivative`].
    fn forces_at_state_with<M: Math>(&self, u: &StepInputs) -> Forces {
        #[cfg(target_arch = "x86_64")]
        if !M::REFERENCE && self.derived.use_avx2 {
            // SAFETY: use_avx2 is set only when the CPU has AVX2.
            return unsafe { self.forces_at_state_fast_avx2(u) };
        }
        self.derivative_with::<M>(&self.x, u, self.tyres_now.at(u.road_wheel_angle_rad))
            .1
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    #[inline(never)]
    unsafe fn forces_at_state_fast_avx2(&self, u: &StepInputs) -> Forces {
        let angle = u.road_wheel_angle_rad;
        let evaluated;
        let wheels = match self.tyres_now.at(angle) {
            Some(w) => w,
            None => {
                evaluated = self.tyres_fast_avx2(&self.x, Fast::sin_cos(angle), None);
                &evaluated
            }
        };
        self.derivative_with::<Fast>(&self.x, u, Some(wheels)).1
    }

    /// The yaw moment on the hull at the current time, by source (a
    /// derivative evaluation at the state, as [`Vehicle::outputs`]).
    pub fn yaw_moments(&self) -> YawMoments {
        let li = &self.last_inputs;
        let u = StepInputs {
            road_wheel_angle_rad: self.road_wheel_angle_rad(li),
            recoil_force_n: self.last_recoil_force_n,
            turret_bearing_rad: li.turret_bearing_rad,
            brake_torque_nm: li.brake_torque_nm,
        };
        self.forces_at_state(&u).yaw_moments
    }

    /// Yaw inertia of the hull without the turret, kg m^2: the yaw moments
    /// divided by it give the hull's yaw acceleration.
    pub fn hull_yaw_inertia_kg_m2(&self) -> f64 {
        self.derived.hull_yaw_inertia_kg_m2
    }

    /// Writes the complete dynamic state (not the parameters) as
    /// [`SERIAL_STATE_LEN`] f64 values.
    pub fn write_state(&self, out: &mut [f64; SERIAL_STATE_LEN]) {
        let mut k = 0;
        let mut put = |v: f64| {
            out[k] = v;
            k += 1;
        };
        put(self.time_s);
        self.x.iter().for_each(|&v| put(v));
        self.steering.state().iter().for_each(|&v| put(v));
        put(self.firing.last_shot_start_s);
        put(f64::from(self.firing.shots_fired));
        put(self.last_recoil_force_n);
        let li = &self.last_inputs;
        put(li.afs_road_wheel_angle_rad);
        put(li.turret_bearing_rad);
        li.brake_torque_nm.iter().for_each(|&v| put(v));
        self.summary.values().iter().for_each(|&v| put(v));
        put(self.tip_over_time_s.unwrap_or(NO_TIP_OVER_S));
    }

    /// Restores a state written by [`Vehicle::write_state`] into a vehicle
    /// with the same parameters. Rejects NaN and infinite values (only the
    /// "no shot yet" marker may be -inf); on error nothing is changed.
    pub fn read_state(&mut self, state: &[f64; SERIAL_STATE_LEN]) -> Result<(), StepError> {
        let shot_slot = 1 + idx::LEN + STEERING_STATE_LEN;
        for (k, v) in state.iter().enumerate() {
            let ok = v.is_finite() || (k == shot_slot && *v == f64::NEG_INFINITY);
            if !ok {
                return Err(StepError::BadState("a state value is not finite"));
            }
        }
        let shots = state[shot_slot + 1];
        if shots < 0.0 || shots > f64::from(u32::MAX) || shots.fract() != 0.0 {
            return Err(StepError::BadState("shot count is not a whole number"));
        }
        let tip_over = state[SERIAL_STATE_LEN - 1];
        // The crossing step ends at most one internal step after the state.
        let tip_over_ok = tip_over > 0.0 && tip_over <= state[0] + self.params.sim.step_s;
        if tip_over != NO_TIP_OVER_S && !tip_over_ok {
            return Err(StepError::BadState(
                "tip-over time is neither -1 nor within one step of the state's time",
            ));
        }
        let mut summary_values = [0.0; RunningSummary::LEN];
        let summary_at = SERIAL_STATE_LEN - 1 - RunningSummary::LEN;
        summary_values.copy_from_slice(&state[summary_at..SERIAL_STATE_LEN - 1]);
        let summary = RunningSummary::from_values(&summary_values)?;
        let mut it = state.iter().copied();
        let mut next = || it.next().unwrap_or(0.0);
        self.time_s = next();
        for i in 0..idx::LEN {
            self.x[i] = next();
        }
        let mut st = [0.0; STEERING_STATE_LEN];
        st.iter_mut().for_each(|v| *v = next());
        self.steering.set_state(&st);
        self.firing.last_shot_start_s = next();
        self.firing.shots_fired = next() as u32;
        self.last_recoil_force_n = next();
        self.last_inputs.afs_road_wheel_angle_rad = next();
        self.last_inputs.turret_bearing_rad = next();
        for i in 0..4 {
            self.last_inputs.brake_torque_nm[i] = next();
        }
        for _ in 0..RunningSummary::LEN {
            next();
        }
        self.summary = summary;
        self.tyres_now.valid = false;
        let tip_over = next();
        self.tip_over_time_s = (tip_over != NO_TIP_OVER_S).then_some(tip_over);
        Ok(())
    }
}

/// Rejects inputs outside their declared ranges (NaN and infinities
/// included), naming the first.
fn check_inputs(inputs: &Inputs) -> Result<(), StepError> {
    for spec in INPUTS {
        let value = spec.value(inputs);
        if !spec.range.contains(value) {
            return Err(StepError::BadInput {
                input: spec.path,
                value,
            });
        }
    }
    Ok(())
}
