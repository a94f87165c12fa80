//! The ground inputs (model/ground.rs): bank and grade against statics the
//! test writes from first principles, road-height steps against the
//! spring/tyre series, a mu-split's yaw, the bank's mirror symmetry, and
//! bad ground inputs refused with the vehicle left usable.
use armoured_vehicle::model::vehicle::{idx, Evaluation, StepError};
use armoured_vehicle::model::{Inputs, Vehicle, VehicleParams, GRAVITY_M_S2};
use nalgebra::{Matrix3, Matrix4, Vector3, Vector4};

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

/// At rest, the speed governor holding it there (so that a grade is
/// held without creep), the tyres' aligning moments made negligible (the
/// smallest trail scale: the statics share the side force between the
/// axles as the weight, which aligning moments would shift).
fn at_rest() -> VehicleParams {
    held_at(0.0)
}

fn held_at(speed_m_s: f64) -> VehicleParams {
    let mut p = VehicleParams::default();
    p.sim.initial_speed_m_s = speed_m_s;
    p.powertrain.speed_gain_nm_per_m_s = 20_000.0;
    p.powertrain.speed_integral_gain_nm_per_m = 20_000.0;
    p.tyre.trail_scale = 0.05;
    p
}

/// Runs `p` to `t_s` with `u` held and returns the vehicle.
fn run(p: &VehicleParams, u: &Inputs, t_s: f64) -> Vehicle {
    let mut v = Vehicle::new(p.clone(), u).unwrap();
    v.advance_to(t_s, u).unwrap();
    v
}

fn banked(bank_rad: f64) -> Inputs {
    Inputs {
        road_bank_rad: bank_rad,
        ..Default::default()
    }
}

/// Statics of the vehicle at rest on a bank, small angles, written from
/// the free bodies. Gravity in the road's axes has the sideways component
/// a = g sin(bank) (to the right for a positive bank) and the normal one
/// g_n = g cos(bank). Sprung body (mass m_s, CG h' above the roll axis
/// through the roll centres, springs k_s at +-t/2, bars k_bar): about the
/// roll axis, m_s a h' + m_s g_n h' phi = sum_k K_k (phi - phi_k), with
/// K_k = k_s t^2 / 2 + k_bar,k. Axle k (a rigid beam, wheels of mass m_w at
/// the hubs, R above the road; the body's share m_s,k of the side force
/// enters through the link at the roll centre h_rc,k; the contact points lie
/// R below the hubs in the wheel planes, so they move R phi_k sideways):
/// about its centre,
/// t dF_k = K_k (phi - phi_k) + h_rc,k m_s,k a + R 2 m_w a + R phi_k W_k,
/// W_k the axle's load; the tyres (k_t each)
/// give t dF_k = k_t t^2 / 2 phi_k. Returns (phi, [dF_front, dF_rear]),
/// dF_k = (F_z,right - F_z,left) / 2 of axle k, N.
fn bank_statics(p: &VehicleParams, bank_rad: f64) -> (f64, [f64; 2]) {
    let r = &p.ride;
    let g = GRAVITY_M_S2;
    let (a, gn) = (g * bank_rad.sin(), g * bank_rad.cos());
    let t = r.track_width_m;
    let big_r = p.handling.tyre_radius_m;
    let wheelbase = r.cg_to_front_axle_m + r.cg_to_rear_axle_m;
    let share = [
        r.cg_to_rear_axle_m / wheelbase,
        r.cg_to_front_axle_m / wheelbase,
    ];
    let hrc = [r.roll_centre_height_front_m, r.roll_centre_height_rear_m];
    let roll_axis_at_cg = hrc[0] + (hrc[1] - hrc[0]) * r.cg_to_front_axle_m / wheelbase;
    let arm = r.cg_height_m - roll_axis_at_cg;
    let ks = [
        r.suspension_stiffness_n_m * t * t / 2.0 + r.anti_roll_front_nm_rad,
        r.suspension_stiffness_n_m * t * t / 2.0 + r.anti_roll_rear_nm_rad,
    ];
    let kt = r.tyre_stiffness_n_m * t * t / 2.0;
    let ms = r.sprung_mass_kg;
    let mu = 2.0 * r.wheel_mass_kg;
    let axle_load = [0, 1].map(|k| (ms * share[k] + mu) * gn);
    // Unknowns (phi, phi_front, phi_rear).
    let m = Matrix3::new(
        ks[0] + ks[1] - ms * gn * arm,
        -ks[0],
        -ks[1],
        -ks[0],
        kt + ks[0] - big_r * axle_load[0],
        0.0,
        -ks[1],
        0.0,
        kt + ks[1] - big_r * axle_load[1],
    );
    let rhs = Vector3::new(
        ms * a * arm,
        hrc[0] * ms * share[0] * a + big_r * mu * a,
        hrc[1] * ms * share[1] * a + big_r * mu * a,
    );
    let x = m.lu().solve(&rhs).unwrap();
    (x[0], [kt * x[1] / t, kt * x[2] / t])
}

