//! How the model is evaluated, in one place: [`Evaluation`], the CPU check
//! of its AVX2 copy, and the kernels that have one.
//!
//! A kernel is written once, generic over the elementary functions `M`
//! ([`Fast`] or [`Libm`]). [`kernel!`] turns its body into a module with
//!
//! * `portable::<M>`, the body compiled for the x86-64 baseline (SSE2) or
//!   the target's default;
//! * `avx2`, the body for [`Fast`] compiled with AVX2 enabled, so that the
//!   four tyres' lanes fill 256-bit registers and the scalar code uses the
//!   three-operand VEX forms (x86-64 only);
//! * `run::<M>`, the dispatch: the AVX2 copy for [`Fast`] when
//!   [`Evaluation::Fast`] runs on a CPU with AVX2 (`Derived::use_avx2`,
//!   passed in), else the portable one;
//! * `evaluate`, `run` with the `M` of an [`Evaluation`].
//!
//! The AVX2 copy and the portable one give the same bits: neither fuses a
//! multiply and an add (tests/paper_reference.rs hashes both). The kernels
//! are the step and the pieces of it that must stay out of line in the
//! AVX2 copy (inlined into the scalar rest, the tyres' lanes are split into
//! halves, a quarter more instructions).
//!
//! A generic helper the optimiser leaves out of line (a long `#[inline]`
//! function, `std::array::from_fn`'s `core::array::try_from_fn` of a long
//! body) is compiled once for the baseline and called from the AVX2 copy
//! in SSE2 code: the model's per-wheel arrays are written out and such
//! helpers are `#[inline(always)]`. `callgrind_annotate` of
//! benchmarks/callgrind_step.sh's output on a build with symbols names any
//! that remain.

use super::derivative::{Forces, StepInputs, WheelForces};
use super::{Inputs, State, StepError, TyresAtState, Vehicle};
#[allow(unused_imports)]
use crate::model::fastmath::{Fast, Libm, Math};
use crate::model::rollover::Stability;
use crate::model::steering::{CoupledStage, Steering, SteeringConstants, SteeringParams};
use crate::model::tyre::TyreLoads4;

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

/// How one step advances the vehicle's 27 states and the steering's 11.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Integrator {
    /// The scheme of the first releases, kept as a check: the steering
    /// first by its own ROS2 substeps (`steering.max_substep`) with the
    /// aligning moment of the step's start held, then RK4 on the vehicle
    /// with the new road-wheel angle held. The splitting makes it first
    /// order in the step for the coupled system.
    Split,
    /// One step of the second-order Rosenbrock-W method ROS2 (Verwer et al.
    /// 1999) over all 38 states with W = diag(J_steering, 0): the stiff
    /// steering linearly implicit through its analytic Jacobian, the
    /// vehicle explicit (on its block the method is Heun's explicit
    /// trapezoidal rule), each stage seeing the other subsystem's stage
    /// values. A W-method keeps its order for any W, so the coupled system
    /// is integrated to second order; but Heun's stability interval on the
    /// real axis, [-2, 0], is too short for the tyre and wheel modes at
    /// 1 ms while a wheel is off the ground (docs/performance.md).
    CoupledHeun,
    /// The steering's ROS2 step of [`Integrator::CoupledHeun`] with the
    /// vehicle by Kutta's third-order method, the road-wheel angle linear
    /// over the step to the steering's stage value and the steering's
    /// second stage fed from the vehicle's last stage: second order for the
    /// coupled system, RK3's stability interval [-2.51, 0].
    CoupledRk3,
    /// [`Integrator::CoupledRk3`] with a three-stage second-order method for
    /// the vehicle whose stability interval on the real axis is [-6.26, 0]
    /// (step.rs, `WIDE_RK2`): the default, chosen from the work-precision
    /// diagram (docs/performance.md).
    #[default]
    CoupledWideRk2,
    /// [`Integrator::CoupledRk3`] with the classical RK4 for the vehicle
    /// (stability interval [-2.79, 0]).
    CoupledRk4,
}

