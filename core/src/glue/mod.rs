//! The FMI glue, generic over the model ([`crate::boundary::Model`]), and the only module
//! with `unsafe` code: the raw pointers of the C calls are checked and turned into safe
//! values in [`exports`], everything else is safe Rust.
//!
//! - [`types`]: the C types of the FMI 2.0 headers.
//! - [`exports`]: the 44 `fmi2*` functions as generic Rust functions, each guarded by the
//!   phases it is allowed in (`phase`), with panics caught at the boundary; the macro
//!   [`export_fmi2!`](crate::export_fmi2) exports them for one model under their C names.
//! - `fmu_state`: what an instance simulates (the FMU state), and its life cycle.
//! - `live`: the model of an instance, with its outputs computed once per state.
//! - `exchange`: the model-exchange operations of the FMU state (event iteration, states,
//!   derivatives, event indicators, directional derivatives).
//! - `values`: getting and setting variables by value reference, through the model's
//!   variable declarations.
//! - `snapshot`: the serialized FMU state.
//! - `logger`: the importer's logger and the log categories.
//! - `registry`: the pointers handed out, so that a bad one is an error, not a crash.

mod exchange;
pub mod exports;
pub mod fmi3;
mod fmu_state;
mod live;
mod logger;
mod phase;
mod registry;
mod snapshot;
pub mod types;
mod values;

#[cfg(feature = "panic-probe")]
pub use values::PANIC_PROBE;

use crate::boundary::Model;
use fmu_interface::fmi2::{
    CoSimulation, Generated, ModelExchange, model_description_with_nominals,
};
use fmu_state::FmuState;
use logger::Logger;

/// What the FMI 2.0 co-simulation glue implements, as its model description states it.
pub const CAPABILITIES: CoSimulation = CoSimulation {
    can_handle_variable_communication_step_size: true,
    can_interpolate_inputs: true,
    max_output_derivative_order: 1,
    can_get_and_set_fmu_state: true,
    can_serialize_fmu_state: true,
    provides_directional_derivative: false,
};

/// What the FMI 2.0 model-exchange glue implements, as its model description states it.
pub const MODEL_EXCHANGE: ModelExchange = ModelExchange {
    completed_integrator_step_not_needed: false,
    can_get_and_set_fmu_state: true,
    can_serialize_fmu_state: true,
    provides_directional_derivative: true,
};

/// The FMI 2.0 model description of model `M`, as the glue implements it: one archive with
/// both interfaces.
pub fn fmi2_description<M: Model>() -> Generated {
    model_description_with_nominals(
        M::interface(),
        &CAPABILITIES,
        Some(&MODEL_EXCHANGE),
        &start_nominals::<M>(),
    )
}

/// The nominals of the continuous states (`Model::nominals`) of model `M` at the start of
/// the default experiment with the default parameters and inputs, as both model descriptions
/// state them; empty if the model cannot start there.
pub fn start_nominals<M: Model>() -> Vec<f64> {
    let m = M::interface();
    let settings = crate::boundary::Settings {
        rel_tol: m.experiment.tolerance,
        ..Default::default()
    };
    let start = m.experiment.start_time;
    match M::new(
        (m.default_params)(),
        (m.default_inputs)(),
        settings,
        start,
        None,
    ) {
        Ok(model) => {
            let mut n = vec![0.0; M::STATES];
            model.nominals(&mut n);
            n
        }
        Err(_) => Vec::new(),
    }
}

/// Why a call failed (`fmi2Error`); logged under `logStatusError`, prefixed with the
/// function's name.
#[derive(Debug)]
struct Error(String);

type Result<T> = std::result::Result<T, Error>;

/// How a call that did not fail ended.
#[derive(Debug, PartialEq)]
enum Outcome {
    Ok,
    /// `fmi2Discard`, with the reason (logged under `logStatusDiscard`).
    Discard(String),
}

/// One FMU instance: the importer's logger and the state it simulates.
struct Instance<M: Model> {
    logger: Logger,
    state: FmuState<M>,
    /// The values the last fmi2GetString returned, alive until the next one.
    strings: Vec<std::ffi::CString>,
}

/// The FMI version an instance or a serialized FMU state belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Version {
    Fmi2,
    Fmi3,
}

impl Version {
    /// The GUID (FMI 2.0) or instantiation token (FMI 3.0) of model `M`'s description.
    pub fn token<M: Model>(self) -> &'static str {
        match self {
            Version::Fmi2 => guid::<M>(),
            Version::Fmi3 => fmi3::instantiation_token::<M>(),
        }
    }

    /// The other version's number, for messages.
    pub fn other(self) -> &'static str {
        match self {
            Version::Fmi2 => "3.0",
            Version::Fmi3 => "2.0",
        }
    }
}

/// A value made once per process, model and `kind` by `make` (the GUID, the instantiation
/// token, the hash a serialized state carries), and kept for the process's life, like the
/// binary's code: strings are leaked to be `'static`. `make` runs without the lock held (it
/// may ask for another value); two threads racing for the same value keep the first one.
fn once_per_model<M: Model, T: Copy + Send + 'static>(kind: u8, make: impl FnOnce() -> T) -> T {
    use std::any::{Any, TypeId};
    use std::sync::{Mutex, PoisonError};
    type Known = Vec<(TypeId, u8, Box<dyn Any + Send>)>;
    static KNOWN: Mutex<Known> = Mutex::new(Vec::new());
    let id = TypeId::of::<M>();
    let look_up = |known: &Known| {
        let found = known.iter().find(|(t, k, _)| *t == id && *k == kind);
        found.and_then(|(_, _, v)| v.downcast_ref::<T>()).copied()
    };
    if let Some(value) = look_up(&KNOWN.lock().unwrap_or_else(PoisonError::into_inner)) {
        return value;
    }
    let value = make();
    let mut known = KNOWN.lock().unwrap_or_else(PoisonError::into_inner);
    if let Some(first) = look_up(&known) {
        return first;
    }
    known.push((id, kind, Box::new(value)));
    value
}

/// The GUID of model `M`'s FMI 2.0 model description: the hash of the description the glue
/// generates from the variable declarations, made once per process and model.
pub fn guid<M: Model>() -> &'static str {
    once_per_model::<M, _>(2, || leak(fmi2_description::<M>().guid))
}

/// `s` for the rest of the process.
fn leak(s: String) -> &'static str {
    Box::leak(s.into_boxed_str())
}