#[test]
fn standing_on_a_bank_the_load_transfer_and_roll_are_the_statics() {
    let p = at_rest();
    for bank_deg in [3.0_f64, -3.0, 6.0] {
        let bank = bank_deg.to_radians();
        let v = run(&p, &banked(bank), 12.0);
        let o = v.outputs();
        let (roll, transfer) = bank_statics(&p, bank);
        let fz = o.normal_load_n;
        let measured = [0.5 * (fz[1] - fz[0]), 0.5 * (fz[3] - fz[2])];
        println!(
            "bank {bank_deg} deg: roll {:.4} deg (statics {:.4}), transfer {measured:.1?} N (statics {transfer:.1?})",
            o.roll_angle_rad.to_degrees(),
            roll.to_degrees()
        );
        // Settled: the body no longer rolls.
        assert!(v.state()[idx::ROLL_RATE].abs() < 1e-4);
        assert!(
            close(o.roll_angle_rad, roll, 0.01),
            "roll {} vs {roll}",
            o.roll_angle_rad
        );
        for k in 0..2 {
            assert!(
                close(measured[k], transfer[k], 0.01),
                "axle {k}: {} vs {}",
                measured[k],
                transfer[k]
            );
        }
        // A positive bank (left side higher) loads the right wheels and
        // rolls the body to the right (positive ISO roll).
        assert_eq!(measured[0].signum(), bank.signum());
        assert_eq!(o.roll_angle_rad.signum(), bank.signum());
        // The road's normal carries the weight's normal component.
        let weight_n = (p.ride.sprung_mass_kg + 4.0 * p.ride.wheel_mass_kg) * GRAVITY_M_S2;
        assert!(close(fz.iter().sum::<f64>(), weight_n * bank.cos(), 1e-4));
    }
}

#[test]
fn the_bank_is_mirror_symmetric() {
    let p = at_rest();
    let left = run(&p, &banked(0.08), 5.0).outputs();
    let right = run(&p, &banked(-0.08), 5.0).outputs();
    let (l, r) = (left.normal_load_n, right.normal_load_n);
    for (a, b) in [(0, 1), (1, 0), (2, 3), (3, 2)] {
        assert!(close(l[a], r[b], 1e-9), "{l:?} vs {r:?}");
    }
    assert!(close(left.roll_angle_rad, -right.roll_angle_rad, 1e-9));
    assert!(close(
        left.lateral_speed_m_s,
        -right.lateral_speed_m_s,
        1e-6
    ));
}

