//! The call-sequence target's FMI 3.0 half: sequences of `fmi3*` calls ([`Op3`], decoded by
//! [`decode`], written by [`encode`] for the seed corpus) run by [`Session3`] against up to
//! [`SLOTS`] instances and [`STATE_SLOTS`] FMU states, of either model. An input whose first
//! byte has bit 7 set is an FMI 3.0 input ([`crate::Input`]: that byte chooses the version and
//! the model and is not an op).
//!
//! What every call must satisfy (the oracle), besides not crashing:
//! - its status is one FMI 3.0 allows ([`checked`]), never fmi3Fatal;
//! - a call on a null or freed instance is fmi3Error, and logs nothing;
//! - a call in a phase the FMI 3.0 co-simulation state machine does not allow it in is
//!   fmi3Error with a logged "illegal call sequence" (the phases are tracked here);
//! - every fmi3Error of a live instance is logged with the function's name and leaves the
//!   instance's FMU state unchanged, byte for byte;
//! - calls that cannot fail where they are allowed (entering and leaving Event Mode with
//!   eventModeUsed, updating discrete states, reset, terminate, taking an FMU state) are not
//!   fmi3Error;
//! - fmi3DoStep returns early only with earlyReturnAllowed, asks for event handling only
//!   with eventModeUsed and only at an early return, and reaches a time in (t, t + h];
//! - every value read with fmi3OK is finite (and the Integers in their ranges);
//! - a serialized state deserializes to the same bytes; one corrupted byte is refused;
//! - a String parameter (RailVehicle's `track`) reads back as the prepared file set last,
//!   also after an FMU state is restored, and a bad file is refused at
//!   fmi3ExitInitializationMode, a message about it naming its path.
//!
//! Instances may be for model exchange (bit 5 of `Instantiate`'s flag byte), and op codes
//! from [`ME_CODE`] on are the model-exchange calls ([`MeCall`]): the phases then follow the
//! FMI 3.0 model-exchange state machine (Event and Continuous-Time Mode), a function of the
//! other interface is an error, and what the model-exchange getters return with fmi3OK is
//! finite.

use crate::fmi3::{Flags, Updates, checked, instantiate, read_floats, serialize, snapshot, time};
use crate::me::{ME_CODE, MeCall, MeFunctions, MePhases, evaluate, me_functions};
use crate::ops::{At, MAX_OPS, MAX_STEPS, Reader, Writer, in_range};
use crate::tracks::track_file;
use crate::{
    Naming, check_refusal, check_strings_read_back, check_track_refused, message_count,
    messages_since,
};
use fmu_interface::FmiType;
use raildrive_core::boundary::Model;
use raildrive_core::glue::fmi3::exports::*;
use raildrive_core::glue::fmi3::types::*;
use std::marker::PhantomData;
use std::ptr::null_mut;

pub const SLOTS: usize = 2;
pub const STATE_SLOTS: usize = 2;

/// The kinds of `fmi3GetXXX` / `fmi3SetXXX` the FMU has variables of.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    Float64,
    Int32,
    /// Enumerations.
    Int64,
    Boolean,
}

const KINDS: [Kind; 4] = [Kind::Float64, Kind::Int32, Kind::Int64, Kind::Boolean];

