//! Behaviour of the steering system: equilibria, ratios, symmetry, assist,
//! compliance, convergence, extreme inputs, state round trip, and the
//! equations' Jacobian and stability.

use super::equations::{rhs, universal_joint, Derived};
use super::*;

type Signal<'a> = &'a dyn Fn(f64) -> f64;

/// Runs from rest with vehicle step `dt` to `t_end`, steering-wheel angle
/// `sw(t)` (evaluated at the start of each step) and aligning moment
/// `ta(t)`; records the road-wheel angle every `rec` seconds.
#[allow(clippy::too_many_arguments)]
fn run(
    p: &SteeringParams,
    st: &mut Steering,
    t0: f64,
    dt: f64,
    t_end: f64,
    sw: &dyn Fn(f64) -> f64,
    ta: &dyn Fn(f64) -> f64,
    rec: f64,
) -> Vec<f64> {
    let n = ((t_end - t0) / dt).round() as usize;
    let every = (rec / dt).round() as usize;
    let mut out = Vec::new();
    for i in 0..n {
        let t = t0 + i as f64 * dt;
        st.advance(p, dt, sw(t), ta(t));
        if (i + 1) % every == 0 {
            out.push(st.road_wheel_angle_rad());
        }
    }
    out
}

fn ramp_to(target: f64, t_ramp: f64) -> impl Fn(f64) -> f64 {
    move |t: f64| target * (t / t_ramp).min(1.0)
}

fn settle(p: &SteeringParams, sw: f64, ta: f64, t_end: f64) -> Steering {
    let mut st = Steering::new(p);
    let r = ramp_to(sw, 0.5);
    let a = ramp_to(ta, 0.5);
    run(p, &mut st, 0.0, 1e-3, t_end, &r, &a, 1.0);
    st
}

fn mech_compliance_rad_per_nm(p: &SteeringParams, theta_sc: f64) -> f64 {
    // Road-wheel deflection per aligning moment with the valve shut off:
    // linkage spring plus gear (torsion bar and column in series, seen
    // through the universal joint), reflected by (n N_M)^2 eta.
    let (_, r, _) = universal_joint(p.universal_joint_angle_rad.cos(), theta_sc);
    let d = Derived::new(p);
    let gear = (1.0 / p.torsion_bar_stiffness_nm_rad + r * r / p.column_stiffness_nm_rad)
        / (d.n * d.n * d.nm * d.nm * d.eta_mean);
    1.0 / p.wheel_pair_stiffness_nm_rad() + gear
}

#[test]
fn static_equilibrium_stays_exactly_put() {
    let p = SteeringParams::default();
    let mut st = Steering::new(&p);
    let s0 = st.state();
    let (ps, pr, pl) = st.pressures_pa();
    assert_eq!(pr, pl);
    assert!(ps > pr && pr > 0.0);
    for _ in 0..5000 {
        st.advance(&p, 1e-3, 0.0, 0.0);
    }
    assert_eq!(st.state(), s0);
    // partial steps and a zero step change nothing either
    for dt in [1e-9, 3.7e-4, 0.0, 2e-3] {
        st.advance(&p, dt, 0.0, 0.0);
    }
    assert_eq!(st.state(), s0);
}

#[test]
fn the_rest_point_is_an_exact_fixed_point_of_the_scheme() {
    // The skip at rest (is_fixed_point) must give the bits of the full
    // advance: f(rest) is exactly zero, and the substeps themselves return
    // the rest state for every step, substep and Jacobian mode, with the
    // fast and the reference functions.
    use crate::model::fastmath::Fast;
    fn check<M: Math>(p: &SteeringParams) {
        let rest = Steering::new(p);
        let d = Derived::new(p);
        assert!(
            is_fixed_point::<M>(p, &d, &rest.x, 0.0, 0.0),
            "f(rest) is not exactly zero"
        );
        for dt in [1e-3, 3.7e-4, 2e-3, 1e-9] {
            let mut full = rest.clone();
            full.integrate::<M>(p, &d, dt, 0.0, 0.0);
            let mut skipped = rest.clone();
            skipped.advance_with::<M>(p, dt, 0.0, 0.0);
            let bits = |s: &Steering| s.state().map(f64::to_bits);
            assert_eq!(bits(&full), bits(&rest), "dt {dt}");
            assert_eq!(bits(&skipped), bits(&full), "dt {dt}");
        }
        // Off the rest point the skip does not apply.
        let mut moved = rest.clone();
        moved.integrate::<M>(p, &d, 1e-3, 0.0, 5.0);
        assert!(!is_fixed_point::<M>(p, &d, &moved.x, 0.0, 0.0));
        assert!(!is_fixed_point::<M>(p, &d, &rest.x, 0.0, 1e-6));
        assert!(!is_fixed_point::<M>(p, &d, &rest.x, 1e-6, 0.0));
    }
    let held = SteeringParams::default();
    let per_substep = SteeringParams {
        jacobian: SteeringJacobian::PerSubstep,
        ..SteeringParams::default()
    };
    let hands_off = SteeringParams {
        hands_off: 1.0,
        ..SteeringParams::default()
    };
    for p in [&held, &per_substep, &hands_off] {
        check::<Fast>(p);
        check::<Libm>(p);
    }
}