/// Statics of the vehicle at rest on a grade with the road raised by
/// `road_m` [front, rear] under both wheels of an axle, small angles, from
/// the free bodies. Per corner: tyre F_z = T - k_t (z - road), spring
/// F_s = S + k_s (z - z_b + x theta) (the body point x from the CG is at
/// z_b - x theta, pitch + nose down), T and S the level static loads. Each
/// wheel: F_z - F_s - m_w g_n +- P = 0 (+ front), P = 4 m_w g sin(grade) R / (2 L)
/// the wheels' weight along the road at hub height moving load rearwards
/// (uphill). Body: 2 (F_sf + F_sr) = m_s g_n; about its ground point, with
/// the longitudinal forces reaching it at the ground and its weight
/// displaced h theta forwards by the pitch,
/// 2 l_r F_sr - 2 l_f F_sf - h m_s g sin(grade) + h theta m_s g_n = 0.
/// Returns (hub displacement [front, rear], heave, pitch, axle loads
/// [front, rear]).
fn pitch_statics(
    p: &VehicleParams,
    grade_rad: f64,
    road_m: [f64; 2],
) -> ([f64; 2], f64, f64, [f64; 2]) {
    let r = &p.ride;
    let g = GRAVITY_M_S2;
    let (gs, gn) = (g * grade_rad.sin(), g * grade_rad.cos());
    let (lf, lr) = (r.cg_to_front_axle_m, r.cg_to_rear_axle_m);
    let wheelbase = lf + lr;
    let (ks, kt) = (r.suspension_stiffness_n_m, r.tyre_stiffness_n_m);
    let (ms, mw, h) = (r.sprung_mass_kg, r.wheel_mass_kg, r.cg_height_m);
    let spring0 = [
        ms * g * lr / (2.0 * wheelbase),
        ms * g * lf / (2.0 * wheelbase),
    ];
    let tyre0 = spring0.map(|s| s + mw * g);
    let pair = 4.0 * mw * gs * p.handling.tyre_radius_m / (2.0 * wheelbase);
    // Unknowns (z_f, z_r, z_b, theta). F_s = spring0 + ks (z - z_b + x theta).
    let x = [lf, -lr];
    // Wheel k: tyre0 - kt (z - road) - spring0 - ks (z - z_b + x theta) - mw gn + sign pair = 0.
    let mut m = Matrix4::zeros();
    let mut rhs = Vector4::zeros();
    for k in 0..2 {
        m[(k, k)] = -kt - ks;
        m[(k, 2)] = ks;
        m[(k, 3)] = -ks * x[k];
        // The pair lifts the front wheels (uphill) and presses the rear.
        let sign = if k == 0 { 1.0 } else { -1.0 };
        rhs[k] = -(tyre0[k] + kt * road_m[k] - spring0[k] - mw * gn + sign * pair);
    }
    // Heave: 2 sum F_s = ms gn.
    m[(2, 0)] = 2.0 * ks;
    m[(2, 1)] = 2.0 * ks;
    m[(2, 2)] = -4.0 * ks;
    m[(2, 3)] = 2.0 * ks * (x[0] + x[1]);
    rhs[2] = ms * gn - 2.0 * (spring0[0] + spring0[1]);
    // Pitch: -2 sum x F_s - h ms g sin + h theta ms gn = 0.
    for k in 0..2 {
        m[(3, k)] = -2.0 * x[k] * ks;
    }
    m[(3, 2)] = 2.0 * ks * (x[0] + x[1]);
    m[(3, 3)] = -2.0 * ks * (x[0] * x[0] + x[1] * x[1]) + h * ms * gn;
    rhs[3] = 2.0 * (x[0] * spring0[0] + x[1] * spring0[1]) + h * ms * gs;
    let s = m.lu().solve(&rhs).unwrap();
    let loads = [0, 1].map(|k| 2.0 * (tyre0[k] - kt * (s[k] - road_m[k])));
    ([s[0], s[1]], s[2], s[3], loads)
}

#[test]
fn standing_on_a_grade_the_longitudinal_load_transfer_is_the_statics() {
    let p = at_rest();
    let (_, _, _, level) = pitch_statics(&p, 0.0, [0.0; 2]);
    for grade_deg in [4.0_f64, -4.0, 8.0] {
        let grade = grade_deg.to_radians();
        let u = Inputs {
            road_grade_rad: grade,
            ..Default::default()
        };
        let v = run(&p, &u, 12.0);
        let fz = v.outputs().normal_load_n;
        let (_, _, pitch, loads) = pitch_statics(&p, grade, [0.0; 2]);
        // The front axle's load lost against the level road: the grade's
        // transfer and the smaller normal component of the weight.
        let transfer = level[0] - loads[0];
        let measured = level[0] - (fz[0] + fz[1]);
        println!(
            "grade {grade_deg} deg: front to rear {measured:.1} N (statics {transfer:.1}), pitch {:.4} deg (statics {:.4})",
            v.state()[idx::PITCH].to_degrees(),
            pitch.to_degrees()
        );
        assert!(close(measured, transfer, 0.01), "{measured} vs {transfer}");
        assert!(close(v.state()[idx::PITCH], pitch, 0.01));
        // Uphill moves load to the rear and pitches the nose up.
        assert_eq!(measured.signum(), grade.signum());
    }
}