/// One FMI 3.0 call. `slot` and `state` are taken modulo [`SLOTS`] and [`STATE_SLOTS`].
#[derive(Clone, Debug, PartialEq)]
pub enum Op3 {
    /// `ask`: the intermediate-update callback (with `flags.callback`) asks for an early
    /// return at every update.
    Instantiate {
        slot: u8,
        flags: Flags,
        ask: bool,
    },
    Free {
        slot: u8,
    },
    EnterInitialization {
        slot: u8,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    ExitInitialization {
        slot: u8,
    },
    EnterEventMode {
        slot: u8,
    },
    UpdateDiscreteStates {
        slot: u8,
    },
    EnterStepMode {
        slot: u8,
    },
    DoStep {
        slot: u8,
        at: At,
        h: f64,
    },
    /// Float64 values; Int32, Int64 and Boolean values are their integer parts.
    Set {
        slot: u8,
        kind: Kind,
        vrs: Vec<u32>,
        values: Vec<f64>,
    },
    Get {
        slot: u8,
        kind: Kind,
        vrs: Vec<u32>,
    },
    GetOutputDerivatives {
        slot: u8,
        vrs: Vec<u32>,
        orders: Vec<i32>,
    },
    GetState {
        slot: u8,
        state: u8,
    },
    SetState {
        slot: u8,
        state: u8,
    },
    FreeState {
        slot: u8,
        state: u8,
    },
    /// Serialize `state`, corrupt one byte (at `corrupt`, modulo the length, if given),
    /// deserialize it into `into`.
    RoundTrip {
        slot: u8,
        state: u8,
        into: u8,
        corrupt: Option<u32>,
    },
    Terminate {
        slot: u8,
    },
    Reset {
        slot: u8,
    },
    /// `fmi3GetString` of `vrs` (`file` None), or `fmi3SetString` of each to the prepared
    /// track file `file` ([`track_file`]).
    Strings {
        slot: u8,
        vrs: Vec<u32>,
        file: Option<u8>,
    },
    /// A model-exchange call.
    Me {
        slot: u8,
        call: MeCall,
    },
}

const OPS: u8 = 18;

impl Op3 {
    pub fn decode(r: &mut Reader) -> Op3 {
        let byte = r.u8();
        let code = byte % OPS;
        let slot = r.u8();
        if byte >= ME_CODE {
            return Op3::Me {
                slot,
                call: MeCall::decode(byte, r),
            };
        }
        let kind = |b: u8| KINDS[b as usize % 4];
        match code {
            0 => {
                let b = r.u8();
                let bit = |k: u8| b & (1 << k) != 0;
                let flags = Flags {
                    logging_on: bit(0),
                    event_mode: bit(1),
                    early_return: bit(2),
                    callback: bit(3),
                    model_exchange: bit(5),
                };
                Op3::Instantiate {
                    slot,
                    flags,
                    ask: bit(4),
                }
            }
            1 => Op3::Free { slot },
            2 => Op3::EnterInitialization {
                slot,
                tolerance: r.option(Reader::value),
                start: r.value(),
                stop: r.option(Reader::value),
            },
            3 => Op3::ExitInitialization { slot },
            4 => Op3::EnterEventMode { slot },
            5 => Op3::UpdateDiscreteStates { slot },
            6 => Op3::EnterStepMode { slot },
            7 => {
                let at = if r.bool() {
                    At::Off(r.value())
                } else {
                    At::Now
                };
                Op3::DoStep {
                    slot,
                    at,
                    h: r.value(),
                }
            }
            8 => Op3::Set {
                slot,
                kind: kind(r.u8()),
                vrs: r.list(Reader::vr),
                values: r.list(Reader::value),
            },
            9 => Op3::Get {
                slot,
                kind: kind(r.u8()),
                vrs: r.list(Reader::vr),
            },
            10 => Op3::GetOutputDerivatives {
                slot,
                vrs: r.list(Reader::vr),
                orders: r.list(Reader::i32),
            },
            11 => Op3::GetState {
                slot,
                state: r.u8(),
            },
            12 => Op3::SetState {
                slot,
                state: r.u8(),
            },
            13 => Op3::FreeState {
                slot,
                state: r.u8(),
            },
            14 => Op3::RoundTrip {
                slot,
                state: r.u8(),
                into: r.u8(),
                corrupt: r.bool().then(|| r.u32()),
            },
            15 => Op3::Terminate { slot },
            16 => Op3::Reset { slot },
            _ => Op3::Strings {
                slot,
                vrs: r.list(Reader::vr),
                file: r.bool().then(|| r.u8()),
            },
        }
    }

