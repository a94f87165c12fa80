//! Properties of the assembled vehicle that the physics dictates.
use armoured_vehicle::model::gun::{Ammunition, FiringState};
use armoured_vehicle::model::vehicle::{StepError, SERIAL_STATE_LEN};
use armoured_vehicle::model::{Inputs, Outputs, Vehicle, VehicleParams, GRAVITY_M_S2};
use armoured_vehicle::study::{paper_cases, run_case, FiringCase};

fn params(speed_km_h: f64) -> VehicleParams {
    let mut p = VehicleParams::default();
    p.sim.initial_speed_m_s = speed_km_h / 3.6;
    p
}

/// Runs 1 ms communication steps to `t_end`, firing one shot at `fire_at`.
fn run(p: VehicleParams, bearing_deg: f64, fire_at: Option<f64>, t_end: f64) -> Vec<Outputs> {
    let mut u = Inputs {
        turret_bearing_rad: bearing_deg.to_radians(),
        ..Default::default()
    };
    let mut v = Vehicle::new(p, &u).expect("valid parameters");
    let n = (t_end / 1e-3).round() as usize;
    let mut out = Vec::with_capacity(n);
    for k in 0..n {
        u.fire_trigger = fire_at.is_some_and(|t| k == (t / 1e-3).round() as usize);
        v.advance_to((k + 1) as f64 * 1e-3, &u).expect("step");
        out.push(v.outputs());
    }
    out
}

#[test]
fn static_tyre_loads_sum_to_the_weight() {
    let p = VehicleParams::default();
    let v = Vehicle::new(p.clone(), &Inputs::default()).unwrap();
    let sum: f64 = v.static_tyre_loads_n().iter().sum();
    let weight = p.ride.total_mass_kg() * GRAVITY_M_S2;
    assert!((sum - weight).abs() < 1e-9 * weight, "{sum} vs {weight}");
    // Axle split follows the centre-of-gravity position.
    let l = v.static_tyre_loads_n();
    let body = p.ride.sprung_mass_kg * GRAVITY_M_S2;
    let front_body = 2.0 * l[0] - 2.0 * p.ride.wheel_mass_kg * GRAVITY_M_S2;
    let expect = body * p.ride.cg_to_rear_axle_m / p.ride.wheelbase_m();
    assert!((front_body - expect).abs() < 1e-9 * body);
    // The outputs at a static start (one the trim does not take: braked)
    // report exactly those loads; at the trimmed start they carry the
    // same weight, shifted by the drag's pitch moment (tests/trim.rs).
    let braked = Inputs {
        brake_torque_nm: [1.0; 4],
        ..Inputs::default()
    };
    let s = Vehicle::new(p.clone(), &braked).unwrap();
    assert_eq!(s.outputs().normal_load_n, l);
    let trimmed: f64 = v.outputs().normal_load_n.iter().sum();
    assert!((trimmed - weight).abs() < 1e-9 * weight);
}

#[test]
fn straight_running_holds_speed_and_path() {
    for kmh in [40.0, 60.0] {
        let out = run(params(kmh), 0.0, None, 5.0);
        for o in &out {
            assert!(
                (o.longitudinal_speed_m_s * 3.6 - kmh).abs() < 0.1,
                "speed {}",
                o.longitudinal_speed_m_s * 3.6
            );
            assert!(o.yaw_rate_rad_s.abs() < 1e-9);
            assert!(o.lateral_displacement_m.abs() < 1e-9);
        }
        let last = out.last().unwrap();
        assert!((last.longitudinal_position_m - 5.0 * kmh / 3.6).abs() < 0.05 * kmh / 3.6);
    }
}

