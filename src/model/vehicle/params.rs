//! The parameters of the whole vehicle (one typed struct per subsystem),
//! the integration settings, and the registry of every parameter
//! ([`ModelParam`]).

use super::{Evaluation, Integrator};
use crate::model::gun::{Ammunition, GunParams};
use crate::model::handling::HandlingParams;
use crate::model::kingpin::KingpinParams;
use crate::model::params::{
    check_specs, param_struct, Expected, ParamError, ParamSpec, Range, Unit,
};
use crate::model::powertrain::PowertrainParams;
use crate::model::ride::RideParams;
use crate::model::rollover::LimitParams;
use crate::model::steering::SteeringParams;
use crate::model::tyre::TyreParams;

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
    pub limits: LimitParams,
    pub sim: SimParams,
}

param_struct! {
    /// Initial condition and integration settings.
    #[derive(Clone, Debug, PartialEq)]
    pub struct SimParams in "sim", specs sim_param {
        plain {
            /// How the elementary functions and the tyres' peak slips are
            /// evaluated (not an FMU parameter: the FMU always runs `Fast`).
            evaluation: Evaluation = Evaluation::Fast,
            /// How the vehicle and the steering are advanced together over
            /// a step (not an FMU parameter).
            integrator: Integrator = Integrator::CoupledWideRk2,
            /// Whether a step at the trim's exact equilibrium (the last
            /// step changed no state the derivative reads, to the bit, and
            /// the inputs and the step are the same) is replaced by the
            /// increment of X and Y it would compute (step.rs). It gives
            /// the same bits either way: the switch is for the tests that
            /// prove it (not an FMU parameter).
            skip_rest_steps: bool = true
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
        self.limits.validate()?;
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
    Limits(&'static ParamSpec<LimitParams>),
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
            ModelParam::Limits($s) => $body,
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
            ModelParam::Limits(s) => (s.get)(&p.limits),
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
            ModelParam::Limits(s) => (s.set)(&mut p.limits, v),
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
        let l = LimitParams::SPECS.iter().map(|s| ModelParam::Limits(s));
        let si = SimParams::SPECS.iter().map(|s| ModelParam::Sim(s));
        r.chain(h)
            .chain(t)
            .chain(st)
            .chain(k)
            .chain(g)
            .chain(a)
            .chain(p)
            .chain(l)
            .chain(si)
    }

    /// The parameter at a dotted path, e.g. `ride.sprung_mass_kg`.
    pub fn by_path(path: &str) -> Option<ModelParam> {
        Self::all().find(|p| p.path() == path)
    }
}