#[test]
fn the_coupled_step_skips_only_what_the_full_stages_would_return() {
    // The coupled ROS2 step (coupled_begin / coupled_end) at the rest point
    // skips the matrix; its result must be the bits of the stages computed
    // in full: the matrix at the start, k1, the second stage with the
    // aligning moment given, the projection and the outputs.
    use super::solver::{ros2_finish, ros2_matrix, Ros2Matrix};
    use crate::model::fastmath::Fast;
    let p = SteeringParams::default();
    let c = SteeringConstants::new(&p);
    let d = Derived::new(&p);
    let h = 1e-3;
    for (gamma, aligning_end) in [Ros2Gamma::Upper, Ros2Gamma::Lower]
        .into_iter()
        .flat_map(|g| [0.0, 3.0, -250.0].map(|a| (g, a)))
    {
        let rest = Steering::new(&p);
        let mut coupled = rest.clone();
        let mut stage = CoupledStage::storage_with(gamma);
        let angle = coupled.coupled_begin::<Fast>(&p, &c, h, 0.0, 0.0, &mut stage);
        coupled.coupled_end::<Fast>(&p, &c, &mut stage, aligning_end);

        let mut m = Ros2Matrix::storage_for_one_step(gamma);
        let f0 = ros2_matrix::<Fast>(&mut m, &p, &d, &rest.x, h, 0.0, 0.0).expect("regular");
        let k1 = m.solve(&f0);
        assert_eq!(angle.to_bits(), (rest.x[DE] + h * k1[DE]).to_bits());
        let mut x = ros2_finish::<Fast>(&p, &d, &m, &rest.x, &k1, 0.0, aligning_end).unwrap();
        project(&p, &d, &mut x);
        let mut full = rest.clone();
        full.x = x;
        full.aux = aux_with::<Fast>(&p, &d, &x);
        let bits = |s: &Steering| s.state().map(f64::to_bits);
        assert_eq!(
            bits(&coupled),
            bits(&full),
            "{gamma:?}, aligning moment {aligning_end}"
        );
        assert_eq!(aligning_end == 0.0, bits(&coupled) == bits(&rest));
    }
}

#[test]
fn steady_state_follows_overall_ratio() {
    let p = SteeringParams::default();
    // small angle: the overall (centre) ratio
    let sw = 0.1;
    let st = settle(&p, sw, 0.0, 4.0);
    let tol = p.road_wheel_friction_nm / p.wheel_pair_stiffness_nm_rad();
    let want = sw / p.overall_ratio();
    let got = st.road_wheel_angle_rad();
    // UJ non-linearity at 0.1 rad is < 0.3 %: well inside the tolerance
    assert!(
        (got - want).abs() < 0.01 * want + tol * 0.1,
        "got {got}, want {want}"
    );
    // large angle: exact kinematics through the universal joint
    for sw in [2.0, -5.0, 8.0] {
        let st = settle(&p, sw, 0.0, 4.0);
        let want = p.kinematic_road_wheel_angle_rad(sw);
        let got = st.road_wheel_angle_rad();
        assert!((got - want).abs() < tol, "sw {sw}: got {got}, want {want}");
        assert!((got - want).abs() < 1e-4, "sw {sw}: got {got}, want {want}");
    }
}

