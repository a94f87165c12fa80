//! The step: [`Vehicle::advance_to`] in fixed internal steps, and one step
//! (the steering by its own scheme with the aligning moment of the step's
//! start, the shot's impulse as the step's mean recoil force, RK4 on the
//! other 27 states, the checks for divergence and tip-over that roll the
//! step back, and the running summary at the new state).

use super::derivative::StepInputs;
use super::evaluation as kernels;
use super::inputs::INPUTS;
use super::{idx, Inputs, State, StepError, TipAxis, TyresAtState, Vehicle};
use crate::model::all_finite;
use crate::model::fastmath::Math;
use crate::model::rollover::TipEdge;

impl Vehicle {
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
    pub(super) fn step(&mut self, dt_s: f64, inputs: &Inputs) -> Result<(), StepError> {
        kernels::step::evaluate(
            self.params.sim.evaluation,
            self.derived.use_avx2,
            self,
            dt_s,
            inputs,
        )
    }

    /// The first RK4 stage, at the state itself: the tyres of the last
    /// step's end when they were evaluated at this road-wheel angle (the
    /// same computation, so the same bits), else their load-dependent part
    /// when it is known there.
    pub(super) fn eval_derivative_at_state<M: Math>(
        &self,
        u: &StepInputs,
        steer_sin_cos: (f64, f64),
    ) -> State {
        if let Some(wheels) = self.tyres_now.at(u.road_wheel_angle_rad) {
            return kernels::rest_of_derivative::run::<M>(
                self.derived.use_avx2,
                self,
                &self.x,
                u,
                wheels,
            );
        }
        match (&self.tyres_now.loads, self.tyres_now.valid) {
            (Some(loads), true) if !M::REFERENCE => {
                let wheels = kernels::tyres::run::<M>(
                    self.derived.use_avx2,
                    self,
                    &self.x,
                    steer_sin_cos,
                    Some(loads),
                );
                kernels::rest_of_derivative::run::<M>(
                    self.derived.use_avx2,
                    self,
                    &self.x,
                    u,
                    &wheels,
                )
            }
            _ => kernels::derivative::run::<M>(
                self.derived.use_avx2,
                self,
                &self.x,
                u,
                steer_sin_cos,
            ),
        }
    }

    /// [`Vehicle::step`] with the functions of `M`.
    #[inline(always)]
    pub(super) fn step_with<M: Math>(
        &mut self,
        dt_s: f64,
        inputs: &Inputs,
    ) -> Result<(), StepError> {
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
                evaluated = kernels::tyres::run::<M>(
                    self.derived.use_avx2,
                    self,
                    &self.x,
                    M::sin_cos(start.road_wheel_angle_rad),
                    None,
                );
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
        kernels::advance_steering::run::<M>(
            self.derived.use_avx2,
            &mut self.steering,
            &self.params.steering,
            &self.derived.steering,
            dt_s,
            driver_input,
            front_aligning_nm,
        );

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
        let k2 = kernels::derivative::run::<M>(
            self.derived.use_avx2,
            self,
            &(x0 + k1 * (0.5 * dt_s)),
            &u,
            sc,
        );
        let k3 = kernels::derivative::run::<M>(
            self.derived.use_avx2,
            self,
            &(x0 + k2 * (0.5 * dt_s)),
            &u,
            sc,
        );
        let k4 =
            kernels::derivative::run::<M>(self.derived.use_avx2, self, &(x0 + k3 * dt_s), &u, sc);
        let x1 = x0 + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt_s / 6.0);

        let steering_ok = all_finite(&self.steering.state());
        if !all_finite(x1.as_slice()) || !steering_ok {
            self.steering = saved_steering;
            self.firing = saved_firing;
            return Err(StepError::Diverged {
                time_s: self.time_s,
            });
        }
        // Tip-over from statics: the whole centre of gravity crossed the
        // line of the outer contact points over this step, moving outwards.
        let d = &self.derived;
        let after = d.stability(&self.params, &x1);
        if let Some(edge) = after.tipped_since(&d.stability(&self.params, &x0)) {
            self.steering = saved_steering;
            self.firing = saved_firing;
            let time_s = self.time_s + dt_s;
            self.tip_over_time_s = Some(time_s);
            let axis = match edge {
                TipEdge::Left | TipEdge::Right => TipAxis::Roll,
                TipEdge::Front => TipAxis::PitchNoseDown,
                TipEdge::Rear => TipAxis::PitchNoseUp,
            };
            return Err(StepError::RolledOver {
                time_s,
                roll_rad: x1[idx::ROLL],
                pitch_rad: x1[idx::PITCH],
                axis,
                lever_m: after.lever_m[edge as usize],
            });
        }
        self.x = x1;
        self.last_recoil_force_n = u.recoil_force_n;
        self.last_inputs = *inputs;
        self.time_s += dt_s;
        // The steering has not moved since u's angle was taken.
        let angle = u.road_wheel_angle_rad;
        let (wheels, loads) =
            kernels::tyres_and_loads::run::<M>(self.derived.use_avx2, self, &self.x, sc);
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
}

/// Rejects inputs outside their declared ranges (NaN and infinities
/// included), naming the first.
pub(super) fn check_inputs(inputs: &Inputs) -> Result<(), StepError> {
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