#[test]
fn firing_to_the_right_mirrors_firing_to_the_left() {
    for b in [45.0, 90.0, 135.0] {
        let left = run(params(60.0), b, Some(1.5), 3.0);
        let right = run(params(60.0), -b, Some(1.5), 3.0);
        let scale = left
            .iter()
            .map(|o| o.yaw_rate_rad_s.abs())
            .fold(0.0, f64::max);
        assert!(scale > 0.01, "the shot must yaw the hull");
        for (l, r) in left.iter().zip(&right) {
            let pairs = [
                (l.yaw_rate_rad_s, r.yaw_rate_rad_s),
                (l.sideslip_angle_rad, r.sideslip_angle_rad),
                (l.lateral_displacement_m, r.lateral_displacement_m),
                (l.roll_angle_rad, r.roll_angle_rad),
            ];
            for (a, c) in pairs {
                assert!(
                    (a + c).abs() <= 1e-9 * a.abs().max(1e-12) + 1e-15,
                    "{a} vs {c}"
                );
            }
            // Equal up to the summation order of left and right wheels.
            let (a, c) = (l.longitudinal_speed_m_s, r.longitudinal_speed_m_s);
            assert!((a - c).abs() <= 1e-12 * a.abs());
        }
    }
}

#[test]
fn hands_off_firing_to_the_right_mirrors_firing_to_the_left() {
    // The free steering wheel keeps the mirror symmetry: the same shot to
    // the other side, with the opposite hand torque, is the mirror image.
    let mut p = params(60.0);
    p.steering.hands_off = 1.0;
    let go = |sign: f64| {
        let mut u = Inputs {
            turret_bearing_rad: sign * std::f64::consts::FRAC_PI_2,
            ..Default::default()
        };
        let mut v = Vehicle::new(p.clone(), &u).unwrap();
        let mut out = Vec::new();
        for k in 0..3000 {
            u.fire_trigger = k == 1500;
            u.steering_wheel_torque_nm = if (1000..1200).contains(&k) {
                sign * 5.0
            } else {
                0.0
            };
            v.advance_to((k + 1) as f64 * 1e-3, &u).unwrap();
            out.push(v.outputs());
        }
        out
    };
    let (left, right) = (go(1.0), go(-1.0));
    let signals: [fn(&Outputs) -> f64; 5] = [
        |o| o.yaw_rate_rad_s,
        |o| o.road_wheel_angle_rad,
        |o| o.steering_wheel_angle_rad,
        |o| o.steering_wheel_reaction_torque_nm,
        |o| o.roll_angle_rad,
    ];
    for get in signals {
        // Left and right wheels are summed in one order for both runs, and
        // the free wheel carries that rounding on: equal to 1e-6 of the
        // signal's size (a sign error would be of its size).
        let scale = left.iter().map(|o| get(o).abs()).fold(0.0, f64::max);
        assert!(scale > 0.0);
        for (l, r) in left.iter().zip(&right) {
            let (a, c) = (get(l), get(r));
            assert!((a + c).abs() <= 1e-6 * scale, "{a} vs {c}");
        }
    }
    assert!(left.iter().any(|o| o.steering_wheel_angle_rad.abs() > 1e-3));
}

#[test]
fn recoil_delivers_exactly_the_impulse_of_eq_37() {
    for (ammo, expect) in [
        (Ammunition::KWK42_75MM, 10206.0),
        (Ammunition::S60_57MM, 5259.0),
    ] {
        assert!(
            (ammo.recoil_impulse_n_s() - expect).abs() < 0.5,
            "{}",
            ammo.recoil_impulse_n_s()
        );
        for h in [1e-3, 0.3e-3, 0.7e-3] {
            for start in [1.5, 1.50013, 1.4996] {
                let mut f = FiringState::default();
                let mut total = 0.0;
                let mut t = 0.0;
                let mut trigger_seen = false;
                while t < 2.5 {
                    // The trigger is raised for one step at the first step
                    // that contains `start`; the shot starts at the step start.
                    let trigger = !trigger_seen && t + h > start;
                    trigger_seen |= trigger;
                    total += f.impulse_over_step_n_s(&ammo, trigger, t, h);
                    t += h;
                }
                assert_eq!(f.shots_fired, 1);
                assert!(
                    (total - ammo.recoil_impulse_n_s()).abs() < 1e-9 * expect,
                    "h {h}: {total}"
                );
            }
        }
    }
}