#[test]
fn mirror_antisymmetry_is_exact() {
    let p = SteeringParams::default();
    let mut a = Steering::new(&p);
    let mut b = Steering::new(&p);
    let sw = |t: f64| 3.0 * (t * 4.0).sin();
    let ta = |t: f64| 500.0 * (t * 7.0).cos() - 200.0;
    for i in 0..1500 {
        let t = i as f64 * 1e-3;
        a.advance(&p, 1e-3, sw(t), ta(t));
        b.advance(&p, 1e-3, -sw(t), -ta(t));
        let (sa, sb) = (a.state(), b.state());
        for k in [TH, OM, Y, V, DE, RD, PD, SW, SWR, N, N + 1] {
            assert_eq!(sa[k], -sb[k], "state {k} at step {i}");
        }
        for k in [PS, PM] {
            assert_eq!(sa[k], sb[k], "state {k} at step {i}");
        }
    }
    assert!(a.road_wheel_angle_rad().abs() > 0.01);
}

#[test]
fn assist_acts_with_driver_and_reduces_effort() {
    let p = SteeringParams::default();
    let mut off = p.clone();
    off.pump_flow_m3_s = 0.0;
    let (sw, ta) = (1.0, -600.0); // left turn against a self-aligning moment
    let on_st = settle(&p, sw, ta, 4.0);
    let off_st = settle(&off, sw, ta, 4.0);
    let t_on = on_st.driver_torque_nm(&p);
    let t_off = off_st.driver_torque_nm(&off);
    assert!(t_off > 0.0 && t_on > 0.0);
    assert!(
        on_st.assist_torque_nm() > 0.0,
        "assist acts with the driver"
    );
    assert!(off_st.assist_torque_nm().abs() < 1e-3 * ta.abs());
    assert!(t_on < 0.8 * t_off, "assisted {t_on} vs manual {t_off}");
    // manual effort = aligning moment through the gear: r(theta) |T_a| / (n N_M eta)
    let d = Derived::new(&p);
    let (_, r, _) = universal_joint(d.cos_phi, off_st.column_angle_rad());
    let want = r * ta.abs() / (d.n * d.nm * d.eta_mean);
    assert!(
        (t_off - want).abs() < 0.02 * want,
        "manual {t_off} want {want}"
    );
    // with assist the road wheels carry the aligning moment: assist + gear
    // torque at the wheels balance it
    let gear_at_wheels = on_st.torsion_bar_torque_nm() * d.n * d.nm * d.eta_mean;
    let total = gear_at_wheels + on_st.assist_torque_nm();
    assert!((total + ta).abs() < 0.02 * ta.abs(), "balance {total}");
}

#[test]
fn aligning_moment_back_drives_by_the_compliance() {
    let p = SteeringParams::default();
    let mut off = p.clone();
    off.pump_flow_m3_s = 0.0;
    let ta = 300.0;
    // Steering wheel held at zero: the aligning moment steers the wheels
    // by the compliance only.
    for (q, assisted) in [(&off, false), (&p, true)] {
        let st = settle(q, 0.0, ta, 4.0);
        let dlt = st.road_wheel_angle_rad();
        let lo = ta / q.wheel_pair_stiffness_nm_rad();
        let hi = ta * mech_compliance_rad_per_nm(q, 0.0);
        if assisted {
            assert!(
                dlt > lo * 0.98 && dlt < hi,
                "assisted {dlt} in [{lo}, {hi}]"
            );
        } else {
            assert!((dlt - hi).abs() < 0.02 * hi, "manual {dlt} want {hi}");
        }
    }
    // Steered and held: a self-aligning moment returns the wheels towards
    // centre by the same compliance.
    let sw = 4.0;
    let st0 = settle(&p, sw, 0.0, 4.0);
    let st1 = settle(&p, sw, -ta, 4.0);
    let back = st0.road_wheel_angle_rad() - st1.road_wheel_angle_rad();
    let lo = ta / p.wheel_pair_stiffness_nm_rad();
    let hi = ta * mech_compliance_rad_per_nm(&p, st1.column_angle_rad());
    assert!(st0.road_wheel_angle_rad() > 0.1);
    assert!(
        back > 0.98 * lo && back < hi,
        "return {back} in [{lo}, {hi}]"
    );
}

