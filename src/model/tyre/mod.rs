//! Magic Formula tyre, paper eqs. 6-13, with the 1987 coefficient set of
//! Bakker, Nyborg and Pacejka (SAE 870421) as tabulated by Wong (the paper's
//! reference \[11\]).
//!
//! Units inside the formula are those of the fitted set: normal load in kN,
//! slip angle in degrees, longitudinal slip in percent, forces in N, moment
//! in N m. The public API takes SI values and returns ISO 8855 signs.
//!
//! Camber is zero on this vehicle, so the shifts of eq. 7 vanish
//! (S_h = a9 gamma = 0, S_v = (a10 Fz^2 + a11 Fz) gamma = 0); the
//! coefficients a9-a11 are kept for completeness.
//!
//! The set was fitted to a passenger-car tyre at 2-8 kN; this vehicle's
//! tyres carry 7-14 kN statically. The set is carried to the larger tyre by
//! a nominal-load scaling (Pacejka's similarity idea, the lambda_Fz0 user
//! factor of his later Magic Formula versions): the vehicle's tyre at load
//! Fz gives lambda times the 1987 tyre's force at load Fz / lambda, with
//! lambda the ratio of the two tyres' rated loads, so friction coefficient
//! and curve shape are kept at the same relative load. A cornering-stiffness
//! scale sets the truck tyre's cornering coefficient, and a length scale its
//! pneumatic trail. `TyreParams::sae_870421()` is the unscaled 1987 set.
//!
//! Two formulas, side by side and independent: [`reference`](mod@reference) (the
//! formula as written, with libm and Newton's method for the peak slips:
//! the accuracy oracle) and [`fast`] (the same formula in four lanes with
//! the polynomial kernels of `fastmath` and tabulated peak slips: what the
//! model steps with). Here: the coefficient sets and parameters, the
//! per-load factors and the forces' types shared by both.

pub mod fast;
pub mod reference;

pub use fast::{Tyre, TyreForces4, TyreLoads4};
pub use reference::{tyre_forces, tyre_forces_on, MagicFormulaFactors};

use reference::reference_factors;

use crate::model::params::{check_specs, param_struct, Expected, ParamError};

/// Coefficients of one Magic Formula channel: D = x1 Fz^2 + x2 Fz,
/// E = x6 Fz^2 + x7 Fz + x8, and BCD from x3-x5 (eq. 12 or 13).
#[derive(Clone, Debug, PartialEq)]
pub struct MagicFormulaCoefficients {
    /// a1..a11 (a9..a11 are camber terms, unused at zero camber).
    pub a: [f64; 11],
    /// Shape factor C (eq. 9 text: 1.30 lateral, 1.65 longitudinal, 2.40 aligning).
    pub shape_c: f64,
}

