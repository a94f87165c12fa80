//! The reference Magic Formula (eqs. 6-13): the formula as written, with
//! libm and Newton's method for the peak slips at every call. It is the
//! accuracy oracle of the fast formula (`fast.rs`, tests/tyre.rs), and
//! the tyre of the reference evaluation.

use super::{MagicFormulaCoefficients, Stiffness, TyreForces, TyreParams};

/// B, C, D, E of one channel at one normal load (eqs. 9-13).
#[derive(Clone, Copy, Debug)]
pub struct MagicFormulaFactors {
    pub b: f64,
    pub c: f64,
    pub d: f64,
    pub e: f64,
}

impl MagicFormulaFactors {
    pub(super) fn new(
        set: &MagicFormulaCoefficients,
        law: Stiffness,
        fz_kn: f64,
        mu: f64,
        stiffness_scale: f64,
    ) -> Self {
        let a = &set.a;
        let d = (a[0] * fz_kn * fz_kn + a[1] * fz_kn) * mu;
        let bcd = stiffness_scale
            * match law {
                Stiffness::Lateral => a[2] * (a[3] * (a[4] * fz_kn).atan()).sin(),
                Stiffness::Exponential => {
                    (a[2] * fz_kn * fz_kn + a[3] * fz_kn) * (-a[4] * fz_kn).exp()
                }
            };
        let e = a[5] * fz_kn * fz_kn + a[6] * fz_kn + a[7];
        let c = set.shape_c;
        // eq. 9; D = 0 only at zero load, where the force is zero anyway.
        let b = if d.abs() > 1e-12 { bcd / (c * d) } else { 0.0 };
        Self { b, c, d, e }
    }

    /// eq. 8 at zero shifts: y(x) = D sin(C atan(B x - E (B x - atan(B x)))).
    pub fn eval(&self, x: f64) -> f64 {
        let bx = self.b * x;
        self.d * (self.c * (bx - self.e * (bx - bx.atan())).atan()).sin()
    }

    /// Slip (in the channel's unit) at which |y| peaks: the root u of
    /// phi(u) = B x - E (B x - atan(B x)) = tan(pi / (2 C)) with u = B x.
    /// phi is increasing for E < 1 (phi' = 1 - E u^2 / (1 + u^2)), so Newton's
    /// method from u = tan(pi / 2C) converges in a few iterations.
    pub fn peak_slip(&self) -> f64 {
        let target = (std::f64::consts::PI / (2.0 * self.c)).tan();
        if self.b.abs() < 1e-12 {
            return f64::INFINITY;
        }
        peak_u(self.e, target) / self.b.abs()
    }
}

/// The root u of phi(u) = u - E (u - atan u) = target (infinite when the
/// curve has no peak: E >= 1 or C <= 1). phi is increasing for E < 1
/// (phi' = 1 - E u^2 / (1 + u^2)), so Newton's method from u = target
/// converges in a few iterations.
pub(super) fn peak_u(e: f64, target: f64) -> f64 {
    if !target.is_finite() || target <= 0.0 || e >= 1.0 {
        return f64::INFINITY;
    }
    let mut u = target;
    for _ in 0..12 {
        let phi = u - e * (u - u.atan()) - target;
        let dphi = 1.0 - e * u * u / (1.0 + u * u);
        let next = (u - phi / dphi).max(0.5 * u);
        if (next - u).abs() <= 1e-13 * u {
            u = next;
            break;
        }
        u = next;
    }
    u
}

