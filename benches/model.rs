//! Criterion benchmarks of the native model (issue 2's performance figures):
//! one 1 ms step in straight running (computed, and repeated at the trim)
//! and in the firing transient, and the
//! paper's whole 5 s firing case; the recoil step also with the SSE2
//! baseline (`Evaluation::FastBaseline`) and the reference evaluation
//! (`Evaluation::Reference`), for the speed-ups under one load.
//! Then the per-case and FMU state operations (issue 27, part 4):
//! `Vehicle::new` with its peak-slip tables built (cold) and from the
//! cache, and through the FMI 2.0 and 3.0 C API the state's get + set, its
//! size, its serialization and its deserialization.
//! Run with `cargo bench --bench model`; `benchmarks/run` prints the
//! README's table of the medians.
use std::hint::black_box;
use std::ptr::null_mut;

#[path = "../tests/fmi_common/mod.rs"]
mod fmi_common;
use fmi_common::fmi3::{fmi3FreeFMUState, fmi3GetFMUState, fmi3SetFMUState, Fmu3};
use fmi_common::*;

use armoured_vehicle::model::tyre::fast::clear_peak_slip_cache;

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
    // From the trim, every straight-running step repeats the last one
    // without evaluating the model (sim.skip_rest_steps): measured as is,
    // and with the repeat off for the cost of a computed step there.
    let (mut v, u) = cruise_at(speed_m_s, 0.0, Evaluation::Fast);
    v.advance_to(1.0, &u).expect("cruise");
    assert!(
        v.repeats_next_step(),
        "straight running from the trim is at rest"
    );
    bench_one_step(c, "step_1ms/straight_60kmh_repeated", v, u);
    let mut params = VehicleParams::default();
    params.sim.initial_speed_m_s = speed_m_s;
    params.sim.skip_rest_steps = false;
    params.gun.ammunition = Ammunition::KWK42_75MM;
    let mut v = Vehicle::new(params, &u).expect("default parameters are valid");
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

/// Building a vehicle (parameters checked, constants derived): what every
/// fmi2ExitInitializationMode and so every sweep case pays once. Cold: the
/// peak-slip tables built and checked (every construction before the
/// cache; a tyre not seen before); cached: the tables of a tyre built
/// before (a reset, a new case of a sweep).
fn construction(c: &mut Criterion) {
    let params = VehicleParams::default();
    let inputs = Inputs::default();
    c.bench_function("vehicle_new/cold", |b| {
        b.iter(|| {
            clear_peak_slip_cache();
            Vehicle::new(black_box(params.clone()), &inputs).expect("valid")
        })
    });
    c.bench_function("vehicle_new/cached", |b| {
        b.iter(|| Vehicle::new(black_box(params.clone()), &inputs).expect("valid"))
    });
}

/// A C-API byte buffer's pointer.
fn bytes_ptr(buf: &[u8]) -> *const fmi2Byte {
    buf.as_ptr() as *const fmi2Byte
}

/// The FMU state operations through the C API, 0.12 s into the paper's
/// firing case at 90 deg (the recoil pulse over, the hull moving): get
/// into a state the importer holds + set it back (what a what-if search
/// does at every branch), the serialized size, serialization, and
/// deserialization into the instance that wrote it (its parameters) and
/// into a fresh instance (fmpy's restore: no vehicle yet, built once).
fn fmu_state(c: &mut Criterion) {
    let f = after_a_shot();
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s) }, fmi2OK);
    let mut group = c.benchmark_group("fmu_state");
    group.bench_function("fmi2_get_set", |b| {
        b.iter(|| unsafe {
            assert_eq!(fmi2GetFMUstate(f.c, black_box(&mut s)), fmi2OK);
            assert_eq!(fmi2SetFMUstate(f.c, black_box(s)), fmi2OK);
        })
    });
    let mut n = 0usize;
    group.bench_function("fmi2_serialized_size", |b| {
        b.iter(|| unsafe {
            assert_eq!(
                fmi2SerializedFMUstateSize(f.c, black_box(s), &mut n),
                fmi2OK
            );
        })
    });
    let mut buf = vec![0u8; n];
    group.bench_function("fmi2_serialize", |b| {
        b.iter(|| unsafe {
            let out = buf.as_mut_ptr() as *mut fmi2Byte;
            assert_eq!(fmi2SerializeFMUstate(f.c, black_box(s), out, n), fmi2OK);
        })
    });
    let mut restored: fmi2FMUstate = null_mut();
    group.bench_function("fmi2_deserialize", |b| {
        b.iter(|| unsafe {
            let r = fmi2DeSerializeFMUstate(f.c, bytes_ptr(black_box(&buf)), n, &mut restored);
            assert_eq!(r, fmi2OK);
        })
    });
    let fresh = Fmu::named("fresh");
    let mut into_fresh: fmi2FMUstate = null_mut();
    group.bench_function("fmi2_deserialize_fresh_instance", |b| {
        b.iter(|| unsafe {
            let r =
                fmi2DeSerializeFMUstate(fresh.c, bytes_ptr(black_box(&buf)), n, &mut into_fresh);
            assert_eq!(r, fmi2OK);
        })
    });
    unsafe {
        assert_eq!(fmi2FreeFMUstate(f.c, &mut restored), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(fresh.c, &mut into_fresh), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(f.c, &mut s), fmi2OK);
    }

    let f3 = Fmu3::new(false, false);
    f3.init_at(0.0, None);
    for k in 0..100 {
        assert_eq!(f3.step(f64::from(k) * 1e-3, 1e-3).0, 0);
    }
    let mut s3 = null_mut();
    assert_eq!(unsafe { fmi3GetFMUState(f3.c, &mut s3) }, 0);
    group.bench_function("fmi3_get_set", |b| {
        b.iter(|| unsafe {
            assert_eq!(fmi3GetFMUState(f3.c, black_box(&mut s3)), 0);
            assert_eq!(fmi3SetFMUState(f3.c, black_box(s3)), 0);
        })
    });
    assert_eq!(unsafe { fmi3FreeFMUState(f3.c, &mut s3) }, 0);
    group.finish();
}

criterion_group!(benches, one_step, firing_case, construction, fmu_state);
criterion_main!(benches);
