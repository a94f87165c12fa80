//! The values the FMU keeps for the importer, in the model's own types:
//! the parameters as a [`VehicleParams`] being staged, the inputs as the
//! model's [`Inputs`]. A variable's [`Binding`] (from the table) says which
//! field it reads or writes; the rest of the FMI layer sees f64 values
//! (Booleans 0/1, Integers and Enumerations as whole numbers, all exact in
//! an f64).

use crate::fmi_core::variables::{
    Binding, VariableDef, AMMUNITION_CUSTOM, AMMUNITION_KWK42_75MM, AMMUNITION_S60_57MM,
};
pub use crate::fmi_core::variables::{SCHEDULED_SHOT_TIME_S, START_TURRET_BEARING_RAD};
use crate::model::gun::Ammunition;
use crate::model::signals::{input, InputAccess, OutputAccess, OutputSpec};
use crate::model::{Inputs, Outputs, ParamError, VehicleParams};
use std::sync::Arc;

/// Parameters and inputs as set by the importer. The ammunition choice and
/// the custom round are combined into `gun.ammunition` only when the
/// vehicle is built, so that the custom round is checked only when chosen.
#[derive(Clone, Debug, PartialEq)]
pub struct Stored {
    /// Shared with the FMU states taken since it last changed (a state
    /// copies a pointer, not 1.2 kB of parameters); a set copies it first
    /// if it is shared ([`Arc::make_mut`]).
    pub params: Arc<VehicleParams>,
    /// The `Ammunition` enumeration value.
    pub round: i32,
    /// `ammunition_number`: 0, or the round that overrides `round`.
    pub round_number: i32,
    pub custom: Ammunition,
    pub inputs: Inputs,
    /// The FMU's own shot, fired when no importer drives `fire_trigger`.
    pub scheduled_shot: ScheduledShot,
}

/// The FMU's own shot: so that an importer that only presses "simulate"
/// sees the paper's firing case, the FMU pulls its own trigger for one
/// internal step at `time_s` (on the importer's clock) unless it is
/// disabled or the importer has set `fire_trigger` (then the importer
/// drives the trigger and the FMU never fires by itself).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScheduledShot {
    pub enabled: bool,
    /// When the shot starts, s (absolute simulation time).
    pub time_s: f64,
    /// Whether the importer has set `fire_trigger`.
    pub trigger_driven: bool,
}

impl Default for ScheduledShot {
    fn default() -> Self {
        ScheduledShot {
            enabled: true,
            time_s: SCHEDULED_SHOT_TIME_S,
            trigger_driven: false,
        }
    }
}

impl ScheduledShot {
    /// The start of the scheduled shot if it falls in the step from `from`
    /// to `to` (absolute times). A shot within `tolerance` of `to` belongs
    /// to the next step, so that float noise in the communication points
    /// never loses it between two steps.
    pub fn due_in(&self, from: f64, to: f64, tolerance: f64) -> Option<f64> {
        let active = self.enabled && !self.trigger_driven;
        (active && self.time_s >= from - tolerance && self.time_s < to - tolerance)
            .then_some(self.time_s)
    }
}

impl Default for Stored {
    /// The start values: the model's defaults.
    fn default() -> Self {
        Stored {
            params: Arc::default(),
            round: AMMUNITION_KWK42_75MM,
            round_number: 0,
            custom: Ammunition::default(),
            inputs: Inputs {
                turret_bearing_rad: START_TURRET_BEARING_RAD,
                ..Inputs::default()
            },
            scheduled_shot: ScheduledShot::default(),
        }
    }
}

impl Stored {
    /// The value of a parameter or input; `None` for other variables.
    pub fn get(&self, var: &VariableDef) -> Option<f64> {
        Some(match var.binding {
            Binding::Param(p) => p.get(&self.params),
            Binding::Round => f64::from(self.round),
            Binding::RoundNumber => f64::from(self.round_number),
            Binding::CustomRound(s) => (s.get)(&self.custom),
            Binding::Input(s) => s.value(&self.inputs),
            Binding::ScheduledShotEnabled => f64::from(u8::from(self.scheduled_shot.enabled)),
            Binding::ScheduledShotTime => self.scheduled_shot.time_s,
            Binding::Time | Binding::Output(_) => return None,
        })
    }

