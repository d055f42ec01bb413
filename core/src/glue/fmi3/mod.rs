//! The FMI 3.0 co-simulation glue, generic over the model: the same FMU state, values,
//! serialization, registry, logger and panic boundary as FMI 2.0 ([`crate::glue`]), with FMI
//! 3.0's own state machine (`phase`), Event Mode, early return and intermediate updates.
//!
//! - [`types`]: the C types of the FMI 3.0 headers.
//! - [`exports`]: the `fmi3*` functions a co-simulation FMU exports, as generic Rust
//!   functions; [`export_fmi3!`](crate::export_fmi3) exports them under their C names.
//! - `phase`: for every function, the phases it may be called in.
//!
//! Both versions live in one binary (`fmi2*` and `fmi3*` names do not collide); an instance,
//! or an FMU state, of one version is not one of the other (separate pointer registries,
//! serialized states tagged with the GUID or the instantiation token).

pub mod exports;
mod phase;
pub mod types;

use super::Version;
use super::fmu_state::FmuState;
use super::logger::Logger;
use crate::boundary::Model;
use fmu_interface::fmi3::{CoSimulation, Generated, model_description};
use types::{fmi3InstanceEnvironment, fmi3IntermediateUpdateCallback};

/// What the FMI 3.0 co-simulation glue implements, as its model description states it.
pub const CAPABILITIES: CoSimulation = CoSimulation {
    can_handle_variable_communication_step_size: true,
    max_output_derivative_order: 1,
    can_get_and_set_fmu_state: true,
    can_serialize_fmu_state: true,
    has_event_mode: true,
    provides_intermediate_update: true,
    might_return_early_from_do_step: true,
    can_return_early_after_intermediate_update: true,
};

/// The FMI 3.0 model description of model `M`, as the glue implements it.
pub fn fmi3_description<M: Model>() -> Generated {
    model_description(M::interface(), &CAPABILITIES)
}

/// The instantiation token of model `M`'s FMI 3.0 description, made once per process.
pub fn instantiation_token<M: Model>() -> &'static str {
    super::once_per_model::<M, _>(3, || super::leak(fmi3_description::<M>().instantiation_token))
}

/// One FMI 3.0 instance: the logger, the state it simulates (the same [`FmuState`] as FMI
/// 2.0's) and what the importer said at instantiation.
struct Instance3<M: Model> {
    logger: Logger,
    state: FmuState<M>,
    event_mode_used: bool,
    early_return_allowed: bool,
    intermediate_update: fmi3IntermediateUpdateCallback,
    environment: fmi3InstanceEnvironment,
    /// The values the last fmi3GetString returned, alive until the next one.
    strings: Vec<std::ffi::CString>,
}

const VERSION: Version = Version::Fmi3;

/// A message of the code FMI 2.0 and 3.0 share, in FMI 3.0's words: the shared code names
/// the FMI 2.0 functions and status.
fn in_fmi3_words(message: &str) -> String {
    message
        .replace("(fmi2Terminated is true)", "(terminateSimulation is true)")
        .replace("FMUstate", "FMUState")
        .replace("fmi2DeSerialize", "fmi3Deserialize")
        .replace("fmi2", "fmi3")
}
