//! The dynamic ride equations, paper eqs. 1-5 with the travel stops, the
//! damped tyre and its rim, and the axles rolling exactly on their tyres
//! (docs/model.md, section 3).

use super::params::RideParams;
use crate::model::fastmath::Math;
use crate::model::rollover::{AxleRoll, LimitParams, Support};
use crate::model::{Wheel, GRAVITY_M_S2};

/// What the ride equations take from [`RideParams`] alone, computed once:
/// the corners' positions and static forces, the roll-centre geometry and
/// the reciprocals the equations multiply by (on the RK4 stages' chain a
/// product takes 3-4 cycles where a division takes 13).
#[derive(Clone, Debug)]
pub struct RideConstants {
    /// Longitudinal position of each wheel from the centre of gravity, m
    /// (+ forward), FL FR RL RR.
    pub wheel_x_m: [f64; 4],
    /// Lateral position of each wheel, m (+ left).
    pub wheel_y_m: [f64; 4],
    /// Static suspension force at each corner, N.
    pub static_spring_n: [f64; 4],
    /// Static tyre load at each wheel, N.
    pub static_tyre_n: [f64; 4],
    /// Static tyre deflection at each wheel, m.
    pub static_deflection_m: [f64; 4],
    /// Height of the hubs above the road at rest (the tyre radius R), m.
    pub hub_height_m: f64,
    /// Height of the sprung centre of gravity above the roll axis, h', m.
    pub roll_arm_m: f64,
    /// Roll centre heights [front, rear], m.
    pub roll_centre_m: [f64; 2],
    /// Height of each roll centre above the hubs, h_rc - R [front, rear], m.
    pub roll_centre_above_hub_m: [f64; 2],
    /// 1 / track width, 1/m.
    pub inv_track_1_m: f64,
    /// 1 / (2 wheelbase), 1/m.
    pub inv_two_wheelbase_1_m: f64,
    /// 1 / wheel (unsprung corner) mass, 1/kg.
    pub inv_wheel_mass_1_kg: f64,
    /// 1 / sprung mass, 1/kg.
    pub inv_sprung_mass_1_kg: f64,
}

impl RideConstants {
    /// For wheels of radius `tyre_radius_m` (the hubs' height at rest) on
    /// tyres that bottom as `limits` says.
    pub fn new(r: &RideParams, limits: &LimitParams, tyre_radius_m: f64) -> Self {
        let g = GRAVITY_M_S2;
        let wheelbase = r.wheelbase_m();
        let front_spring = r.sprung_mass_kg * g * r.cg_to_rear_axle_m / (2.0 * wheelbase);
        let rear_spring = r.sprung_mass_kg * g * r.cg_to_front_axle_m / (2.0 * wheelbase);
        let static_spring_n = [front_spring, front_spring, rear_spring, rear_spring];
        let mut wheel_x_m = [0.0; 4];
        let mut wheel_y_m = [0.0; 4];
        let mut static_tyre_n = [0.0; 4];
        for w in Wheel::ALL {
            let i = w as usize;
            wheel_x_m[i] = if w.is_front() {
                r.cg_to_front_axle_m
            } else {
                -r.cg_to_rear_axle_m
            };
            wheel_y_m[i] = w.side_sign() * 0.5 * r.track_width_m;
            static_tyre_n[i] = static_spring_n[i] + r.wheel_mass_kg * g;
        }
        Self {
            wheel_x_m,
            wheel_y_m,
            static_spring_n,
            static_tyre_n,
            static_deflection_m: static_tyre_n
                .map(|f| limits.static_deflection_m(r.tyre_stiffness_n_m, f)),
            hub_height_m: tyre_radius_m,
            roll_arm_m: r.roll_arm_m(),
            roll_centre_m: r.roll_centre_heights_m(),
            roll_centre_above_hub_m: r.roll_centre_heights_m().map(|h| h - tyre_radius_m),
            inv_track_1_m: 1.0 / r.track_width_m,
            inv_two_wheelbase_1_m: 1.0 / (2.0 * r.wheelbase_m()),
            inv_wheel_mass_1_kg: 1.0 / r.wheel_mass_kg,
            inv_sprung_mass_1_kg: 1.0 / r.sprung_mass_kg,
        }
    }

