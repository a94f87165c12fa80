//! 1-DOF gun turret and recoil, paper eqs. 36-38, Table 2.
//!
//! Recoil (eq. 36): each shot pushes the hull with a constant force
//! F = I_H / t_FC for t_FC seconds, at the trunnion (c_fire behind the centre
//! of gravity, at trunnion height), opposite to the barrel's direction.
//! Impulse (eqs. 37-38): I_H = (m_m + beta_g m_w) v_0, beta_g = (700 + v_0)/v_0.
//!
//! The turret is a real degree of freedom: a rate- and torque-limited servo
//! slews it towards the commanded bearing; its drive torque reacts on the hull.
//!
//! Here: the round's impulse and force ([`Ammunition`], eqs. 36-38), the
//! pulses over a step ([`FiringState`]), the recoil's components on the hull
//! in eqs. 14, 16 and 17 ([`RecoilOnHull`]) and the traverse drive
//! ([`turret_drive_torque_nm`]).

use crate::model::params::{check_specs, param_struct, ParamError};

param_struct! {
    /// Ballistic data of one round (Table 2). The default is the 75 mm round.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Ammunition in "gun.ammunition", specs ammunition_param {
        plain {}
        /// Projectile mass m_m, kg.
        projectile_mass_kg: Kilogram = 6.80, Between(1e-3, 1000.0), "Projectile mass m_m";
        /// Propellant charge mass m_w, kg.
        charge_mass_kg: Kilogram = 2.41, Between(0.0, 1000.0), "Propellant charge mass m_w";
        /// Muzzle velocity v_0, m/s.
        muzzle_velocity_m_s: MetrePerSecond = 925.0, Between(1.0, 3000.0), "Muzzle velocity v_0";
        /// Time of functional cycle t_FC, s: recoil pulse length and burst interval.
        cycle_time_s: Second = 0.25, Between(1e-3, 10.0),
            "Functional cycle time t_FC: recoil pulse length and burst interval";
    }
}

impl Ammunition {
    /// 57 mm S-60 (Table 2): v_0 = 1 100 m/s, m_m = 2.85 kg, m_w = 1.18 kg, t_FC = 0.25 s.
    pub const S60_57MM: Ammunition = Ammunition {
        projectile_mass_kg: 2.85,
        charge_mass_kg: 1.18,
        muzzle_velocity_m_s: 1100.0,
        cycle_time_s: 0.25,
    };
    /// 75 mm KwK 42 (Table 2): v_0 = 925 m/s, m_m = 6.80 kg, m_w = 2.41 kg, t_FC = 0.25 s.
    pub const KWK42_75MM: Ammunition = Ammunition {
        projectile_mass_kg: 6.80,
        charge_mass_kg: 2.41,
        muzzle_velocity_m_s: 925.0,
        cycle_time_s: 0.25,
    };

    /// Factor of activity of the powder gases beta_g, eq. 38 (-).
    pub fn gas_factor(&self) -> f64 {
        (700.0 + self.muzzle_velocity_m_s) / self.muzzle_velocity_m_s
    }

    /// Recoil impulse I_H of one shot, eq. 37, N s.
    pub fn recoil_impulse_n_s(&self) -> f64 {
        (self.projectile_mass_kg + self.gas_factor() * self.charge_mass_kg)
            * self.muzzle_velocity_m_s
    }

    /// Recoil force during the pulse, eq. 36, N.
    pub fn recoil_force_n(&self) -> f64 {
        self.recoil_impulse_n_s() / self.cycle_time_s
    }

    /// Checks every value against its declared range.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_specs(Self::SPECS, self)
    }
}

param_struct! {
    /// Gun, trunnion and turret-drive parameters.
    #[derive(Clone, Debug, PartialEq)]
    pub struct GunParams in "gun", specs gun_param {
        plain {
            /// The round fired (Table 2 presets or user-defined).
            ammunition: Ammunition = Ammunition::KWK42_75MM,
        }
        /// Distance of the trunnion (turret axis) behind the centre of gravity,
        /// c_fire, m (Table 1: 0.35 m).
        trunnion_offset_m: Metre = 0.35, Between(-5.0, 5.0),
            "Distance c_fire of the trunnion behind the centre of gravity (Table 1)";
        /// Height of the trunnion above the ground, m. Not in the paper: 1.9 m.
        trunnion_height_m: Metre = 1.9, Between(0.0, 6.0),
            "Height of the gun trunnion above the ground (not in the paper, see the model documentation)";
        /// Distance from the trunnion to the muzzle along the barrel, m. Not
        /// in the paper: 5.25 m, the 75 mm KwK 42's L/70 barrel (70 calibres).
        barrel_length_m: Metre = 5.25, Between(0.0, 12.0),
            "Distance from the trunnion to the muzzle along the barrel (not in the paper: the 75 mm KwK 42's L/70 barrel, 70 x 75 mm)";
        /// Turret yaw inertia about its own axis, kg m^2. Not in the paper: 1 200.
        turret_inertia_kg_m2: KilogramMetreSquared = 1200.0, Between(1.0, 4000.0),
            "Turret yaw inertia about its own axis (not in the paper)";
        /// Traverse rate limit, rad/s. Not in the paper: 40 deg/s.
        turret_max_rate_rad_s: RadianPerSecond = 40f64.to_radians(), Between(0.001, 10.0),
            "Turret traverse rate limit (not in the paper)";
        /// Traverse drive torque limit, N m. Not in the paper: 6 000 N m.
        turret_max_torque_nm: NewtonMetre = 6000.0, Between(1.0, 1000000.0),
            "Turret traverse drive torque limit (not in the paper)";
        /// Position-loop gain of the traverse servo: commanded rate per bearing
        /// error, 1/s.
        turret_position_gain_1_s: PerSecond = 5.0, Between(0.001, 1000.0),
            "Position-loop gain of the traverse servo";
        /// Rate-loop gain of the traverse servo: angular acceleration per rate
        /// error, 1/s.
        turret_rate_gain_1_s: PerSecond = 40.0, Between(0.001, 10000.0), "Rate-loop gain of the traverse servo";
    }
}