    pub fn encode(&self, w: &mut Writer) {
        let code_slot = |w: &mut Writer, code: u8, slot: u8| {
            w.u8(code);
            w.u8(slot);
        };
        let kind_code = |k: Kind| KINDS.iter().position(|x| *x == k).unwrap() as u8;
        match self {
            Op3::Instantiate { slot, flags, ask } => {
                code_slot(w, 0, *slot);
                let bits = [
                    flags.logging_on,
                    flags.event_mode,
                    flags.early_return,
                    flags.callback,
                    *ask,
                    flags.model_exchange,
                ];
                w.u8(bits
                    .iter()
                    .enumerate()
                    .map(|(k, b)| u8::from(*b) << k)
                    .sum());
            }
            Op3::Free { slot } => code_slot(w, 1, *slot),
            Op3::EnterInitialization {
                slot,
                tolerance,
                start,
                stop,
            } => {
                code_slot(w, 2, *slot);
                w.option(*tolerance);
                w.value(*start);
                w.option(*stop);
            }
            Op3::ExitInitialization { slot } => code_slot(w, 3, *slot),
            Op3::EnterEventMode { slot } => code_slot(w, 4, *slot),
            Op3::UpdateDiscreteStates { slot } => code_slot(w, 5, *slot),
            Op3::EnterStepMode { slot } => code_slot(w, 6, *slot),
            Op3::DoStep { slot, at, h } => {
                code_slot(w, 7, *slot);
                match at {
                    At::Now => w.bool(false),
                    At::Off(dt) => {
                        w.bool(true);
                        w.value(*dt);
                    }
                }
                w.value(*h);
            }
            Op3::Set {
                slot,
                kind,
                vrs,
                values,
            } => {
                code_slot(w, 8, *slot);
                w.u8(kind_code(*kind));
                w.list(vrs, Writer::vr);
                w.list(values, Writer::value);
            }
            Op3::Get { slot, kind, vrs } => {
                code_slot(w, 9, *slot);
                w.u8(kind_code(*kind));
                w.list(vrs, Writer::vr);
            }
            Op3::GetOutputDerivatives { slot, vrs, orders } => {
                code_slot(w, 10, *slot);
                w.list(vrs, Writer::vr);
                w.list(orders, Writer::i32);
            }
            Op3::GetState { slot, state }
            | Op3::SetState { slot, state }
            | Op3::FreeState { slot, state } => {
                let code = match self {
                    Op3::GetState { .. } => 11,
                    Op3::SetState { .. } => 12,
                    _ => 13,
                };
                code_slot(w, code, *slot);
                w.u8(*state);
            }
            Op3::RoundTrip {
                slot,
                state,
                into,
                corrupt,
            } => {
                code_slot(w, 14, *slot);
                w.u8(*state);
                w.u8(*into);
                w.bool(corrupt.is_some());
                if let Some(at) = corrupt {
                    w.u32(*at);
                }
            }
            Op3::Terminate { slot } => code_slot(w, 15, *slot),
            Op3::Reset { slot } => code_slot(w, 16, *slot),
            Op3::Strings { slot, vrs, file } => {
                code_slot(w, 17, *slot);
                w.list(vrs, Writer::vr);
                w.bool(file.is_some());
                if let Some(file) = file {
                    w.u8(*file);
                }
            }
            Op3::Me { slot, call } => call.encode(*slot, w),
        }
    }
}

/// The ops of an FMI 3.0 input (after its version byte).
pub fn decode(bytes: &[u8]) -> Vec<Op3> {
    let mut r = Reader::new(bytes);
    let mut ops = vec![];
    while !r.is_empty() && ops.len() < MAX_OPS {
        ops.push(Op3::decode(&mut r));
    }
    ops
}

/// The bytes of `ops` (after an input's first byte, [`crate::Input`]).
pub fn encode(ops: &[Op3]) -> Vec<u8> {
    let mut w = Writer::default();
    for op in ops {
        op.encode(&mut w);
    }
    w.0
}

/// Runs the FMI 3.0 calls `bytes` decode to on instances of `M`, checking each.
pub fn run<M: Model>(bytes: &[u8]) {
    let mut session = Session3::<M>::default();
    for op in decode(bytes) {
        session.run(&op);
    }
}

/// The FMI 3.0 co-simulation states an instance can be in (FMI 3.0, 4.2; Intermediate Update
/// Mode lasts only as long as the callback, Configuration Mode is not supported).
/// Model exchange adds Continuous-Time Mode (FMI 3.0, 3.2), and shares Event Mode; a
/// co-simulation instance is never in Continuous-Time Mode, a model-exchange one never in Step
/// Mode, so a function's phases are the union of both interfaces'.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Phase {
    Instantiated,
    Initialization,
    Step,
    Event,
    StepDiscarded,
    Terminated,
    ContinuousTime,
}

use Phase::*;

const ANY: &[Phase] = &[
    Instantiated,
    Initialization,
    Step,
    Event,
    StepDiscarded,
    Terminated,
    ContinuousTime,
];
const READABLE: &[Phase] = &[
    Initialization,
    Step,
    Event,
    StepDiscarded,
    Terminated,
    ContinuousTime,
];
const SETTABLE: &[Phase] = &[Instantiated, Initialization, Step, Event, ContinuousTime];
/// Model exchange's own sets.
const EVENT: &[Phase] = &[Event];
const CONTINUOUS: &[Phase] = &[ContinuousTime];
const EVENT_OR_CONTINUOUS: &[Phase] = &[Event, ContinuousTime];
const EVALUABLE: &[Phase] = &[Initialization, Event, ContinuousTime, Terminated];
const NOMINALS: &[Phase] = &[Instantiated, Event, ContinuousTime, Terminated];

/// FMI 3.0's model-exchange evaluations of `M`, and the phases they are allowed in, for
/// [`evaluate`].
fn me_functions<M: Model>() -> MeFunctions<Phase> {
    // SAFETY (of the directional derivative's call): one element each.
    let phases = MePhases::new(Initialization, ContinuousTime, EVALUABLE, NOMINALS, ANY);
    me_functions! {
        M, phases; fmi3GetContinuousStates, fmi3GetContinuousStateDerivatives,
        fmi3GetEventIndicators, fmi3GetNominalsOfContinuousStates, fmi3SetContinuousStates,
        fmi3GetDirectionalDerivative
        |c, unknown, known, seed, out| unsafe {
            fmi3GetDirectionalDerivative::<M>(c, unknown, 1, known, 1, seed, 1, out, 1)
        }
    }
}

/// An instance slot.
enum Slot {
    Empty,
    /// Freed: calls get the stale pointer (unless a live instance has the same address).
    Freed(fmi3Instance),
    Live(Instance),
}

struct Instance {
    c: fmi3Instance,
    phase: Phase,
    flags: Flags,
    /// The callback's environment: it must live as long as the instance.
    updates: Box<Updates>,
    /// The prepared file its String parameter holds ([`track_file`]; RailVehicle's `track`,
    /// RailDrive has none): 0, the perfect track, until one is set.
    track: u8,
}