#[test]
fn one_ms_and_quarter_ms_agree_within_one_percent() {
    let p = SteeringParams::default();
    let cases: [(Signal, Signal); 3] = [
        (&|_t| 1.0, &|_t| 0.0),                              // step
        (&|t| (4.0 * t).min(3.0), &|_t| 0.0),                // ramp
        (&|t| (4.0 * t).min(3.0), &|t| -800.0 * t.min(1.0)), // ramp with load
    ];
    for (k, (sw, ta)) in cases.iter().enumerate() {
        let mut a = Steering::new(&p);
        let mut b = Steering::new(&p);
        let ra = run(&p, &mut a, 0.0, 1e-3, 1.5, *sw, *ta, 1e-3);
        let rb = run(&p, &mut b, 0.0, 2.5e-4, 1.5, *sw, *ta, 1e-3);
        let peak = rb.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let err = ra
            .iter()
            .zip(&rb)
            .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()));
        assert!(err < 0.01 * peak, "case {k}: err {err}, peak {peak}");
    }
}

#[test]
fn partial_steps_match_whole_steps() {
    let p = SteeringParams::default();
    let mut a = Steering::new(&p);
    let mut b = Steering::new(&p);
    let splits = [1e-9, 3e-4, 1.5e-4, 5.5e-4 - 1e-9];
    let mut peak = 0.0_f64;
    let mut err = 0.0_f64;
    for i in 0..800 {
        let t = i as f64 * 1e-3;
        let sw = (6.0 * t).min(2.0);
        a.advance(&p, 1e-3, sw, 0.0);
        for h in splits {
            b.advance(&p, h, sw, 0.0);
        }
        peak = peak.max(a.road_wheel_angle_rad().abs());
        err = err.max((a.road_wheel_angle_rad() - b.road_wheel_angle_rad()).abs());
    }
    assert!(err < 0.01 * peak, "err {err} peak {peak}");
}

#[test]
fn full_lock_and_extreme_inputs_stay_finite() {
    let p = SteeringParams::default();
    let d = Derived::new(&p);
    let mut st = Steering::new(&p);
    let inputs = [
        (100.0, 0.0),
        (-100.0, 0.0),
        (1e9, 1e6),
        (0.0, -1e6),
        (f64::NAN, f64::INFINITY),
        (30.0, -5e4),
        (-30.0, 5e4),
    ];
    for (sw, ta) in inputs {
        for dt in [2e-3, 1e-3, 1e-9, 0.0, 7e-4, f64::NAN, -1.0] {
            for _ in 0..300 {
                st.advance(&p, dt, sw, ta);
                let s = st.state();
                assert!(s.iter().all(|v| v.is_finite()), "{sw} {ta} {dt}: {s:?}");
            }
        }
        let (ps, pr, pl) = st.pressures_pa();
        let p_hi = 10.0 * p.relief_pressure_pa;
        assert!(ps <= p_hi && pr <= p_hi && pl <= p_hi, "{ps} {pr} {pl}");
        assert!(ps > -2e6 && pr > -2e6 && pl > -2e6, "{ps} {pr} {pl}");
        // the gear stop holds the linkage near full travel
        assert!(st.linkage_displacement_m().abs() <= d.y_max + 10.0 * p.gear_stop_band_m);
        assert!(st.road_wheel_angle_rad().abs() <= d.d_stop + 10.0 * p.wheel_stop_band_rad);
    }
    // held at full lock with no load: the wheels rest at the lock angle
    let mut st = Steering::new(&p);
    let r = ramp_to(100.0, 1.0);
    run(&p, &mut st, 0.0, 1e-3, 3.0, &r, &|_| 0.0, 1.0);
    let lock = st.road_wheel_angle_rad();
    assert!(
        (lock - p.lock_angle_rad).abs() < 0.01 * p.lock_angle_rad,
        "lock {lock}"
    );
    // beyond lock in the other direction, against a large moment: the
    // wheels sit at the gear stop plus the linkage compliance
    run(&p, &mut st, 0.0, 1e-3, 4.0, &|_| -1e3, &|_| 2e3, 1.0);
    let want = -p.lock_angle_rad + 2e3 / p.wheel_pair_stiffness_nm_rad();
    assert!(
        (st.road_wheel_angle_rad() - want).abs() < 0.02,
        "{}",
        st.road_wheel_angle_rad()
    );
    assert!(st.road_wheel_angle_rad() > -(d.d_stop + 0.05));
}