param_struct! {
    /// Magic Formula coefficient sets and the scales applied to them.
    #[derive(Clone, Debug, PartialEq)]
    pub struct TyreParams in "tyre", specs tyre_param {
        plain {
            /// Lateral force set (eq. 12 stiffness), C = 1.30.
            lateral: MagicFormulaCoefficients = MagicFormulaCoefficients {
                a: [
                    -22.1, 1011.0, 1078.0, 1.82, 0.208, 0.000, -0.354, 0.707, 0.028, 0.000, 14.8,
                ],
                shape_c: 1.30,
            },
            /// Longitudinal force set (eq. 13 stiffness), C = 1.65.
            longitudinal: MagicFormulaCoefficients = MagicFormulaCoefficients {
                a: [
                    -21.3, 1144.0, 49.6, 226.0, 0.069, -0.006, 0.056, 0.486, 0.0, 0.0, 0.0,
                ],
                shape_c: 1.65,
            },
            /// Aligning moment set (eq. 13 stiffness), C = 2.40.
            aligning: MagicFormulaCoefficients = MagicFormulaCoefficients {
                a: [
                    -2.72, -2.28, -1.86, -2.73, 0.110, -0.070, 0.643, -4.04, 0.015, -0.066, 0.945,
                ],
                shape_c: 2.40,
            },
        }
        /// Road friction scale factor mu on the peak factors D (1 = the dry
        /// asphalt of the fitted set). The slip stiffness BCD is kept.
        road_friction: One = 1.0, Between(0.05, 1.5),
            "Road friction scale factor mu on the tyres' peak forces (1 = the dry asphalt of the tyre data)";
        /// Rated load of the vehicle's tyre, N: the load at which it behaves as
        /// the 1987 tyre at its reference load (see `reference_load_kn`).
        /// Default 14 500 N, the front wheels' static load (a tyre is sized for
        /// its most loaded wheel).
        rated_load_n: Newton = 14_500.0, Between(100.0, 1e6),
            "Rated load of the vehicle's tyre: the load-scaling reference (not in the paper: the front wheels' static load)";
        /// Load of the 1987 tyre that corresponds to the rated load, kN.
        /// Default: half the load at which the set's cornering stiffness peaks
        /// (5.61 kN), because Magic Formula tyres have their peak cornering
        /// stiffness near twice the rated load (Pacejka's p_Ky2 of about 2).
        /// With it the cornering stiffness rises with load up to twice the
        /// rated load.
        reference_load_kn: Kilonewton = 2.805, Between(0.1, 20.0),
            "Load of the 1987 tyre that corresponds to the rated load (half the load of its peak cornering stiffness)";
        /// Scale on the lateral and aligning slip stiffness (Pacejka's
        /// lambda_Ky), -. Default 0.476: a cornering coefficient of 0.15 per
        /// degree at the rated load, the typical radial-tyre value (Gillespie,
        /// Fundamentals of Vehicle Dynamics, ch. 10: 11-19 % of the load per
        /// degree, about 15 %), where the load-scaled 1987 set alone gives 0.315.
        cornering_stiffness_scale: One = 0.476, Between(0.05, 20.0),
            "Scale on the cornering stiffness (lambda_Ky: 0.15 per degree at the rated load, Gillespie's radial tyre)";
        /// Scale on the aligning moment's length (the pneumatic trail), -.
        /// Default 1.5: contact length grows with tyre size; 0.47 m rolling
        /// radius against about 0.31 m for the passenger-car tyre of the set.
        trail_scale: One = 1.5, Between(0.05, 20.0),
            "Scale on the pneumatic trail (tyre size: 0.47 m against the passenger-car tyre's 0.31 m)";
        /// Load of the 1987 tyre above which its coefficients are frozen and
        /// the forces grow linearly with load, kN: the top of the set's fitted
        /// range. With the default scaling it lies at 2.9 times the rated load.
        max_fit_load_kn: Kilonewton = 8.0, Positive,
            "Load of the 1987 tyre above which its coefficients are frozen (top of the fitted range)";
        /// The tyre's own peak-friction scale on the lateral force and the
        /// aligning moment (Pacejka's lambda_muy), -; 1 keeps the 1987
        /// set's friction. The engineering vehicle's fit to its tyre's data
        /// sets it (docs/model.md, "Vehicles").
        lateral_friction_scale: One = 1.0, Between(0.05, 2.0),
            "Peak lateral friction scale of the tyre (lambda_muy; 1 = the 1987 set's, the paper vehicle)";
        /// The tyre's own peak-friction scale on the longitudinal force
        /// (lambda_mux), -.
        longitudinal_friction_scale: One = 1.0, Between(0.05, 2.0),
            "Peak longitudinal friction scale of the tyre (lambda_mux; 1 = the 1987 set's, the paper vehicle)";
        /// Scale on the longitudinal slip stiffness (lambda_Kx), -.
        longitudinal_stiffness_scale: One = 1.0, Between(0.05, 20.0),
            "Scale on the longitudinal slip stiffness (lambda_Kx; 1 = the 1987 set's, the paper vehicle)";
        /// Lateral relaxation length at the rated load, m: the distance the
        /// wheel rolls while the lateral force builds to 63 % of a slip-angle
        /// step (Pacejka 2006, sec. 7.2); it follows the load as the
        /// cornering stiffness does. 0 = no lag (the paper's tyre).
        lateral_relaxation_length_m: Metre = 0.0, Between(0.0, 5.0),
            "Lateral tyre relaxation length at the rated load, load-dependent as the cornering stiffness (0 = none, the paper)";
        /// Longitudinal relaxation length at the rated load, m; follows the
        /// load as the longitudinal slip stiffness does. 0 = no lag.
        longitudinal_relaxation_length_m: Metre = 0.0, Between(0.0, 5.0),
            "Longitudinal tyre relaxation length at the rated load, load-dependent as the slip stiffness (0 = none, the paper)";
    }
}

impl TyreParams {
    /// The 1987 set as published, without any scaling: the passenger-car
    /// tyre of SAE 870421 (the check values of Wong's table hold for it).
    pub fn sae_870421() -> Self {
        Self {
            rated_load_n: 1000.0,
            reference_load_kn: 1.0,
            cornering_stiffness_scale: 1.0,
            trail_scale: 1.0,
            max_fit_load_kn: 20.0,
            ..Self::default()
        }
    }

