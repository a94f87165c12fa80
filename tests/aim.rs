//! Where the gun points (model::aim), checked against rotations written
//! here from first principles: 3x3 matrices about the earth's and the
//! body's axes, multiplied in the model's order (docs/model.md, "Gun aim"):
//! earth <- body = R_z(yaw) R_y(pitch) R_x(roll), barrel = R_z(turret) e_x
//! in the hull. ISO 8855: roll + right side down, pitch + nose down, yaw and
//! turret + left.

use armoured_vehicle::model::aim::{gun_aim, BodyHeights, GunAim, HullPose};
use armoured_vehicle::model::gun::{wrap_angle, Ammunition};
use armoured_vehicle::model::vehicle::{idx, SERIAL_STATE_LEN};
use armoured_vehicle::model::{Inputs, Outputs, Vehicle, VehicleParams};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

mod fmi_common;
use fmi_common::{fmi2OK, vr, Fmu};

type M3 = [[f64; 3]; 3];

fn rx(a: f64) -> M3 {
    let (s, c) = a.sin_cos();
    [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]
}
fn ry(a: f64) -> M3 {
    let (s, c) = a.sin_cos();
    [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
}
fn rz(a: f64) -> M3 {
    let (s, c) = a.sin_cos();
    [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
}
fn mul(a: M3, b: M3) -> M3 {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}
fn apply(a: M3, v: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| (0..3).map(|k| a[i][k] * v[k]).sum())
}

/// Body to earth.
fn hull(yaw: f64, roll: f64, pitch: f64) -> M3 {
    mul(rz(yaw), mul(ry(pitch), rx(roll)))
}

/// The barrel's unit vector in the earth frame.
fn barrel(yaw: f64, roll: f64, pitch: f64, turret: f64) -> [f64; 3] {
    apply(mul(hull(yaw, roll, pitch), rz(turret)), [1.0, 0.0, 0.0])
}

/// (azimuth, elevation) of an earth-frame direction, rad.
fn angles(u: [f64; 3]) -> (f64, f64) {
    (u[1].atan2(u[0]), u[2].asin())
}

#[derive(Clone, Copy, Default)]
struct Pose {
    yaw: f64,
    roll: f64,
    pitch: f64,
    turret: f64,
    yaw_rate: f64,
    roll_rate: f64,
    pitch_rate: f64,
    turret_rate: f64,
    x: f64,
    y: f64,
    heave: f64,
}

/// The vehicle's outputs with its state set to `pose` (through the
/// serialized state: time first, then the integrated state), the turret
/// commanded to `bearing`.
fn outputs_at(p: &VehicleParams, pose: Pose, bearing: f64) -> Outputs {
    let u = Inputs {
        turret_bearing_rad: bearing,
        ..Default::default()
    };
    let mut v = Vehicle::new(p.clone(), &u).expect("valid parameters");
    let mut s = [0.0; SERIAL_STATE_LEN];
    v.write_state(&mut s);
    for (i, value) in [
        (idx::YAW, pose.yaw),
        (idx::ROLL, pose.roll),
        (idx::PITCH, pose.pitch),
        (idx::TURRET, pose.turret),
        (idx::YAW_RATE, pose.yaw_rate),
        (idx::ROLL_RATE, pose.roll_rate),
        (idx::PITCH_RATE, pose.pitch_rate),
        (idx::TURRET_RATE, pose.turret_rate),
        (idx::X, pose.x),
        (idx::Y, pose.y),
        (idx::HEAVE, pose.heave),
    ] {
        s[1 + i] = value;
    }
    v.read_state(&s).expect("a finite state");
    v.outputs()
}

const YAWS: [f64; 7] = [-7.0, -1.0, 0.0, 0.3, 2.5, 6.2, 13.0];
const TURRETS: [f64; 9] = [
    -4.0, -3.0, -FRAC_PI_2, -0.5, 0.0, FRAC_PI_4, FRAC_PI_2, 3.1, PI,
];

/// A few units in the last place of an O(1) angle: each output is a
/// handful of roundings (sin, cos, products, atan2 of 1/2 ulp each) from
/// the exact value, and so is the matrix product here.
const ANGLE_TOL: f64 = 16.0 * f64::EPSILON;

#[test]
fn on_a_level_hull_the_azimuth_is_yaw_plus_turret_angle_exactly() {
    let p = VehicleParams::default();
    for yaw in YAWS {
        for turret in TURRETS {
            let pose = Pose {
                yaw,
                turret,
                yaw_rate: 0.2,
                turret_rate: -0.7,
                ..Default::default()
            };
            let o = outputs_at(&p, pose, turret);
            // Exact: the barrel's horizontal part is (cos b, sin b) with
            // the same bits as the turret's, so its angle from b is atan2(0, 1).
            assert_eq!(
                o.aim.azimuth_rad,
                yaw + turret,
                "yaw {yaw}, turret {turret}"
            );
            assert_eq!(o.aim.elevation_rad, 0.0, "yaw {yaw}, turret {turret}");
            assert_eq!(o.aim.aim_error_elevation_rad, 0.0);
            // The command laid from the initial heading: the error is the yaw
            // (wrapped), to the rounding of yaw + turret - turret.
            let err = o.aim.aim_error_azimuth_rad;
            assert!(
                (err - wrap_angle(yaw)).abs() <= ANGLE_TOL * (1.0 + yaw.abs() + turret.abs()),
                "yaw {yaw}, turret {turret}: {err}"
            );
            // (cos^2 + sin^2) and its products round: not bit-exact.
            let rate = o.aim.azimuth_rate_rad_s;
            assert!((rate - (0.2 - 0.7)).abs() <= 4.0 * f64::EPSILON, "{rate}");
            assert_eq!(o.aim.elevation_rate_rad_s, 0.0);
        }
    }
}

#[test]
fn a_pure_roll_tilts_the_elevation_as_the_rotation_dictates() {
    let p = VehicleParams::default();
    for roll in [-0.45, -0.1, 0.02, 0.2, 0.45] {
        for turret in TURRETS {
            for yaw in [0.0, 1.3, -4.0] {
                let o = outputs_at(
                    &p,
                    Pose {
                        yaw,
                        roll,
                        turret,
                        ..Default::default()
                    },
                    0.0,
                );
                let (az, el) = angles(barrel(yaw, roll, 0.0, turret));
                // The closed form: right side down lifts a barrel laid left.
                let closed = (roll.sin() * turret.sin()).asin();
                assert!((el - closed).abs() <= ANGLE_TOL, "{el} vs {closed}");
                assert!(
                    (o.aim.elevation_rad - el).abs() <= ANGLE_TOL,
                    "roll {roll}, turret {turret}: {} vs {el}",
                    o.aim.elevation_rad
                );
                assert!(
                    wrap_angle(o.aim.azimuth_rad - az).abs() <= ANGLE_TOL * (1.0 + yaw.abs()),
                    "roll {roll}, turret {turret}: {} vs {az}",
                    o.aim.azimuth_rad
                );
            }
        }
        // Broadside left, the barrel rises by the roll angle itself.
        let o = outputs_at(
            &p,
            Pose {
                roll,
                turret: FRAC_PI_2,
                ..Default::default()
            },
            0.0,
        );
        assert!(
            (o.aim.elevation_rad - roll).abs() <= ANGLE_TOL,
            "{}",
            o.aim.elevation_rad
        );
    }
}

#[test]
fn a_pure_pitch_tilts_the_elevation_as_the_rotation_dictates() {
    let p = VehicleParams::default();
    for pitch in [-0.3, -0.05, 0.01, 0.3] {
        for turret in TURRETS {
            let o = outputs_at(
                &p,
                Pose {
                    pitch,
                    turret,
                    yaw: 0.7,
                    ..Default::default()
                },
                0.0,
            );
            let (az, el) = angles(barrel(0.7, 0.0, pitch, turret));
            // Nose down lowers a barrel laid forward.
            let closed = (-pitch.sin() * turret.cos()).asin();
            assert!((el - closed).abs() <= ANGLE_TOL, "{el} vs {closed}");
            assert!(
                (o.aim.elevation_rad - el).abs() <= ANGLE_TOL,
                "pitch {pitch}, turret {turret}"
            );
            assert!(wrap_angle(o.aim.azimuth_rad - az).abs() <= ANGLE_TOL * 2.0);
        }
    }
}

#[test]
fn combined_yaw_roll_and_pitch_follow_the_rotation_order() {
    let p = VehicleParams::default();
    for (yaw, roll, pitch) in [(0.4, 0.3, -0.2), (-2.0, -0.4, 0.25), (5.0, 0.15, 0.35)] {
        for turret in TURRETS {
            let o = outputs_at(
                &p,
                Pose {
                    yaw,
                    roll,
                    pitch,
                    turret,
                    ..Default::default()
                },
                turret,
            );
            let (az, el) = angles(barrel(yaw, roll, pitch, turret));
            assert!((o.aim.elevation_rad - el).abs() <= ANGLE_TOL);
            assert!(wrap_angle(o.aim.azimuth_rad - az).abs() <= ANGLE_TOL * (1.0 + yaw.abs()));
            // The other order (roll outside pitch) differs at these angles:
            // the test would see a wrong order.
            let other = apply(
                mul(rz(yaw), mul(rx(roll), mul(ry(pitch), rz(turret)))),
                [1.0, 0.0, 0.0],
            );
            let (az2, el2) = angles(other);
            let differs = (el2 - el).abs() + wrap_angle(az2 - az).abs();
            assert!(
                turret.sin() * turret.cos() == 0.0 || differs > 1e-4,
                "{differs}"
            );
            // Continuous: the turret angle plus a correction less than pi.
            assert!((o.aim.azimuth_rad - yaw - turret).abs() < FRAC_PI_2);
        }
    }
}

#[test]
fn the_muzzle_is_the_centre_of_gravity_plus_the_rotated_lever() {
    let p = VehicleParams::default();
    let (g, r) = (&p.gun, &p.ride);
    assert_eq!(g.barrel_length_m, 5.25, "the KwK 42's L/70 barrel");
    let h = r.cg_height_m;
    // h' above the roll axis, which joins the two roll centres.
    let wheelbase = r.cg_to_front_axle_m + r.cg_to_rear_axle_m;
    let axis = (r.roll_centre_height_front_m * r.cg_to_rear_axle_m
        + r.roll_centre_height_rear_m * r.cg_to_front_axle_m)
        / wheelbase;
    let h_arm = h - axis;
    for (yaw, roll, pitch, turret) in [
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.0, FRAC_PI_2),
        (0.3, 0.2, -0.05, 1.0),
        (-3.0, -0.4, 0.3, -2.5),
        (8.0, 0.1, 0.1, 3.0),
    ] {
        let pose = Pose {
            yaw,
            roll,
            pitch,
            turret,
            x: 120.0,
            y: -3.5,
            heave: -0.04,
            ..Default::default()
        };
        let o = outputs_at(&p, pose, 0.0);
        // The sprung centre of gravity: rolled about the roll axis (h'
        // sin phi to the right), pitched about the ground (h sin theta
        // ahead), heaved.
        let cg_heading = [h * pitch.sin(), -h_arm * roll.sin(), 0.0];
        let cg_earth = apply(rz(yaw), cg_heading);
        let cg = [pose.x + cg_earth[0], pose.y + cg_earth[1], h + pose.heave];
        let lever = [
            -g.trunnion_offset_m + g.barrel_length_m * turret.cos(),
            g.barrel_length_m * turret.sin(),
            g.trunnion_height_m - h,
        ];
        let arm = apply(hull(yaw, roll, pitch), lever);
        let want: [f64; 3] = std::array::from_fn(|i| cg[i] + arm[i]);
        let got = [o.aim.muzzle_x_m, o.aim.muzzle_y_m, o.aim.muzzle_z_m];
        for i in 0..3 {
            // A few ulps of the 120 m position.
            assert!(
                (got[i] - want[i]).abs() <= 1e-12,
                "{i}: {got:?} vs {want:?}"
            );
        }
        // The muzzle is the barrel's length from the trunnion, along the barrel.
        let trunnion_lever = [-g.trunnion_offset_m, 0.0, g.trunnion_height_m - h];
        let t = apply(hull(yaw, roll, pitch), trunnion_lever);
        let along: [f64; 3] = std::array::from_fn(|i| (got[i] - cg[i] - t[i]) / g.barrel_length_m);
        let u = barrel(yaw, roll, pitch, turret);
        for i in 0..3 {
            assert!((along[i] - u[i]).abs() <= 1e-12, "{along:?} vs {u:?}");
        }
    }
    // At rest, laid forward: c_fire behind the centre of gravity, the barrel ahead.
    let o = outputs_at(&p, Pose::default(), 0.0);
    assert_eq!(o.aim.muzzle_x_m, -g.trunnion_offset_m + g.barrel_length_m);
    assert_eq!(o.aim.muzzle_y_m, 0.0);
    assert!((o.aim.muzzle_z_m - g.trunnion_height_m).abs() <= 4.0 * f64::EPSILON);
}

