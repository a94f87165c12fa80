//! Parameters of the steering system (paper Table 3, the companion paper
//! and documented choices) and their validation: each field's unit, default
//! and accepted range are declared once in the `param_struct!` entry;
//! `validate` adds the conditions across parameters.

use super::equations::{universal_joint, universal_joint_inverse};
use crate::model::params::{check_specs, param_struct, Expected, ParamError};

/// Where the ROS2 substeps of one [`super::Steering::advance`] take the
/// matrix W of (I - gamma h W) k = b.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum SteeringJacobian {
    /// The Jacobian at the start of the advance, one factorisation for all
    /// its substeps: ROS2 is a W-method, of order 2 with any W, and W moves
    /// little over one 1 ms vehicle step (docs/steering.md states the change
    /// against [`SteeringJacobian::PerSubstep`] on the paper's cases).
    #[default]
    PerAdvance,
    /// The Jacobian at the start of every substep, a factorisation each:
    /// the method as first written, for accuracy checks.
    PerSubstep,
}

param_struct! {
    /// Parameters of the steering system.
    ///
    /// Sources: "T3" = paper Table 3; "CP" = companion paper (Int. J. Vehicular
    /// Technology 2016, art. 2175204) (see `docs/steering.md`);
    /// "choice" = not published, chosen for a 4.4 t 4x4 vehicle, see
    /// `docs/steering.md`.
    #[derive(Clone, Debug, PartialEq)]
    pub struct SteeringParams in "steering", specs steering_param {
        plain {
            /// Where the ROS2 substeps take their Jacobian (not an FMU
            /// parameter: the FMU always runs the default).
            jacobian: SteeringJacobian = SteeringJacobian::PerAdvance
        }
        // ---- Table 3 ----
        steering_wheel_inertia_kg_m2: KilogramMetreSquared = 0.035, Between(0.0001, 10.0),
            "Steering-wheel moment of inertia, kg m^2 (T3, first I_sc). In the dynamics in hands-off mode (steering.hands_off = 1); with the wheel angle held it is the driver's.";
        steering_wheel_damping_nms_rad: NewtonMetreSecondPerRadian = 0.36, Between(0.0, 100.0),
            "Steering-wheel viscous damping, N m s/rad (T3, first B_sc). In the dynamics in hands-off mode.";
        hands_off: One = 0.0, Between(0.0, 1.0),
            "Steering input mode: 0 = the driver holds the steering-wheel angle (input steering_wheel_angle), 1 = hands-off: the steering wheel is free and the driver's hand torque (input steering_wheel_torque) acts on it";
        column_inertia_kg_m2: KilogramMetreSquared = 0.055, Between(0.0001, 10.0),
            "Steering-column moment of inertia I_sc, kg m^2 (T3, second I_sc).";
        column_damping_nms_rad: NewtonMetreSecondPerRadian = 0.26, Between(0.0, 100.0),
            "Steering-column viscous damping B_sc, N m s/rad (T3, second B_sc).";
        column_stiffness_nm_rad: NewtonMetrePerRadian = 42_000.0, Between(10.0, 10000000.0),
            "Steering-column rotational stiffness K_sc between wheel and column, N m/rad (T3).";
        torsion_bar_stiffness_nm_rad: NewtonMetrePerRadian = 35_000.0, Between(10.0, 10000000.0),
            "Torsion-bar rotational stiffness K_tr of the rotary valve, N m/rad (T3).";
        torsion_bar_damping_nms_rad: NewtonMetreSecondPerRadian = 0.0, NonNegative,
            "Viscous damping across the torsion bar (oil film between the valve spool and sleeve), N m s/rad (choice: 0, optional; it does not improve the stability of the servo loop).";
        pump_flow_m3_s: CubicMetrePerSecond = 0.0002, Between(0.0, 0.01),
            "Pump flow rate Q_s, m^3/s (T3). Zero disables the assist.";
        piston_area_m2: SquareMetre = 0.005, Between(1e-05, 0.1),
            "Piston area A_p, m^2 (T3).";
        cylinder_length_m: Metre = 0.15, Between(0.125, 2.0),
            "Cylinder length L, m (T3); each chamber is A_p (L/2 +- kappa y_L) long.";
        fluid_density_kg_m3: KilogramPerCubicMetre = 825.0, Between(100.0, 2000.0),
            "Fluid density rho, kg/m^3 (T3).";
        supply_volume_m3: CubicMetre = 8.2e-5, Between(1e-07, 0.01),
            "Fluid volume on the supply side V_s, m^3 (T3).";
        bulk_modulus_pa: Pascal = 7.5e8, Between(10000000.0, 10000000000.0),
            "Effective fluid bulk modulus beta_f, Pa (T3).";
        linkage_friction_n: Newton = 0.5, Between(0.0, 10000.0),
            "Coulomb friction of the steering linkage C_SL, N (T3).";
        linkage_stiffness_nm_rad: NewtonMetrePerRadian = 15_500.0, Between(10.0, 100000000.0),
            "Steering-linkage rotational stiffness K_SL between the linkage and each road wheel, N m/rad (T3). Eq. 34-35 are written per wheel (I_fi,j), so the one road-wheel coordinate of both wheels sees 2 K_SL.";
        valve_nominal_area_m2: SquareMetre = 2.5e-6, Between(3e-08, 0.001),
            "Metering-orifice area of the centred valve A_1 = A_2 = A_0, m^2 (T3: 2.5 mm^2).";
        // ---- companion paper ----
        sector_gear_ratio: One = 0.5, Between(0.01, 10.0),
            "Sector-gear ratio eta_sg (-), torque ratio of the sector stage (CP: 0.5).";
        forward_efficiency: One = 0.985, Between(0.3, 1.0),
            "Forward (gear drives linkage) efficiency eta_f (-) (CP: 0.985).";
        backward_efficiency: One = 0.985, Between(0.3, 1.0),
            "Backward (linkage drives gear) efficiency eta_B (-) (CP: 0.985).";
        universal_joint_angle_rad: Radian = 20f64.to_radians(), Between(0.0, 1.0),
            "Universal-joint angle phi, rad (CP: 20 deg).";
        steering_arm_m: Metre = 0.2, Between(0.01, 0.24),
            "Steering arm l = linkage ratio N_M, m/rad: linkage travel per road-wheel radian (CP: steering arm 0.2 m).";
        discharge_coefficient: One = 0.6, Between(0.01, 1.0),
            "Orifice discharge coefficient C_do (-) (CP: 0.6).";
        return_pressure_pa: Pascal = 0.0, Finite,
            "Return (tank) pressure P_o, Pa gauge (CP: 0 bar).";
        // ---- choices ----
        worm_gear_ratio: One = 47.0, Between(1.0, 500.0),
            "Worm-stage ratio N_w (-) (choice: 47). The total gear torque ratio is G = N_w eta_sg = 23.5; with R_PA = N_M the overall ratio is 22.1:1.";
        pitman_arm_radius_m: Metre = 0.2, Between(0.01, 2.0),
            "Pitman-arm radius R_PA, m (choice: 0.2 m; +-35 deg arm swing at lock).";
        cylinder_lever_ratio: One = 0.5, Between(0.01, 0.6),
            "Cylinder lever ratio kappa (-): piston travel per linkage travel, the cylinder acting on the Pitman arm at kappa R_PA = 0.1 m (choice: 0.5, so that the lock travel fits the 0.15 m cylinder).";
        linkage_mass_kg: Kilogram = 20.0, Between(0.1, 1000.0),
            "Steering-linkage mass M_L (drag link, Pitman arm, piston), kg (choice: 20).";
        linkage_damping_ns_m: NewtonSecondPerMetre = 1e4, Between(0.0, 10000000.0),
            "Steering-linkage viscous damping B_L (cylinder seals, joints), N s/m (choice: 1e4; the linearised model is stable for about 5e3..1.5e4).";
        linkage_friction_speed_m_s: MetrePerSecond = 1e-3, Positive,
            "Velocity scale of the tanh-smoothed linkage friction, m/s (choice: 1e-3).";
        column_friction_nm: NewtonMetre = 0.3, Between(0.0, 100.0),
            "Coulomb friction of the column / universal joint F_C, N m (choice: 0.3).";
        column_friction_rate_rad_s: RadianPerSecond = 0.02, Positive,
            "Rate scale of the tanh-smoothed column friction, rad/s (choice: 0.02).";
        road_wheel_inertia_kg_m2: KilogramMetreSquared = 10.0, Between(0.01, 1000.0),
            "Steer inertia of both front road wheels about their kingpins, kg m^2 (choice: 10, two 50 kg wheels of 0.47 m radius with hubs).";
        road_wheel_damping_nms_rad: NewtonMetreSecondPerRadian = 250.0, Between(0.0, 1000000.0),
            "Steer damping of both road wheels B_fw (bushings), N m s/rad (choice: 250).";
        road_wheel_friction_nm: NewtonMetre = 40.0, Between(0.0, 10000.0),
            "Kingpin Coulomb friction of both road wheels C_fw, N m (choice: 40).";
        road_wheel_friction_rate_rad_s: RadianPerSecond = 0.01, Positive,
            "Rate scale of the tanh-smoothed kingpin friction, rad/s (choice: 0.01).";
        efficiency_power_scale_w: Watt = 1.0, Positive,
            "Power scale of the forward/backward efficiency blend, W (choice: 1).";
        valve_closing_twist_rad: Radian = 6e-3, Positive,
            "Torsion-bar twist that closes a metering edge (A = A_min), rad (choice: 6e-3 rad, i.e. a torsion-bar torque K_tr * twist = 210 N m; smaller values make the servo loop unstable, see docs).";
        valve_min_area_m2: SquareMetre = 0.02e-6, NonNegative,
            "Residual (leakage) area of a closed metering edge A_min, m^2 (choice: 0.02 mm^2).";
        orifice_transition_pa: Pascal = 1e4, Positive,
            "Laminar-turbulent transition pressure of the orifice law, Pa (choice: 1e4).";
        chamber_dead_volume_m3: CubicMetre = 2.5e-5, Positive,
            "Dead (hose) volume of each cylinder chamber, m^3 (choice: 2.5e-5).";
        relief_pressure_pa: Pascal = 1e7, Between(100000.0, 100000000.0),
            "Pump relief-valve cracking pressure above P_o, Pa (choice: 100 bar).";
        relief_gain_m3_s_pa: CubicMetrePerSecondPascal = 1e-9, Positive,
            "Relief-valve flow gain, m^3/(s Pa) (choice: 1e-9: full pump flow at +2 bar).";
        relief_band_pa: Pascal = 1e5, Positive,
            "Width of the C1 smoothing of the relief-valve opening, Pa (choice: 1e5).";
        check_valve_gain_m3_s_pa: CubicMetrePerSecondPascal = 2.5e-8, Positive,
            "Anti-cavitation (make-up) check valves from the tank into the supply line and each chamber: flow gain, m^3/(s Pa) (choice: 2.5e-8).";
        check_valve_cracking_pa: Pascal = 5e4, NonNegative,
            "Depression below P_o at which the check valves open, Pa (choice: 5e4).";
        check_valve_band_pa: Pascal = 2e4, Positive,
            "Width of the C1 smoothing of the check-valve opening, Pa (choice: 2e4).";
        lock_angle_rad: Radian = 35f64.to_radians(), Between(1e-3, 0.74),
            "Road-wheel full lock delta_lock, rad (choice: 35 deg). The gear stop is at y_L = N_M delta_lock.";
        steering_wheel_overtravel_rad: Radian = 0.05, NonNegative,
            "Steering-wheel travel accepted beyond the kinematic lock before the input is clamped, rad (choice: 0.05).";
        gear_stop_stiffness_n_m: NewtonPerMetre = 1e9, Positive,
            "Gear end-stop stiffness on the linkage, N/m (choice: 1e9).";
        gear_stop_band_m: Metre = 5e-4, Positive,
            "Gear end-stop C1 smoothing width, m (choice: 5e-4).";
        wheel_stop_margin_rad: Radian = 3f64.to_radians(), NonNegative,
            "Axle (knuckle) stop beyond delta_lock, rad (choice: 3 deg).";
        wheel_stop_stiffness_nm_rad: NewtonMetrePerRadian = 1e6, Positive,
            "Axle-stop stiffness, N m/rad (choice: 1e6).";
        wheel_stop_band_rad: Radian = 5e-3, Positive,
            "Axle-stop C1 smoothing width, rad (choice: 5e-3).";
        max_substep_s: Second = 2.5e-4, Between(1e-6, 2e-3),
            "Largest internal integration step of the steering in the split integrator (an option of the native model only; the default coupled integrator takes one ROS2 step per vehicle step, stage by stage with the vehicle, and uses this only in its fallback), s (choice: 2.5e-4, i.e. four ROS2 steps per 1 ms vehicle step, for the 1 % step-response convergence with the two wheels' K_SL in parallel; 5e-4 halves the steering's cost and moves the paper's cases by at most 1e-2 of each signal's peak, 1e-3 by at most 5e-2, most in the slip ratio of a wheel landing after lift-off).";
    }
}