pub(super) fn cpu_has_avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    return std::arch::is_x86_feature_detected!("avx2");
    #[cfg(not(target_arch = "x86_64"))]
    false
}

/// `kernel! { name<M>(arg: Type, ..) -> Ret { body } }`: the module `name`
/// with the portable copy, the AVX2 copy, the dispatch `run::<M>(use_avx2,
/// args..)` and `evaluate(evaluation, use_avx2, args..)` of the body (see
/// the module's documentation); `use_avx2` is `Derived::use_avx2`.
macro_rules! kernel {
    (
        $(#[$doc:meta])*
        $name:ident<$M:ident>($($arg:ident: $ty:ty),* $(,)?) -> $ret:ty $body:block
    ) => {
        $(#[$doc])*
        pub(super) mod $name {
            #[allow(unused_imports)]
            use super::*;

            /// [`run`] with the functions of `evaluation`.
            #[allow(dead_code, clippy::too_many_arguments)]
            #[inline(always)]
            pub(in crate::model::vehicle) fn evaluate(
                evaluation: Evaluation,
                use_avx2: bool,
                $($arg: $ty),*
            ) -> $ret {
                match evaluation {
                    Evaluation::Fast | Evaluation::FastBaseline => run::<Fast>(use_avx2, $($arg),*),
                    Evaluation::Reference => run::<Libm>(use_avx2, $($arg),*),
                }
            }

            /// The AVX2 copy for [`Fast`] where `use_avx2`, else the
            /// portable copy.
            #[allow(clippy::too_many_arguments)]
            #[inline(always)]
            pub(in crate::model::vehicle) fn run<$M: Math>(use_avx2: bool, $($arg: $ty),*) -> $ret {
                #[cfg(target_arch = "x86_64")]
                if !$M::REFERENCE && use_avx2 {
                    // SAFETY: use_avx2 is set only when the CPU has AVX2.
                    return unsafe { avx2($($arg),*) };
                }
                let _ = use_avx2;
                portable::<$M>($($arg),*)
            }

            #[allow(clippy::too_many_arguments)]
            #[inline(never)]
            fn portable<$M: Math>($($arg: $ty),*) -> $ret {
                body::<$M>($($arg),*)
            }

            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx2")]
            #[allow(clippy::too_many_arguments)]
            #[inline(never)]
            unsafe fn avx2($($arg: $ty),*) -> $ret {
                body::<Fast>($($arg),*)
            }

            #[allow(clippy::too_many_arguments)]
            #[inline(always)]
            fn body<$M: Math>($($arg: $ty),*) -> $ret $body
        }
    };
}

kernel! {
    /// One integration step ([`Vehicle::step_with`], step.rs).
    step<M>(v: &mut Vehicle, dt_s: f64, inputs: &Inputs) -> Result<(), StepError> {
        v.step_with::<M>(dt_s, inputs)
    }
}

kernel! {
    /// The steering's step ([`crate::model::steering::Steering::advance_prepared`]):
    /// its scalar code is shorter with the three-operand AVX forms.
    advance_steering<M>(
        steering: &mut Steering,
        p: &SteeringParams,
        c: &SteeringConstants,
        dt_s: f64,
        driver_input: f64,
        aligning_nm: f64,
    ) -> () {
        steering.advance_prepared::<M>(p, c, dt_s, driver_input, aligning_nm)
    }
}

kernel! {
    /// The first stage of the coupled step's steering
    /// ([`crate::model::steering::Steering::coupled_begin`]).
    coupled_steering_begin<M>(
        steering: &mut Steering,
        p: &SteeringParams,
        c: &SteeringConstants,
        dt_s: f64,
        driver_input: f64,
        aligning_nm: f64,
        stage: &mut CoupledStage,
    ) -> f64 {
        steering.coupled_begin::<M>(p, c, dt_s, driver_input, aligning_nm, stage)
    }
}

kernel! {
    /// The end of the coupled step's steering
    /// ([`crate::model::steering::Steering::coupled_end`]).
    coupled_steering_end<M>(
        steering: &mut Steering,
        p: &SteeringParams,
        c: &SteeringConstants,
        stage: &mut CoupledStage,
        aligning_nm: f64,
    ) -> () {
        steering.coupled_end::<M>(p, c, stage, aligning_nm)
    }
}

kernel! {
    /// The derivative at `x` (without the forces behind it, which the RK4
    /// stages do not use), the front wheels steered by the road-wheel angle
    /// of `u` whose sine and cosine (by `M`) are `steer_sin_cos`.
    derivative<M>(v: &Vehicle, x: &State, u: &StepInputs, steer_sin_cos: (f64, f64)) -> State {
        let wheels = tyres::run::<M>(v.derived.use_avx2, v, x, steer_sin_cos, None);
        v.derivative_with::<M>(x, u, Some(&wheels))
    }
}

kernel! {
    /// The derivative given the tyres at `x` ([`Vehicle::derivative_with`]).
    rest_of_derivative<M>(v: &Vehicle, x: &State, u: &StepInputs, wheels: &WheelForces) -> State {
        v.derivative_with::<M>(x, u, Some(wheels))
    }
}

kernel! {
    /// [`rest_of_derivative`] into `out` (a stage of the coupled step's
    /// array of stages: written in place, not returned and copied).
    rest_of_derivative_into<M>(
        v: &Vehicle,
        x: &State,
        u: &StepInputs,
        wheels: &WheelForces,
        out: &mut State,
    ) -> () {
        v.derivative_into::<M>(x, u, Some(wheels), out);
    }
}

kernel! {
    /// The four tyres at `x` ([`Vehicle::wheels_with`]), the load-dependent
    /// part of the fast tyres from `loads` if given.
    tyres<M>(v: &Vehicle, x: &State, steer_sin_cos: (f64, f64), loads: Option<&TyreLoads4>) -> WheelForces {
        v.wheels_with::<M>(x, steer_sin_cos.0, steer_sin_cos.1, loads).0
    }
}

kernel! {
    /// The four tyres at the vehicle's state and the load-dependent part of
    /// the fast tyres, evaluated into its cache of them (the next step's
    /// first stage) at the road-wheel angle `road_wheel_angle_bits` whose
    /// sine and cosine are `steer_sin_cos`, with the gravity levers
    /// `stability` there: written in place, not returned and copied.
    tyres_at_state<M>(
        v: &mut Vehicle,
        steer_sin_cos: (f64, f64),
        road_wheel_angle_bits: u64,
        stability: Stability,
    ) -> () {
        let (wheels, loads) = v.wheels_with::<M>(&v.x, steer_sin_cos.0, steer_sin_cos.1, None);
        v.tyres_now = TyresAtState {
            valid: true,
            road_wheel_angle_bits,
            wheels,
            loads,
            stability: Some(stability),
        };
    }
}

kernel! {
    /// The forces at the current state for the frozen inputs `u`
    /// ([`Vehicle::forces_with`]: not the whole derivative), the tyres of
    /// the last step's end reused when they were evaluated at this
    /// road-wheel angle (the same bits as evaluating them again).
    forces_at_state<M>(v: &Vehicle, u: &StepInputs) -> Forces {
        let angle = u.road_wheel_angle_rad;
        let evaluated;
        let wheels = match v.tyres_now.at(angle) {
            Some(w) => w,
            None => {
                evaluated = tyres::run::<M>(v.derived.use_avx2, v, &v.x, M::sin_cos(angle), None);
                &evaluated
            }
        };
        v.forces_with::<M>(&v.x, u, wheels)
    }
}