/// A firing run at `speed_m_s`, turret at `bearing`, one shot of `round` at
/// 0.5 s, internal step `h`: every step's outputs.
fn firing_run(round: Ammunition, bearing: f64, speed_m_s: f64, h: f64, t_end: f64) -> Vec<Outputs> {
    let mut p = VehicleParams::default();
    p.gun.ammunition = round;
    p.sim.step_s = h;
    p.sim.initial_speed_m_s = speed_m_s;
    let mut u = Inputs {
        turret_bearing_rad: bearing,
        ..Default::default()
    };
    let mut v = Vehicle::new(p, &u).expect("valid parameters");
    let n = (t_end / h).round() as usize;
    let mut out = Vec::with_capacity(n);
    for k in 1..=n {
        u.fire_trigger = (k as f64 * h) > 0.5 && (k as f64 * h) < 0.5 + 2.0 * h;
        v.advance_to(k as f64 * h, &u).expect("step");
        out.push(v.outputs());
    }
    out
}

/// The analytic rates against a centred difference of the angles on the
/// same grid. The difference of a function with a continuous first and a
/// bounded second derivative differs from the derivative by at most
/// (h/2) max|A''| (Taylor with the integral remainder; the recoil pulse
/// makes A'' jump, so the h^2 bound of a smooth function does not hold at
/// its edges). max|A''| is taken from the analytic rates' own differences,
/// times 2 for the sampling.
fn check_rates(
    out: &[Outputs],
    h: f64,
    angle: fn(&Outputs) -> f64,
    rate: fn(&Outputs) -> f64,
    what: &str,
) {
    let max_second = out
        .windows(2)
        .map(|w| ((rate(&w[1]) - rate(&w[0])) / h).abs())
        .fold(0.0, f64::max);
    let max_rate = out.iter().map(|o| rate(o).abs()).fold(0.0, f64::max);
    // Rounding of the difference: a few ulps of the angle over 2h.
    let tol = h / 2.0 * 2.0 * max_second + 8.0 * f64::EPSILON * 10.0 / (2.0 * h);
    assert!(
        max_rate > 50.0 * tol,
        "{what}: the run must move it ({max_rate} vs tolerance {tol})"
    );
    for (k, w) in out.windows(3).enumerate() {
        let centred = (angle(&w[2]) - angle(&w[0])) / (2.0 * h);
        let analytic = rate(&w[1]);
        assert!(
            (centred - analytic).abs() <= tol,
            "{what} at step {}: centred {centred}, analytic {analytic}, tolerance {tol}",
            k + 1
        );
    }
}

