//! Where the gun points (not in the paper, which stops at the hull's yaw):
//! the barrel's direction in the earth frame, its rates, the aim error
//! against the commanded line of fire and the muzzle's position.
//!
//! Rotations (docs/model.md, "Gun aim"): body to earth is
//! R = R_z(psi) R_y(theta) R_x(phi), the order the ride model already uses
//! for the body's corners (R_y(theta) R_x(phi)) under the heading psi; roll
//! phi + right side down (about +x), pitch theta + nose down (about +y),
//! yaw psi + left (about +z). The barrel lies along the turret's x axis,
//! level in the hull (the paper's recoil is horizontal in the hull: the gun
//! has no elevation drive), turned by the turret angle beta about the
//! hull's z axis: in the heading frame (earth axes turned by psi) it is
//!
//! ```text
//! v = R_y(theta) R_x(phi) (cos beta, sin beta, 0)
//!   = (cos theta cos beta + sin theta sin phi sin beta,
//!      cos phi sin beta,
//!      -sin theta cos beta + cos theta sin phi sin beta)
//! ```
//!
//! Azimuth A = psi + beta + delta, delta the angle of v's horizontal part
//! from beta (zero on a level hull, so A = psi + beta exactly there, and A
//! is continuous: psi and beta are integrated states, never wrapped).
//! Elevation E = atan2(v_z, |v_xy|), + up.
//!
//! The rates are analytic: the model's hull rates are Euler-angle rates
//! (psi' = r, phi', theta' integrate to the angles), so the barrel turns,
//! relative to the heading frame, at
//! omega = theta' e_y + phi' R_y e_x + beta' R_y R_x e_z, and v' = omega x v.
//!
//! On a banked or graded road (roll and pitch are then relative to the
//! road) the road's tilt R_y(-grade) R_x(bank) comes between the heading
//! and the hull: body to earth is R_z(psi) R_y(-grade) R_x(bank) R_y(theta)
//! R_x(phi).

use crate::model::gun::{wrap_angle, GunParams};

/// The hull's attitude and rates, the turret's angle and rate, where the
/// hull is and the road it stands on.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct HullPose {
    /// Yaw psi, roll phi, pitch theta, rad (ISO 8855 signs; roll and pitch
    /// relative to the road's plane).
    pub yaw_rad: f64,
    pub roll_rad: f64,
    pub pitch_rad: f64,
    /// Their time derivatives, rad/s.
    pub yaw_rate_rad_s: f64,
    pub roll_rate_rad_s: f64,
    pub pitch_rate_rad_s: f64,
    /// Turret angle on the hull beta, rad (+ left), and its rate, rad/s.
    pub turret_rad: f64,
    pub turret_rate_rad_s: f64,
    /// Earth-frame position (X, Y) of the path's frame point, m, and the
    /// sprung body's heave from rest, m (+ up).
    pub frame_x_m: f64,
    pub frame_y_m: f64,
    pub heave_m: f64,
    /// The road's bank (+ left side higher) and grade (+ uphill ahead)
    /// under the hull, rad: the road's attitude is R_z(psi) R_y(-grade)
    /// R_x(bank), held over a step (their rates are not known). Zero on the
    /// level road.
    pub road_bank_rad: f64,
    pub road_grade_rad: f64,
}

/// The two heights the muzzle's position needs from the ride model, m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyHeights {
    /// Height h of the sprung centre of gravity above the road at rest.
    pub cg_height_m: f64,
    /// Its height h' above the roll axis.
    pub roll_arm_m: f64,
}

/// Where the gun points. Angles in rad, rates in rad/s, positions in m.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct GunAim {
    /// Earth-frame azimuth of the barrel from the X axis (the initial
    /// heading), + left; continuous (not wrapped).
    pub azimuth_rad: f64,
    /// Earth-frame elevation of the barrel above the horizontal, + up.
    pub elevation_rad: f64,
    pub azimuth_rate_rad_s: f64,
    pub elevation_rate_rad_s: f64,
    /// Azimuth less the commanded line's, wrapped to (-pi, pi].
    pub aim_error_azimuth_rad: f64,
    /// Elevation less the commanded line's (level: 0).
    pub aim_error_elevation_rad: f64,
    /// Earth-frame position of the muzzle, m.
    pub muzzle_x_m: f64,
    pub muzzle_y_m: f64,
    pub muzzle_z_m: f64,
}

/// The lever from the sprung centre of gravity to the muzzle in hull axes,
/// m: the trunnion c_fire behind and h_t - h above the centre of gravity
/// (as the recoil's, gun.rs), the barrel's length along the barrel.
pub fn muzzle_lever_m(
    p: &GunParams,
    cg_height_m: f64,
    (sin_turret, cos_turret): (f64, f64),
) -> [f64; 3] {
    [
        -p.trunnion_offset_m + p.barrel_length_m * cos_turret,
        p.barrel_length_m * sin_turret,
        p.trunnion_height_m - cg_height_m,
    ]
}

