//! The straight-running trim and whether the discrete step map holds it to
//! the bit: `cargo run --release --example trim_fixed_point`.
//!
//! For 40 and 60 km/h it prints how the trim converged, the held torque
//! against the static estimate it replaced, the largest drift of each
//! settling state over the 1.5 s before the firing cases' shot, how many
//! of those steps left every state that enters the derivative unchanged to
//! the bit, and whether the sequence of states repeats (a cycle) within
//! 20 s of stepping. Figures quoted in docs/model.md ("Start: the
//! straight-running trim").

use armoured_vehicle::model::vehicle::{idx, SERIAL_STATE_LEN};
use armoured_vehicle::model::{Inputs, Vehicle, VehicleParams};
use std::collections::HashMap;
use std::time::Instant;

/// The bits of everything the next step depends on: the state but the
/// earth-frame position, and the steering.
fn key(v: &Vehicle) -> Vec<u64> {
    let mut s = [0.0; SERIAL_STATE_LEN];
    v.write_state(&mut s);
    (1..SERIAL_STATE_LEN)
        .filter(|&k| k != 1 + idx::X && k != 1 + idx::Y)
        .map(|k| s[k].to_bits())
        .collect()
}

fn main() {
    let names = [
        (idx::HEAVE, "heave m"),
        (idx::HEAVE_RATE, "heave rate m/s"),
        (idx::PITCH, "pitch rad"),
        (idx::PITCH_RATE, "pitch rate rad/s"),
        (idx::ROLL, "roll rad"),
        (idx::WHEEL_Z, "wheel FL height m"),
        (idx::WHEEL_Z_RATE, "wheel FL rate m/s"),
        (idx::VX, "v_x m/s"),
        (idx::VY, "v_y m/s"),
        (idx::YAW_RATE, "yaw rate rad/s"),
        (idx::OMEGA, "spin FL rad/s"),
    ];
    for kmh in [40.0, 60.0] {
        let u = Inputs::default();
        let mut p = VehicleParams::default();
        p.sim.initial_speed_m_s = kmh / 3.6;
        let runs = 200;
        let t0 = Instant::now();
        for _ in 0..runs {
            std::hint::black_box(Vehicle::new(p.clone(), &u).unwrap());
        }
        let new_us = t0.elapsed().as_secs_f64() / f64::from(runs) * 1e6;
        let mut v = Vehicle::new(p.clone(), &u).unwrap();
        let h = &p.handling;
        let m = p.ride.sprung_mass_kg + 4.0 * p.ride.wheel_mass_kg;
        let v0 = p.sim.initial_speed_m_s;
        let static_estimate =
            (0.5 * h.air_density_kg_m3 * h.frontal_area_m2 * h.drag_coefficient * v0 * v0
                + m * 9.80665 * h.rolling_resistance_coefficient)
                * h.tyre_radius_m
                + 4.0 * h.wheel_viscous_friction_n_m_s * v0 / h.tyre_radius_m;
        println!(
            "{kmh} km/h: {:?}, Vehicle::new {new_us:.0} us",
            v.start_trim()
        );
        println!(
            "  held torque {:.6} N m (static estimate {static_estimate:.6} N m)",
            v.cruise_torque_nm()
        );
        println!(
            "  min normal load at the trim {:.3} N",
            v.outputs()
                .normal_load_n
                .iter()
                .copied()
                .fold(f64::INFINITY, f64::min)
        );
        let x0 = *v.state();
        let mut drift = vec![0.0f64; names.len()];
        let mut seen: HashMap<Vec<u64>, usize> = HashMap::new();
        let mut last = key(&v);
        seen.insert(last.clone(), 0);
        let (mut unchanged, mut cycle) = (0, None);
        for n in 1..=20_000u32 {
            v.advance_to(f64::from(n) * p.sim.step_s, &u).unwrap();
            let k = key(&v);
            if n <= 1500 {
                unchanged += usize::from(k == last);
                for (d, &(i, _)) in drift.iter_mut().zip(&names) {
                    *d = d.max((v.state()[i] - x0[i]).abs());
                }
            }
            if cycle.is_none() {
                if let Some(&m) = seen.get(&k) {
                    cycle = Some((m, n as usize));
                }
                seen.insert(k.clone(), n as usize);
            }
            last = k;
        }
        println!("  over 1.5 s: {unchanged} of 1500 steps left the state unchanged to the bit");
        for (d, (_, name)) in drift.iter().zip(&names) {
            println!("    largest drift of {name}: {d:.1e}");
        }
        match cycle {
            Some((m, n)) => println!(
                "  the state at step {n} repeats step {m}'s (a cycle of {})",
                n - m
            ),
            None => println!("  no state repeats within 20 000 steps (20 s)"),
        }
    }
}
