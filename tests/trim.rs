//! The straight-running trim the vehicle starts in (src/model/vehicle/trim.rs),
//! checked against statics the test writes from first principles: the
//! normal loads carry the weight, the tyres' longitudinal forces hold the
//! rolling resistance, the drag and the grade, the axle load transfer
//! balances the pitch moment of the drag and of the body's pitched weight,
//! and the state is a fixed point that 1.5 s of stepping leaves in place.

use armoured_vehicle::model::vehicle::{idx, StartTrim, SERIAL_GROUND_LEN, SERIAL_STATE_LEN};
use armoured_vehicle::model::{Inputs, Vehicle, VehicleParams, GRAVITY_M_S2};

const G: f64 = GRAVITY_M_S2;

fn trimmed(p: &VehicleParams, u: &Inputs) -> Vehicle {
    let v = Vehicle::new(p.clone(), u).unwrap();
    match v.start_trim() {
        StartTrim::Trimmed {
            iterations,
            scaled_residual,
        } => {
            assert!(iterations <= 24, "{iterations} Newton iterations");
            assert!(
                scaled_residual <= 1e-12,
                "scaled residual {scaled_residual:e}"
            );
        }
        other => panic!("no trim: {other:?}"),
    }
    v
}

fn total_mass_kg(p: &VehicleParams) -> f64 {
    p.ride.sprung_mass_kg + 4.0 * p.ride.wheel_mass_kg
}

fn drag_n(p: &VehicleParams, v: f64) -> f64 {
    let h = &p.handling;
    0.5 * h.air_density_kg_m3 * h.frontal_area_m2 * h.drag_coefficient * v * v
}

/// Each wheel's spin balance at rest: R F_x = T_drive,i - c omega_i, so the
/// tyres' forces sum to (T - c sum omega) / R; they hold the rolling
/// resistance m g_n C_r, the drag and the weight's component down the grade.
fn longitudinal_balance_n(p: &VehicleParams, v: &Vehicle, grade_rad: f64) -> (f64, f64) {
    let o = v.outputs();
    let h = &p.handling;
    let spins: f64 = o.wheel_speed_rad_s.iter().sum();
    let tyres = (o.drive_torque_nm - h.wheel_viscous_friction_n_m_s * spins) / h.tyre_radius_m;
    let m = total_mass_kg(p);
    let held = m * G * grade_rad.cos() * h.rolling_resistance_coefficient
        + drag_n(p, p.sim.initial_speed_m_s)
        + m * G * grade_rad.sin();
    (tyres, held)
}

#[test]
fn the_trim_carries_the_weight_and_holds_the_speed_on_a_level_road() {
    for kmh in [40.0, 60.0] {
        let mut p = VehicleParams::default();
        p.sim.initial_speed_m_s = kmh / 3.6;
        let v = trimmed(&p, &Inputs::default());
        let o = v.outputs();
        let weight = total_mass_kg(&p) * G;
        let loads: f64 = o.normal_load_n.iter().sum();
        assert!(
            (loads - weight).abs() <= 1e-9 * weight,
            "{loads} N against {weight} N"
        );
        let (tyres, held) = longitudinal_balance_n(&p, &v, 0.0);
        assert!(
            (tyres - held).abs() <= 1e-9 * held,
            "{tyres} N against {held} N"
        );
        // The speed is the initial one and its rate zero.
        assert_eq!(v.state()[idx::VX], p.sim.initial_speed_m_s);
        assert!(o.longitudinal_acceleration_m_s2.abs() <= 1e-12 * G);
        // The front wheels drive (spin faster than they roll), the rear
        // ones are dragged by their bearings (slower).
        let r = p.handling.tyre_radius_m;
        let rolling = p.sim.initial_speed_m_s / r;
        assert!(o.wheel_speed_rad_s[0] > rolling && o.wheel_speed_rad_s[2] < rolling);
        // Straight running: no roll, no side slip, no yaw.
        for i in [idx::ROLL, idx::VY, idx::YAW_RATE, idx::YAW] {
            assert!(v.state()[i].abs() <= 1e-15, "state {i}: {:e}", v.state()[i]);
        }
    }
}

