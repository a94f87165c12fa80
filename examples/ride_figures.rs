//! The quasi-static roll figures of the default vehicle that docs/model.md
//! quotes: roll stiffness per axle, roll gradient, lateral load-transfer
//! distribution and the lift-off thresholds, from the analytic solution of
//! the ride equations (`RideParams::quasi_static_roll`).
//!
//! `cargo run --release --example ride_figures`; `-- --markdown` prints the
//! table of docs/model.md ("Roll stiffness, and what Table 1 implies").
use std::process::ExitCode;

use armoured_vehicle::model::gun::Ammunition;
use armoured_vehicle::model::{VehicleParams, GRAVITY_M_S2};

fn deg_per_g(rad_per_m_s2: f64) -> f64 {
    (rad_per_m_s2 * GRAVITY_M_S2).to_degrees()
}

fn main() -> ExitCode {
    let markdown = match std::env::args().nth(1).as_deref() {
        None => false,
        Some("--markdown") => true,
        Some(other) => {
            eprintln!("ride_figures: unknown argument {other:?} (expected nothing or --markdown)");
            return ExitCode::from(2);
        }
    };
    let p = VehicleParams::default();
    let r = &p.ride;
    let rw = p.handling.tyre_radius_m;
    let weight = r.total_mass_kg() * GRAVITY_M_S2;
    let [ksf, ksr] = r.suspension_roll_stiffness_nm_rad();
    let springs = 0.5 * r.suspension_stiffness_n_m * r.track_width_m.powi(2);
    let kt = r.tyre_roll_stiffness_nm_rad();
    let series = |k: f64| k * kt / (k + kt);
    let gravity_moment = r.sprung_mass_kg * GRAVITY_M_S2 * r.roll_arm_m();
    let gradient = deg_per_g(r.roll_gradient_rad_per_m_s2(rw));
    let front_share = r.front_load_transfer_share(rw);
    let front_weight = r.cg_to_rear_axle_m / r.wheelbase_m();
    let mut rigid_tyres = r.clone();
    rigid_tyres.tyre_stiffness_n_m = 1e12;
    let mut rigid_suspension = r.clone();
    rigid_suspension.anti_roll_front_nm_rad = 1e12;
    rigid_suspension.anti_roll_rear_nm_rad = 1e12;
    let suspension_alone = deg_per_g(rigid_tyres.roll_gradient_rad_per_m_s2(rw));
    let tyres_alone = deg_per_g(rigid_suspension.roll_gradient_rad_per_m_s2(rw));
    let (lift, lift_axle) = r.lift_off_lateral_acceleration_m_s2(rw);
    let h_total = r.whole_cg_height_m(rw);
    let ssf = 0.5 * r.track_width_m / h_total;
    let (force, force_axle) =
        r.lift_off_side_force_n(rw, p.gun.trunnion_height_m, -p.gun.trunnion_offset_m);
    // A rigid vehicle (no spring, bar or tyre compliance) takes the side
    // force's whole moment about the ground into its tyre loads and tips,
    // both wheels of one side unloaded, at F h_t = W t / 2: no suspension
    // can do better with this mass, track and trunnion height.
    let restoring_nm = weight * 0.5 * r.track_width_m;
    let rigid_tip_n = restoring_nm / p.gun.trunnion_height_m;
    let recoil_57_n = Ammunition::S60_57MM.recoil_force_n();
    let axle = |i: usize| ["front", "rear"][i];
    if markdown {
        // the table of docs/model.md, "Roll stiffness, and what Table 1 implies"
        let rows = [
            ("roll stiffness of the springs, K_s t^2 / 2, per axle".to_string(), format!("{:.1} kN m/rad", springs * 1e-3)),
            ("anti-roll bars, front / rear".into(), format!("{:.0} / {:.0} kN m/rad", r.anti_roll_front_nm_rad * 1e-3, r.anti_roll_rear_nm_rad * 1e-3)),
            ("suspension, front / rear".into(), format!("{:.1} / {:.1} kN m/rad", ksf * 1e-3, ksr * 1e-3)),
            ("tyres, K_t t^2 / 2, per axle".into(), format!("{:.1} kN m/rad", kt * 1e-3)),
            ("suspension and tyres in series, front / rear".into(), format!("{:.1} / {:.1} kN m/rad", series(ksf) * 1e-3, series(ksr) * 1e-3)),
            ("roll axis height under the CG; h'".into(), format!("{:.3} m; {:.3} m", r.roll_axis_height_m(), r.roll_arm_m())),
            ("gravity moment m_s g h'".into(), format!("{:.1} kN m/rad", gravity_moment * 1e-3)),
            ("**roll gradient** (steady cornering)".into(), format!("**{gradient:.2} deg/g**")),
            ("of it: suspension alone (rigid tyres) / tyres alone (rigid suspension)".into(), format!("{suspension_alone:.2} / {tyres_alone:.2} deg/g")),
            ("front share of the lateral load transfer".into(), format!("{front_share:.3} (front share of the weight {front_weight:.3})")),
            ("first wheel lift in steady cornering (with compliance)".into(), format!("{:.3} g, {} inner wheel", lift / GRAVITY_M_S2, axle(lift_axle))),
            (format!("static stability factor t / 2h (whole vehicle, h = {h_total:.3} m)"), format!("{ssf:.3}")),
            ("steady lateral force at the trunnion that lifts the first wheel".into(), format!("{:.1} kN ({:.3} of the weight)", force * 1e-3, force / weight)),
            ("steady lateral force at the trunnion that tips a *rigid* vehicle of this mass and track, W t / 2 h_t".into(), format!("{:.1} kN (the 57 mm recoil is {:.0} % of it)", rigid_tip_n * 1e-3, 100.0 * recoil_57_n / rigid_tip_n)),
        ];
        println!("| quantity | value |");
        println!("|---|---|");
        for (quantity, value) in rows {
            println!("| {quantity} | {value} |");
        }
        return ExitCode::SUCCESS;
    }
    println!("roll stiffness, kN m/rad: suspension front {:.1}, rear {:.1} (springs {:.1} each); tyres {:.1} per axle; in series front {:.1}, rear {:.1}",
        ksf * 1e-3, ksr * 1e-3, springs * 1e-3,
        kt * 1e-3, series(ksf) * 1e-3, series(ksr) * 1e-3);
    println!(
        "roll axis {:.3} m above the ground under the CG; sprung CG {:.3} m above it; gravity moment m_s g h' = {:.1} kN m/rad",
        r.roll_axis_height_m(),
        r.roll_arm_m(),
        gravity_moment * 1e-3
    );
    println!(
        "roll gradient {gradient:.2} deg/g; front share of lateral load transfer {front_share:.3} (front share of weight {front_weight:.3})"
    );
    println!(
        "  of which: suspension alone (rigid tyres) {suspension_alone:.2} deg/g; tyres alone (rigid suspension) {tyres_alone:.2} deg/g"
    );
    println!(
        "first wheel lifts (quasi-static, with compliance) at {:.3} g, {} axle; static stability factor t/2h = {ssf:.3} (h = {h_total:.3} m)",
        lift / GRAVITY_M_S2,
        axle(lift_axle)
    );
    println!(
        "a steady lateral force at the trunnion ({:.2} m up, {:.2} m behind the CG) lifts the first wheel at {:.1} kN ({:.3} of the weight), {} axle; recoil forces: 57 mm {:.1} kN, 75 mm {:.1} kN",
        p.gun.trunnion_height_m,
        p.gun.trunnion_offset_m,
        force * 1e-3,
        force / weight,
        axle(force_axle),
        recoil_57_n * 1e-3,
        Ammunition::KWK42_75MM.recoil_force_n() * 1e-3
    );
    println!(
        "a rigid vehicle tips under a steady {:.1} kN at the trunnion (W t / 2 h_t); the 57 mm recoil is {:.0} % of it; a steady 57 mm recoil would tip a rigid vehicle with its trunnion above {:.2} m",
        rigid_tip_n * 1e-3,
        100.0 * recoil_57_n / rigid_tip_n,
        restoring_nm / recoil_57_n
    );
    ExitCode::SUCCESS
}