#[test]
fn holding_speed_on_a_grade_takes_the_drive_torque_of_the_statics() {
    let p = held_at(20.0 / 3.6);
    let level = run(&p, &Inputs::default(), 20.0).outputs();
    let grade = 3.0_f64.to_radians();
    let u = Inputs {
        road_grade_rad: grade,
        ..Default::default()
    };
    let uphill = run(&p, &u, 20.0).outputs();
    // The wheels push the weight's component along the road besides what
    // they pushed on the level, and rolling resistance follows the normal load.
    let m = p.ride.sprung_mass_kg + 4.0 * p.ride.wheel_mass_kg;
    let radius = p.handling.tyre_radius_m;
    let crr = p.handling.rolling_resistance_coefficient;
    let extra = m * GRAVITY_M_S2 * (grade.sin() + (grade.cos() - 1.0) * crr) * radius;
    let measured = uphill.drive_torque_nm - level.drive_torque_nm;
    println!("extra drive torque {measured:.1} N m (statics {extra:.1})");
    assert!(close(
        uphill.longitudinal_speed_m_s,
        p.sim.initial_speed_m_s,
        1e-3
    ));
    assert!(close(measured, extra, 0.01), "{measured} vs {extra}");
}

#[test]
fn a_road_step_under_the_front_axle_lifts_it_by_the_series_statics() {
    let p = at_rest();
    let step_m = 0.03;
    let u = Inputs {
        road_height_m: [step_m, step_m, 0.0, 0.0],
        ..Default::default()
    };
    let v = run(&p, &u, 8.0);
    let x = v.state();
    let (hub, heave, pitch, loads) = pitch_statics(&p, 0.0, [step_m, 0.0]);
    println!(
        "front hubs {:.5} m (statics {:.5}), rear {:.5} ({:.5}), heave {:.5} ({heave:.5}), pitch {:.5} ({pitch:.5})",
        x[idx::WHEEL_Z],
        hub[0],
        x[idx::WHEEL_Z + 2],
        hub[1],
        x[idx::HEAVE],
        x[idx::PITCH]
    );
    assert!(close(x[idx::WHEEL_Z], hub[0], 0.01));
    assert!(close(x[idx::WHEEL_Z + 1], hub[0], 0.01));
    assert!(close(x[idx::HEAVE], heave, 0.01));
    assert!(close(x[idx::PITCH], pitch, 0.01));
    // The rigid-body part: the front rises by the step less what the
    // springs and tyres in series give to the load the pitch moves.
    let series = p.ride.suspension_stiffness_n_m * p.ride.tyre_stiffness_n_m
        / (p.ride.suspension_stiffness_n_m + p.ride.tyre_stiffness_n_m);
    let (_, _, _, level) = pitch_statics(&p, 0.0, [0.0; 2]);
    let front_corner_rise = x[idx::HEAVE] - p.ride.cg_to_front_axle_m * x[idx::PITCH];
    let expected = step_m + (level[0] - loads[0]) / (2.0 * series);
    assert!(
        close(front_corner_rise, expected, 0.01),
        "{front_corner_rise} vs {expected}"
    );
    let fz = v.outputs().normal_load_n;
    assert!(close(fz[0] + fz[1], loads[0], 0.01));
}

#[test]
fn a_road_rising_under_all_wheels_lifts_the_vehicle_rigidly() {
    let p = at_rest();
    let u = Inputs {
        road_height_m: [0.05; 4],
        ..Default::default()
    };
    let v = run(&p, &u, 8.0);
    let x = v.state();
    assert!((x[idx::HEAVE] - 0.05).abs() < 1e-5, "{}", x[idx::HEAVE]);
    for i in 0..4 {
        assert!((x[idx::WHEEL_Z + i] - 0.05).abs() < 1e-5);
    }
    let level = run(&p, &Inputs::default(), 8.0).outputs().normal_load_n;
    let fz = v.outputs().normal_load_n;
    for i in 0..4 {
        assert!(close(fz[i], level[i], 1e-4));
    }
}

#[test]
fn the_road_rate_damps_the_tyre() {
    // A road rising at a constant rate under a wheel loads its tyre by
    // its damping at once: the first step's normal load rises with it.
    let p = at_rest();
    let rate = 0.5;
    let u = Inputs {
        road_height_rate_m_s: [rate, 0.0, 0.0, 0.0],
        ..Default::default()
    };
    let mut still = Vehicle::new(p.clone(), &Inputs::default()).unwrap();
    let mut rising = Vehicle::new(p.clone(), &u).unwrap();
    still.advance_to(0.001, &Inputs::default()).unwrap();
    rising.advance_to(0.001, &u).unwrap();
    let gain = rising.outputs().normal_load_n[0] - still.outputs().normal_load_n[0];
    assert!(gain > 0.0, "{gain}");
}

