//! Checks of the table against the model's specs.

use super::*;

#[test]
fn every_angle_and_angular_speed_has_a_display_unit() {
    // Users read degrees, deg/s or rpm, and vehicle speeds in km/h; a
    // muzzle velocity stays in m/s.
    for v in VARIABLES {
        let needs = match v.unit {
            Some(Unit::Radian | Unit::RadianPerSecond) => true,
            // A road's vertical rate reads best in m/s, not km/h.
            Some(Unit::MetrePerSecond) => {
                !v.name.contains("muzzle") && !v.name.starts_with("road_height_rate")
            }
            _ => false,
        };
        if needs {
            let d = v
                .display_unit
                .unwrap_or_else(|| panic!("{} has no display unit", v.name));
            assert_eq!(Some(d.unit()), v.unit, "{}", v.name);
        }
    }
}

#[test]
fn a_range_error_names_the_unit_and_display_unit() {
    let v = by_name("initial_speed").unwrap();
    let e = v.check_value(50.0).unwrap_err().describe(v.name, 50.0);
    assert_eq!(
        e,
        "initial_speed = 50 m/s (180 km/h): out of its range [0, 40] m/s ([0, 144] km/h)"
    );
}
use crate::model::{Inputs, VehicleParams};

#[test]
fn value_references_are_unique_and_indexed() {
    for (i, v) in VARIABLES.iter().enumerate() {
        assert_eq!(index_of_vr(v.vr), Some(i), "{}", v.name);
        assert_eq!(
            by_name(v.name).map(|w| w.vr),
            Some(v.vr),
            "{} twice",
            v.name
        );
    }
    assert_eq!(index_of_vr(VR_SPAN as u32), None);
    assert_eq!(index_of_vr(u32::MAX), None);
    assert_eq!(index_of_vr(150), None);
}

#[test]
fn start_values_are_the_model_defaults() {
    let p = VehicleParams::default();
    // The inputs start at rest, but for the turret laid broadside.
    let i = Inputs {
        turret_bearing_rad: START_TURRET_BEARING_RAD,
        ..Inputs::default()
    };
    for v in VARIABLES {
        match v.binding {
            Binding::Param(m) => assert_eq!(v.start, Some(m.get(&p)), "{}", v.name),
            Binding::CustomRound(s) => assert_eq!(v.start, Some((s.get)(&p.gun.ammunition))),
            Binding::Input(s) => assert_eq!(v.start, Some(s.value(&i)), "{}", v.name),
            Binding::Round => assert_eq!(v.start, Some(f64::from(AMMUNITION_KWK42_75MM))),
            Binding::RoundNumber => assert_eq!(v.start, Some(0.0)),
            Binding::ScheduledShotEnabled => assert_eq!(v.start, Some(1.0)),
            Binding::ScheduledShotTime => assert_eq!(v.start, Some(SCHEDULED_SHOT_TIME_S)),
            Binding::Time | Binding::Output(_) => assert_eq!(v.start, None),
        }
    }
}

#[test]
fn fmu_parameters_have_closed_ranges_and_named_types() {
    for v in VARIABLES.iter().filter(|v| v.ty == VarType::Real) {
        if v.causality == Causality::Parameter {
            assert!(
                v.range.is_closed(),
                "{}: the XML's min/max must be exact",
                v.name
            );
        }
        let unit = v.unit.expect("a Real has a unit");
        assert!(
            real_type(unit).is_some(),
            "{}: unit {unit} has no type",
            v.name
        );
        if let Some(d) = v.display_unit {
            assert_eq!(d.unit(), unit, "display unit of {}", v.name);
        }
    }
}

#[test]
fn model_paths_map_back_to_their_variables() {
    for v in VARIABLES.iter().filter(|v| v.is_stored()) {
        assert_eq!(
            by_model_path(v.binding.model_path()).map(|w| w.vr),
            Some(v.vr)
        );
    }
}
