//! The sprung body's coupled equations: heave (eq. 1), roll (eq. 2, with
//! the roll axis) and pitch (eq. 3) of the ride model solved together with
//! the lateral and longitudinal accelerations of eqs. 14 and 16.
//!
//! The sprung mass rolls about the roll axis, h' below its centre of
//! gravity, and pitches about the ground (no anti-dive geometry): its
//! centre of gravity sits -h' sin phi sideways and +h sin theta forwards of
//! the roll centres' frame, whose accelerations are (a_x, a_y). That
//! couples its roll and pitch to them, with the centripetal terms of the
//! exact rotation, and swings its weight (the gravity moments
//! m_s g h' sin phi, m_s g h sin theta). Two 2x2 systems, their
//! determinants depending on the angles:
//!
//! ```text
//! m a_y - m_s h' cos phi phi''                        = F_y - m_s h' sin phi phi'^2
//! I_x phi'' + sum (h - h_rc,i) cos phi cos theta m_u,i a_y = M_roll
//! m a_x + m_s h cos theta theta''                     = F_x + m_s h sin theta theta'^2
//! I_y theta'' - h cos theta m_u a_x                   = M_pitch
//! ```
//!
//! The springs push vertically on the body points (x_i, y_i, 0): their
//! levers are the derivatives of those points' heights, y_i cos phi
//! cos theta in roll and -(x_i cos theta + y_i sin phi sin theta) in pitch.

use crate::model::gun::RecoilOnHull;
use crate::model::ride::{BodyMotion, RideConstants, RideParams};

/// What the coupled equations take from the parameters alone.
#[derive(Clone, Copy, Debug)]
pub(super) struct BodyConstants {
    /// Total mass m, kg.
    pub(super) total_mass_kg: f64,
    /// sum over the axles of (h - h_rc) 2 m_u, kg m: the roll equation's
    /// coupling to the axles' lateral acceleration (at zero roll).
    pub(super) roll_link_inertia_kg_m: f64,
}

impl BodyConstants {
    pub(super) fn new(r: &RideParams, total_mass_kg: f64) -> Self {
        let h = r.cg_height_m;
        let unsprung_axle = 2.0 * r.wheel_mass_kg;
        let roll_link_inertia_kg_m = r
            .roll_centre_heights_m()
            .iter()
            .map(|hrc| (h - hrc) * unsprung_axle)
            .sum::<f64>();
        Self {
            total_mass_kg,
            roll_link_inertia_kg_m,
        }
    }
}

/// The loads on the sprung body and the whole vehicle.
#[derive(Clone, Copy, Debug)]
pub(super) struct BodyLoads {
    /// Suspension force at each corner (eqs. 1-5's F_s + F_d), N.
    pub(super) spring_n: [f64; 4],
    /// Lateral tyre force of each axle in body axes [front, rear], N: the
    /// links pass it at the roll centre.
    pub(super) axle_force_y_n: [f64; 2],
    /// Longitudinal tyre forces less the rolling resistance, N: they reach
    /// the body at the ground (aerodynamic drag is taken at the CG).
    pub(super) ground_force_x_n: f64,
    /// Resultant forces on the vehicle in body axes (eqs. 14 and 16), N.
    pub(super) force_x_n: f64,
    pub(super) force_y_n: f64,
    /// The recoil, which acts at the trunnion (body axes).
    pub(super) recoil: RecoilOnHull,
    /// Its vertical component in the road's axes, N.
    pub(super) recoil_up_n: f64,
    /// The anti-roll bars' couples on the body, summed, N m.
    pub(super) anti_roll_nm: f64,
    /// Gravity in the road's axes, m/s^2 (ground.rs): (0, 0, -g) level.
    pub(super) gravity_m_s2: [f64; 3],
}

/// The solution: accelerations of the centre of gravity, m/s^2, and of the
/// body's heave, m/s^2, roll and pitch, rad/s^2.
#[derive(Clone, Copy, Debug)]
pub(super) struct BodyAccelerations {
    pub(super) accel_x_m_s2: f64,
    pub(super) accel_y_m_s2: f64,
    pub(super) heave_m_s2: f64,
    pub(super) roll_rad_s2: f64,
    pub(super) pitch_rad_s2: f64,
}