#[test]
fn braking_on_a_mu_split_yaws_towards_the_high_friction_side() {
    let mut p = VehicleParams::default();
    p.sim.initial_speed_m_s = 50.0 / 3.6;
    for (low_left, expected_sign) in [(true, -1.0), (false, 1.0)] {
        let friction = if low_left {
            [0.2, 1.0, 0.2, 1.0]
        } else {
            [1.0, 0.2, 1.0, 0.2]
        };
        let u = Inputs {
            road_friction_scale: friction,
            brake_torque_nm: [3000.0; 4],
            ..Default::default()
        };
        let v = run(&p, &u, 1.0);
        let o = v.outputs();
        // The high-friction side brakes harder: its longitudinal forces
        // pull the vehicle round towards it (left low: a right, negative
        // yaw; ISO signs).
        println!(
            "low left {low_left}: yaw rate {:.4} rad/s",
            o.yaw_rate_rad_s
        );
        assert_eq!(o.yaw_rate_rad_s.signum(), expected_sign);
        assert!(o.yaw_rate_rad_s.abs() > 0.01);
    }
}

#[test]
fn the_fast_and_reference_tyres_agree_on_a_low_friction_road() {
    let mut p = VehicleParams::default();
    let u = Inputs {
        road_friction_scale: [0.4, 0.6, 0.5, 0.7],
        steering_wheel_angle_rad: 1.5,
        road_bank_rad: 0.05,
        road_height_m: [0.01, -0.01, 0.0, 0.02],
        ..Default::default()
    };
    let fast = run(&p, &u, 3.0).outputs();
    p.sim.evaluation = Evaluation::Reference;
    let reference = run(&p, &u, 3.0).outputs();
    for i in 0..4 {
        assert!(close(
            fast.normal_load_n[i],
            reference.normal_load_n[i],
            1e-9
        ));
    }
    assert!(close(fast.yaw_rate_rad_s, reference.yaw_rate_rad_s, 1e-9));
    assert!(close(fast.roll_angle_rad, reference.roll_angle_rad, 1e-9));
}

#[test]
fn low_friction_lowers_the_cornering_limit() {
    let p = VehicleParams::default();
    let turn = |mu: f64| {
        let u = Inputs {
            steering_wheel_angle_rad: 3.0,
            road_friction_scale: [mu; 4],
            ..Default::default()
        };
        run(&p, &u, 6.0).outputs().lateral_acceleration_m_s2
    };
    let (dry, icy) = (turn(1.0), turn(0.2));
    // Sliding on a 0.2 road the lateral acceleration is bounded by its
    // friction (the tyres' peak factors times 0.2).
    assert!(icy < 0.25 * GRAVITY_M_S2 && icy < dry, "{icy} vs {dry}");
}

#[test]
fn bad_ground_inputs_are_refused_and_the_vehicle_stays_usable() {
    let p = VehicleParams::default();
    let mut v = Vehicle::new(p, &Inputs::default()).unwrap();
    let bad: [(&str, Inputs); 6] = [
        ("road_bank_rad", banked(f64::NAN)),
        (
            "road_grade_rad",
            Inputs {
                road_grade_rad: 1.0,
                ..Default::default()
            },
        ),
        (
            "road_height_m[RL]",
            Inputs {
                road_height_m: [0.0, 0.0, 2.0, 0.0],
                ..Default::default()
            },
        ),
        (
            "road_height_rate_m_s[FR]",
            Inputs {
                road_height_rate_m_s: [0.0, f64::INFINITY, 0.0, 0.0],
                ..Default::default()
            },
        ),
        (
            "road_friction_scale[FL]",
            Inputs {
                road_friction_scale: [0.0, 1.0, 1.0, 1.0],
                ..Default::default()
            },
        ),
        (
            "road_friction_scale[RR]",
            Inputs {
                road_friction_scale: [1.0, 1.0, 1.0, 9.0],
                ..Default::default()
            },
        ),
    ];
    for (name, u) in bad {
        match v.advance_to(0.01, &u) {
            Err(StepError::BadInput { input, .. }) => assert_eq!(input, name),
            other => panic!("{name}: {other:?}"),
        }
        assert_eq!(v.time_s(), 0.0);
    }
    v.advance_to(0.5, &banked(0.05)).unwrap();
    assert!(v.state().as_slice().iter().all(|x| x.is_finite()));
}