#[test]
fn the_rates_are_the_derivatives_of_the_angles_along_a_firing_run() {
    let h = 1e-4;
    for (round, bearing) in [
        (Ammunition::KWK42_75MM, FRAC_PI_2),
        (Ammunition::S60_57MM, FRAC_PI_4),
    ] {
        let out = firing_run(round, bearing, 60.0 / 3.6, h, 1.5);
        check_rates(
            &out,
            h,
            |o| o.aim.azimuth_rad,
            |o| o.aim.azimuth_rate_rad_s,
            "azimuth",
        );
        check_rates(
            &out,
            h,
            |o| o.aim.elevation_rad,
            |o| o.aim.elevation_rate_rad_s,
            "elevation",
        );
        // The shot carried the aim off the commanded line.
        let peak = out
            .iter()
            .map(|o| o.aim.aim_error_azimuth_rad.abs())
            .fold(0.0, f64::max);
        assert!(peak > 1e-3, "peak azimuth error {peak}");
    }
}

#[test]
fn along_a_run_the_aim_is_the_rotation_of_the_state() {
    let h = 1e-3;
    let out = firing_run(Ammunition::KWK42_75MM, FRAC_PI_4, 40.0 / 3.6, h, 2.0);
    for o in &out {
        let (az, el) = angles(barrel(
            o.yaw_angle_rad,
            o.roll_angle_rad,
            o.pitch_angle_rad,
            o.turret_angle_rad,
        ));
        assert!((o.aim.elevation_rad - el).abs() <= ANGLE_TOL);
        assert!(wrap_angle(o.aim.azimuth_rad - az).abs() <= ANGLE_TOL);
        // The error against the line laid from the initial heading.
        let err = wrap_angle(az - FRAC_PI_4);
        assert!((o.aim.aim_error_azimuth_rad - err).abs() <= ANGLE_TOL);
        assert_eq!(o.aim.aim_error_elevation_rad, o.aim.elevation_rad);
    }
}

