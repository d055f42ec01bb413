//! The model-exchange calls of the call-sequence target, the same in both versions' inputs: an
//! op-code byte of [`ME_CODE`] or more (which the co-simulation op codes never need: they are
//! taken modulo their number) is one [`MeCall`], its kind the code's low nibble. Each version's
//! session runs it with its own function names and state machine (`ops`, `ops3`); the calls
//! both check alike (setting the states, the getters, the directional derivative) are
//! [`evaluate`], given the version's functions and phases ([`MeFunctions`]).

use crate::ops::{Reader, Writer};
use raildrive_core::boundary::Model;
use std::ffi::{c_uint, c_void};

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

/// The functions of one FMI version that [`evaluate`] calls, with their names, and the phases
/// of its state machine they are checked against. Both versions' statuses are C `unsigned
/// int`s and their instances `void *`.
pub(crate) struct MeFunctions<P: 'static> {
    /// `fmiXGetContinuousStates`, the derivatives, the event indicators, the nominals.
    pub states: (&'static str, GetVector),
    pub derivatives: (&'static str, GetVector),
    pub indicators: (&'static str, GetVector),
    pub nominals: (&'static str, GetVector),
    pub set_states: (&'static str, SetVector),
    /// One unknown, one known, one seed.
    pub directional: (&'static str, Directional),
    pub phases: MePhases<P>,
}

/// The [`MeFunctions`] of the glue's functions named, each entry named after its function:
/// `me_functions! { M, phases; states, derivatives, indicators, nominals, set_states,
/// directional |c, unknown, known, seed, out| the directional derivative's call }`.
macro_rules! me_functions {
    ($m:ty, $phases:expr; $states:ident, $derivatives:ident, $indicators:ident, $nominals:ident,
        $set_states:ident, $directional:ident $call:expr) => {
        $crate::me::MeFunctions {
            states: (stringify!($states), $states::<$m>),
            derivatives: (stringify!($derivatives), $derivatives::<$m>),
            indicators: (stringify!($indicators), $indicators::<$m>),
            nominals: (stringify!($nominals), $nominals::<$m>),
            set_states: (stringify!($set_states), $set_states::<$m>),
            directional: (stringify!($directional), $call),
            phases: $phases,
        }
    };
}
pub(crate) use me_functions;

type GetVector = unsafe fn(*mut c_void, *mut f64, usize) -> c_uint;
type SetVector = unsafe fn(*mut c_void, *const f64, usize) -> c_uint;
type Directional = unsafe fn(*mut c_void, &u32, &u32, &f64, &mut f64) -> c_uint;

/// The phases of one version's state machine that [`evaluate`] needs.
pub(crate) struct MePhases<P: 'static> {
    initialization: P,
    /// Continuous-Time Mode, the only phase where the states are set.
    continuous_time: [P; 1],
    /// Where the model is evaluated, where the nominals can be asked, and all.
    evaluable: &'static [P],
    nominals: &'static [P],
    any: &'static [P],
}

impl<P: Copy> MePhases<P> {
    /// Initialization Mode, Continuous-Time Mode, and the sets of the fields' order.
    pub const fn new(
        initialization: P,
        continuous_time: P,
        evaluable: &'static [P],
        nominals: &'static [P],
        any: &'static [P],
    ) -> Self {
        MePhases {
            initialization,
            continuous_time: [continuous_time],
            evaluable,
            nominals,
            any,
        }
    }
}

/// Runs and checks `call` (one of [`MeCall::SetStates`], the getters and
/// [`MeCall::Directional`], which both versions check alike) on instance `c`, in `phase` if it
/// is live, for model exchange if `me`, through `guarded` (the version's checked call:
/// function, allowed phases, valid, the call); returns the status.
pub(crate) fn evaluate<M: Model, P: Copy + PartialEq>(
    call: &MeCall,
    (c, me, phase): (*mut c_void, bool, Option<P>),
    functions: &MeFunctions<P>,
    mut guarded: impl FnMut(&str, &[P], bool, &mut dyn FnMut(*mut c_void) -> c_uint) -> c_uint,
) -> c_uint {
    let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
    let phases = &functions.phases;
    let ok = 0; // fmi2OK, fmi3OK
    match call {
        MeCall::SetStates { index, value } => {
            let n = nx::<M>();
            let mut x = vec![0.0; n];
            if me && phase == Some(phases.continuous_time[0]) {
                // SAFETY: an array of n.
                let status = unsafe { (functions.states.1)(c, x.as_mut_ptr(), n) };
                assert_eq!(status, ok, "the states in continuous-time mode");
            }
            x[*index as usize % n] = *value;
            let (name, set) = functions.set_states;
            guarded(name, &phases.continuous_time, finite(&x), &mut |c| unsafe {
                set(c, x.as_ptr(), n)
            })
        }
        MeCall::Derivatives | MeCall::Indicators | MeCall::States | MeCall::Nominals => {
            // Not valid for sure anywhere: the initial model needs valid parameters, and
            // states the importer set may overflow the derivatives.
            let ((function, get), allowed, n) = match call {
                MeCall::Derivatives => (functions.derivatives, phases.evaluable, nx::<M>()),
                MeCall::Indicators => (functions.indicators, phases.evaluable, nz::<M>()),
                MeCall::States => (functions.states, phases.evaluable, nx::<M>()),
                _ => (functions.nominals, phases.nominals, nx::<M>()),
            };
            let mut v = vec![f64::NAN; n];
            let status = guarded(function, allowed, false, &mut |c| unsafe {
                get(c, v.as_mut_ptr(), n)
            });
            if status == ok {
                assert!(finite(&v), "{function} returned OK with {v:?}");
                if matches!(call, MeCall::Nominals) {
                    assert!(v.iter().all(|x| *x > 0.0), "nominals {v:?}");
                }
            }
            status
        }
        MeCall::Directional {
            unknown,
            known,
            seed,
        } => {
            let mut dv = f64::NAN;
            let valid = me
                && is_derivative::<M>(*unknown)
                && is_state_or_input::<M>(*known)
                && seed.is_finite()
                && phase != Some(phases.initialization);
            // Co-simulation instances refuse it in every phase, not as a call sequence.
            let allowed = if me { phases.evaluable } else { phases.any };
            let (name, directional) = functions.directional;
            guarded(name, allowed, valid, &mut |c| unsafe {
                directional(c, unknown, known, seed, &mut dv)
            })
        }
        _ => unreachable!("{call:?} is the session's own to check"),
    }
}