    /// Peak factor scale of the lateral force and aligning moment: road
    /// friction times the tyre's own (exactly the road friction at 1).
    pub fn mu_lateral(&self) -> f64 {
        self.road_friction * self.lateral_friction_scale
    }

    /// Peak factor scale of the longitudinal force.
    pub fn mu_longitudinal(&self) -> f64 {
        self.road_friction * self.longitudinal_friction_scale
    }

    /// The nominal-load ratio lambda of the vehicle's tyre to the 1987 tyre, -.
    pub fn load_scale(&self) -> f64 {
        self.rated_load_n * 1e-3 / self.reference_load_kn
    }

    /// Checks the declared ranges, then that every coefficient is finite
    /// and every shape factor positive.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_specs(Self::SPECS, self)?;
        for (name, set) in [
            ("tyre.lateral", &self.lateral),
            ("tyre.longitudinal", &self.longitudinal),
            ("tyre.aligning", &self.aligning),
        ] {
            let fails = |value: f64, expected: &'static str| ParamError {
                name,
                value,
                expected: Expected::Condition(expected),
            };
            if !(set.shape_c.is_finite() && set.shape_c > 0.0) {
                return Err(fails(set.shape_c, "a shape factor C > 0"));
            }
            if let Some(&a) = set.a.iter().find(|a| !a.is_finite()) {
                return Err(fails(a, "finite coefficients a1..a11"));
            }
        }
        Ok(())
    }
}

/// Which stiffness law of the paper a channel uses.
#[derive(Clone, Copy)]
enum Stiffness {
    /// eq. 12: BCD = a3 sin(a4 atan(a5 Fz)).
    Lateral,
    /// eq. 13: BCD = (a3 Fz^2 + a4 Fz) exp(-a5 Fz).
    Exponential,
}

/// Forces and moment of one tyre in its wheel frame (ISO 8855 signs): x along
/// the wheel heading, y to its left, z up.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TyreForces {
    /// Longitudinal force, N (+ = driving).
    pub fx_n: f64,
    /// Lateral force, N (opposes the sideways sliding).
    pub fy_n: f64,
    /// Aligning moment about z, N m (turns the wheel towards its velocity).
    pub mz_nm: f64,
}

/// set's units (N, N m; slip in deg and %), the load scaling applied: D and
/// BCD are those of the vehicle's tyre, for tests and documentation.
pub fn factors(p: &TyreParams, fz_n: f64) -> [MagicFormulaFactors; 3] {
    let fz_kn_raw = fz_n * 1e-3;
    let fz_kn = (fz_kn_raw / p.load_scale()).min(p.max_fit_load_kn);
    let scale = if fz_kn > 0.0 { fz_kn_raw / fz_kn } else { 1.0 };
    let mut f = reference_factors(p, fz_kn, 1.0);
    for (i, x) in f.iter_mut().enumerate() {
        x.d *= if i == 2 { scale * p.trail_scale } else { scale };
    }
    f
}

/// Cornering stiffness of the vehicle's tyre at a load, N/rad: the slope of
/// the lateral force at zero slip.
pub fn cornering_stiffness_n_rad(p: &TyreParams, fz_n: f64) -> f64 {
    if fz_n.is_nan() || fz_n <= 0.0 {
        return 0.0;
    }
    let [lat, ..] = factors(p, fz_n);
    lat.b * lat.c * lat.d * (180.0 / std::f64::consts::PI)
}

/// Longitudinal slip stiffness of the vehicle's tyre at a load, N per unit
/// slip ratio: the slope of the longitudinal force at zero slip.
pub fn longitudinal_stiffness_n(p: &TyreParams, fz_n: f64) -> f64 {
    slip_stiffness(p, fz_n).1 * 100.0
}

/// Cornering stiffness, N/deg, and longitudinal slip stiffness, N/%, at a
/// load by the reference formula: the units of
/// [`TyreLoads4::slip_stiffness4`], what the relaxation lengths follow.
pub fn slip_stiffness(p: &TyreParams, fz_n: f64) -> (f64, f64) {
    if fz_n.is_nan() || fz_n <= 0.0 {
        return (0.0, 0.0);
    }
    let [lat, lon, _] = factors(p, fz_n);
    (lat.b * lat.c * lat.d, lon.b * lon.c * lon.d)
}
