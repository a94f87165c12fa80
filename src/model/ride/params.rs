//! The ride parameters (one `param_struct!` entry each) and the static
//! geometry and loads derived from them.

use crate::model::params::{check_specs, param_struct, Expected, ParamError};
use crate::model::GRAVITY_M_S2;

param_struct! {
    /// Ride parameters: Table 1, plus the centre-of-gravity height the paper omits.
    #[derive(Clone, Debug, PartialEq)]
    pub struct RideParams in "ride", specs ride_param {
        plain {}
        /// Sprung (body) mass m_b, kg (Table 1: 4 210 kg).
        sprung_mass_kg: Kilogram = 4210.0, Between(100.0, 20000.0),
            "Sprung (body) mass m_b (Table 1)";
        /// Mass of each wheel, kg (Table 1: 50 kg).
        wheel_mass_kg: Kilogram = 50.0, Between(10.0, 1000.0), "Mass of each wheel (Table 1)";
        /// Roll inertia of the sprung mass about x, kg m^2 (Table 1 "Roll Inertia", 4 300).
        roll_inertia_kg_m2: KilogramMetreSquared = 4300.0, Between(500.0, 1e6),
            "Roll inertia of the sprung body (Table 1, 'Roll Inertia')";
        /// Pitch inertia of the sprung mass about y, kg m^2 (Table 1 "Pitch Inertia", 5 000).
        pitch_inertia_kg_m2: KilogramMetreSquared = 5000.0, Between(1000.0, 1e6),
            "Pitch inertia of the sprung body (Table 1, 'Pitch Inertia')";
        /// Distance from the centre of gravity to the front axle l_f, m (Table 1: 1 070 mm).
        cg_to_front_axle_m: Metre = 1.070, Between(0.1, 10.0),
            "Distance l_f from the centre of gravity to the front axle (Table 1)";
        /// Distance from the centre of gravity to the rear axle l_r, m (Table 1: 2 230 mm).
        cg_to_rear_axle_m: Metre = 2.230, Between(0.1, 10.0),
            "Distance l_r from the centre of gravity to the rear axle (Table 1)";
        /// Track width t, m (Table 1 "vehicle width": 1 900 mm).
        track_width_m: Metre = 1.900, Between(0.8, 5.0), "Track width t (Table 1, 'vehicle width')";
        /// Vertical tyre stiffness K_t, N/m (Table 1: 100 000, printed "Nm").
        tyre_stiffness_n_m: NewtonPerMetre = 100_000.0, Between(15_000.0, 1e8),
            "Vertical tyre stiffness K_t (Table 1)";
        /// Suspension spring stiffness K_s, N/m (Table 1: 25 000, printed "Nm").
        suspension_stiffness_n_m: NewtonPerMetre = 25_000.0, Between(100.0, 1e8),
            "Suspension spring stiffness K_s (Table 1)";
        /// Suspension damping C_s, N s/m (Table 1: 8 000).
        suspension_damping_n_s_m: NewtonSecondPerMetre = 8_000.0, Between(10.0, 1e5),
            "Suspension damping C_s (Table 1)";
        /// Height of the sprung mass's centre of gravity above the ground, m.
        /// Not in the paper: see docs/model.md.
        cg_height_m: Metre = 1.0, Between(0.5, 3.5),
            "Height of the sprung mass's centre of gravity above the ground (not in the paper: a light 4x4 armoured hull, see the model documentation)";
        /// Height of the front roll centre above the ground, m: where the front
        /// suspension links pass the tyres' lateral force to the body. Not in
        /// the paper: see docs/model.md.
        roll_centre_height_front_m: Metre = 0.45, Between(0.0, 0.9),
            "Height of the front roll centre (not in the paper: a beam axle's lateral link near hub height)";
        /// Height of the rear roll centre above the ground, m.
        roll_centre_height_rear_m: Metre = 0.45, Between(0.0, 0.9),
            "Height of the rear roll centre (not in the paper: a beam axle's lateral link near hub height)";
        /// Anti-roll bar stiffness of the front axle, N m/rad of body roll
        /// relative to the axle. Not in the paper: see docs/model.md.
        anti_roll_front_nm_rad: NewtonMetrePerRadian = 250_000.0, Between(0.0, 1e8),
            "Anti-roll bar stiffness of the front axle (not in the paper: 4.1 deg/g suspension roll, 70 % of the load transfer at the front)";
        /// Anti-roll bar stiffness of the rear axle, N m/rad.
        anti_roll_rear_nm_rad: NewtonMetrePerRadian = 0.0, Between(0.0, 1e8),
            "Anti-roll bar stiffness of the rear axle (not in the paper: none, see the model documentation)";
    }
}