/// The gun's aim for the hull `pose` and the commanded line of fire: the
/// bearing `commanded_bearing_rad` (hull frame) laid from the hull's
/// initial heading (earth azimuth 0) at zero elevation.
pub fn gun_aim(
    p: &GunParams,
    body: &BodyHeights,
    pose: &HullPose,
    commanded_bearing_rad: f64,
) -> GunAim {
    let (sr, cr) = pose.roll_rad.sin_cos();
    let (sp, cp) = pose.pitch_rad.sin_cos();
    let (sb, cb) = pose.turret_rad.sin_cos();
    // The barrel in the road's frame (turned by psi, tilted by the road).
    let v_road = [cp * cb + sp * sr * sb, cr * sb, -sp * cb + cp * sr * sb];
    // The barrel's angular velocity relative to that frame.
    let (dphi, dtheta, dbeta) = (
        pose.roll_rate_rad_s,
        pose.pitch_rate_rad_s,
        pose.turret_rate_rad_s,
    );
    let omega = [
        dphi * cp + dbeta * sp * cr,
        dtheta - dbeta * sr,
        -dphi * sp + dbeta * cp * cr,
    ];
    let dv_road = cross(omega, v_road);
    let tilt = RoadTilt::new(pose);
    // The barrel in the heading frame (earth axes turned by psi).
    let (v, dv) = (tilt.apply(v_road), tilt.apply(dv_road));
    let delta = (v[1] * cb - v[0] * sb).atan2(v[0] * cb + v[1] * sb);
    let horizontal_sq = v[0] * v[0] + v[1] * v[1];
    let horizontal = horizontal_sq.sqrt();
    let azimuth = pose.yaw_rad + pose.turret_rad + delta;
    let elevation = v[2].atan2(horizontal);
    let azimuth_rate = pose.yaw_rate_rad_s + (v[0] * dv[1] - v[1] * dv[0]) / horizontal_sq;
    let d_horizontal = (v[0] * dv[0] + v[1] * dv[1]) / horizontal;
    let elevation_rate = (horizontal * dv[2] - v[2] * d_horizontal) / (horizontal_sq + v[2] * v[2]);
    // The muzzle: the centre of gravity plus R times the lever.
    let l = muzzle_lever_m(p, body.cg_height_m, (sb, cb));
    let lever_road = [
        cp * l[0] + sp * sr * l[1] + sp * cr * l[2],
        cr * l[1] - sr * l[2],
        -sp * l[0] + cp * sr * l[1] + cp * cr * l[2],
    ];
    let lever = tilt.apply(lever_road);
    let (sy, cy) = pose.yaw_rad.sin_cos();
    let c = sprung_cg_earth_m(pose, body);
    GunAim {
        azimuth_rad: azimuth,
        elevation_rad: elevation,
        azimuth_rate_rad_s: azimuth_rate,
        elevation_rate_rad_s: elevation_rate,
        aim_error_azimuth_rad: wrap_angle(azimuth - commanded_bearing_rad),
        aim_error_elevation_rad: elevation,
        muzzle_x_m: c[0] + cy * lever[0] - sy * lever[1],
        muzzle_y_m: c[1] + sy * lever[0] + cy * lever[1],
        muzzle_z_m: c[2] + lever[2],
    }
}

/// Earth-frame position of the sprung centre of gravity, m: the roll
/// centres' frame at (X, Y) on the road carries it h' sin phi to the right
/// of its roll axis and h sin theta ahead of its pitch point (as the
/// coupled body equations, vehicle/body.rs), h + heave along the road's
/// normal; Z is measured from the road's plane under (X, Y).
pub fn sprung_cg_earth_m(pose: &HullPose, body: &BodyHeights) -> [f64; 3] {
    let road = RoadTilt::new(pose).apply([
        body.cg_height_m * pose.pitch_rad.sin(),
        -body.roll_arm_m * pose.roll_rad.sin(),
        body.cg_height_m + pose.heave_m,
    ]);
    let (sy, cy) = pose.yaw_rad.sin_cos();
    [
        pose.frame_x_m + cy * road[0] - sy * road[1],
        pose.frame_y_m + sy * road[0] + cy * road[1],
        road[2],
    ]
}

/// R_y(-grade) R_x(bank): the road's axes in the heading frame.
struct RoadTilt {
    level: bool,
    sin_cos_bank: (f64, f64),
    sin_cos_grade: (f64, f64),
}

impl RoadTilt {
    fn new(pose: &HullPose) -> Self {
        Self {
            level: pose.road_bank_rad == 0.0 && pose.road_grade_rad == 0.0,
            sin_cos_bank: pose.road_bank_rad.sin_cos(),
            sin_cos_grade: pose.road_grade_rad.sin_cos(),
        }
    }

    /// The heading-frame components of the road-frame vector `v` (on a
    /// level road `v` itself, to the bit).
    fn apply(&self, v: [f64; 3]) -> [f64; 3] {
        if self.level {
            return v;
        }
        let (sb, cb) = self.sin_cos_bank;
        let (sg, cg) = self.sin_cos_grade;
        let w = [v[0], cb * v[1] - sb * v[2], sb * v[1] + cb * v[2]];
        [cg * w[0] - sg * w[2], w[1], sg * w[0] + cg * w[2]]
    }
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