    /// Height of axle k's centre above the road, z_C, m, its wheels' hubs
    /// displaced by `wheel_z_m` from rest.
    #[inline(always)]
    pub fn axle_centre_height_m(&self, wheel_z_m: &[f64; 4], k: usize) -> f64 {
        self.hub_height_m + 0.5 * (wheel_z_m[2 * k] + wheel_z_m[2 * k + 1])
    }
}

/// Heave, roll and pitch of the sprung body from static equilibrium and
/// their rates (ISO signs: heave + up, roll + right side down, pitch + nose
/// down), m, rad, m/s, rad/s, with the sines and cosines of the angles
/// (exact rotations: the body's attitude is R_y(theta) R_x(phi)).
#[derive(Clone, Copy, Debug)]
pub struct BodyMotion {
    pub heave_m: f64,
    pub heave_rate_m_s: f64,
    pub roll_rad: f64,
    pub roll_rate_rad_s: f64,
    pub pitch_rad: f64,
    pub pitch_rate_rad_s: f64,
    pub sin_cos_roll: (f64, f64),
    pub sin_cos_pitch: (f64, f64),
}

/// The exact roll of each axle on its tyres [front, rear] and its rate,
/// rad/s, from the hubs' displacements `wheel_z_m` and rates.
#[inline(always)]
pub fn axle_rolls(
    c: &RideConstants,
    wheel_z_m: &[f64; 4],
    wheel_z_rate_m_s: &[f64; 4],
) -> ([AxleRoll; 2], [f64; 2]) {
    let inv_t = c.inv_track_1_m;
    let a = [
        AxleRoll::from_hubs(wheel_z_m[0], wheel_z_m[1], inv_t),
        AxleRoll::from_hubs(wheel_z_m[2], wheel_z_m[3], inv_t),
    ];
    let rate = [
        a[0].rate_rad_s(wheel_z_rate_m_s[0], wheel_z_rate_m_s[1], inv_t),
        a[1].rate_rad_s(wheel_z_rate_m_s[2], wheel_z_rate_m_s[3], inv_t),
    ];
    (a, rate)
}

/// The suspension travel of corner `i` from its static position, m (+
/// towards bump): the hub's displacement `wheel_z_m` less the body point's
/// (x_i, y_i, 0) height above its static one,
/// z_b + y_i sin phi cos theta - x_i sin theta (`sin_roll`, `cos_pitch`,
/// `sin_pitch`).
#[inline(always)]
pub fn suspension_travel_m(
    c: &RideConstants,
    i: usize,
    heave_m: f64,
    sin_roll: f64,
    cos_pitch: f64,
    sin_pitch: f64,
    wheel_z_m: f64,
) -> f64 {
    let corner_z = heave_m + c.wheel_y_m[i] * sin_roll * cos_pitch - c.wheel_x_m[i] * sin_pitch;
    wheel_z_m - corner_z
}

/// [f(0), f(1), f(2), f(3)] written out: `std::array::from_fn` of a body
/// this long stays an out-of-line call (`core::array::try_from_fn`,
/// compiled for the baseline even inside the AVX2 kernels), where four
/// calls of the closure are inlined into the caller.
#[inline(always)]
fn per_wheel<T>(f: impl Fn(usize) -> T) -> [T; 4] {
    [f(0), f(1), f(2), f(3)]
}