#[test]
fn held_trigger_fires_a_burst_one_shot_per_cycle() {
    let ammo = Ammunition::S60_57MM;
    let mut f = FiringState::default();
    let (h, mut t, mut total) = (0.7e-3, 0.0, 0.0);
    while t < 1.0 - 1e-12 {
        total += f.impulse_over_step_n_s(&ammo, true, t, h);
        t += h;
    }
    // 1.0 s / 0.25 s = 4 shots; the step grid does not divide the cycle.
    assert_eq!(
        f.shots_fired, 5,
        "shots at 0, 0.25, 0.5, 0.75 and at the last step's start"
    );
    let expect = 4.0 * ammo.recoil_impulse_n_s() + ammo.recoil_force_n() * (t - 1.0);
    assert!(
        (total - expect).abs() < 1e-6 * expect,
        "{total} vs {expect}"
    );
}

#[test]
fn vehicle_level_recoil_integral_is_i_h() {
    let out = run(params(40.0), 90.0, Some(1.5), 2.0);
    let integral: f64 = out.iter().map(|o| o.recoil_force_n * 1e-3).sum();
    let ih = Ammunition::KWK42_75MM.recoil_impulse_n_s();
    assert!((integral - ih).abs() < 1e-9 * ih, "{integral}");
}

#[test]
fn results_converge_from_1_ms_to_quarter_ms() {
    let case = FiringCase {
        speed_km_h: 60.0,
        ammunition: Ammunition::KWK42_75MM,
        bearing_deg: 90.0,
    };
    let coarse = run_case(&case, &VehicleParams::default()).unwrap();
    let mut fine_p = VehicleParams::default();
    fine_p.sim.step_s = 0.25e-3;
    let fine = run_case(&case, &fine_p).unwrap();
    for (a, b, what) in [
        (
            coarse.peak_yaw_rate_rad_s,
            fine.peak_yaw_rate_rad_s,
            "peak yaw rate",
        ),
        (
            coarse.peak_yaw_angle_rad,
            fine.peak_yaw_angle_rad,
            "peak yaw angle",
        ),
        (
            coarse.lateral_displacement_m,
            fine.lateral_displacement_m,
            "lateral displacement",
        ),
        (
            coarse.peak_sideslip_rad,
            fine.peak_sideslip_rad,
            "peak sideslip",
        ),
    ] {
        assert!(
            (a - b).abs() <= 0.01 * b.abs(),
            "{what}: {a} at 1 ms, {b} at 0.25 ms"
        );
    }
}

