//! Criterion benchmarks of the native model (issue 2's performance figures):
//! one 1 ms step in straight running and in the firing transient, and the
//! paper's whole 5 s firing case; the recoil step also with the SSE2
//! baseline (`Evaluation::FastBaseline`) and the reference evaluation
//! (`Evaluation::Reference`), for the speed-ups under one load.
//! Run with `cargo bench --bench model`; `benchmarks/run` prints the
//! README's table of the medians.
use std::hint::black_box;

use armoured_vehicle::model::gun::Ammunition;
use armoured_vehicle::model::vehicle::Evaluation;
use armoured_vehicle::model::{Inputs, Vehicle, VehicleParams};
use armoured_vehicle::study::{run_case, FiringCase, FIRE_TIME_S};
use criterion::{criterion_group, criterion_main, BatchSize, Criterion};

const STEP_S: f64 = 1e-3;

/// The 75 mm round at `speed_m_s`, the turret laid on `bearing_rad`.
fn cruise_at(speed_m_s: f64, bearing_rad: f64, evaluation: Evaluation) -> (Vehicle, Inputs) {
    let mut params = VehicleParams::default();
    params.sim.initial_speed_m_s = speed_m_s;
    params.sim.evaluation = evaluation;
    params.gun.ammunition = Ammunition::KWK42_75MM;
    let inputs = Inputs {
        turret_bearing_rad: bearing_rad,
        ..Default::default()
    };
    let vehicle = Vehicle::new(params, &inputs).expect("default parameters are valid");
    (vehicle, inputs)
}

/// One step from `vehicle`'s instant: every sample steps a fresh clone, and
/// the clone is not timed.
fn bench_one_step(c: &mut Criterion, name: &str, vehicle: Vehicle, inputs: Inputs) {
    c.bench_function(name, |b| {
        b.iter_batched_ref(
            || vehicle.clone(),
            |v| {
                let t = v.time_s() + STEP_S;
                v.advance_to(t, black_box(&inputs)).expect("step");
            },
            BatchSize::SmallInput,
        )
    });
}

fn one_step(c: &mut Criterion) {
    let speed_m_s = 60.0 / 3.6;
    let (mut v, u) = cruise_at(speed_m_s, 0.0, Evaluation::Fast);
    v.advance_to(1.0, &u).expect("cruise");
    bench_one_step(c, "step_1ms/straight_60kmh", v, u);

    // 0.15 s into the recoil: the hull slides sideways and rolls, the
    // rear-left tyre is down to 0.5 kN of its 7.2 kN static load.
    // The SSE2 baseline (what CPUs without AVX2 run) and the reference
    // evaluation (libm, Newton's peak slips) beside the fast one, measured
    // under the same machine load.
    for (name, evaluation) in [
        ("step_1ms/after_75mm_shot_90deg", Evaluation::Fast),
        (
            "step_1ms/after_75mm_shot_90deg_baseline",
            Evaluation::FastBaseline,
        ),
        (
            "step_1ms/after_75mm_shot_90deg_reference",
            Evaluation::Reference,
        ),
    ] {
        let bearing = std::f64::consts::FRAC_PI_2;
        let (mut v, mut u) = cruise_at(speed_m_s, bearing, evaluation);
        v.advance_to(FIRE_TIME_S, &u).expect("cruise");
        u.fire_trigger = true;
        v.advance_to(FIRE_TIME_S + 0.15, &u).expect("recoil");
        u.fire_trigger = false;
        bench_one_step(c, name, v, u);
    }
}

fn firing_case(c: &mut Criterion) {
    let case = FiringCase {
        speed_km_h: 60.0,
        ammunition: Ammunition::KWK42_75MM,
        bearing_deg: 90.0,
    };
    let params = VehicleParams::default();
    let mut group = c.benchmark_group("firing_case_5s");
    group.sample_size(20);
    group.bench_function("60kmh_75mm_90deg", |b| {
        b.iter(|| run_case(black_box(&case), &params).expect("firing case"))
    });
    group.finish();
}

/// Building a vehicle (parameters checked, peak-slip tables computed): what
/// every fmi2ExitInitializationMode and so every sweep case pays once.
fn construction(c: &mut Criterion) {
    let params = VehicleParams::default();
    let inputs = Inputs::default();
    c.bench_function("vehicle_new", |b| {
        b.iter(|| Vehicle::new(black_box(params.clone()), &inputs).expect("valid"))
    });
}

criterion_group!(benches, one_step, firing_case, construction);
criterion_main!(benches);