/// The spring and damper forces F_s + F_d of eqs. 1-5 at each corner, N (+
/// pushing the body up and the wheel down), with the travel stops. The
/// spring acts vertically between the wheel's hub and the body point
/// (x_i, y_i, 0), whose height above its static one is exactly
/// z_b + y_i sin phi cos theta - x_i sin theta; the travel is the hub's
/// displacement less that.
#[inline(always)]
pub fn suspension_forces_n(
    r: &RideParams,
    limits: &LimitParams,
    c: &RideConstants,
    body: &BodyMotion,
    wheel_z_m: &[f64; 4],
    wheel_z_rate_m_s: &[f64; 4],
) -> [f64; 4] {
    let (sr, cr) = body.sin_cos_roll;
    let (sp, cp) = body.sin_cos_pitch;
    let (roll_rate, pitch_rate) = (body.roll_rate_rad_s, body.pitch_rate_rad_s);
    per_wheel(|i| {
        let (xi, yi) = (c.wheel_x_m[i], c.wheel_y_m[i]);
        let corner_zd = body.heave_rate_m_s + yi * (cr * cp * roll_rate - sr * sp * pitch_rate)
            - xi * cp * pitch_rate;
        let travel = suspension_travel_m(c, i, body.heave_m, sr, cp, sp, wheel_z_m[i]);
        c.static_spring_n[i]
            + r.suspension_stiffness_n_m * travel
            + r.suspension_damping_n_s_m * (wheel_z_rate_m_s[i] - corner_zd)
            + limits.stop_force_n(travel)
    })
}

/// The anti-roll bars' couples between body and axle [front, rear], N m:
/// k_bar (phi - phi_a), the body's roll relative to the axle's (potential
/// k_bar (phi - phi_a)^2 / 2). `axle_roll_rad` is each axle's roll angle.
#[inline(always)]
pub fn anti_roll_moments_nm(r: &RideParams, roll_rad: f64, axle_roll_rad: [f64; 2]) -> [f64; 2] {
    [
        r.anti_roll_front_nm_rad * (roll_rad - axle_roll_rad[0]),
        r.anti_roll_rear_nm_rad * (roll_rad - axle_roll_rad[1]),
    ]
}

/// The tyre deflections of eqs. 4-5, m (+ compressed, - lifted), at the
/// hubs' heights `hub_above_road_m` above the road under them, from rest
/// (the hubs' displacements less the road's heights, [`Ground`]): each
/// tyre's contact point is the point of its axle that touches the road at
/// rest, R below the hub in the wheel plane, which the axle's roll lifts by
/// R (1 - cos phi_a).
///
/// [`Ground`]: crate::model::ground::Ground
#[inline(always)]
pub fn tyre_deflections_m(
    c: &RideConstants,
    axles: &[AxleRoll; 2],
    hub_above_road_m: &[f64; 4],
) -> [f64; 4] {
    per_wheel(|i| {
        axles[i / 2].tyre_deflection_m(
            c.static_deflection_m[i],
            hub_above_road_m[i],
            c.hub_height_m,
        )
    })
}

/// The tyre forces F_t of eqs. 4-5, N: spring, damper and, past the
/// section height, the rim ([`LimitParams::tyre_normal_force_n`]); a tyre
/// never pulls the road. The axles roll with the hubs `wheel_z_m`; the
/// tyres deflect by the hubs' heights above the road under them,
/// `hub_above_road_m`, and their rates (equal on a flat road).
#[inline(always)]
pub fn tyre_normal_loads_n(
    r: &RideParams,
    limits: &LimitParams,
    c: &RideConstants,
    (wheel_z_m, wheel_z_rate_m_s): (&[f64; 4], &[f64; 4]),
    (hub_above_road_m, hub_above_road_rate_m_s): (&[f64; 4], &[f64; 4]),
) -> [f64; 4] {
    let (axles, rate) = axle_rolls(c, wheel_z_m, wheel_z_rate_m_s);
    let deflection = tyre_deflections_m(c, &axles, hub_above_road_m);
    per_wheel(|i| {
        let k = i / 2;
        let deflection_rate =
            axles[k].tyre_deflection_rate_m_s(hub_above_road_rate_m_s[i], rate[k], c.hub_height_m);
        limits.tyre_normal_force_from_rest_n(
            r.tyre_stiffness_n_m,
            c.static_tyre_n[i],
            c.static_deflection_m[i],
            deflection[i],
            deflection_rate,
        )
    })
}

