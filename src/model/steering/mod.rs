//! 2-DOF Pitman arm hydraulic power steering, paper section 2.5, eqs. 24-35,
//! Table 3, completed from the companion paper (Int. J. Vehicular Technology
//! 2016, art. 2175204) and documented choices. See `docs/steering.md`.
//!
//! Chain, from the driver to the road wheels:
//!
//! ```text
//! theta_sw --K_sc-- column theta_sc --UJ (eq. 25)-- theta_k --K_tr (torsion bar, valve)-- worm
//!   worm --G = N_w * eta_sg-- sector / Pitman arm R_PA -- linkage y_L --K_SL/N_M-- road wheels delta_f
//!                                                         ^ cylinder (kappa A_p (P_l - P_r))
//! ```
//!
//! The worm is rigidly geared to the linkage (theta_wg = G y_L / R_PA), so the
//! mechanical degrees of freedom are the column, the linkage and the road
//! wheels, and in hands-off mode the steering wheel (Table 3's first
//! I_sc, B_sc) on the column stiffness K_sc; the hydraulic states are the supply pressure and the two cylinder
//! chamber pressures (held as their mean and difference, which makes the
//! left/right mirror symmetry of the model exact in floating point).
//!
//! Files: `params.rs` (the parameters and their validation), `equations.rs`
//! (right-hand side and analytic Jacobian, eqs. 24-35), `solver.rs` (ROS2 and
//! the linearly implicit Euler fallback); this file holds the state and its
//! public API.
//!
//! Integration: second-order L-stable Rosenbrock method ROS2 (Verwer et al.
//! 1999) with the analytic Jacobian, one factorisation of the 11 x 11
//! iteration matrix per advance shared by its substeps of at most
//! [`SteeringParams::max_substep_s`] (on the fast path through the reduced
//! 7 x 7 system's explicit inverse), gamma = 1 + 1/sqrt(2); the vehicle's
//! coupled step takes one ROS2 step per vehicle step
//! ([`Steering::coupled_begin`]) with the gamma of its method
//! ([`Ros2Gamma`]: the default's is 1 - 1/sqrt(2)). Allocation-free.

mod equations;
mod params;
mod solver;

pub use params::{steering_param, SteeringJacobian, SteeringParams};
pub use solver::Ros2Gamma;

use crate::model::fastmath::{Libm, Math};
use equations::{aux_with, rhs, Aux, Derived};
use solver::{euler_step, rhs_only, ros2_finish, ros2_matrix, ros2_step, Ros2Matrix};

/// Number of f64 values in the steering state (see [`Steering::state`]).
///
/// Layout: `[theta_sc rad, omega_sc rad/s, y_L m, v_L m/s, delta_f rad,
/// delta_f rate rad/s, P_s Pa, (P_l + P_r)/2 Pa, P_l - P_r Pa, steering-wheel
/// angle rad, steering-wheel rate rad/s, torsion-bar torque N m, assist
/// torque N m]`. The steering wheel is integrated in hands-off mode and held
/// at the (clamped) input angle otherwise; the last two are not integrated,
/// they are stored so that the outputs are restored exactly with the state.
pub const STEERING_STATE_LEN: usize = 13;

/// Number of integrated states.
const N: usize = 11;
const TH: usize = 0; // column angle theta_sc
const OM: usize = 1; // column rate
const Y: usize = 2; // linkage displacement y_L
const V: usize = 3; // linkage velocity
const DE: usize = 4; // road-wheel angle delta_f
const RD: usize = 5; // road-wheel rate
const PS: usize = 6; // supply pressure
const PM: usize = 7; // mean chamber pressure (P_l + P_r) / 2
const PD: usize = 8; // chamber pressure difference P_l - P_r
const SW: usize = 9; // steering-wheel angle theta_sw
const SWR: usize = 10; // steering-wheel rate

/// What [`Steering::advance`] derives from the parameters alone (libm's
/// cos, sin, atan2 and sqrt of them), for callers that advance many times
/// with the same parameters.
#[derive(Clone, Copy, Debug)]
pub struct SteeringConstants {
    derived: Derived,
    /// The largest held steering-wheel angle, rad: the lock angle plus the
    /// overtravel.
    input_limit_rad: f64,
}