#[test]
fn state_round_trip_is_bit_exact() {
    let p = SteeringParams::default();
    let mut a = Steering::new(&p);
    let sw = |t: f64| 2.0 * (3.0 * t).sin();
    let ta = |t: f64| -300.0 * (5.0 * t).sin();
    run(&p, &mut a, 0.0, 1e-3, 0.3, &sw, &ta, 1e-3);
    let saved = a.state();
    let mut b = Steering::new(&p);
    b.set_state(&saved);
    assert_eq!(a, b);
    for i in 0..400 {
        let t = 0.3 + i as f64 * 1e-3;
        a.advance(&p, 1e-3, sw(t), ta(t));
        b.advance(&p, 1e-3, sw(t), ta(t));
        assert_eq!(a.state(), b.state());
    }
    assert_eq!(a, b);
}

#[test]
fn analytic_jacobian_matches_finite_differences() {
    let p = SteeringParams::default();
    let d = Derived::new(&p);
    let mut dummy = [[0.0; N]; N];
    // a few operating points: centre, steered under load, near lock
    let mut pts = vec![Steering::new(&p).x];
    for (sw, ta) in [(1.0, -600.0), (12.0, -800.0), (-3.0, 400.0)] {
        let mut st = settle(&p, sw, ta, 0.6);
        st.x[OM] += 0.3;
        st.x[V] -= 0.01;
        st.x[RD] += 0.05;
        pts.push(st.x);
    }
    // Held wheel, and hands-off (the input is then the hand torque, and the
    // wheel is a state, set off the column for a loaded torsion).
    let free = SteeringParams {
        hands_off: 1.0,
        ..p.clone()
    };
    let cases = pts.iter().flat_map(|x| {
        let mut xf = *x;
        xf[SW] = x[TH] + 2e-3;
        xf[SWR] = -0.4;
        [(&p, *x), (&free, xf)]
    });
    for (p, x) in cases {
        let (sw, ta) = (x[TH] + 1e-3, -100.0);
        let mut j = [[0.0; N]; N];
        rhs::<true>(p, &d, &x, sw, ta, &mut j);
        let scale_x = [
            1e-3, 1e-1, 1e-4, 1e-3, 1e-3, 1e-2, 1e5, 1e5, 1e5, 1e-3, 1e-1,
        ];
        for k in 0..N {
            let hk = 1e-6 * scale_x[k];
            let mut xp = x;
            let mut xm = x;
            xp[k] += hk;
            xm[k] -= hk;
            let (fp, _) = rhs::<false>(p, &d, &xp, sw, ta, &mut dummy);
            let (fm, _) = rhs::<false>(p, &d, &xm, sw, ta, &mut dummy);
            for i in 0..N {
                let fd = (fp[i] - fm[i]) / (2.0 * hk);
                let an = j[i][k];
                let tol = 1e-5 * (an.abs() + fd.abs())
                    + 1e-9 * (j[i].iter().fold(0.0_f64, |m, v| m.max(v.abs())));
                assert!(
                    (fd - an).abs() <= tol,
                    "J[{i}][{k}]: analytic {an:e}, fd {fd:e}"
                );
            }
        }
    }
}

/// The physical model (not just its discretisation) is stable: every
/// eigenvalue of the Jacobian has a negative real part at rest and at
/// steered, loaded and near-lock operating points.
#[test]
fn linearised_model_is_stable_at_operating_points() {
    let p = SteeringParams::default();
    let d = Derived::new(&p);
    let points = [
        (0.0, 0.0),
        (0.5, -100.0),
        (1.0, -600.0),
        (3.0, -1500.0),
        (1.0, -2500.0),
        (-2.0, 300.0),
        (5.0, -200.0),
        (8.0, 0.0),
        (11.0, -300.0),
        (12.0, -1000.0),
        (13.5, -100.0),
        (14.0, 0.0),
        (20.0, 0.0),
    ];
    for (sw, ta) in points {
        let st = settle(&p, sw, ta, 3.0);
        let mut j = [[0.0; N]; N];
        rhs::<true>(&p, &d, &st.x, sw, ta, &mut j);
        // With the steering wheel held its two states are constants (zero
        // rows): the dynamics are the other SW states.
        let m = nalgebra::DMatrix::from_fn(SW, SW, |i, k| j[i][k]);
        for ev in m.complex_eigenvalues().iter() {
            assert!(ev.re < 0.0, "sw {sw} ta {ta}: eigenvalue {ev}");
        }
    }
}