impl GunParams {
    /// Checks the round and every parameter against its declared range.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.ammunition.validate()?;
        check_specs(Self::SPECS, self)
    }
}

/// The recoil force on the hull in body axes and where it acts: the
/// F_recoil cos(phi), F_recoil sin(phi) terms of eqs. 14, 16 and 17, with
/// the signs corrected to push opposite to the barrel, and the trunnion
/// c_fire behind and above the centre of gravity.
#[derive(Clone, Copy, Debug)]
pub struct RecoilOnHull {
    /// Body-axis components of the force, N.
    pub force_x_n: f64,
    pub force_y_n: f64,
    /// Position of the trunnion from the centre of gravity: x (+ forward)
    /// and the height above the sprung centre of gravity, m.
    pub trunnion_x_m: f64,
    pub trunnion_dz_m: f64,
}

impl RecoilOnHull {
    /// The recoil force `force_n` of a turret at the angle whose sine and
    /// cosine are `(sin_turret, cos_turret)`, for a sprung centre of
    /// gravity `cg_height_m` above the ground.
    #[inline(always)]
    pub fn new(
        p: &GunParams,
        force_n: f64,
        (sin_turret, cos_turret): (f64, f64),
        cg_height_m: f64,
    ) -> Self {
        Self {
            force_x_n: -force_n * cos_turret,
            force_y_n: -force_n * sin_turret,
            trunnion_x_m: -p.trunnion_offset_m,
            trunnion_dz_m: p.trunnion_height_m - cg_height_m,
        }
    }

    /// The yaw moment about the centre of gravity, N m (eq. 17's c_fire term).
    #[inline(always)]
    pub fn yaw_moment_nm(&self) -> f64 {
        self.trunnion_x_m * self.force_y_n
    }
}

/// Traverse drive torque on the turret (its reaction acts on the hull), N m.
///
/// A cascaded servo: bearing error -> rate command (rate limited) -> torque
/// (torque limited). `bearing_error_rad` is wrapped to (-pi, pi] so the turret
/// takes the short way round.
#[inline]
pub fn turret_drive_torque_nm(
    p: &GunParams,
    bearing_error_rad: f64,
    turret_rate_rad_s: f64,
) -> f64 {
    let err = wrap_angle(bearing_error_rad);
    let rate_cmd =
        (p.turret_position_gain_1_s * err).clamp(-p.turret_max_rate_rad_s, p.turret_max_rate_rad_s);
    let torque = p.turret_inertia_kg_m2 * p.turret_rate_gain_1_s * (rate_cmd - turret_rate_rad_s);
    torque.clamp(-p.turret_max_torque_nm, p.turret_max_torque_nm)
}

/// Wraps an angle to (-pi, pi], rad.
#[inline]
pub fn wrap_angle(a: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    let w = a - two_pi * ((a + std::f64::consts::PI) / two_pi).floor();
    // floor() maps +pi to -pi; keep +pi so that the wrap is (-pi, pi].
    if w <= -std::f64::consts::PI {
        w + two_pi
    } else {
        w
    }
}

/// Firing logic: which shots are in progress, so that the recoil force over
/// any time interval is known exactly.
///
/// A shot starts when the trigger is held and the previous shot's functional
/// cycle has ended, so a rising edge fires at once (or when the cycle in
/// progress ends) and a held trigger fires a burst, one shot per t_FC.
#[derive(Clone, Debug, PartialEq)]
pub struct FiringState {
    /// Start time of the most recent shot, s; `f64::NEG_INFINITY` before the first.
    pub last_shot_start_s: f64,
    /// Shots fired since the start.
    pub shots_fired: u32,
}

impl Default for FiringState {
    fn default() -> Self {
        Self {
            last_shot_start_s: f64::NEG_INFINITY,
            shots_fired: 0,
        }
    }
}

impl FiringState {
    /// Fires the shots due in `[t_s, t_s + h_s)` and returns the recoil impulse
    /// delivered to the hull in that interval, N s: the exact integral of the
    /// rectangular pulses over the interval, wherever their edges fall.
    pub fn impulse_over_step_n_s(
        &mut self,
        ammo: &Ammunition,
        trigger: bool,
        t_s: f64,
        h_s: f64,
    ) -> f64 {
        let t_fc = ammo.cycle_time_s;
        let force = ammo.recoil_force_n();
        let t_end = t_s + h_s;
        let overlap = |start: f64| ((start + t_fc).min(t_end) - start.max(t_s)).max(0.0);
        let mut impulse = force * overlap(self.last_shot_start_s);
        if trigger {
            // A cycle that ends within rounding of the step's end (the clock
            // is a sum of steps, a burst's starts a sum of cycles) starts its
            // shot in the next step, at that step's start: the count then
            // changes in the step where the shot begins, and the force loses
            // at most F times this tolerance here.
            let tolerance_s = (1e-6 * h_s).max(64.0 * f64::EPSILON * t_end.abs());
            // Bounded: at most h / t_FC + 1 shots start in one step.
            let mut next = (self.last_shot_start_s + t_fc).max(t_s);
            while next < t_end - tolerance_s {
                self.last_shot_start_s = next;
                self.shots_fired = self.shots_fired.saturating_add(1);
                impulse += force * overlap(next);
                next += t_fc;
            }
        }
        impulse
    }
}
