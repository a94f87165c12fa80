//! 7-DOF handling model, paper eqs. 14-21: longitudinal and lateral velocity
//! and yaw rate of the hull, four wheel spin speeds.
//!
//! * [`TyresOnBody`]: the tyres' forces resolved in body axes and their yaw
//!   moments, the tyre terms of eqs. 14, 16 and 17;
//! * [`aero_drag_n`], [`rolling_resistance_n`]: eq. 15;
//! * [`YawMoments`]: the yaw moment of eq. 17 by source;
//! * [`velocity_rates`], [`earth_velocity`]: eq. 18 and the path;
//! * [`wheel_spin_accelerations`]: eqs. 20-21.
//!
//! The sprung body's coupled lateral-roll and longitudinal-pitch equations,
//! which turn the resultant forces of eqs. 14 and 16 into the accelerations
//! a_x and a_y, are in `vehicle/body.rs`.

use crate::model::params::{check_specs, param_struct, ParamError};
use crate::model::tyre::TyreForces4;
use crate::model::Wheel;

param_struct! {
    /// Handling parameters: Table 1 and eq. 15, plus what the paper omits.
    #[derive(Clone, Debug, PartialEq)]
    pub struct HandlingParams in "handling", specs handling_param {
        plain {}
        /// Yaw inertia of the whole vehicle (turret included) about z, kg m^2 (Table 1: 4 700).
        yaw_inertia_kg_m2: KilogramMetreSquared = 4700.0, Between(2000.0, 1e6),
            "Yaw inertia I_z of the vehicle, turret included (Table 1)";
        /// Spin inertia of each wheel, kg m^2 (Table 1: 15).
        wheel_inertia_kg_m2: KilogramMetreSquared = 15.0, Between(0.1, 1000.0),
            "Spin inertia of each wheel (Table 1)";
        /// Tyre rolling radius R_w, m (Table 1: 0.47, printed "mm").
        tyre_radius_m: Metre = 0.47, Between(0.1, 2.0),
            "Tyre rolling radius R_w (Table 1, printed 0.47 mm)";
        /// Aerodynamic drag coefficient C_d, - (eq. 15 text: 0.29).
        drag_coefficient: One = 0.29, Between(0.0, 5.0), "Aerodynamic drag coefficient C_d (eq. 15)";
        /// Frontal area A, m^2. Not in the paper: 5.0 m^2, see docs/model.md.
        frontal_area_m2: SquareMetre = 5.0, Between(0.0, 50.0), "Frontal area A (not in the paper)";
        /// Air density rho, kg/m^3. Not in the paper: ISA sea level, 1.225.
        air_density_kg_m3: KilogramPerCubicMetre = 1.225, Between(0.0, 5.0),
            "Air density rho (ISA sea level)";
        /// Rolling-resistance coefficient C_r, - (eq. 15 text: 0.01).
        rolling_resistance_coefficient: One = 0.01, Between(0.0, 0.5),
            "Rolling-resistance coefficient C_r (eq. 15)";
        /// Viscous friction of each wheel bearing, N m s/rad. Not in the paper: 0.5.
        wheel_viscous_friction_n_m_s: NewtonMetreSecondPerRadian = 0.5, Between(0.0, 1000.0),
            "Viscous friction of each wheel bearing (not in the paper)";
    }
}

impl HandlingParams {
    /// Checks every parameter against its declared range.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_specs(Self::SPECS, self)
    }
}

/// Aerodynamic drag of eq. 15, N, opposing the motion.
#[inline(always)]
pub fn aero_drag_n(h: &HandlingParams, v_x: f64) -> f64 {
    0.5 * h.air_density_kg_m3 * h.frontal_area_m2 * h.drag_coefficient * v_x * v_x.abs()
}

/// Speed scale of the smoothed sign() in rolling resistance, m/s: makes the
/// force vanish continuously at a standstill instead of chattering.
pub const ROLLING_SIGN_SPEED_M_S: f64 = 0.1;
/// Wheel-speed scale of the smoothed sign() of the brake torque, rad/s:
/// large enough that a held brake at a standstill stays within RK4's
/// stability region at 1 ms (20 kN m / (15 kg m^2 * 1 rad/s) * 1 ms = 1.3).
pub const BRAKE_SIGN_SPEED_RAD_S: f64 = 1.0;

/// Rolling resistance of eq. 15, corrected to m g_n C_r sign(v_x), N, g_n
/// the weight's component along the road's normal, m/s^2 (g when level).
#[inline(always)]
pub fn rolling_resistance_n(
    h: &HandlingParams,
    mass_kg: f64,
    normal_gravity_m_s2: f64,
    v_x: f64,
) -> f64 {
    mass_kg
        * normal_gravity_m_s2
        * h.rolling_resistance_coefficient
        * smooth_sign(v_x / ROLLING_SIGN_SPEED_M_S)
}

/// tanh(x), whose value is +-1 to the last bit beyond |x| = 22: returned
/// without calling libm there.
#[inline(always)]
pub fn smooth_sign(x: f64) -> f64 {
    if x.abs() >= 22.0 {
        1.0f64.copysign(x)
    } else {
        x.tanh()
    }
}

