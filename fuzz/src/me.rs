//! The model-exchange calls of the call-sequence target, the same in both versions' inputs: an
//! op-code byte of [`ME_CODE`] or more (which the co-simulation op codes never need: they are
//! taken modulo their number) is one [`MeCall`], its kind the code's low nibble. Each version's
//! session runs it with its own function names and state machine (`ops`, `ops3`).

use crate::ops::{Reader, Writer};
use raildrive_core::boundary::Model;

/// Op-code bytes from here on are model-exchange calls.
pub const ME_CODE: u8 = 0xF0;

/// The number of continuous states of `M`.
pub fn nx<M: Model>() -> usize {
    M::STATES
}

/// The number of event indicators of `M`.
pub fn nz<M: Model>() -> usize {
    M::interface().event_indicators
}

/// One model-exchange call with its arguments.
#[derive(Clone, Debug, PartialEq)]
pub enum MeCall {
    EnterEventMode,
    /// `fmi2NewDiscreteStates` / `fmi3UpdateDiscreteStates`.
    Update,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime(f64),
    /// The instance's own continuous states with component `index` (modulo their number,
    /// [`nx`]) replaced by `value`.
    SetStates {
        index: u8,
        value: f64,
    },
    Derivatives,
    Indicators,
    States,
    Nominals,
    /// One unknown, one known, one seed.
    Directional {
        unknown: u32,
        known: u32,
        seed: f64,
    },
}

const KINDS: u8 = 11;

impl MeCall {
    /// The call of op-code byte `code` (at least [`ME_CODE`]) and the arguments after it.
    pub fn decode(code: u8, r: &mut Reader) -> MeCall {
        match (code - ME_CODE) % KINDS {
            0 => MeCall::EnterEventMode,
            1 => MeCall::Update,
            2 => MeCall::EnterContinuousTimeMode,
            3 => MeCall::CompletedIntegratorStep,
            4 => MeCall::SetTime(r.value()),
            5 => MeCall::SetStates {
                index: r.u8(),
                value: r.value(),
            },
            6 => MeCall::Derivatives,
            7 => MeCall::Indicators,
            8 => MeCall::States,
            9 => MeCall::Nominals,
            _ => MeCall::Directional {
                unknown: r.vr(),
                known: r.vr(),
                seed: r.value(),
            },
        }
    }

    /// Writes the op code, then `slot`, then the arguments (the order [`Self::decode`] reads
    /// them in after the caller has read the slot).
    pub fn encode(&self, slot: u8, w: &mut Writer) {
        let kind = match self {
            MeCall::EnterEventMode => 0,
            MeCall::Update => 1,
            MeCall::EnterContinuousTimeMode => 2,
            MeCall::CompletedIntegratorStep => 3,
            MeCall::SetTime(_) => 4,
            MeCall::SetStates { .. } => 5,
            MeCall::Derivatives => 6,
            MeCall::Indicators => 7,
            MeCall::States => 8,
            MeCall::Nominals => 9,
            MeCall::Directional { .. } => 10,
        };
        w.u8(ME_CODE + kind);
        w.u8(slot);
        match self {
            MeCall::SetTime(t) => w.value(*t),
            MeCall::SetStates { index, value } => {
                w.u8(*index);
                w.value(*value);
            }
            MeCall::Directional {
                unknown,
                known,
                seed,
            } => {
                w.vr(*unknown);
                w.vr(*known);
                w.value(*seed);
            }
            _ => {}
        }
    }
}

/// Whether `vr` is a `der(...)` variable of `M`, and whether it is a continuous state or an
/// input: the unknowns and knowns a directional derivative takes.
pub fn is_derivative<M: Model>(vr: u32) -> bool {
    M::interface()
        .continuous_states()
        .iter()
        .any(|&(_, d)| d == vr)
}

pub fn is_state_or_input<M: Model>(vr: u32) -> bool {
    let m = M::interface();
    m.continuous_states().iter().any(|&(s, _)| s == vr)
        || m.by_reference(vr)
            .is_some_and(|v| v.causality() == fmu_interface::Causality::Input)
}
