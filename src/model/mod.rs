//! The vehicle model of the paper, section 2, as a pure Rust library.
//!
//! Frame: ISO 8855 throughout. Body axes x forward, y left, z up; yaw, roll
//! and pitch positive by the right-hand rule about z, x and y. Earth axes X,
//! Y, Z with X along the initial heading. Wheel order everywhere:
//! `[front-left, front-right, rear-left, rear-right]` (see [`Wheel`]).
//!
//! One file or folder per subsystem of the paper, each citing its
//! equations (docs/architecture.md maps every equation to its file):
//! * [`ride`]       eqs. 1-5   7-DOF ride (heave, roll, pitch, 4 wheel hops):
//!   suspension and tyre vertical forces, wheel hop
//! * [`tyre`]       eqs. 6-13  Magic Formula 1987 tyre: the reference formula
//!   (`tyre/reference.rs`) and the fast one (`tyre/fast.rs`) side by side
//! * [`handling`]   eqs. 14-21 7-DOF handling (u, v, r, 4 wheel spins): tyre
//!   forces in body axes, yaw moments, drag, wheel spin
//! * [`slip`]       eqs. 22-23 slip angle and slip ratio
//! * [`steering`]   eqs. 24-35 2-DOF Pitman arm hydraulic power steering
//! * [`kingpin`]              caster and kingpin moments on the road wheels
//! * [`gun`]        eqs. 36-38 1-DOF turret and recoil
//! * [`aim`]                   where the gun points: earth-frame azimuth and
//!   elevation, their rates, aim error, muzzle position
//! * [`powertrain`]            front-wheel drive speed hold, brakes
//! * [`ground`]                road bank and grade (gravity in the road's
//!   axes), per-wheel road height and rate, per-wheel friction
//! * [`rollover`]              travel stops, tyre bottoming, axle roll, tip-over statics
//! * [`vehicle`]               the assembly: the derivative in the paper's
//!   order, the coupled sprung body (eqs. 1-3 with 14, 16), the step, the
//!   state, the evaluations and their AVX2 copies, inputs and outputs
//!
//! Beside them, [`params`] declares units, ranges and the [`params::ParamSpec`]
//! of every parameter (each struct's fields and specs come from one
//! `param_struct!` entry per parameter); the inputs and outputs are declared
//! the same way in `vehicle/inputs.rs` and `vehicle/outputs.rs`, and
//! [`signals`] gathers their specs for the FMI layer.

pub mod aim;
pub mod fastmath;
pub mod ground;
pub mod gun;
pub mod handling;
pub mod kingpin;
pub mod lanes;
pub mod params;
pub mod powertrain;
pub mod ride;
pub mod rollover;
pub mod signals;
pub mod slip;
pub mod steering;
pub mod tyre;
pub mod tyre_relaxation;
pub mod vehicle;
pub mod vehicle_state_check;

pub use params::ParamError;
pub use vehicle::{Inputs, Integrator, ModelParam, Outputs, Vehicle, VehicleParams};

/// Standard gravity, m/s^2 (ISO 80000-3 conventional value).
pub const GRAVITY_M_S2: f64 = 9.80665;

/// Whether every value is finite; without the early exit of `all`, which
/// keeps the common all-finite case in a short straight-line loop (the
/// integrators check every step's result with it).
#[inline(always)]
pub(crate) fn all_finite(values: &[f64]) -> bool {
    values.iter().fold(true, |ok, v| ok & v.is_finite())
}

/// Wheel index, in the order used by every per-wheel array of the model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wheel {
    FrontLeft = 0,
    FrontRight = 1,
    RearLeft = 2,
    RearRight = 3,
}

impl Wheel {
    pub const ALL: [Wheel; 4] = [
        Wheel::FrontLeft,
        Wheel::FrontRight,
        Wheel::RearLeft,
        Wheel::RearRight,
    ];
    pub fn is_front(self) -> bool {
        matches!(self, Wheel::FrontLeft | Wheel::FrontRight)
    }
    pub fn is_left(self) -> bool {
        matches!(self, Wheel::FrontLeft | Wheel::RearLeft)
    }
    /// +1 for left wheels (y = +t/2 in ISO axes), -1 for right wheels.
    pub fn side_sign(self) -> f64 {
        if self.is_left() {
            1.0
        } else {
            -1.0
        }
    }
}
