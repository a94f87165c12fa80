//! The initial dependencies of the outputs (ModelStructure/InitialUnknown).

use super::*;

/// ModelStructure's dependencies. No output depends directly on an input
/// (an input acts from the next step on; outputs are those of the last
/// step's end): every output's `dependencies` is empty. In Initialization
/// Mode the outputs are those of a vehicle built from the values set so
/// far; each initial unknown depends on exactly these knowns (found by
/// perturbing every parameter and input at three base points, and checked
/// the same way by tests/fmi_dependencies.rs). wheel_lift_off is derived
/// from the normal loads and is given their dependencies.
#[rustfmt::skip]
pub static INITIAL_DEPENDENCIES: &[(&str, &[&str])] = &[
    ("lateral_acceleration", TYRE_FORCES_DEPEND_ON),
    ("longitudinal_speed", &["initial_speed"]),
    ("road_wheel_angle", &["afs_road_wheel_angle"]),
    ("turret_angle", &["turret_bearing"]),
    // The gun laid on the bearing, the hull level at rest: the barrel's
    // azimuth is the bearing and the aim error zero; the muzzle at the
    // barrel's end, the trunnion's height (h + (h_t - h) rounds to h_t).
    ("gun_azimuth", &["turret_bearing"]),
    ("muzzle_x", &["turret_bearing", "trunnion_offset", "gun.barrel_length"]),
    ("muzzle_y", &["turret_bearing", "gun.barrel_length"]),
    ("muzzle_z", &["trunnion_height"]),
    ("normal_load_fl", LOADS_DEPEND_ON),
    ("normal_load_fr", LOADS_DEPEND_ON),
    ("normal_load_rl", LOADS_DEPEND_ON),
    ("normal_load_rr", LOADS_DEPEND_ON),
    ("wheel_lift_off", LOADS_DEPEND_ON),
    ("min_normal_load", LOADS_DEPEND_ON),
    // At rest the smallest gravity lever is the half track or the front
    // axle's distance from the whole centre of gravity (the wheels' masses
    // move it).
    ("stability_margin", &[
        "sprung_mass", "wheel_mass", "cg_to_front_axle", "cg_to_rear_axle", "track_width",
    ]),
    ("longitudinal_acceleration", &[
        "afs_road_wheel_angle", "initial_speed", "road_friction", "sprung_mass", "wheel_mass",
        "cg_to_front_axle", "cg_to_rear_axle", "tyre.rated_load", "tyre.cornering_stiffness_scale",
        "tyre.lateral_friction_scale", "tyre.longitudinal_friction_scale",
        "tyre.longitudinal_stiffness_scale", "tyre.lateral_relaxation_length",
        "tyre.longitudinal_relaxation_length", "handling.drag_coefficient", "handling.frontal_area", "handling.air_density",
        "handling.rolling_resistance_coefficient",
    ]),
    ("drive_torque", &[
        "initial_speed", "sprung_mass", "wheel_mass", "tyre_radius", "handling.drag_coefficient",
        "handling.frontal_area", "handling.air_density", "handling.rolling_resistance_coefficient",
        "handling.wheel_viscous_friction",
    ]),
    ("wheel_speed_fl", &["initial_speed", "tyre_radius"]),
    ("wheel_speed_fr", &["initial_speed", "tyre_radius"]),
    ("wheel_speed_rl", &["initial_speed", "tyre_radius"]),
    ("wheel_speed_rr", &["initial_speed", "tyre_radius"]),
    // Only the steered front wheels see the AFS angle at rest. The slip
    // angle there is -delta whatever the speed; the fast atan of issue 12
    // moves it in its last bits with the speed, which the perturbation test
    // sees, so the speed is declared too (a harmless superset).
    ("slip_angle_fl", &["afs_road_wheel_angle", "initial_speed"]),
    ("slip_angle_fr", &["afs_road_wheel_angle", "initial_speed"]),
    ("slip_ratio_fl", &["afs_road_wheel_angle", "initial_speed"]),
    ("slip_ratio_fr", &["afs_road_wheel_angle", "initial_speed"]),
];

/// The lateral tyre forces at rest (the AFS angle steers the front tyres;
/// the slip angle, -delta, does not depend on the speed).
const TYRE_FORCES_DEPEND_ON: &[&str] = &[
    "afs_road_wheel_angle",
    "road_friction",
    "sprung_mass",
    "wheel_mass",
    "cg_to_front_axle",
    "cg_to_rear_axle",
    "tyre.rated_load",
    "tyre.cornering_stiffness_scale",
    "tyre.lateral_friction_scale",
    "tyre.longitudinal_friction_scale",
    "tyre.longitudinal_stiffness_scale",
    // The lag starts at the kinematic slip, but its slip angle is atan of
    // the lagged tangent where the kinematic one is atan of the quotient:
    // the last bits differ, which the perturbation test sees.
    "tyre.lateral_relaxation_length",
    "tyre.longitudinal_relaxation_length",
];

const LOADS_DEPEND_ON: &[&str] = &[
    "sprung_mass",
    "wheel_mass",
    "cg_to_front_axle",
    "cg_to_rear_axle",
];

/// The knowns an initial unknown depends on, in table order (none for an
/// output not listed in [`INITIAL_DEPENDENCIES`]: a constant at
/// initialization, such as the yaw rate).
pub fn initial_dependencies(output: &str) -> Vec<&'static VariableDef> {
    let names = INITIAL_DEPENDENCIES
        .iter()
        .find(|(o, _)| *o == output)
        .map_or(&[][..], |(_, d)| *d);
    VARIABLES
        .iter()
        .filter(|v| names.contains(&v.name))
        .collect()
}

#[cfg(test)]
mod dependency_tests {
    use super::*;

    #[test]
    fn dependencies_name_outputs_and_knowns_of_the_table() {
        for (o, deps) in INITIAL_DEPENDENCIES {
            assert_eq!(
                by_name(o).map(|v| v.causality),
                Some(Causality::Output),
                "{o}"
            );
            for d in *deps {
                assert!(by_name(d).is_some_and(|v| v.is_stored()), "{o} on {d}");
            }
            assert_eq!(initial_dependencies(o).len(), deps.len(), "{o}");
        }
    }
}