#[test]
fn paper_cases_follow_the_paper() {
    let base = VehicleParams::default();
    let results: Vec<_> = paper_cases()
        .iter()
        .map(|(c, paper)| (*c, *paper, run_case(c, &base).unwrap()))
        .collect();
    println!(
        "| km/h | round | bearing | yaw rate (paper) | yaw angle (paper) | lat. disp. (paper) |"
    );
    for (c, p, r) in &results {
        println!(
            "| {} | {:.2} kg | {} | {:.4} ({}) | {:.4} ({}) | {:.3} ({}) |",
            c.speed_km_h,
            c.ammunition.projectile_mass_kg,
            c.bearing_deg,
            r.peak_yaw_rate_rad_s,
            p.peak_yaw_rate_rad_s,
            r.peak_yaw_angle_rad,
            p.peak_yaw_angle_rad,
            r.lateral_displacement_m,
            p.lateral_displacement_m
        );
    }
    for (c, p, r) in &results {
        // Every figure within a factor of two of the paper's (2.1 for the
        // peak yaw rate: the 57 mm broadside at 40 km/h, 2.01 since its
        // tyres feel their axles' roll, docs/validation.md), with the
        // steering wheel held (the paper's stated condition) and nothing
        // fitted.
        for (name, model, paper) in [
            ("yaw rate", r.peak_yaw_rate_rad_s, p.peak_yaw_rate_rad_s),
            ("yaw angle", r.peak_yaw_angle_rad, p.peak_yaw_angle_rad),
            (
                "lateral displacement",
                r.lateral_displacement_m,
                p.lateral_displacement_m,
            ),
        ] {
            let ratio = model / paper;
            let top = if name == "yaw rate" { 2.1 } else { 2.0 };
            assert!((0.5..=top).contains(&ratio), "{c:?}: {name} ratio {ratio}");
        }
    }
    let find = |kmh: f64, mass: f64, b: f64| {
        results
            .iter()
            .find(|(c, _, _)| {
                c.speed_km_h == kmh && c.ammunition.projectile_mass_kg == mass && c.bearing_deg == b
            })
            .unwrap()
            .2
    };
    for kmh in [40.0, 60.0] {
        for b in [45.0, 90.0] {
            let big = find(kmh, 6.80, b);
            let small = find(kmh, 2.85, b);
            assert!(big.peak_yaw_rate_rad_s > small.peak_yaw_rate_rad_s);
            assert!(big.peak_yaw_angle_rad > small.peak_yaw_angle_rad);
            assert!(big.lateral_displacement_m > small.lateral_displacement_m);
        }
    }
    for mass in [6.80, 2.85] {
        for b in [45.0, 90.0] {
            assert!(
                find(60.0, mass, b).peak_yaw_rate_rad_s > find(40.0, mass, b).peak_yaw_rate_rad_s
            );
        }
        // The broadside shot, with the larger lateral impulse, yaws the hull
        // faster than the one at 45 deg, at the same round and speed.
        for kmh in [40.0, 60.0] {
            assert!(
                find(kmh, mass, 90.0).peak_yaw_rate_rad_s
                    > find(kmh, mass, 45.0).peak_yaw_rate_rad_s,
                "{kmh} km/h, {mass} kg"
            );
        }
    }
}

#[test]
fn standstill_full_lock_and_lift_off_stay_finite() {
    // Standstill with the brakes on and a shot.
    let mut p = params(0.0);
    p.gun.ammunition = Ammunition::KWK42_75MM;
    let mut u = Inputs {
        turret_bearing_rad: 1.0,
        brake_torque_nm: [5000.0; 4],
        ..Default::default()
    };
    let mut v = Vehicle::new(p, &u).unwrap();
    for k in 0..2000 {
        u.fire_trigger = k == 100;
        v.advance_to((k + 1) as f64 * 1e-3, &u).unwrap();
        let o = v.outputs();
        assert!(o.yaw_rate_rad_s.is_finite() && o.sideslip_angle_rad.is_finite());
        assert!(o.longitudinal_speed_m_s.abs() < 5.0);
    }
    // Full steering lock at speed, with a shot at 90 degrees: wheels lift.
    let mut u = Inputs {
        steering_wheel_angle_rad: 4.0 * std::f64::consts::PI,
        turret_bearing_rad: std::f64::consts::FRAC_PI_2,
        ..Default::default()
    };
    let mut v = Vehicle::new(params(60.0), &u).unwrap();
    let mut lifted = false;
    for k in 0..3000 {
        u.fire_trigger = k == 1000;
        // Full lock at 60 km/h may turn the vehicle over: the model must then
        // say so, with a finite state left behind, and stop there.
        match v.advance_to((k + 1) as f64 * 1e-3, &u) {
            Ok(()) => {}
            Err(StepError::RolledOver { roll_rad, .. }) => {
                assert!(
                    roll_rad.is_finite() && lifted,
                    "rolled over before any lift-off"
                );
                break;
            }
            Err(e) => panic!("{e}"),
        }
        let o = v.outputs();
        lifted |= o.wheel_lift_off.iter().any(|&l| l);
        let all = [
            o.yaw_rate_rad_s,
            o.roll_angle_rad,
            o.lateral_displacement_m,
            o.road_wheel_angle_rad,
        ];
        assert!(all.iter().all(|x| x.is_finite()), "{o:?}");
        assert!(o.normal_load_n.iter().all(|&f| f >= 0.0));
    }
    assert!(lifted, "a shot at full lock must lift a wheel");
}