impl SteeringConstants {
    pub fn new(p: &SteeringParams) -> Self {
        Self {
            derived: Derived::new(p),
            input_limit_rad: p.lock_steering_wheel_angle_rad() + p.steering_wheel_overtravel_rad,
        }
    }
}

/// Steering system state. Advanced by the vehicle once per integration step
/// with the front tyres' total aligning moment held over the step.
#[derive(Clone, Debug, PartialEq)]
pub struct Steering {
    pub(super) x: [f64; N],
    /// Outputs evaluated at the current state.
    aux: Aux,
}

impl Steering {
    /// At rest, centred, pressures at their static (open-centre) equilibrium.
    pub fn new(p: &SteeringParams) -> Self {
        let mut x = [0.0; N];
        let (ps, pm) = static_pressures(p);
        x[PS] = ps;
        x[PM] = pm;
        x[PD] = 0.0;
        let mut st = Self {
            x,
            aux: Aux::default(),
        };
        st.refresh_aux(p, 0.0);
        st
    }

    fn refresh_aux(&mut self, p: &SteeringParams, t_align: f64) {
        let d = Derived::new(p);
        let mut dummy = [[0.0; N]; N];
        let input = if p.is_hands_off() { 0.0 } else { self.x[SW] };
        let (_, aux) = rhs::<false>(p, &d, &self.x, input, t_align, &mut dummy);
        self.aux = aux;
    }

    /// Advances by `dt_s` seconds with the driver's input and the summed
    /// moment of both front tyres about the steering axes (N m, positive
    /// about +z), both held constant. The driver's input is the
    /// steering-wheel angle (rad, positive = left turn, ISO) when the driver
    /// holds the wheel, or the hand torque on it (N m, positive = left) in
    /// hands-off mode ([`SteeringParams::hands_off`]).
    ///
    /// Non-positive or non-finite `dt_s` is a no-op; non-finite inputs are
    /// treated as zero. A held steering-wheel angle is clamped to the lock
    /// angle plus [`SteeringParams::steering_wheel_overtravel_rad`].
    pub fn advance(
        &mut self,
        p: &SteeringParams,
        dt_s: f64,
        driver_input: f64,
        aligning_moment_nm: f64,
    ) {
        self.advance_with::<Libm>(p, dt_s, driver_input, aligning_moment_nm)
    }

    /// [`Steering::advance`] with the elementary functions of `M` (tanh,
    /// sin, cos, atan2 of the equations).
    #[inline(always)]
    pub fn advance_with<M: Math>(
        &mut self,
        p: &SteeringParams,
        dt_s: f64,
        driver_input: f64,
        aligning_moment_nm: f64,
    ) {
        let c = SteeringConstants::new(p);
        self.advance_prepared::<M>(p, &c, dt_s, driver_input, aligning_moment_nm)
    }

    /// [`Steering::advance_with`] with `c` = [`SteeringConstants::new`] of
    /// `p`, computed once by a caller whose parameters do not change.
    #[inline(always)]
    pub fn advance_prepared<M: Math>(
        &mut self,
        p: &SteeringParams,
        c: &SteeringConstants,
        dt_s: f64,
        driver_input: f64,
        aligning_moment_nm: f64,
    ) {
        if !dt_s.is_finite() || dt_s <= 0.0 {
            return;
        }
        let input = self.held_input(p, c, driver_input);
        let t_align = finite_or_zero(aligning_moment_nm);
        let d = c.derived;
        // At rest with no input and no aligning moment the advance would
        // return the state's own bits: skip it (see `is_fixed_point`).
        if input == 0.0 && t_align == 0.0 && is_fixed_point::<M>(p, &d, &self.x, input, t_align) {
            self.aux = aux_with::<M>(p, &d, &self.x);
            return;
        }
        self.integrate::<M>(p, &d, dt_s, input, t_align);
    }