/// The yaw moment on the hull about the centre of gravity, by where it comes
/// from, N m (+ = turning left): the terms of eq. 17 (corrected), plus the
/// turret drive's reaction. Their sum over the hull's yaw inertia is the
/// yaw acceleration.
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

/// The four tyres' forces on the body, in body axes.
#[derive(Clone, Copy, Debug, Default)]
pub struct TyresOnBody {
    /// Sum of the longitudinal forces, N.
    pub force_x_n: f64,
    /// Lateral force of each axle [front, rear], N.
    pub axle_force_y_n: [f64; 2],
    /// Their yaw moments (the tyre terms of [`YawMoments`]; recoil and
    /// turret reaction zero).
    pub moments: YawMoments,
}

impl TyresOnBody {
    /// The tyre terms of eqs. 14, 16 and 17: the wheel-frame forces `tyre`
    /// of the wheels at (`wheel_x_m`, `wheel_y_m`) from the centre of
    /// gravity, the front ones steered by the angle whose sine and cosine
    /// are `sin_cos_steer` (cos/sin delta_f in the equations).
    #[inline(always)]
    pub fn new(
        tyre: &TyreForces4,
        (sd, cd): (f64, f64),
        wheel_x_m: &[f64; 4],
        wheel_y_m: &[f64; 4],
    ) -> Self {
        let mut on_body = Self::default();
        // Wheel frame -> body frame: the front wheels turned by delta_f, the
        // rear ones in the body's frame (the same expressions at sin 0, cos 1).
        for i in 0..2 {
            on_body.add(i, tyre, sd, cd, wheel_x_m, wheel_y_m);
        }
        for i in 2..4 {
            on_body.add(i, tyre, 0.0, 1.0, wheel_x_m, wheel_y_m);
        }
        on_body
    }

    /// Adds wheel `i`, turned by the angle whose sine and cosine are `s`,
    /// `c`, to the sums (in the order of the wheels, as the sums are taken).
    #[inline(always)]
    fn add(
        &mut self,
        i: usize,
        tyre: &TyreForces4,
        s: f64,
        c: f64,
        wheel_x_m: &[f64; 4],
        wheel_y_m: &[f64; 4],
    ) {
        let t = tyre.wheel(i);
        let fxb = t.fx_n * c - t.fy_n * s;
        let fyb = t.fx_n * s + t.fy_n * c;
        let axle = usize::from(i >= 2);
        self.force_x_n += fxb;
        self.axle_force_y_n[axle] += fyb;
        let lateral = wheel_x_m[i] * fyb;
        if axle == 0 {
            self.moments.front_tyres_nm += lateral;
        } else {
            self.moments.rear_tyres_nm += lateral;
        }
        self.moments.longitudinal_nm -= wheel_y_m[i] * fxb;
        self.moments.aligning_nm += t.mz_nm;
    }
}

/// eq. 18 in a body frame: dv_x/dt = a_x + v_y r, dv_y/dt = a_y - v_x r
/// (the paper prints + v_x r), m/s^2.
#[inline(always)]
pub fn velocity_rates(
    accel_x_m_s2: f64,
    accel_y_m_s2: f64,
    v_x: f64,
    v_y: f64,
    yaw_rate: f64,
) -> (f64, f64) {
    (accel_x_m_s2 + v_y * yaw_rate, accel_y_m_s2 - v_x * yaw_rate)
}

/// Earth-frame velocity (dX/dt, dY/dt) of the centre of gravity, m/s, at
/// the heading whose sine and cosine are given.
#[inline(always)]
pub fn earth_velocity(v_x: f64, v_y: f64, (sin_yaw, cos_yaw): (f64, f64)) -> (f64, f64) {
    (v_x * cos_yaw - v_y * sin_yaw, v_x * sin_yaw + v_y * cos_yaw)
}

/// eqs. 20-21: the spin accelerations of the four wheels, rad/s^2, under
/// the drive torque `drive_torque_nm` (split evenly over the front wheels),
/// the brakes, the tyres' longitudinal forces `fx_n` at the rolling radius
/// and the bearings' viscous friction; `inv_wheel_inertia` is 1 / I_w.
#[inline(always)]
pub fn wheel_spin_accelerations(
    h: &HandlingParams,
    drive_torque_nm: f64,
    brake_torque_nm: &[f64; 4],
    omega_rad_s: &[f64; 4],
    fx_n: &[f64; 4],
    inv_wheel_inertia_1_kg_m2: f64,
) -> [f64; 4] {
    let mut acc = [0.0; 4];
    for w in Wheel::ALL {
        let i = w as usize;
        let omega = omega_rad_s[i];
        let engine = if w.is_front() {
            0.5 * drive_torque_nm
        } else {
            0.0
        };
        let brake = if brake_torque_nm[i] == 0.0 {
            0.0
        } else {
            brake_torque_nm[i] * smooth_sign(omega / BRAKE_SIGN_SPEED_RAD_S)
        };
        let reaction = -fx_n[i] * h.tyre_radius_m;
        let viscous = h.wheel_viscous_friction_n_m_s * omega;
        acc[i] = (engine + reaction - brake - viscous) * inv_wheel_inertia_1_kg_m2;
    }
    acc
}