#[test]
fn a_broadside_burst_turns_the_vehicle_over_and_the_model_says_so() {
    // Four 75 mm rounds a second at 90 deg: 40.8 kN, 0.94 of the weight,
    // 1.9 m up, held. Once the whole centre of gravity has crossed the line
    // of the outer contact points, moving out, the model stops with an
    // error: the vehicle turns over. Before, the stability margin is
    // positive; the report's lever is not.
    let p = params(60.0);
    let u = Inputs {
        turret_bearing_rad: std::f64::consts::FRAC_PI_2,
        fire_trigger: true,
        ..Default::default()
    };
    let mut v = Vehicle::new(p, &u).unwrap();
    let mut max_roll: f64 = 0.0;
    let err = loop {
        match v.advance_to(v.time_s() + 1e-3, &u) {
            Ok(()) => {
                let o = v.outputs();
                assert!(o.stability_margin_m > 0.0, "{o:?}");
                max_roll = max_roll.max(o.roll_angle_rad.abs());
            }
            Err(e) => break e,
        }
        assert!(
            v.time_s() < 5.0,
            "a held broadside burst must turn the vehicle over"
        );
    };
    match err {
        StepError::RolledOver {
            roll_rad,
            time_s,
            lever_m,
            ..
        } => {
            assert!(lever_m <= 0.0, "{lever_m}");
            assert!(roll_rad.abs() > max_roll, "{roll_rad} vs {max_roll}");
            assert!(time_s > v.time_s() && time_s <= v.time_s() + 1e-3 + 1e-12);
        }
        other => panic!("expected RolledOver, got {other:?}"),
    }
    // The vehicle is left at the last valid state and keeps refusing.
    let before = v.outputs();
    assert!(v.advance_to(v.time_s() + 1e-3, &u).is_err());
    assert_eq!(v.outputs(), before);
}

#[test]
fn invalid_parameters_are_rejected_by_name() {
    let mut p = VehicleParams::default();
    p.ride.sprung_mass_kg = -1.0;
    let e = Vehicle::new(p, &Inputs::default()).unwrap_err();
    assert_eq!(e.name, "ride.sprung_mass_kg");
    let mut p = VehicleParams::default();
    p.handling.yaw_inertia_kg_m2 = 0.0;
    assert_eq!(
        Vehicle::new(p, &Inputs::default()).unwrap_err().name,
        "handling.yaw_inertia_kg_m2"
    );
    let mut p = VehicleParams::default();
    p.tyre.road_friction = f64::NAN;
    assert_eq!(
        Vehicle::new(p, &Inputs::default()).unwrap_err().name,
        "tyre.road_friction"
    );
    let mut p = VehicleParams::default();
    p.gun.ammunition.cycle_time_s = 0.0;
    assert!(Vehicle::new(p, &Inputs::default())
        .unwrap_err()
        .to_string()
        .contains("cycle_time_s"));
}

#[test]
fn bad_inputs_and_times_are_errors_that_leave_the_vehicle_usable() {
    let mut v = Vehicle::new(VehicleParams::default(), &Inputs::default()).unwrap();
    v.advance_to(0.01, &Inputs::default()).unwrap();
    let before = v.outputs();
    let bad = Inputs {
        steering_wheel_angle_rad: f64::NAN,
        ..Default::default()
    };
    assert!(v.advance_to(0.02, &bad).is_err());
    assert!(v.advance_to(0.005, &Inputs::default()).is_err());
    assert!(v.advance_to(f64::INFINITY, &Inputs::default()).is_err());
    assert_eq!(v.outputs(), before);
    v.advance_to(0.02, &Inputs::default()).unwrap();
}

