//! The FMI 2.0 co-simulation C API, and the only module with `unsafe` code: the raw pointers
//! of the C calls are checked and turned into safe values in [`exports`], everything else is
//! safe Rust.
//!
//! - [`types`]: the C types of the standard headers.
//! - `exports`: the 34 `fmi2*` functions, each guarded by the phases it is allowed in
//!   (`phase`), with panics caught at the boundary.
//! - `fmu_state`: what an instance simulates (the FMU state), and its life cycle.
//! - `values`: getting and setting variables by value reference.
//! - `snapshot`: the serialized FMU state.
//! - `logger`: the importer's logger and the log categories.
//! - `registry`: the pointers handed out, so that a bad one is an error, not a crash.

mod exports;
mod fmu_state;
mod logger;
mod phase;
mod registry;
mod snapshot;
pub mod types;
mod values;

pub use exports::*;
#[cfg(feature = "panic-probe")]
pub use values::PANIC_PROBE;

use fmu_state::FmuState;
use logger::Logger;

/// The GUID of the model description this binary was built with.
pub const GUID: &str = env!("RAILDRIVE_GUID");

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
struct Instance {
    logger: Logger,
    state: FmuState,
}