#[test]
fn the_axle_load_transfer_balances_the_drag_and_the_pitched_body() {
    // Moments about the road point under the sprung CG (x forward from it,
    // pitch + nose down): the normal loads at the axles, x_f = a, x_r = -b;
    // the sprung weight, moved forward by h sin(theta) by the pitch; the
    // wheels' weight at their axles; the drag at the CG's height h. The
    // tyres' and the rolling resistance's forces act at the road, no lever.
    //   sum F_z,i x_i = m_s g h sin(theta) + m_u g sum x_i - D h
    // Statically the same sum is m_u g sum x_i, so the front axle gains
    //   dF_f = (m_s g h sin(theta) - D h) / (a + b)
    // (to first order in the pitch and the heave, whose product with the
    // weight is below 0.01 N here).
    for kmh in [40.0, 60.0] {
        let mut p = VehicleParams::default();
        p.sim.initial_speed_m_s = kmh / 3.6;
        let v = trimmed(&p, &Inputs::default());
        let o = v.outputs();
        let r = &p.ride;
        let (a, b, h) = (r.cg_to_front_axle_m, r.cg_to_rear_axle_m, r.cg_height_m);
        let pitch = v.state()[idx::PITCH];
        let front = o.normal_load_n[0] + o.normal_load_n[1];
        let static_front: f64 = v.static_tyre_loads_n()[..2].iter().sum();
        let hand = (r.sprung_mass_kg * G * h * pitch.sin()
            - drag_n(&p, p.sim.initial_speed_m_s) * h)
            / (a + b);
        let model = front - static_front;
        assert!(
            (model - hand).abs() <= 0.01,
            "{kmh} km/h: front axle gains {model} N, statics {hand} N"
        );
        // The drag pitches the nose up only if the pitch term is smaller:
        // both are present and of the size the hand calculation gives.
        assert!(hand.abs() > 1.0);
    }
}

#[test]
fn the_trim_holds_a_grade_with_the_torque_that_climbs_it() {
    let p = VehicleParams::default();
    let grade = 0.05;
    let u = Inputs {
        road_grade_rad: grade,
        ..Inputs::default()
    };
    let level = trimmed(&p, &Inputs::default());
    let v = trimmed(&p, &u);
    let (tyres, held) = longitudinal_balance_n(&p, &v, grade);
    assert!(
        (tyres - held).abs() <= 1e-9 * held,
        "{tyres} N against {held} N"
    );
    // Climbing takes about m g sin(grade) R more torque.
    let extra = v.cruise_torque_nm() - level.cruise_torque_nm();
    let climb = total_mass_kg(&p) * G * grade.sin() * p.handling.tyre_radius_m;
    assert!(
        (extra - climb).abs() < 0.01 * climb,
        "{extra} N m against {climb} N m"
    );
    // Normal loads carry the weight's component along the road's normal.
    let loads: f64 = v.outputs().normal_load_n.iter().sum();
    let normal = total_mass_kg(&p) * G * grade.cos();
    assert!((loads - normal).abs() <= 1e-9 * normal);
}

#[test]
fn with_tyre_relaxation_the_lagged_slips_are_the_kinematic_ones() {
    let mut p = VehicleParams::default();
    p.tyre.lateral_relaxation_length_m = 0.4;
    p.tyre.longitudinal_relaxation_length_m = 0.2;
    let v = trimmed(&p, &Inputs::default());
    let o = v.outputs();
    for i in 0..4 {
        let lag = v.state()[idx::LAG_LONGITUDINAL + i];
        assert!(
            (lag - o.slip_ratio[i]).abs() <= 1e-12,
            "wheel {i}: {lag} against {}",
            o.slip_ratio[i]
        );
    }
    // And the driven wheels slip forwards.
    assert!(o.slip_ratio[0] > 0.0 && o.slip_ratio[2] < 0.0);
}