#[derive(Clone, Copy)]
struct State {
    s: fmi3FMUState,
    /// The phase and track file of the instance it was taken from.
    phase: Phase,
    track: u8,
}

/// The instances and states of one input; dropping it frees them all.
pub struct Session3<M: Model> {
    slots: [Slot; SLOTS],
    states: [Option<State>; STATE_SLOTS],
    names: usize,
    steps: usize,
    model: PhantomData<M>,
}

impl<M: Model> Default for Session3<M> {
    fn default() -> Self {
        Session3 {
            slots: [Slot::Empty, Slot::Empty],
            states: [None, None],
            names: 0,
            steps: 0,
            model: PhantomData,
        }
    }
}

impl<M: Model> Session3<M> {
    fn live(&self, slot: u8) -> Option<&Instance> {
        match &self.slots[slot as usize % SLOTS] {
            Slot::Live(i) => Some(i),
            _ => None,
        }
    }

    fn set_phase(&mut self, slot: u8, phase: Phase) {
        if let Slot::Live(i) = &mut self.slots[slot as usize % SLOTS] {
            i.phase = phase;
        }
    }

    fn set_track(&mut self, slot: u8, track: u8) {
        if let Slot::Live(i) = &mut self.slots[slot as usize % SLOTS] {
            i.track = track;
        }
    }

    /// The pointer a call on `slot` passes.
    fn pointer(&self, slot: u8) -> fmi3Instance {
        match &self.slots[slot as usize % SLOTS] {
            Slot::Empty => null_mut(),
            Slot::Live(i) => i.c,
            Slot::Freed(c) => {
                let reused = self
                    .slots
                    .iter()
                    .any(|s| matches!(s, Slot::Live(i) if i.c == *c));
                if reused { null_mut() } else { *c }
            }
        }
    }

    fn state(&self, state: u8) -> Option<&State> {
        self.states[state as usize % STATE_SLOTS].as_ref()
    }

    /// Runs `call` on `slot` and checks what every call must satisfy; `allowed` are the
    /// phases FMI 3.0 allows the function in, `valid` whether it cannot fail there. Returns
    /// the status.
    fn guarded(
        &mut self,
        slot: u8,
        function: &str,
        allowed: &[Phase],
        valid: bool,
        call: impl FnOnce(fmi3Instance) -> fmi3Status,
    ) -> fmi3Status {
        let c = self.pointer(slot);
        let Some(instance) = self.live(slot) else {
            let before = message_count();
            let status = checked(function, call(c));
            assert_eq!(status, fmi3Error, "{function} on a null or freed instance");
            assert_eq!(message_count(), before, "{function} logged for no instance");
            return status;
        };
        let phase = instance.phase;
        let before = snapshot::<M>(c).expect("an instance outside the error state gives its state");
        let logged = message_count();
        let status = checked(function, call(c));
        let legal = allowed.contains(&phase);
        if !legal {
            assert_eq!(status, fmi3Error, "{function} in {phase:?}");
        }
        if legal && valid {
            assert_ne!(
                status,
                fmi3Error,
                "{function} in {phase:?}: {:?}",
                messages_since(logged)
            );
        }
        let naming = Some(Naming::AfterInstance);
        check_refusal(
            function,
            status,
            fmi3Error,
            legal,
            naming,
            logged,
            &before,
            || snapshot::<M>(c),
        );
        status
    }