    /// Sets a parameter or input to a value already checked against the
    /// variable ([`VariableDef::check_value`]); other variables are ignored.
    pub fn set(&mut self, var: &VariableDef, value: f64) {
        match var.binding {
            Binding::Param(p) => p.set(Arc::make_mut(&mut self.params), value),
            // A checked enumeration value is a whole number of the items.
            Binding::Round => self.round = value as i32,
            Binding::RoundNumber => self.round_number = value as i32,
            Binding::CustomRound(s) => (s.set)(&mut self.custom, value),
            Binding::Input(s) => {
                if std::ptr::eq(s, input::fire_trigger) {
                    self.scheduled_shot.trigger_driven = true;
                }
                match s.access {
                    InputAccess::Real { set, .. } => set(&mut self.inputs, value),
                    InputAccess::Flag { set, .. } => set(&mut self.inputs, value != 0.0),
                }
            }
            Binding::ScheduledShotEnabled => self.scheduled_shot.enabled = value != 0.0,
            Binding::ScheduledShotTime => self.scheduled_shot.time_s = value,
            Binding::Time | Binding::Output(_) => {}
        }
    }

    /// The model's parameters, with the chosen round.
    pub fn vehicle_params(&self) -> VehicleParams {
        let mut p = VehicleParams::clone(&self.params);
        let round = if self.round_number != 0 {
            self.round_number
        } else {
            self.round
        };
        p.gun.ammunition = match round {
            AMMUNITION_S60_57MM => Ammunition::S60_57MM,
            AMMUNITION_CUSTOM => self.custom,
            _ => Ammunition::KWK42_75MM,
        };
        p
    }
}

/// The value of an output as an f64 (a flag as 0 or 1, a count saturated
/// at the largest fmi2Integer, an instant on the importer's clock, whose
/// model clock starts at `start_time`).
pub fn output_value(o: &Outputs, s: &OutputSpec, start_time: f64) -> f64 {
    match s.access {
        OutputAccess::Real(get) => get(o),
        OutputAccess::Instant(get) => match get(o) {
            t if t < 0.0 => t,
            t => t + start_time,
        },
        OutputAccess::Flag(get) => f64::from(u8::from(get(o))),
        OutputAccess::Count(get) => f64::from(get(o).min(i32::MAX as u32)),
    }
}

/// A parameter error in FMI terms: names the FMI variable when the model's
/// parameter is one, otherwise the model's own name (an internal parameter
/// that fails a cross-check).
pub fn describe_param_error(e: &ParamError) -> String {
    match crate::fmi_core::variables::by_model_path(e.name) {
        Some(v) => format!(
            "invalid parameter {} = {} (model {}): expected {}",
            v.name,
            crate::fmi_core::number::Num(e.value),
            e.name,
            e.expected
        ),
        None => format!(
            "invalid parameter combination: internal model parameter {} = {}: expected {}",
            e.name,
            crate::fmi_core::number::Num(e.value),
            e.expected
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi_core::variables::VARIABLES;

    #[test]
    fn start_values_reproduce_the_model_defaults() {
        let mut s = Stored::default();
        for v in VARIABLES.iter().filter(|v| v.is_stored()) {
            s.set(v, v.start.expect("a stored variable has a start value"));
        }
        // Setting fire_trigger, even to its start value, hands the trigger
        // to the importer: the FMU's own shot is off.
        assert!(s.scheduled_shot.trigger_driven);
        s.scheduled_shot.trigger_driven = false;
        assert_eq!(s, Stored::default());
        assert_eq!(s.vehicle_params(), VehicleParams::default());
    }

    #[test]
    fn every_stored_variable_reads_back_what_was_set() {
        let mut s = Stored::default();
        for v in VARIABLES.iter().filter(|v| v.is_stored()) {
            let x = match (v.min, v.max) {
                (Some(a), Some(b)) => 0.25 * a + 0.75 * b,
                _ => v.start.unwrap_or(0.0) + 1.0,
            };
            let x = if v.enumeration().is_some() {
                f64::from(AMMUNITION_CUSTOM)
            } else if v.ty == crate::fmi_core::variables::VarType::Boolean {
                1.0
            } else if v.ty == crate::fmi_core::variables::VarType::Integer {
                x.round()
            } else {
                x
            };
            s.set(v, x);
            assert_eq!(s.get(v), Some(x), "{}", v.name);
        }
    }
}