/// Solves the iteration matrix of `p` at state `x` for substeps `hs` by the
/// full LU, by the explicit reduced inverse and by the reduced LU, on the scaled system itself
/// and on the unscaled one through the scaling the solver uses, five
/// right-hand sides each: asserts that every row agrees within 1e-12 of the
/// LU solution's largest entry and returns the largest difference found so.
fn assert_reduced_inverse_matches_lu(p: &SteeringParams, x: &[f64; N], hs: &[f64]) -> f64 {
    use super::solver::{
        iteration_matrix, lu_factor, lu_solve, reduced_inverse, reduced_lu, scaled_solve, SCALE,
    };
    let gamma = 1.0 + std::f64::consts::FRAC_1_SQRT_2;
    let d = Derived::new(p);
    let mut j = [[0.0; N]; N];
    rhs::<true>(p, &d, x, x[TH] + 1e-3, -100.0, &mut j);
    let mut worst = 0.0f64;
    let mut close = |zf: &[f64; N], zr: &[f64; N], what: &str| {
        let size = zf.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        for i in 0..N {
            let e = (zf[i] - zr[i]).abs() / size;
            worst = worst.max(e);
            assert!(e <= 1e-12, "{what}, row {i}: {} vs {}", zf[i], zr[i]);
        }
    };
    for &h in hs {
        let m = iteration_matrix(&j, gamma * h);
        let mut full = m;
        let mut perm = [0usize; N];
        assert!(lu_factor(&mut full, &mut perm));
        let reduced = reduced_inverse(&m, &[1.0; N]).expect("regular");
        let unscaled = reduced_inverse(&m, &SCALE).expect("regular");
        let reduced_lu_scaled = reduced_lu(&m, &[1.0; N]).expect("regular");
        let reduced_lu_unscaled = reduced_lu(&m, &SCALE).expect("regular");
        for seed in 0..5 {
            let b: [f64; N] = std::array::from_fn(|i| ((i * 7 + seed * 3) % 11) as f64 - 5.0);
            let zf = lu_solve(&full, &perm, &b);
            close(&zf, &reduced.solve(&b), &format!("h {h}, scaled"));
            close(
                &zf,
                &reduced_lu_scaled.solve(&b),
                &format!("h {h}, scaled, LU"),
            );
            let bu: [f64; N] = std::array::from_fn(|i| b[i] * SCALE[i]);
            let zu = scaled_solve(&full, &perm, &bu);
            close(&zu, &unscaled.solve(&bu), &format!("h {h}, unscaled"));
            close(
                &zu,
                &reduced_lu_unscaled.solve(&bu),
                &format!("h {h}, unscaled, LU"),
            );
        }
    }
    worst
}

#[test]
fn the_reduced_solve_equals_the_full_lu_within_rounding() {
    let p = SteeringParams::default();
    let mut pts = vec![Steering::new(&p).x];
    for (sw, ta) in [(1.0, -600.0), (12.0, -800.0), (-3.0, 400.0), (0.2, 1500.0)] {
        let mut st = settle(&p, sw, ta, 0.6);
        st.x[OM] += 0.3;
        st.x[RD] -= 0.05;
        pts.push(st.x);
    }
    for x in pts {
        assert_reduced_inverse_matches_lu(&p, &x, &[1e-4, 2.5e-4, 1e-3]);
    }
}

/// The explicit reduced inverse against the full LU where the iteration
/// matrix is worst conditioned within the parameters' ranges: the stiffest
/// fluid (bulk modulus at its 1e10 Pa bound), chambers and supply a hundred
/// times smaller (dead volume 2.5e-7 m^3, supply 1/100), the largest substep
/// the parameter allows (2 ms) down to its smallest (1 us), held and
/// hands-off. A product with an explicit inverse loses accuracy with the
/// condition number where substitution does not; this bounds what it loses.
#[test]
fn the_reduced_inverse_holds_at_the_stiff_corners_of_the_parameter_ranges() {
    let mut worst = 0.0f64;
    for hands_off in [0.0, 1.0] {
        let mut p = SteeringParams {
            bulk_modulus_pa: 1e10,
            hands_off,
            ..SteeringParams::default()
        };
        p.chamber_dead_volume_m3 *= 1e-2;
        p.supply_volume_m3 *= 1e-2;
        p.validate().expect("corner inside the declared ranges");
        let mut st = settle(&p, if hands_off > 0.5 { 0.0 } else { 2.0 }, -700.0, 0.3);
        st.x[OM] += 0.3;
        let e = assert_reduced_inverse_matches_lu(&p, &st.x, &[1e-6, 2.5e-4, 2e-3]);
        worst = worst.max(e);
    }
    eprintln!(
        "explicit inverse against LU at the stiff corners: worst {worst:.1e} of the solution"
    );
}