    /// Runs one call and checks it.
    pub fn run(&mut self, op: &Op3) {
        match op {
            Op3::Instantiate { slot, flags, ask } => {
                self.free(*slot);
                self.names += 1;
                let mut updates = Box::new(Updates {
                    instance: null_mut(),
                    ask: *ask,
                    seen: 0,
                });
                let c = instantiate::<M>(&format!("fuzz3-{}", self.names), *flags, &mut *updates);
                updates.instance = c;
                self.slots[*slot as usize % SLOTS] = Slot::Live(Instance {
                    c,
                    phase: Instantiated,
                    flags: *flags,
                    updates,
                    track: 0,
                });
            }
            Op3::Free { slot } => self.free(*slot),
            Op3::EnterInitialization {
                slot,
                tolerance,
                start,
                stop,
            } => {
                let status = self.guarded(
                    *slot,
                    "fmi3EnterInitializationMode",
                    &[Instantiated],
                    false,
                    |c| unsafe {
                        fmi3EnterInitializationMode::<M>(
                            c,
                            tolerance.is_some(),
                            tolerance.unwrap_or(0.0),
                            *start,
                            stop.is_some(),
                            stop.unwrap_or(0.0),
                        )
                    },
                );
                if status != fmi3Error {
                    self.set_phase(*slot, Initialization);
                }
            }
            Op3::ExitInitialization { slot } => {
                let logged = message_count();
                let before = self.live(*slot).filter(|i| i.phase == Initialization);
                let track = before.map(|i| i.track);
                let status = self.guarded(
                    *slot,
                    "fmi3ExitInitializationMode",
                    &[Initialization],
                    false,
                    |c| unsafe { fmi3ExitInitializationMode::<M>(c) },
                );
                if let Some(track) = track {
                    check_track_refused(track, status == fmi3Error, true, logged);
                }
                if status != fmi3Error {
                    let event_mode = self
                        .live(*slot)
                        .is_some_and(|i| i.flags.event_mode || i.flags.model_exchange);
                    self.set_phase(*slot, if event_mode { Event } else { Step });
                }
            }
            Op3::EnterEventMode { slot } => {
                let event_mode = self
                    .live(*slot)
                    .is_some_and(|i| i.flags.event_mode || i.flags.model_exchange);
                let status = self.guarded(
                    *slot,
                    "fmi3EnterEventMode",
                    &[Step, ContinuousTime],
                    event_mode,
                    |c| unsafe { fmi3EnterEventMode::<M>(c) },
                );
                if status != fmi3Error {
                    self.set_phase(*slot, Event);
                }
            }
            Op3::UpdateDiscreteStates { slot } => {
                let mut flags = [false; 5];
                let mut next = f64::NAN;
                let status = self.guarded(
                    *slot,
                    "fmi3UpdateDiscreteStates",
                    &[Event],
                    true,
                    |c| unsafe {
                        let [a, b, d, e, f] = &mut flags;
                        fmi3UpdateDiscreteStates::<M>(c, a, b, d, e, f, &mut next)
                    },
                );
                let [pending, terminate, nominals, _, next_defined] = flags;
                if self.is_me(*slot) {
                    // Model exchange: another pass when the new modes are inconsistent at
                    // once; chattering ends the simulation (a discard).
                    if status != fmi3Error {
                        assert!(!nominals && !next_defined, "{flags:?}");
                        assert_eq!(terminate, status == fmi3Discard, "{flags:?}");
                    }
                } else if status == fmi3OK {
                    assert!(
                        !pending && !terminate && !next_defined,
                        "no discrete state of this FMU asks for more"
                    );
                }
            }
            Op3::EnterStepMode { slot } => {
                let me = self.is_me(*slot);
                let status = self.guarded(*slot, "fmi3EnterStepMode", &[Event], !me, |c| unsafe {
                    fmi3EnterStepMode::<M>(c)
                });
                assert!(!me || status == fmi3Error, "co-simulation's, refused in ME");
                if status != fmi3Error {
                    self.set_phase(*slot, Step);
                }
            }
            Op3::DoStep { slot, at, h } => {
                if self.steps < MAX_STEPS {
                    self.step(*slot, *at, *h);
                }
            }
            Op3::Set {
                slot,
                kind,
                vrs,
                values,
            } => self.set(*slot, *kind, vrs, values),
            Op3::Get { slot, kind, vrs } => self.get(*slot, *kind, vrs),
            Op3::GetOutputDerivatives { slot, vrs, orders } => {
                let n = vrs.len().min(orders.len());
                let mut values = vec![f64::NAN; n];
                let allowed = &[Step, Event, StepDiscarded, Terminated];
                let status = self.guarded(
                    *slot,
                    "fmi3GetOutputDerivatives",
                    allowed,
                    false,
                    |c| unsafe {
                        fmi3GetOutputDerivatives::<M>(
                            c,
                            vrs.as_ptr(),
                            n,
                            orders.as_ptr(),
                            values.as_mut_ptr(),
                            n,
                        )
                    },
                );
                if status == fmi3OK {
                    assert!(
                        values.iter().all(|x| x.is_finite()),
                        "output derivatives {values:?}"
                    );
                }
                assert!(
                    !self.is_me(*slot) || status == fmi3Error,
                    "co-simulation's, refused in ME"
                );
            }
            Op3::GetState { slot, state } => {
                let k = *state as usize % STATE_SLOTS;
                let mut s = self.states[k].as_ref().map_or(null_mut(), |s| s.s);
                let status = self.guarded(*slot, "fmi3GetFMUState", ANY, true, |c| unsafe {
                    fmi3GetFMUState::<M>(c, &mut s)
                });
                if status == fmi3OK {
                    let phase = self.live(*slot).expect("live").phase;
                    let track = self.live(*slot).expect("live").track;
                    self.states[k] = Some(State { s, phase, track });
                }
            }
            Op3::SetState { slot, state } => {
                let Some(&State { s, phase, track }) = self.state(*state) else {
                    return;
                };
                let status = self.guarded(*slot, "fmi3SetFMUState", ANY, false, |c| unsafe {
                    fmi3SetFMUState::<M>(c, s)
                });
                if status == fmi3OK {
                    self.set_phase(*slot, phase);
                    self.set_track(*slot, track);
                }
            }
            Op3::FreeState { slot, state } => {
                let k = *state as usize % STATE_SLOTS;
                if self.live(*slot).is_none() {
                    return;
                }
                let mut s = self.states[k].as_ref().map_or(null_mut(), |s| s.s);
                let status = self.guarded(*slot, "fmi3FreeFMUState", ANY, true, |c| unsafe {
                    fmi3FreeFMUState::<M>(c, &mut s)
                });
                assert_eq!(status, fmi3OK);
                assert!(s.is_null(), "fmi3FreeFMUState sets the pointer to NULL");
                self.states[k] = None;
            }
            Op3::RoundTrip {
                slot,
                state,
                into,
                corrupt,
            } => self.round_trip(*slot, *state, *into, *corrupt),
            Op3::Terminate { slot } => {
                let status = self.guarded(
                    *slot,
                    "fmi3Terminate",
                    &[Step, Event, StepDiscarded, ContinuousTime],
                    true,
                    |c| unsafe { fmi3Terminate::<M>(c) },
                );
                if status != fmi3Error {
                    self.set_phase(*slot, Terminated);
                }
            }
            Op3::Reset { slot } => {
                let status = self.guarded(*slot, "fmi3Reset", ANY, true, |c| unsafe {
                    fmi3Reset::<M>(c)
                });
                if status != fmi3Error {
                    self.set_phase(*slot, Instantiated);
                    self.set_track(*slot, 0);
                }
            }
            Op3::Strings { slot, vrs, file } => self.strings(*slot, vrs, *file),
            Op3::Me { slot, call } => self.me(*slot, call),
        }
    }

