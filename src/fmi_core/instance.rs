//! The FMI-level data of one instance, of either standard: state machine
//! state, times, parameter and input values, the vehicle. It is kept apart
//! from the logger and the importer's callbacks so that an FMU state is
//! simply a clone of [`InstanceData`].

use crate::fmi_core::binding::{self, Stored};
use crate::fmi_core::error::FmiError;
use crate::fmi_core::state::{settable_states, ModelState};
use crate::fmi_core::status::Status;
use crate::fmi_core::variables::{self, Binding, VarType, VariableDef};
use crate::model::vehicle::StepError;
use crate::model::{Inputs, Outputs, Vehicle, VehicleParams};

/// Tolerance for comparing communication points, s, for a step of `step_s`
/// s at time `t` s: importers compute points as start + n*h or by summing
/// h, so they carry a few units of the float resolution at t, never a
/// sizeable part of a step. 1e-6 of the step, or 64 ulps of t where the
/// float resolution is coarser: at t = 1e9 s that is 7.6e-6 s, far below a
/// 1 ms step, so a skipped step is never taken for noise (a tolerance
/// relative to |t| alone reached 1 ms at t = 1e6 s).
pub fn time_tolerance(t: f64, step_s: f64) -> f64 {
    let resolution = 64.0 * f64::EPSILON * t.abs();
    (1e-6 * step_s.abs()).max(resolution).max(1e-15)
}

/// What an FMU state captures.
#[derive(Clone, Debug)]
pub struct InstanceData {
    pub state: ModelState,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// Current communication point (absolute time); the vehicle's own time
    /// starts at 0 and runs `comm_time - start_time` behind.
    pub comm_time: f64,
    /// Values of the parameters and inputs, in the model's types.
    pub stored: Stored,
    /// Built at fmi2ExitInitializationMode.
    pub vehicle: Option<Vehicle>,
    /// Outputs of `vehicle`, or of a provisional vehicle during
    /// initialization; `None` = to be recomputed.
    pub outputs: Option<Outputs>,
}

impl InstanceData {
    /// Just instantiated: start values everywhere.
    pub fn new() -> InstanceData {
        InstanceData {
            state: ModelState::Instantiated,
            start_time: 0.0,
            stop_time: None,
            comm_time: 0.0,
            stored: Stored::default(),
            vehicle: None,
            outputs: None,
        }
    }