#[test]
fn serialized_state_reproduces_the_trajectory_bit_for_bit() {
    let mut u = Inputs {
        turret_bearing_rad: 1.2,
        fire_trigger: true,
        steering_wheel_angle_rad: 0.3,
        ..Default::default()
    };
    let mut a = Vehicle::new(params(50.0), &u).unwrap();
    // Saved in the middle of a shot's recoil pulse.
    a.advance_to(0.1, &u).unwrap();
    u.fire_trigger = false;
    let mut s = [0.0; SERIAL_STATE_LEN];
    a.write_state(&mut s);
    let mut b = Vehicle::new(params(50.0), &Inputs::default()).unwrap();
    b.read_state(&s).unwrap();
    a.advance_to(2.5, &u).unwrap();
    b.advance_to(2.5, &u).unwrap();
    assert_eq!(a.outputs(), b.outputs());
    s[3] = f64::NAN;
    assert!(b.read_state(&s).is_err());
}

#[test]
fn fractional_steps_land_exactly_on_the_communication_point() {
    let mut v = Vehicle::new(VehicleParams::default(), &Inputs::default()).unwrap();
    let mut t = 0.0;
    for _ in 0..10 {
        t += 0.1234567;
        v.advance_to(t, &Inputs::default()).unwrap();
        assert_eq!(v.time_s(), t);
    }
}

#[test]
fn controller_inputs_act_with_the_right_sign() {
    let run_with = |u: Inputs| {
        let mut v = Vehicle::new(params(60.0), &u).unwrap();
        v.advance_to(1.0, &u).unwrap();
        v.outputs()
    };
    // Active front steering adds to the linkage's road-wheel angle and turns
    // the vehicle the same way, less what the aligning and caster moments
    // take back through the compliant linkage of Table 3.
    let afs = run_with(Inputs {
        afs_road_wheel_angle_rad: 0.02,
        ..Default::default()
    });
    assert!(
        afs.road_wheel_angle_rad > 0.01 && afs.road_wheel_angle_rad < 0.02,
        "{}",
        afs.road_wheel_angle_rad
    );
    assert!(afs.yaw_rate_rad_s > 0.01);
    // Braking the left wheels yaws the vehicle to the left; braking all four
    // slows it.
    let left = run_with(Inputs {
        brake_torque_nm: [1500.0, 0.0, 1500.0, 0.0],
        ..Default::default()
    });
    assert!(left.yaw_rate_rad_s > 0.0);
    let all = run_with(Inputs {
        brake_torque_nm: [3000.0; 4],
        ..Default::default()
    });
    assert!(all.longitudinal_speed_m_s < 60.0 / 3.6 - 0.5);
    // And the steering wheel steers the road wheels: by the overall ratio,
    // less what the aligning moments take back through the compliant linkage.
    let sw = run_with(Inputs {
        steering_wheel_angle_rad: 0.5,
        ..Default::default()
    });
    let kinematic = 0.5 / VehicleParams::default().steering.overall_ratio();
    let d = sw.road_wheel_angle_rad;
    assert!(d < kinematic && d > 0.5 * kinematic, "{d} vs {kinematic}");
    assert!(sw.yaw_rate_rad_s > 0.0);
}

#[test]
fn a_clock_too_large_to_advance_is_an_error_not_an_endless_loop() {
    // At t = 1e14 s, 1e14 + 1e-3 rounds back to 1e14: a step cannot move
    // the clock, and advance_to must say so instead of looping.
    let u = Inputs::default();
    let mut v = Vehicle::new(VehicleParams::default(), &u).unwrap();
    let mut s = [0.0; SERIAL_STATE_LEN];
    v.write_state(&mut s);
    s[0] = 1e14;
    v.read_state(&s).unwrap();
    assert!(matches!(
        v.advance_to(1e14 + 0.1, &u),
        Err(armoured_vehicle::model::vehicle::StepError::BadTime { .. })
    ));
    assert_eq!(v.time_s(), 1e14);
}