    /// A live instance for model exchange.
    fn is_me(&self, slot: u8) -> bool {
        self.live(slot).is_some_and(|i| i.flags.model_exchange)
    }

    /// One model-exchange call. On a co-simulation instance each is an error: "illegal call
    /// sequence" where the phase does not allow it, a refusal naming both interfaces where it
    /// does.
    fn me(&mut self, slot: u8, call: &MeCall) {
        let me = self.is_me(slot);
        let cs = self.live(slot).is_some() && !me;
        let status = match call {
            MeCall::EnterEventMode => {
                // (Op3::EnterEventMode's call, as an ME op too.)
                let status = self.guarded(
                    slot,
                    "fmi3EnterEventMode",
                    &[Step, ContinuousTime],
                    me,
                    |c| unsafe { fmi3EnterEventMode::<M>(c) },
                );
                if status != fmi3Error {
                    self.set_phase(slot, Event);
                }
                if cs {
                    return;
                }
                status
            }
            MeCall::Update => {
                self.run(&Op3::UpdateDiscreteStates { slot });
                return;
            }
            MeCall::EnterContinuousTimeMode => {
                let status =
                    self.guarded(slot, "fmi3EnterContinuousTimeMode", EVENT, me, |c| unsafe {
                        fmi3EnterContinuousTimeMode::<M>(c)
                    });
                if status != fmi3Error {
                    self.set_phase(slot, ContinuousTime);
                }
                status
            }
            MeCall::CompletedIntegratorStep => {
                let (mut enter, mut terminate) = (true, true);
                let status = self.guarded(
                    slot,
                    "fmi3CompletedIntegratorStep",
                    CONTINUOUS,
                    true,
                    |c| unsafe {
                        fmi3CompletedIntegratorStep::<M>(c, true, &mut enter, &mut terminate)
                    },
                );
                if status == fmi3OK {
                    assert_eq!((enter, terminate), (false, false));
                }
                status
            }
            MeCall::SetTime(t) => self.guarded(
                slot,
                "fmi3SetTime",
                EVENT_OR_CONTINUOUS,
                me && t.is_finite(),
                |c| unsafe { fmi3SetTime::<M>(c, *t) },
            ),
            _ => {
                let at = (
                    self.pointer(slot),
                    self.is_me(slot),
                    self.live(slot).map(|i| i.phase),
                );
                evaluate::<M, _>(call, at, &me_functions::<M>(), |f, a, v, call| {
                    self.guarded(slot, f, a, v, call)
                })
            }
        };
        if cs {
            assert_eq!(status, fmi3Error, "{call:?} on a co-simulation instance");
        }
    }

    fn step(&mut self, slot: u8, at: At, h: f64) {
        let c = self.pointer(slot);
        let now = self.live(slot).and_then(|_| time::<M>(c)).unwrap_or(0.0);
        let t = match at {
            At::Now => now,
            At::Off(dt) => now + dt,
        };
        let (mut event, mut terminate, mut early, mut reached) = (false, false, false, f64::NAN);
        let seen = self.live(slot).map_or(0, |i| i.updates.seen);
        let status = self.guarded(slot, "fmi3DoStep", &[Step], false, |c| unsafe {
            fmi3DoStep::<M>(
                c,
                t,
                h,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut reached,
            )
        });
        if status == fmi3Error {
            return;
        }
        self.steps += 1;
        let instance = self.live(slot).expect("a step on a live instance");
        let (flags, updates) = (instance.flags, instance.updates.seen - seen);
        assert!(
            !early || flags.early_return,
            "an early return without earlyReturnAllowed"
        );
        assert!(
            !event || (flags.event_mode && early),
            "eventHandlingNeeded without Event Mode or early return"
        );
        assert!(
            updates == 0 || flags.callback,
            "an intermediate update without a callback"
        );
        assert!(
            reached >= now && reached <= t + h,
            "stepped from {now} by {h}, reached {reached}"
        );
        assert!(
            !early || reached < t + h,
            "earlyReturn at {reached}, the step's end {}",
            t + h
        );
        self.set_phase(
            slot,
            if status == fmi3Discard {
                StepDiscarded
            } else {
                Step
            },
        );
        let read = read_floats::<M>(c);
        assert!(
            read.is_some() || status == fmi3Discard,
            "the outputs after a step"
        );
    }