#[test]
fn a_start_the_trim_cannot_hold_is_the_static_start() {
    let p = VehicleParams::default();
    let steered = Inputs {
        afs_road_wheel_angle_rad: 0.01,
        ..Inputs::default()
    };
    assert_eq!(
        Vehicle::new(p.clone(), &steered).unwrap().start_trim(),
        StartTrim::StaticInputs
    );
    let braked = Inputs {
        brake_torque_nm: [100.0; 4],
        ..Inputs::default()
    };
    assert_eq!(
        Vehicle::new(p.clone(), &braked).unwrap().start_trim(),
        StartTrim::StaticInputs
    );
    // On a bank the lateral states cannot stay zero: the trim of the
    // settling states leaves the side force, and the start stays static.
    let banked = Inputs {
        road_bank_rad: 0.05,
        ..Inputs::default()
    };
    let v = Vehicle::new(p.clone(), &banked).unwrap();
    assert!(
        matches!(v.start_trim(), StartTrim::StaticNoTrim { .. }),
        "{:?}",
        v.start_trim()
    );
    assert_eq!(v.state()[idx::HEAVE], 0.0);
    // A grade the engine cannot climb: its torque saturates.
    let steep = Inputs {
        road_grade_rad: 0.5,
        ..Inputs::default()
    };
    let v = Vehicle::new(p, &steep).unwrap();
    assert!(
        matches!(v.start_trim(), StartTrim::StaticNoTrim { .. }),
        "{:?}",
        v.start_trim()
    );
}

#[test]
fn from_the_trim_the_steps_stay_at_it() {
    // 1.5 s of stepping (the time before the firing cases' shot): every
    // settling state stays within rounding of the trim. At the old static
    // start the smallest normal load moved by 47 N over this time.
    let mut p = VehicleParams::default();
    p.sim.initial_speed_m_s = 60.0 / 3.6;
    let u = Inputs::default();
    let mut v = trimmed(&p, &u);
    let x0 = *v.state();
    let loads0 = v.outputs().normal_load_n;
    v.advance_to(1.5, &u).unwrap();
    let x = v.state();
    for (i, bound) in [
        (idx::HEAVE, 1e-15),
        (idx::PITCH, 1e-15),
        (idx::ROLL, 1e-15),
        (idx::VX, 1e-12),
        (idx::VY, 1e-15),
        (idx::YAW_RATE, 1e-15),
        (idx::OMEGA, 1e-12),
        (idx::OMEGA + 2, 1e-12),
        (idx::WHEEL_Z, 1e-15),
        (idx::WHEEL_Z + 2, 1e-15),
    ] {
        assert!(
            (x[i] - x0[i]).abs() <= bound,
            "state {i}: {} to {}",
            x0[i],
            x[i]
        );
    }
    let loads = v.outputs().normal_load_n;
    for i in 0..4 {
        assert!(
            (loads[i] - loads0[i]).abs() <= 1e-8,
            "wheel {i}: {} to {} N",
            loads0[i],
            loads[i]
        );
    }
    // The distance run is the speed's.
    assert!((x[idx::X] - 1.5 * p.sim.initial_speed_m_s).abs() <= 1e-9);
}

#[test]
fn a_restored_state_carries_its_trim_torque() {
    // A state trimmed on a grade, restored into a vehicle started on the
    // level: the held torque is the state's, so the steps give the same bits.
    let p = VehicleParams::default();
    let hill = Inputs {
        road_grade_rad: 0.05,
        ..Inputs::default()
    };
    let mut a = trimmed(&p, &hill);
    a.advance_to(0.01, &hill).unwrap();
    let (mut s, mut g) = ([0.0; SERIAL_STATE_LEN], [0.0; SERIAL_GROUND_LEN]);
    a.write_state(&mut s);
    a.write_ground(&mut g);
    let b0 = trimmed(&p, &Inputs::default());
    let mut b = b0.config().restored(&hill, &s, &g).unwrap();
    assert_eq!(
        b.cruise_torque_nm().to_bits(),
        a.cruise_torque_nm().to_bits()
    );
    a.advance_to(0.1, &hill).unwrap();
    b.advance_to(0.1, &hill).unwrap();
    let bits = |v: &Vehicle| v.state().iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&a), bits(&b));
}