#[test]
fn the_azimuth_is_continuous_through_the_turrets_wrap_around() {
    // Laid at 3.0 rad, commanded to -3.0 rad: the short way round is
    // through pi, and the turret angle goes on to -3.0 + 2 pi.
    let h = 1e-3;
    let p = VehicleParams::default();
    let mut u = Inputs {
        turret_bearing_rad: 3.0,
        ..Default::default()
    };
    let mut v = Vehicle::new(p, &u).expect("valid parameters");
    u.turret_bearing_rad = -3.0;
    let mut last = v.outputs().aim.azimuth_rad;
    let mut max_jump: f64 = 0.0;
    for k in 1..=3000 {
        v.advance_to(k as f64 * h, &u).expect("step");
        let o = v.outputs();
        max_jump = max_jump.max((o.aim.azimuth_rad - last).abs());
        last = o.aim.azimuth_rad;
        let e = o.aim.aim_error_azimuth_rad;
        assert!(e > -PI && e <= PI, "wrapped error {e}");
    }
    let o = v.outputs();
    // 40 deg/s at most: 0.7 mrad a step, nothing near 2 pi.
    assert!(max_jump < 1e-3, "largest step of the azimuth {max_jump}");
    assert!(
        o.turret_angle_rad > PI,
        "the turret went through pi: {}",
        o.turret_angle_rad
    );
    assert!(
        (o.aim.azimuth_rad - (2.0 * PI - 3.0)).abs() < 0.01,
        "{}",
        o.aim.azimuth_rad
    );
    // The error is against the line, not the number: small, not 2 pi.
    assert!(
        o.aim.aim_error_azimuth_rad.abs() < 0.01,
        "{}",
        o.aim.aim_error_azimuth_rad
    );
    // Many turns of the hull: the azimuth keeps counting.
    let o = outputs_at(
        &VehicleParams::default(),
        Pose {
            yaw: 20.0,
            turret: 1.0,
            ..Default::default()
        },
        1.0,
    );
    assert_eq!(o.aim.azimuth_rad, 21.0);
}