#[test]
fn the_aux_quantities_alone_are_those_of_the_right_hand_side() {
    use super::equations::aux_with;
    use crate::model::fastmath::{Fast, Libm};
    let p = SteeringParams::default();
    let d = Derived::new(&p);
    let mut dummy = [[0.0; N]; N];
    for (sw, ta) in [(0.0, 0.0), (1.0, -600.0), (12.0, -800.0), (-3.0, 400.0)] {
        let st = settle(&p, sw, ta, 0.4);
        let (_, full) = rhs::<false>(&p, &d, &st.x, sw, ta, &mut dummy);
        assert_eq!(aux_with::<Libm>(&p, &d, &st.x), full);
        let (_, fast) =
            super::equations::rhs_with::<Fast, false>(&p, &d, &st.x, sw, ta, &mut dummy);
        assert_eq!(aux_with::<Fast>(&p, &d, &st.x), fast);
    }
}

/// One coupled ROS2 step of `h` from `st` with the input and the aligning
/// moment held (the steering's part of the vehicle's coupled step) by
/// `gamma`.
fn coupled_step(
    p: &SteeringParams,
    st: &Steering,
    gamma: Ros2Gamma,
    h: f64,
    input: f64,
    aligning_nm: f64,
) -> Steering {
    use crate::model::fastmath::Fast;
    let c = SteeringConstants::new(p);
    let mut s = st.clone();
    let mut stage = CoupledStage::storage_with(gamma);
    s.coupled_begin::<Fast>(p, &c, h, input, aligning_nm, &mut stage);
    s.coupled_end::<Fast>(p, &c, &mut stage, aligning_nm);
    s
}

#[test]
fn the_coupled_steering_step_is_third_order_locally_and_the_lower_gamma_is_the_closer() {
    // From a state in the middle of a 400 deg/s steer against an aligning
    // moment, the wheel then held 0.4 deg further (the next communication
    // step's input, as an importer holds it): one ROS2 step of h against
    // the same ODE integrated by ROS2 at 1/4096 of the step (second order
    // there: its error is about 4096^2 times below the step's). ROS2's
    // local error is O(h^3): halving h divides it by 8 once h resolves the
    // modes the step excites, and by the error constants (ROS2's on
    // y' = lambda y: -1.374 at gamma = 1 + 1/sqrt(2), 0.0404 at 1 - 1/sqrt(2))
    // the lower root is the closer. Errors as fractions of the road-wheel
    // angle's change over the 1 ms step.
    let p = SteeringParams::default();
    let rate = 400f64.to_radians();
    let mut st = Steering::new(&p);
    let aligning = |t: f64| -150.0 * (t / 0.1).min(1.0);
    run(&p, &mut st, 0.0, 1e-3, 0.1, &|t| rate * t, &aligning, 1e-3);
    let input = rate * 0.1 + 0.4f64.to_radians();
    let moment = aligning(0.1);
    let exact = |h: f64| {
        let mut fine = st.clone();
        let fine_p = SteeringParams {
            max_substep_s: h / 4096.0,
            ..p
        };
        fine.advance(&fine_p, h, input, moment);
        fine.road_wheel_angle_rad()
    };
    let scale = (exact(1e-3) - st.road_wheel_angle_rad()).abs();
    let steps = [1e-3, 5e-4, 2.5e-4, 1.25e-4, 6.25e-5, 3.125e-5];
    let errors = |gamma| {
        steps.map(|h| {
            let one = coupled_step(&p, &st, gamma, h, input, moment);
            (one.road_wheel_angle_rad() - exact(h)).abs() / scale
        })
    };
    let upper = errors(Ros2Gamma::Upper);
    let lower = errors(Ros2Gamma::Lower);
    eprintln!("local error of the road-wheel angle, of its change over 1 ms, at h = {steps:?}: gamma = 1 + 1/sqrt(2) {upper:?}, 1 - 1/sqrt(2) {lower:?}");
    // The default's root is in the asymptotic range from 0.25 ms down.
    for pair in lower[2..].windows(2) {
        let ratio = pair[0] / pair[1];
        assert!((6.5..9.5).contains(&ratio), "lower root: {lower:?}");
    }
    // Where both are, the errors' ratio tends to the error constants'
    // (-1.374 / 0.0404 = 34).
    let constant = |g: Ros2Gamma| {
        let g = g.value();
        3.0 * g * g - 2.0 * g * g * g - 1.0 / 6.0
    };
    let constants = (constant(Ros2Gamma::Upper) / constant(Ros2Gamma::Lower)).abs();
    let ratio = upper[5] / lower[5];
    assert!(
        (0.7 * constants..1.3 * constants).contains(&ratio),
        "{ratio} against {constants}"
    );
    // At the vehicle's 1 ms step and at every step tried.
    for (u, l) in upper.iter().zip(&lower) {
        assert!(l * 10.0 < *u, "{upper:?} {lower:?}");
    }
}