    fn set(&mut self, slot: u8, kind: Kind, vrs: &[u32], values: &[f64]) {
        let n = vrs.len().min(values.len());
        let ints: Vec<i64> = values.iter().map(|x| *x as i64).collect();
        let (i32s, bools): (Vec<i32>, Vec<bool>) = (
            ints.iter().map(|x| *x as i32).collect(),
            ints.iter().map(|x| *x != 0).collect(),
        );
        let (function, status) = match kind {
            Kind::Float64 => (
                "fmi3SetFloat64",
                self.guarded(slot, "fmi3SetFloat64", SETTABLE, false, |c| unsafe {
                    fmi3SetFloat64::<M>(c, vrs.as_ptr(), n, values.as_ptr(), n)
                }),
            ),
            Kind::Int32 => (
                "fmi3SetInt32",
                self.guarded(slot, "fmi3SetInt32", SETTABLE, false, |c| unsafe {
                    fmi3SetInt32::<M>(c, vrs.as_ptr(), n, i32s.as_ptr(), n)
                }),
            ),
            Kind::Int64 => (
                "fmi3SetInt64",
                self.guarded(slot, "fmi3SetInt64", SETTABLE, false, |c| unsafe {
                    fmi3SetInt64::<M>(c, vrs.as_ptr(), n, ints.as_ptr(), n)
                }),
            ),
            Kind::Boolean => (
                "fmi3SetBoolean",
                self.guarded(slot, "fmi3SetBoolean", SETTABLE, false, |c| unsafe {
                    fmi3SetBoolean::<M>(c, vrs.as_ptr(), n, bools.as_ptr(), n)
                }),
            ),
        };
        if status == fmi3OK && kind == Kind::Float64 {
            // A set value reads back (once values exist; the last one, for a reference set
            // twice).
            let c = self.pointer(slot);
            let mut back = vec![f64::NAN; n];
            // SAFETY: arrays of n elements.
            if unsafe { fmi3GetFloat64::<M>(c, vrs.as_ptr(), n, back.as_mut_ptr(), n) } == fmi3OK {
                for (i, vr) in vrs[..n].iter().enumerate() {
                    let last = vrs[..n].iter().rposition(|v| v == vr).expect("present");
                    let (got, set) = (back[i], values[last]);
                    assert_eq!(
                        got.to_bits(),
                        set.to_bits(),
                        "{function}: {vr} = {set} read back as {got}"
                    );
                }
            }
        }
    }

    fn get(&mut self, slot: u8, kind: Kind, vrs: &[u32]) {
        let n = vrs.len();
        match kind {
            Kind::Float64 => {
                let mut v = vec![f64::NAN; n];
                let status = self.guarded(slot, "fmi3GetFloat64", READABLE, false, |c| unsafe {
                    fmi3GetFloat64::<M>(c, vrs.as_ptr(), n, v.as_mut_ptr(), n)
                });
                if status == fmi3OK {
                    assert!(
                        v.iter().all(|x| x.is_finite()),
                        "fmi3GetFloat64 {vrs:?}: {v:?}"
                    );
                }
            }
            Kind::Int32 | Kind::Int64 => {
                let (mut v32, mut v64) = (vec![0i32; n], vec![0i64; n]);
                let status = if kind == Kind::Int32 {
                    self.guarded(slot, "fmi3GetInt32", READABLE, false, |c| unsafe {
                        fmi3GetInt32::<M>(c, vrs.as_ptr(), n, v32.as_mut_ptr(), n)
                    })
                } else {
                    let s = self.guarded(slot, "fmi3GetInt64", READABLE, false, |c| unsafe {
                        fmi3GetInt64::<M>(c, vrs.as_ptr(), n, v64.as_mut_ptr(), n)
                    });
                    v32 = v64
                        .iter()
                        .map(|x| i32::try_from(*x).expect("an Enumeration item"))
                        .collect();
                    s
                };
                if status == fmi3OK {
                    for (vr, x) in vrs.iter().zip(&v32) {
                        assert!(
                            (*vr as usize) < M::interface().variables.len()
                                && in_range::<M>(*vr, *x),
                            "value reference {vr} = {x}"
                        );
                    }
                }
            }
            Kind::Boolean => {
                let mut v = vec![false; n];
                self.guarded(slot, "fmi3GetBoolean", READABLE, false, |c| unsafe {
                    fmi3GetBoolean::<M>(c, vrs.as_ptr(), n, v.as_mut_ptr(), n)
                });
            }
        }
    }