#[test]
fn the_fmus_aim_outputs_are_the_rotation_of_its_attitude_outputs() {
    // The FMU's default experiment: broadside left, its own shot at 1.5 s.
    let f = Fmu::initialized();
    let bearing = f.real(vr("turret_bearing"));
    assert_eq!(bearing, FRAC_PI_2);
    assert_eq!(
        f.real(vr("gun_azimuth")),
        bearing,
        "laid on the bearing at rest"
    );
    assert_eq!(f.real(vr("aim_error_azimuth")), 0.0);
    let mut peak_elevation: f64 = 0.0;
    for k in 0..2500 {
        assert_eq!(f.step(k as f64 * 1e-3, 1e-3), fmi2OK);
        let [yaw, roll, pitch, turret] =
            ["yaw_angle", "roll_angle", "pitch_angle", "turret_angle"].map(|n| f.real(vr(n)));
        let (az, el) = angles(barrel(yaw, roll, pitch, turret));
        let azimuth = f.real(vr("gun_azimuth"));
        let elevation = f.real(vr("gun_elevation"));
        assert!(wrap_angle(azimuth - az).abs() <= ANGLE_TOL, "step {k}");
        assert!((elevation - el).abs() <= ANGLE_TOL, "step {k}");
        let err = f.real(vr("aim_error_azimuth"));
        assert!(
            (err - wrap_angle(az - bearing)).abs() <= ANGLE_TOL,
            "step {k}"
        );
        assert_eq!(f.real(vr("aim_error_elevation")), elevation);
        peak_elevation = peak_elevation.max(elevation);
    }
    // The shot rolled the hull right side down, lifting the barrel on the left.
    assert!(peak_elevation > 0.1, "{peak_elevation}");
}