    /// The ROS2 substeps of [`Steering::advance_prepared`] over `dt_s` > 0
    /// with the input and aligning moment held, and the outputs at the end.
    #[inline(always)]
    fn integrate<M: Math>(
        &mut self,
        p: &SteeringParams,
        d: &Derived,
        dt_s: f64,
        input: f64,
        t_align: f64,
    ) {
        let d = *d;
        // The 1e-9 slack keeps a step of h + float noise at the same count.
        let n_sub = (dt_s / p.max_substep_s * (1.0 - 1e-9)).ceil().max(1.0);
        let h = dt_s / n_sub;
        let n_sub = n_sub as usize;
        // Filled in place by the first substep (and by each with
        // `SteeringJacobian::PerSubstep`), not moved.
        let mut matrix = Ros2Matrix::storage();
        let mut have_matrix = false;
        for _ in 0..n_sub {
            let x0 = self.x;
            let step = if have_matrix && p.shares_jacobian() {
                let f0 = rhs_only::<M>(p, &d, &x0, input, t_align);
                ros2_step::<M>(p, &d, &matrix, &x0, &f0, input, t_align)
            } else {
                let f0 = ros2_matrix::<M>(&mut matrix, p, &d, &x0, h, input, t_align);
                have_matrix = f0.is_some();
                f0.and_then(|f0| ros2_step::<M>(p, &d, &matrix, &x0, &f0, input, t_align))
            };
            match step {
                Some(x1) => self.x = x1,
                None => {
                    // Fallback (never needed with valid parameters so far):
                    // eight linearly implicit Euler steps, else hold.
                    let mut xs = x0;
                    let mut ok = true;
                    for _ in 0..8 {
                        match euler_step::<M>(p, &d, &xs, h / 8.0, input, t_align) {
                            Some(x1) => xs = x1,
                            None => {
                                ok = false;
                                break;
                            }
                        }
                    }
                    self.x = if ok { xs } else { x0 };
                }
            }
            project(p, &d, &mut self.x);
        }
        self.aux = aux_with::<M>(p, &d, &self.x);
    }

    /// The first stage of one step of ROS2 over the steering and the vehicle
    /// together (vehicle/step.rs): the iteration matrix I - gamma h J of
    /// the steering's Jacobian at its state with the aligning moment
    /// `aligning0_nm` of the step's start, k1 = (I - gamma h J)^-1 f(x0)
    /// into `stage`, and the road-wheel angle of the second stage's
    /// argument x0 + h k1, rad, by the gamma `stage` was made for
    /// ([`CoupledStage::storage_with`]). At an exact fixed point (zero input and
    /// moment, `is_fixed_point`) k1 is zero and the matrix is left to
    /// [`Steering::coupled_end`], which needs it only if the second stage
    /// moves the state.
    #[inline(always)]
    pub fn coupled_begin<M: Math>(
        &mut self,
        p: &SteeringParams,
        c: &SteeringConstants,
        h: f64,
        driver_input: f64,
        aligning0_nm: f64,
        stage: &mut CoupledStage,
    ) -> f64 {
        let input = self.held_input(p, c, driver_input);
        let t_align = finite_or_zero(aligning0_nm);
        let d = &c.derived;
        stage.h = h;
        stage.input = input;
        stage.t_align0 = t_align;
        stage.state = StageState::Factored;
        if input == 0.0 && t_align == 0.0 && is_fixed_point::<M>(p, d, &self.x, input, t_align) {
            stage.state = StageState::AtRest;
            return self.x[DE];
        }
        match ros2_matrix::<M>(&mut stage.matrix, p, d, &self.x, h, input, t_align) {
            Some(f0) => {
                stage.k1 = stage.matrix.solve(&f0);
                self.x[DE] + h * stage.k1[DE]
            }
            None => {
                stage.state = StageState::Failed;
                self.x[DE]
            }
        }
    }