/// Solves the coupled body equations in the attitude and rates of `body`.
#[inline(always)]
pub(super) fn body_accelerations(
    r: &RideParams,
    c: &RideConstants,
    b: &BodyConstants,
    loads: &BodyLoads,
    body: &BodyMotion,
) -> BodyAccelerations {
    // Ground: the weight along the road's normal, g on a level road; the
    // road-plane components are in force_x and force_y (derivative.rs).
    let [gx, gy, gz] = loads.gravity_m_s2;
    let g = -gz;
    let h = r.cg_height_m;
    let ms = r.sprung_mass_kg;
    let m = b.total_mass_kg;
    let unsprung_axle = 2.0 * r.wheel_mass_kg;
    let recoil = &loads.recoil;
    let (force_x, force_y) = (loads.force_x_n, loads.force_y_n);
    let (sr, cr) = body.sin_cos_roll;
    let (sp, cp) = body.sin_cos_pitch;
    let (roll_rate, pitch_rate) = (body.roll_rate_rad_s, body.pitch_rate_rad_s);
    // eqs. 1-3: the suspension's heave force and moments.
    let mut heave_force = ms * gz + loads.recoil_up_n;
    let mut spring_roll = 0.0;
    let mut spring_pitch = 0.0;
    let mut spring_sum = 0.0;
    for ((fs, yi), xi) in loads.spring_n.iter().zip(c.wheel_y_m).zip(c.wheel_x_m) {
        spring_sum += fs;
        spring_roll += yi * cr * cp * fs;
        spring_pitch -= (xi * cp + yi * sr * sp) * fs;
    }
    heave_force += spring_sum;
    // Roll about the sprung CG. The links pass each axle's lateral tyre
    // force, less what accelerates the wheels (m_u a_y), at the roll
    // centre, (h - h_rc) cos phi cos theta below the CG; the recoil acts at
    // the trunnion (a body-fixed lever); the bars twist the body back.
    let roll_arm = c.roll_arm_m;
    let link_cos = cr * cp;
    let mut roll_moment =
        spring_roll - loads.anti_roll_nm - recoil.trunnion_dz_m * recoil.force_y_n
            + roll_arm * sr * ms * g;
    for (fy, hrc) in loads.axle_force_y_n.iter().zip(c.roll_centre_m) {
        roll_moment += (h - hrc) * link_cos * fy;
    }
    let link_inertia = b.roll_link_inertia_kg_m * link_cos;
    // Ground: the links pass the wheels' lateral weight too, m_u (a_y - g_y).
    roll_moment += link_inertia * gy;
    let ix = r.roll_inertia_kg_m2;
    let coupling_y = ms * roll_arm * cr;
    let lateral = force_y - ms * roll_arm * sr * roll_rate * roll_rate;
    let inv_det_y = 1.0 / (m * ix + coupling_y * link_inertia);
    let accel_y = (lateral * ix + coupling_y * roll_moment) * inv_det_y;
    let roll_acc = (m * roll_moment - link_inertia * lateral) * inv_det_y;
    // Pitch about the sprung CG; the tyres' longitudinal forces (less the
    // wheels' inertia) reach the body at the ground, h cos theta below it,
    // the recoil at the trunnion.
    let ground_lever = h * cp;
    let pitch_moment = spring_pitch - ground_lever * loads.ground_force_x_n
        + recoil.trunnion_dz_m * recoil.force_x_n
        + h * sp * ms * g;
    let unsprung = 2.0 * unsprung_axle;
    // Ground: the wheels' weight along the road, like their inertia.
    let pitch_moment = pitch_moment - ground_lever * unsprung * gx;
    let iy = r.pitch_inertia_kg_m2;
    let coupling_x = ms * ground_lever;
    let longitudinal = force_x + ms * h * sp * pitch_rate * pitch_rate;
    let inv_det_x = 1.0 / (m * iy + coupling_x * ground_lever * unsprung);
    let accel_x = (longitudinal * iy - coupling_x * pitch_moment) * inv_det_x;
    let pitch_acc = (m * pitch_moment + ground_lever * unsprung * longitudinal) * inv_det_x;
    BodyAccelerations {
        accel_x_m_s2: accel_x,
        accel_y_m_s2: accel_y,
        heave_m_s2: heave_force * c.inv_sprung_mass_1_kg,
        roll_rad_s2: roll_acc,
        pitch_rad_s2: pitch_acc,
    }
}