#[test]
fn on_a_banked_and_graded_road_the_road_tilt_comes_between_heading_and_hull() {
    let p = VehicleParams::default();
    let body = BodyHeights {
        cg_height_m: 1.0,
        roll_arm_m: 0.55,
    };
    for (bank, grade) in [(0.2, 0.0), (0.0, 0.12), (-0.15, -0.1), (0.1, 0.25)] {
        for (yaw, roll, pitch, turret) in [
            (0.0, 0.0, 0.0, FRAC_PI_2),
            (0.7, 0.1, -0.05, 0.4),
            (-2.0, -0.3, 0.2, -2.8),
        ] {
            let pose = HullPose {
                yaw_rad: yaw,
                roll_rad: roll,
                pitch_rad: pitch,
                turret_rad: turret,
                frame_x_m: 30.0,
                frame_y_m: 2.0,
                heave_m: 0.03,
                road_bank_rad: bank,
                road_grade_rad: grade,
                ..Default::default()
            };
            let a = gun_aim(&p.gun, &body, &pose, turret);
            // The road: a negative pitch by the grade, then a roll by the bank.
            let road = mul(rz(yaw), mul(ry(-grade), rx(bank)));
            let earth = mul(road, mul(ry(pitch), rx(roll)));
            let u = apply(mul(earth, rz(turret)), [1.0, 0.0, 0.0]);
            let (az, el) = angles(u);
            assert!(
                (a.elevation_rad - el).abs() <= ANGLE_TOL,
                "{bank} {grade}: {} vs {el}",
                a.elevation_rad
            );
            assert!(wrap_angle(a.azimuth_rad - az).abs() <= ANGLE_TOL * 4.0);
            let cg_road = [pitch.sin(), -0.55 * roll.sin(), 1.0 + 0.03];
            let cg_off = apply(road, cg_road);
            let g = &p.gun;
            let lever = apply(
                earth,
                [
                    -g.trunnion_offset_m + g.barrel_length_m * turret.cos(),
                    g.barrel_length_m * turret.sin(),
                    g.trunnion_height_m - 1.0,
                ],
            );
            let want = [
                30.0 + cg_off[0] + lever[0],
                2.0 + cg_off[1] + lever[1],
                cg_off[2] + lever[2],
            ];
            let got = [a.muzzle_x_m, a.muzzle_y_m, a.muzzle_z_m];
            for i in 0..3 {
                assert!((got[i] - want[i]).abs() <= 1e-13, "{got:?} vs {want:?}");
            }
        }
        // Uphill ahead lifts a barrel laid forward by the grade; a bank with
        // the left side higher lifts one laid left by the bank.
        let level = HullPose {
            road_bank_rad: bank,
            road_grade_rad: grade,
            ..Default::default()
        };
        let ahead = gun_aim(&p.gun, &body, &level, 0.0);
        assert!((ahead.elevation_rad - grade).abs() <= ANGLE_TOL);
        let left = gun_aim(
            &p.gun,
            &body,
            &HullPose {
                turret_rad: FRAC_PI_2,
                ..level
            },
            0.0,
        );
        let want = (grade.cos() * bank.sin()).asin();
        assert!((left.elevation_rad - want).abs() <= ANGLE_TOL);
    }
}