impl SteeringParams {
    /// Stiffness between the linkage and the road-wheel coordinate, which
    /// stands for both front wheels: the two K_SL in parallel, N m/rad.
    pub fn wheel_pair_stiffness_nm_rad(&self) -> f64 {
        2.0 * self.linkage_stiffness_nm_rad
    }

    /// Checks every parameter against its declared range, then the
    /// conditions across parameters.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_specs(Self::SPECS, self)?;
        if self.valve_min_area_m2 >= self.valve_nominal_area_m2 {
            return Err(ParamError {
                name: "steering.valve_min_area_m2",
                value: self.valve_min_area_m2,
                expected: Expected::Condition("an area below steering.valve_nominal_area_m2"),
            });
        }
        if self.cylinder_lever_ratio * self.steering_arm_m * self.lock_angle_rad
            >= 0.5 * self.cylinder_length_m
        {
            return Err(ParamError {
                name: "steering.lock_angle_rad",
                value: self.lock_angle_rad,
                expected: Expected::Condition(
                    "a lock whose piston travel kappa*N_M*lock fits in half the cylinder",
                ),
            });
        }
        Ok(())
    }

    /// Total gear torque ratio G = N_w eta_sg (worm turns per sector turn).
    pub fn gear_ratio(&self) -> f64 {
        self.worm_gear_ratio * self.sector_gear_ratio
    }

    /// Worm angle per linkage travel n = G / R_PA, rad/m.
    pub fn worm_rad_per_m(&self) -> f64 {
        self.gear_ratio() / self.pitman_arm_radius_m
    }

    /// Overall steering ratio at centre, steering-wheel angle / road-wheel
    /// angle in steady state with zero aligning moment (small angles):
    /// cos(phi) G N_M / R_PA.
    pub fn overall_ratio(&self) -> f64 {
        self.universal_joint_angle_rad.cos() * self.worm_rad_per_m() * self.steering_arm_m
    }

    /// Steady-state road-wheel angle with zero aligning moment for a held
    /// steering-wheel angle (exact kinematics including the universal joint,
    /// without the input clamp at lock), rad.
    pub fn kinematic_road_wheel_angle_rad(&self, steering_wheel_angle_rad: f64) -> f64 {
        let (theta_k, _, _) = universal_joint(
            self.universal_joint_angle_rad.cos(),
            steering_wheel_angle_rad,
        );
        theta_k / (self.worm_rad_per_m() * self.steering_arm_m)
    }

    /// Whether the ROS2 substeps of one advance share the Jacobian of its
    /// first substep.
    pub fn shares_jacobian(&self) -> bool {
        self.jacobian == SteeringJacobian::PerAdvance
    }

    /// Whether the steering wheel is free with the driver's hand torque on
    /// it (hands-off mode), rather than held at the input angle.
    pub fn is_hands_off(&self) -> bool {
        self.hands_off >= 0.5
    }

    /// Steering-wheel angle at which the unloaded linkage reaches the gear stop, rad.
    pub fn lock_steering_wheel_angle_rad(&self) -> f64 {
        let theta_k = self.worm_rad_per_m() * self.steering_arm_m * self.lock_angle_rad;
        universal_joint_inverse(self.universal_joint_angle_rad.cos(), theta_k)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_plausible() {
        let p = SteeringParams::default();
        p.validate().unwrap();
        let ratio = p.overall_ratio();
        assert!((20.0..=25.0).contains(&ratio), "overall ratio {ratio}");
        let lock = p.lock_steering_wheel_angle_rad();
        assert!(
            lock.is_finite() && lock > 10.0 && lock < 20.0,
            "lock {lock}"
        );
        // kinematic road-wheel angle at the lock input is the lock angle
        let d = p.kinematic_road_wheel_angle_rad(lock);
        assert!((d - p.lock_angle_rad).abs() < 1e-12);
    }

    #[test]
    fn validate_rejects_bad_values_by_name() {
        let base = SteeringParams::default();
        type Setter = fn(&mut SteeringParams, f64);
        let cases: [(&str, Setter); 8] = [
            ("steering.torsion_bar_stiffness_nm_rad", |p, v| {
                p.torsion_bar_stiffness_nm_rad = v
            }),
            ("steering.column_stiffness_nm_rad", |p, v| {
                p.column_stiffness_nm_rad = v
            }),
            ("steering.pump_flow_m3_s", |p, v| p.pump_flow_m3_s = v),
            ("steering.valve_nominal_area_m2", |p, v| {
                p.valve_nominal_area_m2 = v
            }),
            ("steering.linkage_mass_kg", |p, v| p.linkage_mass_kg = v),
            ("steering.forward_efficiency", |p, v| {
                p.forward_efficiency = v
            }),
            ("steering.bulk_modulus_pa", |p, v| p.bulk_modulus_pa = v),
            ("steering.road_wheel_friction_nm", |p, v| {
                p.road_wheel_friction_nm = v
            }),
        ];
        for (name, set) in cases {
            for bad in [f64::NAN, -1.0, f64::INFINITY] {
                let mut p = base.clone();
                set(&mut p, bad);
                let e = p.validate().unwrap_err();
                assert_eq!(e.name, name);
            }
        }
        let mut p = base.clone();
        p.lock_angle_rad = 1.0; // piston travel would exceed the cylinder
        assert_eq!(p.validate().unwrap_err().name, "steering.lock_angle_rad");
        let mut p = base.clone();
        p.forward_efficiency = 1.2;
        assert_eq!(
            p.validate().unwrap_err().name,
            "steering.forward_efficiency"
        );
        let mut p = base;
        p.valve_min_area_m2 = 3e-6;
        assert_eq!(p.validate().unwrap_err().name, "steering.valve_min_area_m2");
    }
}