    /// fmi3GetString (`file` None) or fmi3SetString of `vrs`: valid where every reference
    /// is a String variable and, for a set of any, parameters can be set; what is read is the
    /// file set last.
    fn strings(&mut self, slot: u8, vrs: &[u32], file: Option<u8>) {
        let n = vrs.len();
        let strings = vrs.iter().all(|vr| {
            M::interface()
                .by_reference(*vr)
                .is_some_and(|v| v.fmi_type() == FmiType::String)
        });
        let phase = self.live(slot).map(|i| i.phase);
        let Some(file) = file else {
            let mut v = vec![std::ptr::null(); n];
            let readable = phase.is_some_and(|p| READABLE.contains(&p));
            let status = self.guarded(slot, "fmi3GetString", READABLE, strings, |c| unsafe {
                fmi3GetString::<M>(c, vrs.as_ptr(), n, v.as_mut_ptr(), n)
            });
            assert!(
                strings || !readable || status == fmi3Error,
                "fmi3GetString of {vrs:?} accepted a variable that is not a String"
            );
            if status == fmi3OK {
                let track = self.live(slot).expect("OK on a live instance").track;
                // SAFETY: the FMU's strings, valid until its next fmi3GetString.
                unsafe { check_strings_read_back(&v, track) };
            }
            return;
        };
        let values = vec![track_file(file).path.as_ptr(); n];
        let before_init = matches!(phase, Some(Instantiated | Initialization));
        let valid = strings && (n == 0 || before_init);
        let status = self.guarded(slot, "fmi3SetString", SETTABLE, valid, |c| unsafe {
            fmi3SetString::<M>(c, vrs.as_ptr(), n, values.as_ptr(), n)
        });
        assert!(
            strings || status == fmi3Error,
            "fmi3SetString of {vrs:?} accepted a variable that is not a String"
        );
        if status == fmi3OK && n > 0 {
            self.set_track(slot, file);
        }
    }

    fn round_trip(&mut self, slot: u8, state: u8, into: u8, corrupt: Option<u32>) {
        let Some(&source) = self.state(state) else {
            return;
        };
        let Some(c) = self.live(slot).map(|i| i.c) else {
            return;
        };
        let mut blob = serialize::<M>(c, source.s);
        if let Some(at) = corrupt {
            let i = at as usize % blob.len();
            blob[i] ^= 1 << (at >> 29);
        }
        let k = into as usize % STATE_SLOTS;
        let mut target = self.states[k].as_ref().map_or(null_mut(), |s| s.s);
        let status = self.guarded(
            slot,
            "fmi3DeserializeFMUState",
            ANY,
            corrupt.is_none(),
            |c| unsafe { fmi3DeserializeFMUState::<M>(c, blob.as_ptr(), blob.len(), &mut target) },
        );
        if corrupt.is_some() {
            assert_eq!(status, fmi3Error, "a corrupted byte is refused");
            return;
        }
        self.states[k] = Some(State {
            s: target,
            ..source
        });
        assert!(
            serialize::<M>(c, target) == blob,
            "a deserialized state serializes to the same bytes"
        );
    }

    /// fmi3FreeInstance of the slot's pointer: live, stale or null, the FMU must cope.
    fn free(&mut self, slot: u8) {
        let k = slot as usize % SLOTS;
        let c = self.pointer(slot);
        // SAFETY: live, stale or null: the FMU must cope with each.
        unsafe { fmi3FreeInstance::<M>(c) };
        if !matches!(self.slots[k], Slot::Empty) {
            self.slots[k] = Slot::Freed(c);
        }
    }
}

impl<M: Model> Drop for Session3<M> {
    /// The states belong to the binary, not to an instance: they are freed through a live
    /// instance (one is made if there is none), then the instances.
    fn drop(&mut self) {
        for k in 0..STATE_SLOTS {
            if let Some(mut state) = self.states[k].take() {
                if self.live(0).is_none() && self.live(1).is_none() {
                    self.run(&Op3::Instantiate {
                        slot: 0,
                        flags: Flags::default(),
                        ask: false,
                    });
                }
                let c = self.live(0).or(self.live(1)).expect("a live instance").c;
                // SAFETY: a live state.
                assert_eq!(unsafe { fmi3FreeFMUState::<M>(c, &mut state.s) }, fmi3OK);
            }
        }
        for slot in 0..SLOTS as u8 {
            if self.live(slot).is_some() {
                self.free(slot);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decode_reads_what_encode_writes() {
        for (name, ops) in crate::seeds::call_sequences3()
            .into_iter()
            .chain(crate::seeds::vehicle_sequences3())
        {
            let bytes = encode(&ops);
            assert_eq!(
                format!("{:?}", decode(&bytes)),
                format!("{ops:?}"),
                "{name}"
            );
        }
    }
}