/// A smooth attitude history with its exact derivatives: angles, rates.
fn smooth_pose(t: f64, bank: f64, grade: f64) -> HullPose {
    HullPose {
        yaw_rad: 0.5 * t + 0.1 * t.sin(),
        yaw_rate_rad_s: 0.5 + 0.1 * t.cos(),
        roll_rad: 0.3 * (2.0 * t).sin(),
        roll_rate_rad_s: 0.6 * (2.0 * t).cos(),
        pitch_rad: 0.2 * (3.0 * t).cos(),
        pitch_rate_rad_s: -0.6 * (3.0 * t).sin(),
        turret_rad: 1.0 + 0.8 * (1.5 * t).sin(),
        turret_rate_rad_s: 1.2 * (1.5 * t).cos(),
        road_bank_rad: bank,
        road_grade_rad: grade,
        ..Default::default()
    }
}

#[test]
fn on_a_smooth_motion_the_rates_are_the_derivatives_to_the_step_squared() {
    // Smooth angles: the centred difference's error is h^2/6 |A'''| at
    // most; |A'''| is bounded here by the third difference on a step of
    // 0.01 s (times 2 for its sampling).
    let p = VehicleParams::default();
    let body = BodyHeights {
        cg_height_m: 1.0,
        roll_arm_m: 0.55,
    };
    let (h, big) = (1e-4, 1e-2);
    for (bank, grade) in [(0.0, 0.0), (0.15, -0.1)] {
        let at = |t: f64| gun_aim(&p.gun, &body, &smooth_pose(t, bank, grade), 0.0);
        for (name, angle, rate) in [
            (
                "azimuth",
                (|a: &GunAim| a.azimuth_rad) as fn(&GunAim) -> f64,
                (|a: &GunAim| a.azimuth_rate_rad_s) as fn(&GunAim) -> f64,
            ),
            (
                "elevation",
                |a: &GunAim| a.elevation_rad,
                |a: &GunAim| a.elevation_rate_rad_s,
            ),
        ] {
            let third = (0..400)
                .map(|k| {
                    let t = k as f64 * big;
                    let f = |j: f64| angle(&at(t + j * big));
                    ((f(3.0) - 3.0 * f(2.0) + 3.0 * f(1.0) - f(0.0)) / big.powi(3)).abs()
                })
                .fold(0.0, f64::max);
            let tol = h * h / 6.0 * 2.0 * third + 16.0 * f64::EPSILON * 4.0 / (2.0 * h);
            let mut worst: f64 = 0.0;
            for k in 0..4000 {
                let t = k as f64 * 1e-3;
                let centred = (angle(&at(t + h)) - angle(&at(t - h))) / (2.0 * h);
                let err = (centred - rate(&at(t))).abs();
                worst = worst.max(err);
                assert!(err <= tol, "{name} at {t} s: {err} > {tol}");
            }
            assert!(
                tol < 1e-5,
                "{name}: the tolerance must be tight ({tol}, worst {worst})"
            );
        }
    }
}