#[test]
fn ros2_is_l_stable_and_second_order_at_both_gammas() {
    // ROS2's stages on y' = lambda y with W = lambda (z = h lambda):
    // k1 = lambda y / (1 - gamma z), k2 = (lambda (y + h k1) - 2 k1) /
    // (1 - gamma z), y1 = y + h (3/2 k1 + 1/2 k2) = R(z) y, in complex
    // arithmetic written out.
    type C = (f64, f64);
    let mul = |a: C, b: C| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
    let div = |a: C, b: C| {
        let d = b.0 * b.0 + b.1 * b.1;
        ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
    };
    let stability = |gamma: f64, z: C| -> C {
        let w = (1.0 - gamma * z.0, -gamma * z.1);
        let k1 = div(z, w); // h k1 for y = 1
        let y2 = (1.0 + k1.0, k1.1);
        let f2 = mul(z, y2);
        let k2 = div((f2.0 - 2.0 * k1.0, f2.1 - 2.0 * k1.1), w);
        (1.0 + 1.5 * k1.0 + 0.5 * k2.0, 1.5 * k1.1 + 0.5 * k2.1)
    };
    let abs = |a: C| a.0.hypot(a.1);
    for gamma in [Ros2Gamma::Upper, Ros2Gamma::Lower] {
        let g = gamma.value();
        // L-stability: |R| <= 1 on the left half-plane (its boundary, the
        // imaginary axis, and a grid inside it), R(z) -> 0 as z -> -inf.
        for k in 0..=400 {
            let y = 10f64.powf(-3.0 + 12.0 * k as f64 / 400.0);
            assert!(
                abs(stability(g, (0.0, y))) <= 1.0 + 1e-12,
                "{gamma:?} at {y}i"
            );
            for x in [-1e-3, -0.1, -1.0, -10.0, -1e3, -1e6] {
                assert!(abs(stability(g, (x, y))) <= 1.0, "{gamma:?} at {x} + {y}i");
            }
        }
        assert!(abs(stability(g, (-1e12, 0.0))) < 1e-11, "{gamma:?}");
        // Order two with the error constant of the solver's comment:
        // (R(z) - e^z) / z^3 -> 3 gamma^2 - 2 gamma^3 - 1/6.
        let constant = 3.0 * g * g - 2.0 * g * g * g - 1.0 / 6.0;
        for z in [-1e-2, 1e-2] {
            let e = (stability(g, (z, 0.0)).0 - z.exp()) / (z * z * z);
            assert!(
                (e - constant).abs() < 0.05 * constant.abs(),
                "{gamma:?}: {e} at {z}"
            );
        }
    }
    // Which is why the coupled default takes the lower root.
    let lower = Ros2Gamma::Lower.value();
    let upper = Ros2Gamma::Upper.value();
    let constant = |g: f64| 3.0 * g * g - 2.0 * g * g * g - 1.0 / 6.0;
    assert!(constant(upper).abs() > 30.0 * constant(lower).abs());
}