/// Lateral speed of each wheel's point on the road besides the body's, m/s:
/// the axle's centre C moves (h_rc - R) cos phi_a phi_a' sideways of the
/// roll centre and the axle's roll adds z_C phi_a' at the road, z_C below C.
#[inline(always)]
pub fn contact_lateral_speeds_m_s(
    c: &RideConstants,
    axles: &[AxleRoll; 2],
    axle_rate_rad_s: &[f64; 2],
    wheel_z_m: &[f64; 4],
) -> [f64; 4] {
    per_wheel(|i| {
        let k = i / 2;
        let lever =
            c.roll_centre_above_hub_m[k] * axles[k].cos + c.axle_centre_height_m(wheel_z_m, k);
        lever * axle_rate_rad_s[k]
    })
}

/// What the wheel-hop equations take besides the tyres and springs.
#[derive(Clone, Copy, Debug)]
pub struct AxleLoads {
    /// Lateral tyre force of each axle in body axes [front, rear], N.
    pub axle_force_y_n: [f64; 2],
    /// The frame's accelerations (a_x, a_y), m/s^2.
    pub accel_m_s2: (f64, f64),
    /// The anti-roll bars' couples on the axles [front, rear], N m.
    pub anti_roll_nm: [f64; 2],
    /// Gravity in the road's axes, m/s^2 ([`Ground`](crate::model::ground::Ground)):
    /// (0, 0, -g) on a level road.
    pub gravity_m_s2: [f64; 3],
}

/// Wheel hop, eqs. 4-5: the vertical accelerations of the four wheels,
/// m/s^2. Each axle is a rigid beam, its wheels' masses at the hubs (roll
/// inertia m_w t^2 / 2), rolled by phi_a. About its centre C, z_C above the
/// road, act: the tyres' normal forces at their contact points,
/// +-t/2 cos phi_a + R sin phi_a from C; their lateral forces on the road;
/// the link's force -L = -(F_y - m_u a_y) at the roll centre, (h_rc - R)
/// cos phi_a above C; the bar's couple; the springs at the hubs. The two
/// hubs' vertical equations carry it as a pair +-P,
///
/// ```text
/// 2 P = -sin^2 phi_a (dF_z - dF_s) + (2 cos phi_a / t) M_rest - m_w t sin phi_a phi_a'^2
/// M_rest = R sin phi_a (F_zl + F_zr) + z_C F_y + (h_rc - R) cos phi_a L + M_bar
/// ```
///
/// (dF = left - right), so that they reproduce the beam's exact roll. For
/// small angles P = (h_rc L + m_u a_y R + R phi_a W) / t, the links'
/// geometric load transfer. Longitudinally the wheels' inertia
/// m_u a_x R_w / L moves load between the axles.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub fn wheel_hop_accelerations(
    r: &RideParams,
    c: &RideConstants,
    loads: &AxleLoads,
    axles: &[AxleRoll; 2],
    axle_rate_rad_s: &[f64; 2],
    wheel_z_m: &[f64; 4],
    normal_load_n: &[f64; 4],
    spring_n: &[f64; 4],
) -> [f64; 4] {
    let unsprung_axle = 2.0 * r.wheel_mass_kg;
    let unsprung = 2.0 * unsprung_axle;
    // The wheels' inertia and the road-plane components of their weight
    // load the links alike: what they transmit is m_u (a - g).
    let [gx, gy, gz] = loads.gravity_m_s2;
    let (accel_x_m_s2, accel_y_m_s2) = (loads.accel_m_s2.0 - gx, loads.accel_m_s2.1 - gy);
    let mut axle_pair_n = [0.0; 2];
    for (k, pair) in axle_pair_n.iter_mut().enumerate() {
        let (left, right) = (2 * k, 2 * k + 1);
        let a = &axles[k];
        let fy = loads.axle_force_y_n[k];
        let link = fy - unsprung_axle * accel_y_m_s2;
        let rest = c.hub_height_m * a.sin * (normal_load_n[left] + normal_load_n[right])
            + c.axle_centre_height_m(wheel_z_m, k) * fy
            + c.roll_centre_above_hub_m[k] * a.cos * link
            + loads.anti_roll_nm[k];
        let pair_borne =
            (normal_load_n[left] - normal_load_n[right]) - (spring_n[left] - spring_n[right]);
        let rate = axle_rate_rad_s[k];
        *pair = 0.5
            * (-a.sin * a.sin * pair_borne + 2.0 * a.cos * c.inv_track_1_m * rest
                - r.wheel_mass_kg * r.track_width_m * a.sin * rate * rate);
    }
    let pitch_pair_n = unsprung * accel_x_m_s2 * c.hub_height_m * c.inv_two_wheelbase_1_m;
    let mut acc = [0.0; 4];
    for w in Wheel::ALL {
        let i = w as usize;
        let axle = usize::from(!w.is_front());
        let up = w.side_sign() * axle_pair_n[axle]
            + if w.is_front() {
                pitch_pair_n
            } else {
                -pitch_pair_n
            };
        acc[i] = (normal_load_n[i] - spring_n[i] + up) * c.inv_wheel_mass_1_kg + gz;
    }
    acc
}