    /// The experiment's times (fmi2SetupExperiment, fmi3EnterInitializationMode):
    /// a finite start, and a stop, if any, finite and not before it. On an
    /// error nothing changes.
    pub fn set_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), FmiError> {
        if !start.is_finite() {
            return Err(FmiError::BadStartTime(start));
        }
        if let Some(stop) = stop.filter(|s| !s.is_finite() || *s < start) {
            return Err(FmiError::BadStopTime { start, stop });
        }
        self.start_time = start;
        self.comm_time = start;
        self.stop_time = stop;
        Ok(())
    }

    /// Enters the error state after a call that returned `status` (a Fatal
    /// instance stays Fatal).
    pub fn fail(&mut self, status: Status) {
        if status == Status::Fatal {
            self.state = ModelState::Fatal;
        } else if status == Status::Error && self.state != ModelState::Fatal {
            self.state = ModelState::Error;
        }
    }

    /// Said once at initialization (category logInfo): that the FMU will
    /// fire a round by itself, when, and how to switch that off. `None` when
    /// it will not (switched off, or the importer drives the trigger).
    pub fn scheduled_shot_notice(&self) -> Option<String> {
        let shot = self.stored.scheduled_shot;
        (shot.enabled && !shot.trigger_driven).then(|| {
            format!(
                "the FMU fires its scheduled round by itself at t = {} s (scheduled_shot_time); set scheduled_shot_enabled = false to switch it off, or set fire_trigger to fire yourself",
                shot.time_s
            )
        })
    }

    pub fn params(&self) -> VehicleParams {
        self.stored.vehicle_params()
    }

    pub fn inputs(&self) -> &Inputs {
        &self.stored.inputs
    }

    /// Builds the vehicle from the current parameters and inputs.
    pub fn build_vehicle(&self) -> Result<Vehicle, FmiError> {
        Ok(Vehicle::new(self.params(), self.inputs())?)
    }

    /// Leaves initialization mode into `next` (either standard's
    /// ExitInitializationMode): the vehicle is built from the final
    /// parameters and the inputs as set now, so the turret starts laid on
    /// the initial bearing, at the start time. Returns the notice of
    /// [`Self::scheduled_shot_notice`] for the caller to log.
    pub fn exit_initialization(&mut self, next: ModelState) -> Result<Option<String>, FmiError> {
        let vehicle = self.build_vehicle()?;
        self.outputs = Some(vehicle.outputs());
        self.vehicle = Some(vehicle);
        self.comm_time = self.start_time;
        self.state = next;
        Ok(self.scheduled_shot_notice())
    }

    /// The outputs for fmi2GetXxx: those of the vehicle, or during
    /// initialization those of a provisional vehicle built from the values
    /// set so far.
    fn current_outputs(&mut self) -> Result<&Outputs, FmiError> {
        // Computed once per state, then borrowed: an fmi2GetReal of many
        // outputs must not copy the whole struct for each.
        if self.outputs.is_none() {
            let computed = match &self.vehicle {
                Some(v) => v.outputs(),
                None => self
                    .build_vehicle()
                    .map_err(|e| FmiError::NoOutputs(Box::new(e)))?
                    .outputs(),
            };
            return Ok(self.outputs.insert(computed));
        }
        Ok(self.outputs.get_or_insert_with(Outputs::default))
    }

    /// Looks a value reference up and checks that it has one of the types
    /// of the calling fmi2GetXxx/fmi2SetXxx function.
    pub fn lookup(vr: u32, ty: &[VarType]) -> Result<&'static VariableDef, FmiError> {
        // let-else, not ok_or: an error value built on every lookup is
        // dropped on every lookup too.
        let Some(var) = variables::by_vr(vr) else {
            return Err(FmiError::UnknownValueReference(vr));
        };
        if !ty.contains(&var.ty) {
            return Err(FmiError::WrongType {
                vr,
                name: var.name,
                type_name: var.ty.xml_name(),
            });
        }
        Ok(var)
    }

    /// The value of any variable, as an f64.
    pub fn get(&mut self, var: &VariableDef) -> Result<f64, FmiError> {
        Ok(match var.binding {
            Binding::Time => self.comm_time,
            Binding::Output(spec) => {
                let start_time = self.start_time;
                binding::output_value(self.current_outputs()?, spec, start_time)
            }
            // Every other binding is a stored parameter or input.
            _ => self.stored.get(var).unwrap_or(f64::NAN),
        })
    }

    /// The values of `vrs` (each of one of `types`) into `out`, as
    /// [`InstanceData::get`] one by one; the outputs are looked up in place.
    pub fn get_many<T>(
        &mut self,
        vrs: &[u32],
        types: &[VarType],
        out: &mut [T],
        convert: fn(f64) -> T,
    ) -> Result<(), FmiError> {
        for (r, o) in vrs.iter().zip(out.iter_mut()) {
            let var = Self::lookup(*r, types)?;
            let value = match var.binding {
                Binding::Output(spec) => {
                    if self.outputs.is_none() {
                        self.current_outputs()?;
                    }
                    match &self.outputs {
                        Some(outputs) => binding::output_value(outputs, spec, self.start_time),
                        None => f64::NAN,
                    }
                }
                _ => self.get(var)?,
            };
            *o = convert(value);
        }
        Ok(())
    }

    /// Checks that a parameter or input may be set to `value` in the current
    /// state and that the value is acceptable.
    pub fn check_set(&self, var: &VariableDef, value: f64) -> Result<(), FmiError> {
        // FMI 3.0's Event Mode allows what Step Mode (StepComplete) allows:
        // inputs and tunable parameters.
        let as_state = match self.state {
            ModelState::EventMode => ModelState::StepComplete,
            s => s,
        };
        if !settable_states(var.causality, var.variability).contains(as_state) {
            return Err(FmiError::NotSettable {
                name: var.name,
                causality: var.causality,
                variability: var.variability,
                state: self.state,
            });
        }
        var.check_value(value).map_err(|why| FmiError::BadValue {
            name: var.name,
            value,
            why,
        })
    }

    /// Sets a parameter or input already accepted by
    /// [`InstanceData::check_set`].
    pub fn set_checked(&mut self, var: &VariableDef, value: f64) {
        self.stored.set(var, value);
        // A provisional vehicle depends on every value; a built one only on
        // the inputs, which it reads at the next step.
        if self.vehicle.is_none() {
            self.outputs = None;
        }
    }

    /// The checks of a step, shared by fmi2DoStep and fmi3DoStep: the
    /// communication point, the step size, the stop time and the bound on
    /// the work of one call. Changes nothing.
    pub fn plan_step(&self, t: f64, h: f64) -> Result<StepPlan, FmiError> {
        if !t.is_finite() {
            return Err(FmiError::BadCommunicationPoint(t));
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(FmiError::BadStepSize(h));
        }
        let tolerance = time_tolerance(self.comm_time, h);
        if (t - self.comm_time).abs() > tolerance {
            return Err(FmiError::TimeMismatch {
                t,
                fmu_time: self.comm_time,
                tolerance,
            });
        }
        // The importer's clock, not a sum of steps: t = start + n*h lands
        // where the importer expects, without drift.
        let target = t + h;
        if target <= self.comm_time {
            return Err(FmiError::NoAdvance {
                target,
                fmu_time: self.comm_time,
            });
        }
        // The standard asks for an error past the stop time; importers such
        // as fmi-sim overshoot the last step, so the step is computed and
        // the caller warns.
        let past_stop = self
            .stop_time
            .filter(|&stop| target > stop + time_tolerance(stop, h));
        let model_target = target - self.start_time;
        let vehicle = self.vehicle.as_ref().ok_or(FmiError::NotInitialized)?;
        // Bounds the work of one call (a step of 1e9 s would run for days):
        // checked before anything changes, so the instance stays as it was.
        // Counted on the model's own clock, which is what the model steps.
        let internal_step_s = vehicle.params().sim.step_s;
        let internal_steps = (model_target - vehicle.time_s()) / internal_step_s;
        if internal_steps.is_nan() || internal_steps > MAX_INTERNAL_STEPS_PER_DO_STEP {
            return Err(FmiError::TooManySteps {
                h,
                internal_steps,
                internal_step_s,
                max: MAX_INTERNAL_STEPS_PER_DO_STEP,
            });
        }
        Ok(StepPlan {
            target,
            model_target,
            past_stop,
        })
    }

    /// Advances the vehicle from the communication time `from` to `to`
    /// (both on the importer's clock; `model_to` is `to` on the vehicle's),
    /// with the inputs as set and, when it falls in the interval, the FMU's
    /// own scheduled shot: the trigger held for one internal step from the
    /// shot's time, a rising edge the model fires on. Shared by fmi2DoStep
    /// and fmi3DoStep (which may advance in several pieces).
    pub fn advance_vehicle(&mut self, from: f64, to: f64, model_to: f64) -> Result<(), StepError> {
        let inputs = self.stored.inputs;
        let shot = self
            .stored
            .scheduled_shot
            .due_in(from, to, time_tolerance(to, to - from));
        let start_time = self.start_time;
        let Some(vehicle) = self.vehicle.as_mut() else {
            return Ok(());
        };
        let internal_step_s = vehicle.params().sim.step_s;
        match shot {
            None => vehicle.advance_to(model_to, &inputs),
            Some(shot_time) => {
                let shot_start = (shot_time - start_time).max(vehicle.time_s());
                let pulse_end = (shot_start + internal_step_s).min(model_to);
                let pulled = Inputs {
                    fire_trigger: true,
                    ..inputs
                };
                vehicle
                    .advance_to(shot_start, &inputs)
                    .and_then(|()| vehicle.advance_to(pulse_end, &pulled))
                    .and_then(|()| vehicle.advance_to(model_to, &inputs))
            }
        }
    }
}

/// Where a step goes, once [`InstanceData::plan_step`] accepted it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepPlan {
    /// `t + h`, the importer's clock.
    pub target: f64,
    /// The same on the vehicle's clock.
    pub model_target: f64,
    /// The stop time, when `target` is past it.
    pub past_stop: Option<f64>,
}

/// The most internal integration steps one fmi2DoStep may take: 100 s of
/// model time at the default 1 ms step (about a second of wall time). A
/// longer communication step is an error (docs/hardening.md).
pub const MAX_INTERNAL_STEPS_PER_DO_STEP: f64 = 100_000.0;

impl Default for InstanceData {
    fn default() -> Self {
        Self::new()
    }
}