    /// The second stage and the end of the step [`Steering::coupled_begin`]
    /// started, with the aligning moment `aligning1_nm` at the second
    /// stage's argument: k2 = (I - gamma h J)^-1 (f(x0 + h k1) - 2 k1),
    /// x1 = x0 + h (3/2 k1 + 1/2 k2). If the matrix was singular or the
    /// result is not finite, the step falls back to [`Steering::advance`]'s
    /// scheme with the start's moment held.
    #[inline(always)]
    pub fn coupled_end<M: Math>(
        &mut self,
        p: &SteeringParams,
        c: &SteeringConstants,
        stage: &mut CoupledStage,
        aligning1_nm: f64,
    ) {
        let d = &c.derived;
        let (h, input) = (stage.h, stage.input);
        let t_align1 = finite_or_zero(aligning1_nm);
        if stage.state == StageState::AtRest {
            if t_align1 == 0.0 {
                // f(x0 + h k1) = f(x0) = 0: the step returns x0.
                self.aux = aux_with::<M>(p, d, &self.x);
                return;
            }
            // The matrix and k1 as the first stage would have formed them
            // (k1 is +-0, so x0 + h k1 was x0).
            stage.state = StageState::Failed;
            if let Some(f0) =
                ros2_matrix::<M>(&mut stage.matrix, p, d, &self.x, h, input, stage.t_align0)
            {
                stage.k1 = stage.matrix.solve(&f0);
                stage.state = StageState::Factored;
            }
        }
        let x0 = self.x;
        if stage.state == StageState::Factored {
            if let Some(x1) = ros2_finish::<M>(p, d, &stage.matrix, &x0, &stage.k1, input, t_align1)
            {
                self.x = x1;
                project(p, d, &mut self.x);
                self.aux = aux_with::<M>(p, d, &self.x);
                return;
            }
        }
        self.integrate::<M>(p, d, h, input, stage.t_align0);
    }

    /// The driver's input as the equations take it, the held steering
    /// wheel set to it (clamped) when the driver holds the wheel.
    #[inline(always)]
    fn held_input(&mut self, p: &SteeringParams, c: &SteeringConstants, driver_input: f64) -> f64 {
        if p.is_hands_off() {
            finite_or_zero(driver_input)
        } else {
            let lim = c.input_limit_rad;
            let theta_sw = finite_or_zero(driver_input).clamp(-lim, lim);
            self.x[SW] = theta_sw;
            self.x[SWR] = 0.0;
            theta_sw
        }
    }

    /// Road-wheel steer angle delta_f produced by the linkage, rad (ISO, + = left).
    pub fn road_wheel_angle_rad(&self) -> f64 {
        self.x[DE]
    }

    /// Hydraulic assist T_HP expressed as a torque about the road wheels'
    /// steering axes (same basis as the aligning moment), N m:
    /// N_M kappa A_p (P_l - P_r), i.e. eq. 30 with the arm l = N_M and the
    /// cylinder lever ratio kappa. Positive steers left.
    pub fn assist_torque_nm(&self) -> f64 {
        self.aux.assist_torque_nm
    }

    /// Pressures (supply P_s, right chamber P_r, left chamber P_l), Pa gauge.
    pub fn pressures_pa(&self) -> (f64, f64, f64) {
        let (pm, pd) = (self.x[PM], self.x[PD]);
        (self.x[PS], pm - 0.5 * pd, pm + 0.5 * pd)
    }

    /// Torque the steering wheel puts into the column K_sc (theta_sw -
    /// theta_sc), N m (+ = left): with the wheel held, the driver's torque.
    pub fn driver_torque_nm(&self, p: &SteeringParams) -> f64 {
        p.column_stiffness_nm_rad * (self.x[SW] - self.x[TH])
    }

    /// Reaction torque of the steering system on the steering wheel, N m
    /// (+ = turning it left): K_sc (theta_sc - theta_sw), what a driver's
    /// hands feel and a driving simulator's force feedback reproduces.
    pub fn steering_wheel_reaction_torque_nm(&self, p: &SteeringParams) -> f64 {
        -self.driver_torque_nm(p)
    }

    /// Steering-wheel angle, rad (+ = left): the held input, or the free
    /// wheel's angle in hands-off mode.
    pub fn steering_wheel_angle_rad(&self) -> f64 {
        self.x[SW]
    }