/// Where the vehicle stands: its contact points and its whole centre of
/// gravity on the road, relative to the roll centres' line and the body's
/// static centre of gravity. The contact points of axle k lie
/// +-t/2 cos phi_a + h_rc sin phi_a from its roll centre; the body's centre
/// of gravity h' sin phi to the right of the roll axis and h sin theta
/// ahead of its ground point; the axles' centres (h_rc - R) sin phi_a to
/// the left of their roll centres. On a banked or graded road the weight
/// acts along `gravity_m_s2` (road axes): the centre of gravity, at its
/// height at rest H above the road, is projected on the road along it,
/// H (g_x, g_y) / (-g_z) from its foot. Inlined: out of line it is
/// compiled for the SSE2 baseline even when the AVX2 step calls it.
#[inline(always)]
pub fn support<M: Math>(
    r: &RideParams,
    c: &RideConstants,
    axles: &[AxleRoll; 2],
    (roll_rad, pitch_rad): (f64, f64),
    gravity_m_s2: &[f64; 3],
) -> Support {
    let half_t = 0.5 * r.track_width_m;
    let contact_m = std::array::from_fn(|i| {
        let k = i / 2;
        let y = c.wheel_y_m[i].signum() * half_t * axles[k].cos + c.roll_centre_m[k] * axles[k].sin;
        (c.wheel_x_m[i], y)
    });
    let ms = r.sprung_mass_kg;
    let mu = 2.0 * r.wheel_mass_kg;
    let m = ms + 2.0 * mu;
    let mut cg_x = ms * r.cg_height_m * M::sin(pitch_rad);
    let mut cg_y = -ms * c.roll_arm_m * M::sin(roll_rad);
    for (k, axle) in axles.iter().enumerate() {
        cg_x += mu * c.wheel_x_m[2 * k];
        cg_y += mu * c.roll_centre_above_hub_m[k] * axle.sin;
    }
    // Ground: the weight's line leaves the road plane's normal.
    let [gx, gy, gz] = *gravity_m_s2;
    let height_moment = ms * r.cg_height_m + 2.0 * mu * c.hub_height_m;
    cg_x += height_moment * (gx / -gz);
    cg_y += height_moment * (gy / -gz);
    Support {
        contact_m,
        cg_m: (cg_x / m, cg_y / m),
    }
}
