//! The table of model variables: the single source of truth for value
//! references, names, types, causality, variability, initial and start
//! values, units, ranges and descriptions, and for what each variable reads
//! or writes in the model (its [`Binding`]). `modelDescription.xml`, the
//! documentation page, the C header, fmi2Get/fmi2Set and the serialized
//! state all come from [`VARIABLES`]; the XML is checked against it
//! (fmu-build and its tests), never the other way round.
//!
//! A row names the FMI variable and its value reference and points at a
//! spec of the model ([`crate::model::params`], [`crate::model::signals`]):
//! unit, declared type, range, start value and description are derived
//! from that spec at compile time, so the model's own validation and the
//! FMU's checks accept exactly the same values.
//!
//! # How to add a parameter, an input or an output
//!
//! * **Parameter.** Give the model field its entry in the subsystem's
//!   `param_struct!` (unit, default, range, description; e.g. in
//!   `src/model/ride/params.rs`), then add one row here:
//!   `parameter("anti_roll_front", 224, ModelParam::Ride(ride_param::anti_roll_front_nm_rad), None)`.
//!   Give it a closed range (`Range::Between`), so that the XML's min and
//!   max say exactly what is accepted (a test checks this). The value
//!   reference is new and never reused; change [`GUID`].
//! * **Input.** Add the field to `Inputs` and its `const` to
//!   `src/model/signals.rs` (and to `INPUTS`, which the model checks), then
//!   one row `input("name", vr, input::field, display_unit)`.
//! * **Output.** Add the field to `Outputs` (computed in `Vehicle::outputs`),
//!   its `const` to `signals::output`, then one row
//!   `output("name", vr, output::field, display_unit)`. No output may depend
//!   directly on an input (ModelStructure declares `dependencies=""`); give
//!   its initial dependencies in [`INITIAL_DEPENDENCIES`]
//!   (tests/fmi_dependencies.rs says which knowns move it).
//!
//! Then regenerate `modelDescription.xml`
//! (`cargo run -p fmu-build -- --print-model-description > modelDescription.xml`)
//! and the C header (`--print-c-header`); their tests say when they are stale.

use crate::model::gun::gun_param;
use crate::model::gun::{ammunition_param, Ammunition};
use crate::model::handling::handling_param;
use crate::model::kingpin::kingpin_param;
use crate::model::params::{DisplayUnit, ParamSpec, Range, Unit};
use crate::model::powertrain::powertrain_param;
use crate::model::ride::ride_param;
use crate::model::rollover::limits_param;
use crate::model::signals::{input, output, InputAccess, InputSpec, OutputAccess, OutputSpec};
use crate::model::steering::steering_param;
use crate::model::tyre::tyre_param;
use crate::model::vehicle::sim_param;
use crate::model::ModelParam;

/// Model identifier: the binary's name and the FMU's name.
pub const MODEL_IDENTIFIER: &str = "ArmouredVehicle";
/// The author and licence both modelDescription.xml files name.
pub const AUTHOR: &str = "The armoured_vehicle developers";
pub const LICENSE: &str = env!("CARGO_PKG_LICENSE");
/// Changes whenever the variable table or the model's meaning changes.
pub const GUID: &str = "{7b9cc998-13da-4fc3-ba47-68086d6a9fad}";

mod dependencies;
mod rows;
mod table;
#[cfg(test)]
mod tests;
mod types;
mod values;

pub use dependencies::{initial_dependencies, INITIAL_DEPENDENCIES};
pub use rows::{MAX_SCHEDULED_SHOT_TIME_S, SCHEDULED_SHOT_TIME_S, START_TURRET_BEARING_RAD};
pub use table::VARIABLES;
pub use types::*;
pub use values::ValueError;

/// Largest value reference of the table plus one: the size of [`VR_INDEX`].
const VR_SPAN: usize = 512;

/// Position in [`VARIABLES`] of each value reference (`u16::MAX` = none):
/// a lookup in one indexing, built at compile time.
static VR_INDEX: [u16; VR_SPAN] = {
    let mut index = [u16::MAX; VR_SPAN];
    let mut i = 0;
    while i < VARIABLES.len() {
        let vr = VARIABLES[i].vr as usize;
        assert!(vr < VR_SPAN, "value reference beyond VR_SPAN: raise it");
        assert!(index[vr] == u16::MAX, "value reference used twice");
        index[vr] = i as u16;
        i += 1;
    }
    index
};

/// Position of a variable in [`VARIABLES`] (ModelVariables index - 1).
pub fn index_of_vr(vr: u32) -> Option<usize> {
    let i = *VR_INDEX.get(usize::try_from(vr).ok()?)?;
    (i != u16::MAX).then_some(usize::from(i))
}

/// Looks a variable up by value reference.
pub fn by_vr(vr: u32) -> Option<&'static VariableDef> {
    index_of_vr(vr).map(|i| &VARIABLES[i])
}

/// Looks a variable up by name.
pub fn by_name(name: &str) -> Option<&'static VariableDef> {
    VARIABLES.iter().find(|v| v.name == name)
}

/// The FMI variable that binds a model path (a parameter, the round or a
/// field of the custom round, an input), if any.
pub fn by_model_path(path: &str) -> Option<&'static VariableDef> {
    VARIABLES.iter().find(|v| match v.binding {
        Binding::Time | Binding::Output(_) => false,
        _ => v.binding.model_path() == path,
    })
}