    /// Torsion-bar torque K_tr (theta_k - theta_wg), N m (+ = left).
    pub fn torsion_bar_torque_nm(&self) -> f64 {
        self.aux.torsion_bar_torque_nm
    }

    /// Steering-column angle theta_sc, rad.
    pub fn column_angle_rad(&self) -> f64 {
        self.x[TH]
    }

    /// Steering-linkage displacement y_L, m (+ steers left).
    pub fn linkage_displacement_m(&self) -> f64 {
        self.x[Y]
    }

    /// Flat copy of the state for FMU-state serialization (layout at
    /// [`STEERING_STATE_LEN`]).
    pub fn state(&self) -> [f64; STEERING_STATE_LEN] {
        let mut s = [0.0; STEERING_STATE_LEN];
        s[..N].copy_from_slice(&self.x);
        s[N] = self.aux.torsion_bar_torque_nm;
        s[N + 1] = self.aux.assist_torque_nm;
        s
    }

    /// The steering in a state written by [`Steering::state`] (no
    /// parameters needed: the state is all of it).
    pub fn from_state(s: &[f64; STEERING_STATE_LEN]) -> Self {
        let mut st = Self {
            x: [0.0; N],
            aux: Aux::default(),
        };
        st.set_state(s);
        st
    }

    /// Restores a state written by [`Steering::state`].
    pub fn set_state(&mut self, s: &[f64; STEERING_STATE_LEN]) {
        self.x.copy_from_slice(&s[..N]);
        self.aux = Aux {
            torsion_bar_torque_nm: s[N],
            assist_torque_nm: s[N + 1],
        };
    }
}

/// Non-finite inputs are taken as zero.
#[inline(always)]
fn finite_or_zero(v: f64) -> f64 {
    if v.is_finite() {
        v
    } else {
        0.0
    }
}

/// Where a coupled step stands after [`Steering::coupled_begin`].
#[derive(Clone, Copy, PartialEq, Eq)]
enum StageState {
    /// The matrix is factorised and k1 solved.
    Factored,
    /// At an exact fixed point: k1 = 0, no matrix yet.
    AtRest,
    /// The matrix is singular: the step falls back to the split scheme.
    Failed,
}

/// The steering's part of one coupled ROS2 step between its two stages
/// (storage on the caller's stack, filled in place).
pub struct CoupledStage {
    matrix: Ros2Matrix,
    k1: [f64; N],
    h: f64,
    input: f64,
    t_align0: f64,
    state: StageState,
}

impl CoupledStage {
    /// Storage for [`Steering::coupled_begin`] to fill, gamma = 1 + 1/sqrt(2).
    #[inline(always)]
    pub fn storage() -> Self {
        Self::storage_with(Ros2Gamma::Upper)
    }

    /// [`CoupledStage::storage`] for a ROS2 step with `gamma`.
    #[inline(always)]
    pub fn storage_with(gamma: Ros2Gamma) -> Self {
        CoupledStage {
            matrix: Ros2Matrix::storage_for_one_step(gamma),
            k1: [0.0; N],
            h: 0.0,
            input: 0.0,
            t_align0: 0.0,
            state: StageState::Failed,
        }
    }
}

/// Whether an advance from `x` with these inputs returns `x` bit for bit,
/// whatever the step and the substeps: f(x) is exactly zero in every
/// component, no component is -0.0, and [`project`] leaves `x` alone. Then
/// in every ROS2 substep k1 = W^-1 f(x) is a sum of products with zero,
/// hence +-0 (or NaN if W^-1 is not finite, and the step falls back to
/// linearly implicit Euler, whose k = W^-1 f(x) is +-0 alike, or holds x
/// when that fails too); x + h k1 = x (x + (+-0) is x for x != -0.0), so
/// f(x + h k1) = f(x) = 0, k2 = W^-1 (0 - 2 k1) = +-0 and
/// x + h (3/2 k1 + 1/2 k2) = x; `project` is then a no-op, and every
/// further substep starts from the same x. The rest state of
/// [`Steering::new`] with zero input and zero aligning moment is such a
/// point when its static pressures balance the supply exactly (tests).
#[inline(always)]
fn is_fixed_point<M: Math>(
    p: &SteeringParams,
    d: &Derived,
    x: &[f64; N],
    input: f64,
    t_align: f64,
) -> bool {
    let negative_zero = (-0.0f64).to_bits();
    if x.iter()
        .any(|v| v.to_bits() == negative_zero || !v.is_finite())
    {
        return false;
    }
    let f = rhs_only::<M>(p, d, x, input, t_align);
    if f.iter().any(|&v| v != 0.0) {
        return false;
    }
    let mut projected = *x;
    project(p, d, &mut projected);
    projected
        .iter()
        .zip(x)
        .all(|(a, b)| a.to_bits() == b.to_bits())
}