/// Tyre forces for a normal load, a slip angle and a slip ratio.
///
/// * `slip_angle_rad`: angle of the contact patch's velocity from the wheel
///   heading, atan2(v_y, v_x) in the wheel frame (+ = sliding to the left).
/// * `slip_ratio`: (omega R - v_x) / |v_x| (+ = driving, -1 = locked).
///
/// Combined slip (both slips large) uses normalised slips: each slip is
/// divided by the slip at which its pure-slip curve peaks, the forces take
/// the magnitude of the pure curves at the combined normalised slip and the
/// direction of the normalised slip vector. This reduces exactly to the pure
/// Magic Formula when either slip is zero, leaves the linear range
/// uncoupled, and keeps the resultant inside the friction ellipse of the two
/// peak forces, the friction-ellipse concept of Wong (the paper's
/// reference \[11\]).
///
/// This is the reference evaluation (libm, Newton's peak slip at every
/// call); the model steps with [`Tyre::forces4`](super::Tyre::forces4), the same formula with the
/// fast kernels, within about 1e-15 of it (tests/tyre.rs).
pub fn tyre_forces(p: &TyreParams, fz_n: f64, slip_angle_rad: f64, slip_ratio: f64) -> TyreForces {
    tyre_forces_on(p, fz_n, slip_angle_rad, slip_ratio, 1.0)
}

/// [`tyre_forces`] on a road whose friction is `friction` times the tyre
/// data's: a scale on the peak factors D of the three channels (Pacejka's
/// lambda_mu), the slip stiffnesses BCD kept, so that the peak slips
/// scale with it (docs/model.md, "Ground").
pub fn tyre_forces_on(
    p: &TyreParams,
    fz_n: f64,
    slip_angle_rad: f64,
    slip_ratio: f64,
    friction: f64,
) -> TyreForces {
    if fz_n.is_nan() || fz_n <= 0.0 {
        return TyreForces::default();
    }
    // The 1987 tyre's load that corresponds to fz (similarity), capped at
    // the top of the fitted range; `load_scale` carries its forces back.
    let fz_kn_raw = fz_n * 1e-3;
    let fz_kn = (fz_kn_raw / p.load_scale()).min(p.max_fit_load_kn);
    let load_scale = fz_kn_raw / fz_kn;
    let [lat, lon, ali] = reference_factors(p, fz_kn, friction);

    // The set's slip-angle input is the SAE angle in degrees; the lateral
    // force it gives is positive for positive input. In ISO signs the force
    // opposes the sliding: Fy = -y(alpha).
    let alpha_deg = slip_angle_rad.to_degrees();
    let kappa_pct = slip_ratio * 100.0;

    let alpha_peak = lat.peak_slip();
    let kappa_peak = lon.peak_slip();
    let sy = alpha_deg / alpha_peak;
    let sx = kappa_pct / kappa_peak;
    let s = sx.hypot(sy);
    let (fx, fy, mz) = if s < 1e-12 {
        (0.0, 0.0, 0.0)
    } else {
        let fx0 = lon.eval(s * kappa_peak);
        let fy0 = lat.eval(s * alpha_peak);
        // The aligning moment follows the lateral slip at the combined slip
        // (it is a product of lateral force and trail).
        let mz0 = ali.eval(s * alpha_peak);
        (fx0 * sx / s, -fy0 * sy / s, -mz0 * sy / s)
    };
    TyreForces {
        fx_n: fx * load_scale,
        fy_n: fy * load_scale,
        mz_nm: mz * load_scale * p.trail_scale,
    }
}

/// Factors of the 1987 tyre at its load `fz_ref_kn` (friction and stiffness
/// scales applied, the road's `friction` scale too, the load scaling not).
pub(super) fn reference_factors(
    p: &TyreParams,
    fz_ref_kn: f64,
    friction: f64,
) -> [MagicFormulaFactors; 3] {
    let (mu_y, mu_x) = (p.mu_lateral() * friction, p.mu_longitudinal() * friction);
    let k = p.cornering_stiffness_scale;
    [
        MagicFormulaFactors::new(&p.lateral, Stiffness::Lateral, fz_ref_kn, mu_y, k),
        MagicFormulaFactors::new(
            &p.longitudinal,
            Stiffness::Exponential,
            fz_ref_kn,
            mu_x,
            p.longitudinal_stiffness_scale,
        ),
        // The aligning moment's peak factor is friction-limited as well; its
        // slip axis is scaled like the lateral force's, so the trail at a
        // given force is kept.
        MagicFormulaFactors::new(&p.aligning, Stiffness::Exponential, fz_ref_kn, mu_y, k),
    ]
}
