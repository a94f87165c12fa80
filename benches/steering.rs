//! Criterion benchmarks of one 1 ms advance of the steering system (ROS2 with
//! four substeps sharing one Jacobian and its factorisation), steered and
//! loaded so that the valve, the friction and the hydraulics are all active:
//! the reference evaluation (`Steering::advance`, libm's functions) and the
//! fast one the vehicle's step runs (polynomial kernels, constants derived
//! once, in an AVX2 copy where the CPU has it, as in the vehicle). Run with
//! `cargo bench --bench steering`; the figures back the choices of
//! `src/model/steering/solver.rs` and `docs/steering.md`.
use std::hint::black_box;

use armoured_vehicle::model::fastmath::Fast;
use armoured_vehicle::model::steering::{Steering, SteeringConstants, SteeringParams};
use criterion::{criterion_group, criterion_main, BatchSize, Criterion};

/// Half a second of a steering ramp under load: a mid-manoeuvre state.
fn mid_manoeuvre(p: &SteeringParams) -> Steering {
    let mut st = Steering::new(p);
    for i in 0..500 {
        let t = f64::from(i) * 1e-3;
        st.advance(p, 1e-3, 4.0 * t, -600.0 * t);
    }
    st
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline(never)]
unsafe fn advance_fast_avx2(s: &mut Steering, p: &SteeringParams, c: &SteeringConstants) {
    s.advance_prepared::<Fast>(p, c, 1e-3, black_box(2.0), black_box(-300.0));
}

fn advance_fast(s: &mut Steering, p: &SteeringParams, c: &SteeringConstants) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2.
        return unsafe { advance_fast_avx2(s, p, c) };
    }
    s.advance_prepared::<Fast>(p, c, 1e-3, black_box(2.0), black_box(-300.0));
}

fn steering_advance(c: &mut Criterion) {
    let p = SteeringParams::default();
    let st = mid_manoeuvre(&p);
    c.bench_function("steering advance 1 ms (steered, loaded)", |b| {
        b.iter_batched_ref(
            || st.clone(),
            |s| s.advance(&p, 1e-3, black_box(2.0), black_box(-300.0)),
            BatchSize::SmallInput,
        )
    });
    let constants = SteeringConstants::new(&p);
    c.bench_function("steering advance 1 ms fast (steered, loaded)", |b| {
        b.iter_batched_ref(
            || st.clone(),
            |s| advance_fast(s, &p, &constants),
            BatchSize::SmallInput,
        )
    });
}

criterion_group!(benches, steering_advance);
criterion_main!(benches);