/// Static (centred, at rest) pressures (P_s, (P_l + P_r)/2): the four metering
/// edges are equal, so P_l = P_r = (P_s + P_o)/2, and P_s balances the pump
/// flow against the two supply edges (and the relief valve). Found by
/// bisection on the same floating-point supply balance the integrator uses, so
/// that the rest state is a fixed point of [`Steering::advance`].
fn static_pressures(p: &SteeringParams) -> (f64, f64) {
    let po = p.return_pressure_pa;
    let d = Derived::new(p);
    let residual = |e: f64| {
        let mut dummy = [[0.0; N]; N];
        let mut x = [0.0; N];
        x[PS] = po + e;
        x[PM] = po + 0.5 * e;
        let (f, _) = rhs::<false>(p, &d, &x, 0.0, 0.0, &mut dummy);
        f[PS]
    };
    if p.pump_flow_m3_s <= 0.0 {
        return (po, po);
    }
    let mut lo = 0.0_f64;
    let mut hi = 1e5_f64;
    while residual(hi) > 0.0 && hi < 1e12 {
        lo = hi;
        hi *= 2.0;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if residual(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let e = if residual(lo).abs() <= residual(hi).abs() {
        lo
    } else {
        hi
    };
    (po + e, po + 0.5 * e)
}

/// Safety limits, inactive in normal operation (they lie beyond the smooth end
/// stops and the relief pressure): after a violent, unphysical input (for
/// example a steering-wheel position jump of several turns, or an aligning
/// moment of 1e6 N m) the linkage and the road wheels are held within ten stop
/// smoothing widths of their stops, their outward velocity is removed, and the
/// pressures are held in [P_o - cracking - 1 MPa, 10 x relief]. Symmetric, so
/// the mirror symmetry of the model is kept.
#[inline(always)]
fn project(p: &SteeringParams, d: &Derived, x: &mut [f64; N]) {
    let y_lim = d.y_max + 10.0 * p.gear_stop_band_m;
    if x[Y] > y_lim {
        x[Y] = y_lim;
        x[V] = x[V].min(0.0);
    } else if x[Y] < -y_lim {
        x[Y] = -y_lim;
        x[V] = x[V].max(0.0);
    }
    let d_lim = d.d_stop + 10.0 * p.wheel_stop_band_rad;
    if x[DE] > d_lim {
        x[DE] = d_lim;
        x[RD] = x[RD].min(0.0);
    } else if x[DE] < -d_lim {
        x[DE] = -d_lim;
        x[RD] = x[RD].max(0.0);
    }
    let p_lo = p.return_pressure_pa - p.check_valve_cracking_pa - 1e6;
    let p_hi = p.return_pressure_pa + 10.0 * p.relief_pressure_pa;
    x[PS] = x[PS].clamp(p_lo, p_hi);
    let mut pl = x[PM] + 0.5 * x[PD];
    let mut pr = x[PM] - 0.5 * x[PD];
    if pl < p_lo || pl > p_hi || pr < p_lo || pr > p_hi {
        pl = pl.clamp(p_lo, p_hi);
        pr = pr.clamp(p_lo, p_hi);
        x[PM] = 0.5 * (pl + pr);
        x[PD] = pl - pr;
    }
}

#[cfg(test)]
mod tests;