impl RideParams {
    /// Checks every parameter against its declared range, then the
    /// conditions across them.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_specs(Self::SPECS, self)?;
        for (name, h) in [
            (
                ride_param::roll_centre_height_front_m.path,
                self.roll_centre_height_front_m,
            ),
            (
                ride_param::roll_centre_height_rear_m.path,
                self.roll_centre_height_rear_m,
            ),
        ] {
            if h >= self.cg_height_m {
                return Err(ParamError {
                    name,
                    value: h,
                    expected: Expected::Condition(
                        "a roll centre below the centre of gravity (ride.cg_height_m)",
                    ),
                });
            }
        }
        // The gravity moments must not overcome the roll stiffness of
        // suspension and tyres in series: the vehicle would fall over
        // standing still.
        let k = self.net_roll_stiffness_nm_rad();
        if k.is_nan() || k <= 0.0 {
            return Err(ParamError {
                name: ride_param::anti_roll_front_nm_rad.path,
                value: self.anti_roll_front_nm_rad,
                expected: Expected::Condition(
                    "suspension, anti-roll bars and tyres stiff enough in roll to carry the gravity moment of the sprung mass",
                ),
            });
        }
        Ok(())
    }

    /// Total vehicle mass (body and four wheels), kg.
    pub fn total_mass_kg(&self) -> f64 {
        self.sprung_mass_kg + 4.0 * self.wheel_mass_kg
    }

    /// Height above the road of the whole vehicle's centre of gravity at
    /// rest (the body's at `cg_height_m`, the four wheels' at their hubs,
    /// `tyre_radius_m` up), m.
    pub fn whole_cg_height_m(&self, tyre_radius_m: f64) -> f64 {
        (self.sprung_mass_kg * self.cg_height_m + 4.0 * self.wheel_mass_kg * tyre_radius_m)
            / self.total_mass_kg()
    }

    pub fn wheelbase_m(&self) -> f64 {
        self.cg_to_front_axle_m + self.cg_to_rear_axle_m
    }

    /// Roll centre heights [front, rear], m.
    pub fn roll_centre_heights_m(&self) -> [f64; 2] {
        [
            self.roll_centre_height_front_m,
            self.roll_centre_height_rear_m,
        ]
    }

    /// Height of the roll axis (the line through the two roll centres) under
    /// the centre of gravity, m.
    pub fn roll_axis_height_m(&self) -> f64 {
        (self.roll_centre_height_front_m * self.cg_to_rear_axle_m
            + self.roll_centre_height_rear_m * self.cg_to_front_axle_m)
            / self.wheelbase_m()
    }

    /// Height of the sprung centre of gravity above the roll axis, h', m.
    pub fn roll_arm_m(&self) -> f64 {
        self.cg_height_m - self.roll_axis_height_m()
    }

    /// Static sprung weight carried by each axle [front, rear], N.
    pub fn axle_sprung_weight_n(&self) -> [f64; 2] {
        let w = self.sprung_mass_kg * GRAVITY_M_S2 / self.wheelbase_m();
        [w * self.cg_to_rear_axle_m, w * self.cg_to_front_axle_m]
    }

    /// Static tyre load of one wheel on each axle [front, rear], N.
    pub fn static_wheel_load_n(&self) -> [f64; 2] {
        let [f, r] = self.axle_sprung_weight_n();
        let wheel = self.wheel_mass_kg * GRAVITY_M_S2;
        [0.5 * f + wheel, 0.5 * r + wheel]
    }

    /// Roll stiffness of each axle's suspension (springs and anti-roll bar)
    /// between body and axle [front, rear], N m/rad: K_s t^2 / 2 + k_bar.
    pub fn suspension_roll_stiffness_nm_rad(&self) -> [f64; 2] {
        let springs = 0.5 * self.suspension_stiffness_n_m * self.track_width_m.powi(2);
        [
            springs + self.anti_roll_front_nm_rad,
            springs + self.anti_roll_rear_nm_rad,
        ]
    }

    /// Roll stiffness of each axle's tyres between axle and road, N m/rad:
    /// K_t t^2 / 2.
    pub fn tyre_roll_stiffness_nm_rad(&self) -> f64 {
        0.5 * self.tyre_stiffness_n_m * self.track_width_m.powi(2)
    }
}