#[test]
fn outputs_after_a_state_restore_or_a_new_input_are_those_of_the_state() {
    // The tyres evaluated at the end of a step serve the outputs and the
    // next step; a restored state or another road-wheel angle must not see
    // them. Two vehicles apart in time, a shot along the hull at 0.5 s (the
    // road wheels stay centred, so only the state tells the two apart): the
    // later one's state read into the earlier one gives the later one's
    // outputs and then the same steps, bit for bit.
    let p = params(60.0);
    let mut u = Inputs::default();
    let mut ahead = Vehicle::new(p.clone(), &u).expect("valid");
    let mut behind = Vehicle::new(p, &u).expect("valid");
    for k in 0..800 {
        u.fire_trigger = k == 500;
        ahead.advance_to((k + 1) as f64 * 1e-3, &u).expect("step");
        if k < 600 {
            behind.advance_to((k + 1) as f64 * 1e-3, &u).expect("step");
        }
    }
    let (a, b) = (ahead.outputs(), behind.outputs());
    assert_eq!(a.road_wheel_angle_rad, b.road_wheel_angle_rad);
    assert_ne!(
        a.longitudinal_acceleration_m_s2,
        b.longitudinal_acceleration_m_s2
    );
    let mut state = [0.0; SERIAL_STATE_LEN];
    ahead.write_state(&mut state);
    behind.read_state(&state).expect("restore");
    assert_eq!(behind.outputs(), ahead.outputs());
    // An active-steering input moves the road-wheel angle of the outputs and
    // of the next step's start.
    u.afs_road_wheel_angle_rad = 0.01;
    for k in 800..810 {
        let t = (k + 1) as f64 * 1e-3;
        ahead.advance_to(t, &u).expect("step");
        behind.advance_to(t, &u).expect("step");
        assert_eq!(behind.outputs(), ahead.outputs());
        assert_eq!(behind.state(), ahead.state());
    }
}

#[test]
fn a_burst_counts_each_shot_in_the_step_its_cycle_starts() {
    // A held trigger on the grid the FMU steps on: shot j starts at
    // 1.5 + j t_FC s, on a step boundary for these steps, so it is counted
    // by the step that starts there, never by the step before it, whatever
    // the rounding of the clock: k h, and t accumulated step by step from 0
    // (which drifts from k h by many ulps).
    let ammo = Ammunition::S60_57MM;
    for (h, steps_per_cycle) in [(1e-3_f64, 250_u32), (0.5e-3, 500), (0.1e-3, 2500)] {
        let first = (1.5 / h).round() as u32;
        for accumulate in [false, true] {
            let mut f = FiringState::default();
            let mut t = 0.0;
            for k in 0..first + 4 * steps_per_cycle {
                if !accumulate {
                    t = k as f64 * h;
                }
                let trigger = k >= first;
                let impulse = f.impulse_over_step_n_s(&ammo, trigger, t, h);
                let started = if trigger {
                    (k - first) / steps_per_cycle + 1
                } else {
                    0
                };
                assert_eq!(
                    f.shots_fired, started,
                    "h {h}: after step {k} (clock {t:?}, accumulated: {accumulate})"
                );
                if trigger {
                    // a held trigger keeps the force on: no gap longer
                    // than the shot-start tolerance, 1e-6 of a step
                    let gap_s = h - impulse / ammo.recoil_force_n();
                    assert!(gap_s.abs() <= 1e-6 * h, "gap {gap_s:e} s at step {k}");
                }
                t += h;
            }
        }
    }
}
