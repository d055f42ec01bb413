//! The call-sequence target: its input is a sequence of [`Op`]s (FMI calls with their
//! arguments, decoded from bytes by [`decode`]; [`encode`] writes the seed corpus), run by
//! [`Session`] against up to [`SLOTS`] instances and [`STATE_SLOTS`] FMU states.
//!
//! What every call must satisfy (the oracle), besides not crashing:
//! - its status is one FMI 2.0 allows ([`checked`]);
//! - a call on a null or freed instance is `fmi2Error`;
//! - a call in a phase FMI 2.0 does not allow it in is `fmi2Error` ("illegal call
//!   sequence"); the phases are tracked here from the standard's state machine;
//! - every `fmi2Error` of a live instance is logged, prefixed with the function's name
//!   (unless the importer switched `logStatusError` off), and leaves the instance's FMU state
//!   unchanged, byte for byte;
//! - a call whose arguments are all valid, in a phase that allows it, is not `fmi2Error`,
//!   except a read of Real outputs that overflowed, after a discard, which is refused with a
//!   message that says so;
//! - every value read with `fmi2OK` is finite and in its variable's range;
//! - a serialized state deserializes to the same bytes; one corrupted byte is refused;
//! - a String parameter (RailVehicle's `track`) reads back as the prepared file set last,
//!   also after an FMU state is restored, and a bad file is refused at
//!   fmi2ExitInitializationMode, a message about it naming its path.
//!
//! Instances may be for model exchange (bit 1 of `Instantiate`'s flag byte), and op codes
//! from [`ME_CODE`] on are the model-exchange calls ([`MeCall`]): the phases then follow the
//! FMI 2.0 model-exchange state machine (Event and Continuous-Time Mode), a function of the
//! other interface is an error, an FMU state goes back only to an instance of its interface,
//! and what the model-exchange getters return with fmi2OK is finite.

use crate::me::{ME_CODE, MeCall, MeFunctions, MePhases, evaluate, me_functions};
use crate::tracks::track_file;
use crate::{
    Naming, check_refusal, check_strings_read_back, check_track_refused, checked, guid,
    instantiate, last_successful_time, message_count, messages_since, read_reals, serialize,
    snapshot,
};
use fmu_interface::{Access, Causality, FmiType, Variable};
use raildrive_core::boundary::Model;
use raildrive_core::glue::exports::*;
use raildrive_core::glue::types::*;
use std::ffi::{CString, c_char};
use std::marker::PhantomData;
use std::ptr::{null, null_mut};

pub const SLOTS: usize = 2;
pub const STATE_SLOTS: usize = 3;
/// Longer inputs are cut.
pub const MAX_OPS: usize = 48;
/// Steps an input may take (refused ones do not count); later ones are skipped. The stiffest
/// valid cases run into the step limit (200,000 internal steps under `cfg(fuzzing)`,
/// `Settings::MAX_STEPS_PER_ADVANCE`), which takes about 10 s of RailVehicle's integration
/// under the sanitizer and coverage instrumentation (1.5 s of RailDrive's): three of them
/// still fit into libFuzzer's `-timeout=60`, which then finds a step that is not bounded.
pub const MAX_STEPS: usize = 3;

/// A Real argument: the special values come with their own tags, so the fuzzer finds them
/// with one byte.
fn value_from(tag: u8, r: &mut Reader) -> f64 {
    match tag % 8 {
        0 => r.f64(),
        1 => f64::NAN,
        2 => f64::INFINITY,
        3 => f64::NEG_INFINITY,
        4 => 0.0,
        5 => -1.0,
        6 => f64::from(r.u8()) * 0.01,
        _ => 10f64.powi(i32::from(r.u8() % 33) - 16),
    }
}

/// Reads the input format; past the end every read is zero.
pub struct Reader<'a>(&'a [u8]);

impl<'a> Reader<'a> {
    pub fn new(bytes: &'a [u8]) -> Self {
        Reader(bytes)
    }
    pub(crate) fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
    pub(crate) fn bytes<const N: usize>(&mut self) -> [u8; N] {
        let mut out = [0; N];
        let n = N.min(self.0.len());
        out[..n].copy_from_slice(&self.0[..n]);
        self.0 = &self.0[n..];
        out
    }
    pub(crate) fn u8(&mut self) -> u8 {
        self.bytes::<1>()[0]
    }
    pub(crate) fn bool(&mut self) -> bool {
        self.u8() & 1 == 1
    }
    pub(crate) fn u32(&mut self) -> u32 {
        u32::from_le_bytes(self.bytes())
    }
    pub(crate) fn i32(&mut self) -> i32 {
        i32::from_le_bytes(self.bytes())
    }
    pub(crate) fn f64(&mut self) -> f64 {
        f64::from_le_bytes(self.bytes())
    }
    pub(crate) fn value(&mut self) -> f64 {
        let tag = self.u8();
        value_from(tag, self)
    }
    /// Small references (known variables and a few unknown ones) take one byte.
    pub(crate) fn vr(&mut self) -> u32 {
        match self.u8() {
            b @ 0..200 => u32::from(b),
            _ => self.u32(),
        }
    }
    pub(crate) fn option(&mut self, f: impl FnOnce(&mut Self) -> f64) -> Option<f64> {
        self.bool().then(|| f(self))
    }
    /// Up to four elements.
    pub(crate) fn list<T>(&mut self, f: impl Fn(&mut Self) -> T) -> Vec<T> {
        let n = self.u8() % 5;
        (0..n).map(|_| f(self)).collect()
    }
}

/// Writes the input format (the seed corpus); `Reader` reads back what it wrote.
#[derive(Default)]
pub struct Writer(pub Vec<u8>);

impl Writer {
    pub(crate) fn u8(&mut self, b: u8) {
        self.0.push(b);
    }
    pub(crate) fn bool(&mut self, b: bool) {
        self.u8(b.into());
    }
    pub(crate) fn u32(&mut self, x: u32) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    pub(crate) fn i32(&mut self, x: i32) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    pub(crate) fn value(&mut self, x: f64) {
        let tag = match x {
            _ if x.is_nan() => 1,
            f64::INFINITY => 2,
            f64::NEG_INFINITY => 3,
            -1.0 => 5,
            _ if x == 0.0 && x.is_sign_positive() => 4,
            _ => 0,
        };
        self.u8(tag);
        if tag == 0 {
            self.0.extend_from_slice(&x.to_le_bytes());
        }
    }
    pub(crate) fn vr(&mut self, vr: u32) {
        match u8::try_from(vr) {
            Ok(b) if b < 200 => self.u8(b),
            _ => {
                self.u8(200);
                self.u32(vr);
            }
        }
    }
    pub(crate) fn option(&mut self, x: Option<f64>) {
        self.bool(x.is_some());
        if let Some(x) = x {
            self.value(x);
        }
    }
    pub(crate) fn list<T: Copy>(&mut self, items: &[T], f: impl Fn(&mut Self, T)) {
        assert!(items.len() < 5, "lists have up to four elements");
        self.u8(items.len() as u8);
        for x in items {
            f(self, *x);
        }
    }
}

/// Where `fmi2DoStep` says the step starts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum At {
    /// The instance's time (`fmi2LastSuccessfulTime`, 0 where it cannot be asked).
    Now,
    /// The instance's time plus an offset.
    Off(f64),
}

/// The kinds of `fmi2GetXXX`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
    String,
}

/// Bad arguments of `fmi2Instantiate`, each of which must give NULL.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BadInstantiate {
    UnknownType,
    WrongGuid,
    EmptyName,
    NullName,
    NullGuid,
    NullCallbacks,
}

/// The log categories `fmi2SetDebugLogging` picks from (by bit), one of them unknown.
pub const CATEGORIES: [&str; 6] = [
    "logEvents",
    "logStatusWarning",
    "logStatusDiscard",
    "logStatusError",
    "logAll",
    "logBogus",
];

/// One call. `slot` and `state` are taken modulo [`SLOTS`] and [`STATE_SLOTS`].
#[derive(Clone, Debug, PartialEq)]
pub enum Op {
    Instantiate {
        slot: u8,
        logging_on: bool,
        /// For model exchange (else co-simulation).
        me: bool,
    },
    InstantiateBad(BadInstantiate),
    Free {
        slot: u8,
    },
    SetDebugLogging {
        slot: u8,
        on: bool,
        categories: u8,
    },
    Setup {
        slot: u8,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    Enter {
        slot: u8,
    },
    Exit {
        slot: u8,
    },
    Terminate {
        slot: u8,
    },
    Reset {
        slot: u8,
    },
    SetReal {
        slot: u8,
        vrs: Vec<u32>,
        values: Vec<f64>,
    },
    SetInteger {
        slot: u8,
        vrs: Vec<u32>,
        values: Vec<i32>,
    },
    SetBoolean {
        slot: u8,
        vrs: Vec<u32>,
        values: Vec<i32>,
    },
    /// Each of `vrs` set to the prepared track file `file` ([`track_file`]).
    SetString {
        slot: u8,
        vrs: Vec<u32>,
        file: u8,
    },
    Get {
        slot: u8,
        kind: Kind,
        vrs: Vec<u32>,
    },
    SetInputDerivatives {
        slot: u8,
        vrs: Vec<u32>,
        orders: Vec<i32>,
        values: Vec<f64>,
    },
    GetOutputDerivatives {
        slot: u8,
        vrs: Vec<u32>,
        orders: Vec<i32>,
    },
    DoStep {
        slot: u8,
        at: At,
        h: f64,
    },
    GetState {
        slot: u8,
        state: u8,
        in_place: bool,
    },
    SetState {
        slot: u8,
        state: u8,
    },
    FreeState {
        slot: u8,
        state: u8,
    },
    /// Serialize `state`, corrupt one byte (at `corrupt`, modulo the length, if given), and
    /// deserialize it into `into`.
    RoundTrip {
        slot: u8,
        state: u8,
        into: u8,
        corrupt: Option<u32>,
    },
    Status {
        slot: u8,
        kind: u32,
        of: Kind,
    },
    /// `fmi2GetDirectionalDerivative` (true) or `fmi2CancelStep`: never supported.
    Unsupported {
        slot: u8,
        directional: bool,
    },
    /// A model-exchange call.
    Me {
        slot: u8,
        call: MeCall,
    },
}

const OPS: u8 = 23;

impl Op {
    pub fn decode(r: &mut Reader) -> Op {
        let byte = r.u8();
        let code = byte % OPS;
        let slot = r.u8();
        if byte >= ME_CODE {
            return Op::Me {
                slot,
                call: MeCall::decode(byte, r),
            };
        }
        let kind = |b: u8| [Kind::Real, Kind::Integer, Kind::Boolean, Kind::String][b as usize % 4];
        match code {
            0 => {
                let flags = r.u8();
                Op::Instantiate {
                    slot,
                    logging_on: flags & 1 == 1,
                    me: flags & 2 != 0,
                }
            }
            1 => Op::InstantiateBad(
                [
                    BadInstantiate::UnknownType,
                    BadInstantiate::WrongGuid,
                    BadInstantiate::EmptyName,
                    BadInstantiate::NullName,
                    BadInstantiate::NullGuid,
                    BadInstantiate::NullCallbacks,
                ][slot as usize % 6],
            ),
            2 => Op::Free { slot },
            3 => Op::SetDebugLogging {
                slot,
                on: r.bool(),
                categories: r.u8(),
            },
            4 => Op::Setup {
                slot,
                tolerance: r.option(Reader::value),
                start: r.value(),
                stop: r.option(Reader::value),
            },
            5 => Op::Enter { slot },
            6 => Op::Exit { slot },
            7 => Op::Terminate { slot },
            8 => Op::Reset { slot },
            9 => Op::SetReal {
                slot,
                vrs: r.list(Reader::vr),
                values: r.list(Reader::value),
            },
            10 => Op::SetInteger {
                slot,
                vrs: r.list(Reader::vr),
                values: r.list(Reader::i32),
            },
            11 => Op::SetBoolean {
                slot,
                vrs: r.list(Reader::vr),
                values: r.list(Reader::i32),
            },
            12 => Op::SetString {
                slot,
                vrs: r.list(Reader::vr),
                file: r.u8(),
            },
            13 => Op::Get {
                slot,
                kind: kind(r.u8()),
                vrs: r.list(Reader::vr),
            },
            14 => Op::SetInputDerivatives {
                slot,
                vrs: r.list(Reader::vr),
                orders: r.list(Reader::i32),
                values: r.list(Reader::value),
            },
            15 => Op::GetOutputDerivatives {
                slot,
                vrs: r.list(Reader::vr),
                orders: r.list(Reader::i32),
            },
            16 => Op::DoStep {
                slot,
                at: match r.option(Reader::value) {
                    None => At::Now,
                    Some(x) => At::Off(x),
                },
                h: r.value(),
            },
            17 => Op::GetState {
                slot,
                state: r.u8(),
                in_place: r.bool(),
            },
            18 => Op::SetState {
                slot,
                state: r.u8(),
            },
            19 => Op::FreeState {
                slot,
                state: r.u8(),
            },
            20 => Op::RoundTrip {
                slot,
                state: r.u8(),
                into: r.u8(),
                corrupt: r.bool().then(|| r.u32()),
            },
            21 => Op::Status {
                slot,
                kind: r.u32(),
                of: kind(r.u8()),
            },
            _ => Op::Unsupported {
                slot,
                directional: r.bool(),
            },
        }
    }

    pub fn encode(&self, w: &mut Writer) {
        let kind = |k: Kind| k as u8;
        match self {
            Op::Instantiate {
                slot,
                logging_on,
                me,
            } => {
                w.u8(0);
                w.u8(*slot);
                w.u8(u8::from(*logging_on) | u8::from(*me) << 1);
            }
            Op::InstantiateBad(bad) => {
                w.u8(1);
                w.u8(*bad as u8);
            }
            Op::Free { slot } => {
                w.u8(2);
                w.u8(*slot);
            }
            Op::SetDebugLogging {
                slot,
                on,
                categories,
            } => {
                w.u8(3);
                w.u8(*slot);
                w.bool(*on);
                w.u8(*categories);
            }
            Op::Setup {
                slot,
                tolerance,
                start,
                stop,
            } => {
                w.u8(4);
                w.u8(*slot);
                w.option(*tolerance);
                w.value(*start);
                w.option(*stop);
            }
            Op::Enter { slot }
            | Op::Exit { slot }
            | Op::Terminate { slot }
            | Op::Reset { slot } => {
                w.u8(match self {
                    Op::Enter { .. } => 5,
                    Op::Exit { .. } => 6,
                    Op::Terminate { .. } => 7,
                    _ => 8,
                });
                w.u8(*slot);
            }
            Op::SetReal { slot, vrs, values } => {
                w.u8(9);
                w.u8(*slot);
                w.list(vrs, Writer::vr);
                w.list(values, Writer::value);
            }
            Op::SetInteger { slot, vrs, values } | Op::SetBoolean { slot, vrs, values } => {
                w.u8(if matches!(self, Op::SetInteger { .. }) {
                    10
                } else {
                    11
                });
                w.u8(*slot);
                w.list(vrs, Writer::vr);
                w.list(values, Writer::i32);
            }
            Op::SetString { slot, vrs, file } => {
                w.u8(12);
                w.u8(*slot);
                w.list(vrs, Writer::vr);
                w.u8(*file);
            }
            Op::Get { slot, kind: k, vrs } => {
                w.u8(13);
                w.u8(*slot);
                w.u8(kind(*k));
                w.list(vrs, Writer::vr);
            }
            Op::SetInputDerivatives {
                slot,
                vrs,
                orders,
                values,
            } => {
                w.u8(14);
                w.u8(*slot);
                w.list(vrs, Writer::vr);
                w.list(orders, Writer::i32);
                w.list(values, Writer::value);
            }
            Op::GetOutputDerivatives { slot, vrs, orders } => {
                w.u8(15);
                w.u8(*slot);
                w.list(vrs, Writer::vr);
                w.list(orders, Writer::i32);
            }
            Op::DoStep { slot, at, h } => {
                w.u8(16);
                w.u8(*slot);
                w.option(match at {
                    At::Now => None,
                    At::Off(x) => Some(*x),
                });
                w.value(*h);
            }
            Op::GetState {
                slot,
                state,
                in_place,
            } => {
                w.u8(17);
                w.u8(*slot);
                w.u8(*state);
                w.bool(*in_place);
            }
            Op::SetState { slot, state } | Op::FreeState { slot, state } => {
                w.u8(if matches!(self, Op::SetState { .. }) {
                    18
                } else {
                    19
                });
                w.u8(*slot);
                w.u8(*state);
            }
            Op::RoundTrip {
                slot,
                state,
                into,
                corrupt,
            } => {
                w.u8(20);
                w.u8(*slot);
                w.u8(*state);
                w.u8(*into);
                w.bool(corrupt.is_some());
                if let Some(at) = corrupt {
                    w.u32(*at);
                }
            }
            Op::Status { slot, kind: k, of } => {
                w.u8(21);
                w.u8(*slot);
                w.u32(*k);
                w.u8(kind(*of));
            }
            Op::Unsupported { slot, directional } => {
                w.u8(22);
                w.u8(*slot);
                w.bool(*directional);
            }
            Op::Me { slot, call } => call.encode(*slot, w),
        }
    }
}

/// The calls an input decodes to (at most [`MAX_OPS`]).
pub fn decode(bytes: &[u8]) -> Vec<Op> {
    let mut r = Reader(bytes);
    let mut ops = vec![];
    while !r.is_empty() && ops.len() < MAX_OPS {
        ops.push(Op::decode(&mut r));
    }
    ops
}

/// The bytes of `ops` (after an input's first byte, [`crate::Input`]).
pub fn encode(ops: &[Op]) -> Vec<u8> {
    let mut w = Writer::default();
    for op in ops {
        op.encode(&mut w);
    }
    w.0
}

/// Runs the calls `bytes` decode to on instances of `M`, checking each.
pub fn run<M: Model>(bytes: &[u8]) {
    let mut session = Session::<M>::default();
    for op in decode(bytes) {
        session.run(&op);
    }
}

/// The FMI 2.0 states an instance can be in (the standard's state machines of co-simulation
/// and model exchange; an instance never reaches "error" or "fatal" without a bug, which
/// aborts the fuzzer first). A co-simulation instance is never in Event or Continuous-Time
/// Mode, a model-exchange one never in StepComplete or StepFailed, so a function's phases are
/// the union of both interfaces'.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Phase {
    Instantiated,
    Initialization,
    StepComplete,
    StepFailed,
    Terminated,
    EventMode,
    ContinuousTime,
}

use Phase::*;

const ANY: &[Phase] = &[
    Instantiated,
    Initialization,
    StepComplete,
    StepFailed,
    Terminated,
    EventMode,
    ContinuousTime,
];
const READABLE: &[Phase] = &[
    Initialization,
    StepComplete,
    StepFailed,
    Terminated,
    EventMode,
    ContinuousTime,
];
const SETTABLE: &[Phase] = &[
    Instantiated,
    Initialization,
    StepComplete,
    EventMode,
    ContinuousTime,
];
const SIMULATED: &[Phase] = &[StepComplete, StepFailed, Terminated];
/// Model exchange's own sets.
const EVENT: &[Phase] = &[EventMode];
const CONTINUOUS: &[Phase] = &[ContinuousTime];
const EVENT_OR_CONTINUOUS: &[Phase] = &[EventMode, ContinuousTime];
const EVALUABLE: &[Phase] = &[Initialization, EventMode, ContinuousTime, Terminated];
const NOMINALS: &[Phase] = &[Instantiated, EventMode, ContinuousTime, Terminated];

/// FMI 2.0's model-exchange evaluations of `M`, and the phases they are allowed in, for
/// [`evaluate`].
fn me_functions<M: Model>() -> MeFunctions<Phase> {
    // SAFETY (of the directional derivative's call): one element each.
    let phases = MePhases::new(Initialization, ContinuousTime, EVALUABLE, NOMINALS, ANY);
    me_functions! {
        M, phases; fmi2GetContinuousStates, fmi2GetDerivatives, fmi2GetEventIndicators,
        fmi2GetNominalsOfContinuousStates, fmi2SetContinuousStates, fmi2GetDirectionalDerivative
        |c, unknown, known, seed, out| unsafe {
            fmi2GetDirectionalDerivative::<M>(c, unknown, 1, known, 1, seed, out)
        }
    }
}

/// An instance slot.
enum Slot {
    Empty,
    /// Freed: calls get the stale pointer (unless a live instance has the same address).
    Freed(fmi2Component),
    Live(Instance),
}

struct Instance {
    c: fmi2Component,
    phase: Phase,
    /// For model exchange.
    me: bool,
    /// `logStatusError` is on (it is from the start; `fmi2SetDebugLogging` may switch it).
    errors_logged: bool,
    /// The prepared file its String parameter holds ([`track_file`]; RailVehicle's `track`,
    /// RailDrive has none): 0, the perfect track, until one is set.
    track: u8,
}

struct State {
    s: fmi2FMUstate,
    /// The phase, interface and track file of the instance it was taken from.
    phase: Phase,
    me: bool,
    track: u8,
}

/// The instances (of model `M`) and states of one input; dropping it frees them all.
pub struct Session<M: Model> {
    slots: [Slot; SLOTS],
    states: [Option<State>; STATE_SLOTS],
    names: usize,
    steps: usize,
    model: PhantomData<M>,
}

impl<M: Model> Default for Session<M> {
    fn default() -> Self {
        Session {
            slots: [Slot::Empty, Slot::Empty],
            states: [None, None, None],
            names: 0,
            steps: 0,
            model: PhantomData,
        }
    }
}

fn variable<M: Model>(vr: u32) -> Option<&'static Variable<M>> {
    M::interface().by_reference(vr)
}

fn is_type<M: Model>(vr: u32, kind: Kind) -> bool {
    variable::<M>(vr).is_some_and(|v| {
        matches!(
            (v.fmi_type(), kind),
            (FmiType::Real, Kind::Real)
                | (FmiType::Boolean, Kind::Boolean)
                | (FmiType::Integer | FmiType::Enumeration, Kind::Integer)
                | (FmiType::String, Kind::String)
        )
    })
}

fn is_input<M: Model>(vr: u32) -> bool {
    variable::<M>(vr).is_some_and(|v| v.causality() == Causality::Input)
}

/// A Real value the FMU must accept for `vr` in `phase`: finite, and for an input under its
/// declared rule (the loads and friction coefficients not negative, docs/interface.md "Bad
/// input"); parameters are checked only at fmi2ExitInitializationMode.
fn real_accepted<M: Model>(vr: u32, x: f64, phase: Phase) -> bool {
    let Some(v) = variable::<M>(vr) else {
        return false;
    };
    let settable = match v.causality() {
        Causality::Parameter => matches!(phase, Instantiated | Initialization),
        Causality::Input => (v.rule.ok)(x),
        _ => false,
    };
    v.fmi_type() == FmiType::Real && settable && x.is_finite()
}

/// An Integer value the FMU must accept for `vr` before initialization ends: an item of an
/// Enumeration parameter, or an Integer parameter's value in its range.
fn integer_accepted<M: Model>(vr: u32, x: i32) -> bool {
    variable::<M>(vr).is_some_and(|v| match &v.access {
        Access::EnumParameter { ty, .. } => ty.items.iter().any(|item| item.1 == x),
        Access::IntegerParameter { min, max, .. } => (*min..=*max).contains(&x),
        _ => false,
    })
}

/// The range of an Integer or Boolean variable read with fmi2OK: a parameter's as
/// [`integer_accepted`] (the only values a set lets in); a contact mode (an Integer output
/// named `mode`) -1, 0 or +1; any other Integer output counts, from 0; a Boolean 0 or 1.
pub(crate) fn in_range<M: Model>(vr: u32, x: i32) -> bool {
    let v = &M::interface().variables[vr as usize];
    match v.access {
        Access::EnumParameter { .. } | Access::IntegerParameter { .. } => {
            integer_accepted::<M>(vr, x)
        }
        Access::IntegerOutput(_) if v.name.contains("mode") => (-1..=1).contains(&x),
        Access::IntegerOutput(_) => x >= 0,
        _ => x == fmi2False || x == fmi2True,
    }
}

/// Whether `M` has a Boolean variable the importer can set (neither model has: every Boolean
/// is an output).
fn settable_boolean<M: Model>() -> bool {
    M::interface()
        .variables
        .iter()
        .any(|v| v.fmi_type() == FmiType::Boolean && v.causality() != Causality::Output)
}

impl<M: Model> Session<M> {
    fn live(&self, slot: u8) -> Option<&Instance> {
        match &self.slots[slot as usize % SLOTS] {
            Slot::Live(i) => Some(i),
            _ => None,
        }
    }

    fn live_mut(&mut self, slot: u8) -> Option<&mut Instance> {
        match &mut self.slots[slot as usize % SLOTS] {
            Slot::Live(i) => Some(i),
            _ => None,
        }
    }

    /// The pointer a call on `slot` passes.
    fn pointer(&self, slot: u8) -> fmi2Component {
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

    fn phase(&self, slot: u8) -> Option<Phase> {
        self.live(slot).map(|i| i.phase)
    }

    /// A live instance for model exchange.
    fn is_me(&self, slot: u8) -> bool {
        self.live(slot).is_some_and(|i| i.me)
    }

    /// A live instance for co-simulation.
    fn is_cs(&self, slot: u8) -> bool {
        self.live(slot).is_some_and(|i| !i.me)
    }

    fn state(&self, state: u8) -> Option<&State> {
        self.states[state as usize % STATE_SLOTS].as_ref()
    }

    fn state_pointer(&self, state: u8) -> fmi2FMUstate {
        self.state(state).map_or(null_mut(), |s| s.s)
    }

    /// Runs `call` on `slot` and checks what every call must satisfy; `allowed` are the phases
    /// FMI 2.0 allows the function in, `valid` whether its arguments are all valid there.
    /// Returns the status.
    fn guarded(
        &mut self,
        slot: u8,
        function: &str,
        allowed: &[Phase],
        valid: bool,
        call: impl FnOnce(fmi2Component) -> fmi2Status,
    ) -> fmi2Status {
        let c = self.pointer(slot);
        let Some(instance) = self.live(slot) else {
            let before = message_count();
            let status = checked(function, call(c));
            assert_eq!(status, fmi2Error, "{function} on a null or freed instance");
            assert_eq!(message_count(), before, "{function} logged for no instance");
            return status;
        };
        let (phase, errors_logged) = (instance.phase, instance.errors_logged);
        let before = snapshot::<M>(c).expect("an instance outside the error state gives its state");
        let logged = message_count();
        let status = checked(function, call(c));
        let legal = allowed.contains(&phase);
        if !legal {
            assert_eq!(status, fmi2Error, "{function} in {phase:?}");
        }
        if legal && valid {
            assert_ne!(
                status, fmi2Error,
                "{function} with valid arguments in {phase:?}"
            );
        }
        let naming = errors_logged.then_some(Naming::Prefix);
        check_refusal(
            function,
            status,
            fmi2Error,
            legal,
            naming,
            logged,
            &before,
            || snapshot::<M>(c),
        );
        status
    }

    /// Runs one call and checks it.
    pub fn run(&mut self, op: &Op) {
        match op {
            Op::Instantiate {
                slot,
                logging_on,
                me,
            } => {
                self.free(*slot);
                self.names += 1;
                let name = format!("fuzz{}", self.names);
                let c = if *me {
                    crate::instantiate_me::<M>(&name, *logging_on)
                } else {
                    instantiate::<M>(&name, *logging_on)
                };
                self.slots[*slot as usize % SLOTS] = Slot::Live(Instance {
                    c,
                    phase: Instantiated,
                    me: *me,
                    errors_logged: true,
                    track: 0,
                });
            }
            Op::InstantiateBad(bad) => instantiate_bad::<M>(*bad),
            Op::Free { slot } => self.free(*slot),
            Op::SetDebugLogging {
                slot,
                on,
                categories,
            } => {
                let names: Vec<CString> = (0..CATEGORIES.len())
                    .filter(|i| categories & (1 << i) != 0)
                    .map(|i| CString::new(CATEGORIES[i]).expect("no NUL"))
                    .collect();
                let pointers: Vec<*const c_char> = names.iter().map(|n| n.as_ptr()).collect();
                let listed = |name: &str| names.iter().any(|n| n.to_str() == Ok(name));
                let valid = !listed("logBogus");
                let status = self.guarded(*slot, "fmi2SetDebugLogging", ANY, valid, |c| unsafe {
                    fmi2SetDebugLogging::<M>(c, (*on).into(), pointers.len(), pointers.as_ptr())
                });
                if !valid {
                    assert_eq!(status, fmi2Error, "an unknown category");
                }
                if status == fmi2OK
                    && (names.is_empty() || listed("logAll") || listed("logStatusError"))
                {
                    self.live_mut(*slot)
                        .expect("OK on a live instance")
                        .errors_logged = *on;
                }
            }
            Op::Setup {
                slot,
                tolerance,
                start,
                stop,
            } => {
                let valid = start.is_finite()
                    && tolerance.is_none_or(|t| (1e-13..=0.1).contains(&t))
                    && stop.is_none_or(|t| t.is_finite() && t >= *start);
                self.guarded(
                    *slot,
                    "fmi2SetupExperiment",
                    &[Instantiated],
                    valid,
                    |c| unsafe {
                        fmi2SetupExperiment::<M>(
                            c,
                            tolerance.is_some().into(),
                            tolerance.unwrap_or(f64::NAN),
                            *start,
                            stop.is_some().into(),
                            stop.unwrap_or(f64::NAN),
                        )
                    },
                );
            }
            Op::Enter { slot }
            | Op::Exit { slot }
            | Op::Terminate { slot }
            | Op::Reset { slot } => {
                type Call = unsafe fn(fmi2Component) -> fmi2Status;
                // (function, its phases, whether valid there, the phase it leads to). Exit is
                // valid only if the parameters are, which is the FMU's to say.
                let (function, call, allowed, valid, to): (&str, Call, &[Phase], bool, Phase) =
                    match op {
                        Op::Enter { .. } => (
                            "fmi2EnterInitializationMode",
                            fmi2EnterInitializationMode::<M>,
                            &[Instantiated],
                            true,
                            Initialization,
                        ),
                        Op::Exit { .. } => (
                            "fmi2ExitInitializationMode",
                            fmi2ExitInitializationMode::<M>,
                            &[Initialization],
                            false,
                            if self.is_me(*slot) {
                                EventMode
                            } else {
                                StepComplete
                            },
                        ),
                        Op::Terminate { .. } => (
                            "fmi2Terminate",
                            fmi2Terminate::<M>,
                            &[StepComplete, StepFailed, EventMode, ContinuousTime],
                            true,
                            Terminated,
                        ),
                        _ => ("fmi2Reset", fmi2Reset::<M>, ANY, true, Instantiated),
                    };
                let logged = message_count();
                let status = self.guarded(*slot, function, allowed, valid, |c| unsafe { call(c) });
                if matches!(op, Op::Exit { .. }) {
                    self.check_track(*slot, status, logged);
                }
                if status == fmi2OK && matches!(op, Op::Reset { .. }) {
                    self.live_mut(*slot).expect("OK on a live instance").track = 0;
                }
                self.transition(*slot, status, to);
            }
            Op::SetReal { slot, vrs, values } => {
                let n = vrs.len().min(values.len());
                let phase = self.phase(*slot);
                let valid =
                    phase.is_some_and(|p| (0..n).all(|i| real_accepted::<M>(vrs[i], values[i], p)));
                let status = self.guarded(*slot, "fmi2SetReal", SETTABLE, valid, |c| unsafe {
                    fmi2SetReal::<M>(c, vrs.as_ptr(), n, values.as_ptr())
                });
                if status == fmi2OK && phase != Some(Instantiated) {
                    self.read_back(*slot, &vrs[..n], &values[..n]);
                }
            }
            Op::SetInteger { slot, vrs, values } => {
                let n = vrs.len().min(values.len());
                let before_init = matches!(self.phase(*slot), Some(Instantiated | Initialization));
                let valid = before_init && (0..n).all(|i| integer_accepted::<M>(vrs[i], values[i]));
                self.guarded(*slot, "fmi2SetInteger", SETTABLE, valid, |c| unsafe {
                    fmi2SetInteger::<M>(c, vrs.as_ptr(), n, values.as_ptr())
                });
            }
            Op::SetBoolean { slot, vrs, values } => {
                let n = vrs.len().min(values.len());
                let status = self.guarded(*slot, "fmi2SetBoolean", SETTABLE, n == 0, |c| unsafe {
                    fmi2SetBoolean::<M>(c, vrs.as_ptr(), n, values.as_ptr())
                });
                assert!(
                    n == 0 || settable_boolean::<M>() || status == fmi2Error,
                    "there is no settable Boolean"
                );
            }
            Op::SetString { slot, vrs, file } => {
                let values = vec![track_file(*file).path.as_ptr(); vrs.len()];
                let before_init = matches!(self.phase(*slot), Some(Instantiated | Initialization));
                let strings = vrs.iter().all(|vr| is_type::<M>(*vr, Kind::String));
                let status = self.guarded(
                    *slot,
                    "fmi2SetString",
                    SETTABLE,
                    strings && (vrs.is_empty() || before_init),
                    |c| unsafe { fmi2SetString::<M>(c, vrs.as_ptr(), vrs.len(), values.as_ptr()) },
                );
                assert!(
                    strings || status == fmi2Error,
                    "fmi2SetString of {vrs:?} accepted a variable that is not a String"
                );
                if status == fmi2OK && !vrs.is_empty() {
                    self.live_mut(*slot).expect("OK on a live instance").track = *file;
                }
            }
            Op::Get { slot, kind, vrs } => self.get(*slot, *kind, vrs),
            Op::SetInputDerivatives {
                slot,
                vrs,
                orders,
                values,
            } => {
                let n = vrs.len().min(orders.len()).min(values.len());
                let me = self.is_me(*slot);
                let valid = !me
                    && (0..n)
                        .all(|i| is_input::<M>(vrs[i]) && orders[i] == 1 && values[i].is_finite());
                let status = self.guarded(
                    *slot,
                    "fmi2SetRealInputDerivatives",
                    SETTABLE,
                    valid,
                    |c| unsafe {
                        fmi2SetRealInputDerivatives::<M>(
                            c,
                            vrs.as_ptr(),
                            n,
                            orders.as_ptr(),
                            values.as_ptr(),
                        )
                    },
                );
                assert!(!me || status == fmi2Error, "co-simulation's, refused in ME");
            }
            Op::GetOutputDerivatives { slot, vrs, orders } => {
                let n = vrs.len().min(orders.len());
                let mut values = vec![f64::NAN; n];
                let status = self.guarded(
                    *slot,
                    "fmi2GetRealOutputDerivatives",
                    SIMULATED,
                    false,
                    |c| unsafe {
                        fmi2GetRealOutputDerivatives::<M>(
                            c,
                            vrs.as_ptr(),
                            n,
                            orders.as_ptr(),
                            values.as_mut_ptr(),
                        )
                    },
                );
                if status == fmi2OK {
                    assert!(
                        values.iter().all(|x| x.is_finite()),
                        "derivatives {values:?}"
                    );
                }
                assert!(
                    !self.is_me(*slot) || status == fmi2Error,
                    "co-simulation's, refused in ME"
                );
            }
            Op::DoStep { .. } if self.steps == MAX_STEPS => {}
            Op::DoStep { slot, at, h } => {
                if self.step(*slot, *at, *h) != fmi2Error {
                    self.steps += 1;
                }
            }
            Op::GetState {
                slot,
                state,
                in_place,
            } => {
                let k = *state as usize % STATE_SLOTS;
                if !in_place {
                    self.free_state(k);
                }
                let mut s = self.state_pointer(*state);
                let status = self.guarded(*slot, "fmi2GetFMUstate", ANY, true, |c| unsafe {
                    fmi2GetFMUstate::<M>(c, &mut s)
                });
                if let Some(i) = self.live(*slot).filter(|_| status == fmi2OK) {
                    let (phase, me, track) = (i.phase, i.me, i.track);
                    self.states[k] = Some(State {
                        s,
                        phase,
                        me,
                        track,
                    });
                }
            }
            Op::SetState { slot, state } => {
                let (s, phase, track) = (
                    self.state_pointer(*state),
                    self.state(*state).map(|s| s.phase),
                    self.state(*state).map_or(0, |s| s.track),
                );
                // A state goes back only to an instance of its interface.
                let same = self.state(*state).map(|s| s.me) == self.live(*slot).map(|i| i.me);
                let valid = phase.is_some() && same;
                let status = self.guarded(*slot, "fmi2SetFMUstate", ANY, valid, |c| unsafe {
                    fmi2SetFMUstate::<M>(c, s)
                });
                if let Some(phase) = phase {
                    if !same && self.live(*slot).is_some() {
                        assert_eq!(status, fmi2Error, "a state of the other interface");
                    }
                    if status == fmi2OK {
                        self.live_mut(*slot).expect("OK on a live instance").track = track;
                    }
                    self.transition(*slot, status, phase);
                } else {
                    assert_eq!(status, fmi2Error, "fmi2SetFMUstate(NULL)");
                }
            }
            Op::FreeState { slot, state } => {
                let k = *state as usize % STATE_SLOTS;
                let mut s = self.state_pointer(*state);
                let status = self.guarded(*slot, "fmi2FreeFMUstate", ANY, true, |c| unsafe {
                    fmi2FreeFMUstate::<M>(c, &mut s)
                });
                if status == fmi2OK {
                    assert!(s.is_null(), "fmi2FreeFMUstate sets the pointer to NULL");
                    self.states[k] = None;
                }
            }
            Op::RoundTrip {
                slot,
                state,
                into,
                corrupt,
            } => self.round_trip(*slot, *state, *into, *corrupt),
            Op::Status { slot, kind, of } => self.status(*slot, *kind, *of),
            Op::Unsupported { slot, directional } => {
                let status = if *directional {
                    let (mut dv, known) = (0.0, 0u32);
                    self.guarded(
                        *slot,
                        "fmi2GetDirectionalDerivative",
                        ANY,
                        false,
                        |c| unsafe {
                            fmi2GetDirectionalDerivative::<M>(
                                c, &known, 1, &known, 1, &1.0, &mut dv,
                            )
                        },
                    )
                } else {
                    self.guarded(*slot, "fmi2CancelStep", ANY, false, |c| unsafe {
                        fmi2CancelStep::<M>(c)
                    })
                };
                assert_eq!(status, fmi2Error, "unsupported functions are errors");
            }
            Op::Me { slot, call } => self.me(*slot, call),
        }
    }

    /// One model-exchange call. On a co-simulation instance each is an error: "illegal call
    /// sequence" where the phase does not allow it, a refusal naming both interfaces where it
    /// does.
    fn me(&mut self, slot: u8, call: &MeCall) {
        let cs = self.is_cs(slot);
        let status = match call {
            MeCall::EnterEventMode => {
                let status = self.guarded(
                    slot,
                    "fmi2EnterEventMode",
                    EVENT_OR_CONTINUOUS,
                    true,
                    |c| unsafe { fmi2EnterEventMode::<M>(c) },
                );
                self.transition(slot, status, EventMode);
                status
            }
            MeCall::Update => {
                let mut info = fmi2EventInfo {
                    newDiscreteStatesNeeded: 9,
                    terminateSimulation: 9,
                    nominalsOfContinuousStatesChanged: 9,
                    valuesOfContinuousStatesChanged: 9,
                    nextEventTimeDefined: 9,
                    nextEventTime: f64::NAN,
                };
                let status = self.guarded(slot, "fmi2NewDiscreteStates", EVENT, true, |c| unsafe {
                    fmi2NewDiscreteStates::<M>(c, &mut info)
                });
                if status == fmi2OK || status == fmi2Discard {
                    let flag = |b: fmi2Boolean| b == fmi2False || b == fmi2True;
                    assert!(
                        flag(info.newDiscreteStatesNeeded)
                            && flag(info.valuesOfContinuousStatesChanged)
                            && info.nominalsOfContinuousStatesChanged == fmi2False
                            && info.nextEventTimeDefined == fmi2False,
                        "{info:?}"
                    );
                    assert_eq!(
                        info.terminateSimulation == fmi2True,
                        status == fmi2Discard,
                        "terminateSimulation exactly with a discard: {info:?}"
                    );
                }
                status
            }
            MeCall::EnterContinuousTimeMode => {
                let status = self.guarded(
                    slot,
                    "fmi2EnterContinuousTimeMode",
                    EVENT,
                    true,
                    |c| unsafe { fmi2EnterContinuousTimeMode::<M>(c) },
                );
                self.transition(slot, status, ContinuousTime);
                status
            }
            MeCall::CompletedIntegratorStep => {
                let (mut enter, mut terminate) = (9, 9);
                let status = self.guarded(
                    slot,
                    "fmi2CompletedIntegratorStep",
                    CONTINUOUS,
                    true,
                    |c| unsafe {
                        fmi2CompletedIntegratorStep::<M>(c, fmi2True, &mut enter, &mut terminate)
                    },
                );
                if status == fmi2OK {
                    assert_eq!((enter, terminate), (fmi2False, fmi2False));
                }
                status
            }
            MeCall::SetTime(t) => self.guarded(
                slot,
                "fmi2SetTime",
                EVENT_OR_CONTINUOUS,
                t.is_finite(),
                |c| unsafe { fmi2SetTime::<M>(c, *t) },
            ),
            _ => {
                let at = (self.pointer(slot), self.is_me(slot), self.phase(slot));
                evaluate::<M, _>(call, at, &me_functions::<M>(), |f, a, v, call| {
                    self.guarded(slot, f, a, v, call)
                })
            }
        };
        if cs {
            assert_eq!(status, fmi2Error, "{call:?} on a co-simulation instance");
        }
    }

    /// After fmi2ExitInitializationMode in Initialization Mode (the messages from `logged`
    /// on): a bad track file set is refused, with a message naming its path.
    fn check_track(&self, slot: u8, status: fmi2Status, logged: usize) {
        let Some(i) = self.live(slot).filter(|i| i.phase == Initialization) else {
            return;
        };
        check_track_refused(i.track, status == fmi2Error, i.errors_logged, logged);
    }

    fn transition(&mut self, slot: u8, status: fmi2Status, to: Phase) {
        if status == fmi2OK {
            self.live_mut(slot).expect("OK on a live instance").phase = to;
        }
    }

    fn free(&mut self, slot: u8) {
        let k = slot as usize % SLOTS;
        let c = self.pointer(slot);
        // SAFETY: live, stale or null: the FMU must cope with each.
        unsafe { fmi2FreeInstance::<M>(c) };
        if !matches!(self.slots[k], Slot::Empty) {
            self.slots[k] = Slot::Freed(c);
        }
    }

    fn free_state(&mut self, k: usize) {
        if let Some(mut state) = self.states[k].take() {
            let c = self.any_instance();
            // SAFETY: a live state.
            assert_eq!(unsafe { fmi2FreeFMUstate::<M>(c, &mut state.s) }, fmi2OK);
        }
    }

    /// A live instance to free states through (one is made if there is none).
    fn any_instance(&mut self) -> fmi2Component {
        if let Some(c) = self.slots.iter().find_map(|s| match s {
            Slot::Live(i) => Some(i.c),
            _ => None,
        }) {
            return c;
        }
        self.run(&Op::Instantiate {
            slot: 0,
            logging_on: false,
            me: false,
        });
        self.pointer(0)
    }

    /// After a set in a readable phase, the values read back are those set (the last one, for
    /// a reference set twice).
    fn read_back(&mut self, slot: u8, vrs: &[u32], values: &[f64]) {
        let c = self.pointer(slot);
        let mut got = vec![f64::NAN; vrs.len()];
        // SAFETY: arrays of vrs.len() elements.
        let status = unsafe { fmi2GetReal::<M>(c, vrs.as_ptr(), vrs.len(), got.as_mut_ptr()) };
        assert_eq!(status, fmi2OK, "reading back what was set");
        for (i, vr) in vrs.iter().enumerate() {
            let last = vrs.iter().rposition(|v| v == vr).expect("present");
            assert_eq!(got[i].to_bits(), values[last].to_bits(), "{vr} read back");
        }
    }

    fn get(&mut self, slot: u8, kind: Kind, vrs: &[u32]) {
        let n = vrs.len();
        let typed = vrs.iter().all(|vr| is_type::<M>(*vr, kind));
        // In initialization mode the outputs need valid parameters, which is the FMU's to say.
        let phase = self.phase(slot);
        let valid = typed
            && phase.is_some_and(|p| SIMULATED.contains(&p) || EVENT_OR_CONTINUOUS.contains(&p));
        // In model exchange the importer sets the states: outputs may overflow there.
        let me = self.is_me(slot);
        let (function, status, ints): (&str, fmi2Status, Vec<i32>) = match kind {
            Kind::Real => {
                // After a discard (and a terminate that follows one) outputs that overflowed
                // are refused, saying so: such a refusal is the one error a valid read may get.
                let after_discard = phase.is_some_and(|p| matches!(p, StepFailed | Terminated));
                let logged = message_count();
                let mut v = vec![f64::NAN; n];
                let status = self.guarded(
                    slot,
                    "fmi2GetReal",
                    READABLE,
                    valid && !after_discard && !me,
                    |c| unsafe { fmi2GetReal::<M>(c, vrs.as_ptr(), n, v.as_mut_ptr()) },
                );
                if status == fmi2OK {
                    assert!(
                        v.iter().all(|x| x.is_finite()),
                        "fmi2GetReal {vrs:?} = {v:?}"
                    );
                } else if valid
                    && after_discard
                    && !me
                    && self.live(slot).is_some_and(|i| i.errors_logged)
                {
                    let why = messages_since(logged);
                    assert!(
                        why.iter()
                            .any(|m| m.text.contains("is not finite: the simulation overflowed")),
                        "fmi2GetReal with valid arguments after a discard: {why:?}"
                    );
                }
                ("fmi2GetReal", status, vec![])
            }
            Kind::Integer | Kind::Boolean => {
                let mut v = vec![i32::MIN; n];
                let status = if kind == Kind::Integer {
                    self.guarded(slot, "fmi2GetInteger", READABLE, valid, |c| unsafe {
                        fmi2GetInteger::<M>(c, vrs.as_ptr(), n, v.as_mut_ptr())
                    })
                } else {
                    self.guarded(slot, "fmi2GetBoolean", READABLE, valid, |c| unsafe {
                        fmi2GetBoolean::<M>(c, vrs.as_ptr(), n, v.as_mut_ptr())
                    })
                };
                ("fmi2GetInteger/Boolean", status, v)
            }
            Kind::String => {
                let mut v: Vec<fmi2String> = vec![null(); n];
                let status = self.guarded(slot, "fmi2GetString", READABLE, valid, |c| unsafe {
                    fmi2GetString::<M>(c, vrs.as_ptr(), n, v.as_mut_ptr())
                });
                if status == fmi2OK {
                    let track = self.live(slot).expect("OK on a live instance").track;
                    // SAFETY: the FMU's strings, valid until its next fmi2GetString.
                    unsafe { check_strings_read_back(&v, track) };
                }
                ("fmi2GetString", status, vec![])
            }
        };
        if status == fmi2OK {
            assert!(typed, "{function} of {vrs:?} accepted a wrong type");
            for (vr, x) in vrs.iter().zip(&ints) {
                assert!(
                    in_range::<M>(*vr, *x),
                    "{function}: {} = {x}",
                    M::interface().variables[*vr as usize].name
                );
            }
        }
    }

    fn step(&mut self, slot: u8, at: At, h: f64) -> fmi2Status {
        let c = self.pointer(slot);
        let now = self
            .live(slot)
            .and_then(|_| last_successful_time::<M>(c))
            .unwrap_or(0.0);
        let t = match at {
            At::Now => now,
            At::Off(dt) => now + dt,
        };
        let status = self.guarded(slot, "fmi2DoStep", &[StepComplete], false, |c| unsafe {
            fmi2DoStep::<M>(c, t, h, fmi2True)
        });
        let to = match status {
            fmi2OK => StepComplete,
            fmi2Discard => StepFailed,
            _ => return status,
        };
        self.live_mut(slot)
            .expect("a step on a live instance")
            .phase = to;
        // After a discard, outputs that overflowed are refused rather than read.
        let read = read_reals::<M>(c);
        assert!(
            read.is_some() || status == fmi2Discard,
            "the outputs after a step"
        );
        let reached = last_successful_time::<M>(c).expect("the time can be asked after a step");
        assert!(
            reached >= now && reached <= t + h,
            "stepped from {now} by {h}, reached {reached}"
        );
        status
    }

    fn round_trip(&mut self, slot: u8, state: u8, into: u8, corrupt: Option<u32>) {
        let Some(source) = self.state(state) else {
            return;
        };
        let (s, phase, me, track) = (source.s, source.phase, source.me, source.track);
        let Some(c) = self.live(slot).map(|i| i.c) else {
            return;
        };
        let mut blob = serialize::<M>(c, s);
        if let Some(at) = corrupt {
            let i = at as usize % blob.len();
            blob[i] ^= 1 << (at >> 29);
        }
        let k = into as usize % STATE_SLOTS;
        let mut target = self.state_pointer(into);
        let status = self.guarded(
            slot,
            "fmi2DeSerializeFMUstate",
            ANY,
            corrupt.is_none(),
            |c| unsafe {
                fmi2DeSerializeFMUstate::<M>(c, blob.as_ptr().cast(), blob.len(), &mut target)
            },
        );
        if corrupt.is_some() {
            assert_eq!(status, fmi2Error, "a corrupted byte is refused");
            return;
        }
        self.states[k] = Some(State {
            s: target,
            phase,
            me,
            track,
        });
        assert!(
            serialize::<M>(c, target) == blob,
            "a deserialized state serializes to the same bytes"
        );
    }

    fn status(&mut self, slot: u8, kind: u32, of: Kind) {
        let me = self.is_me(slot);
        let known = kind <= fmi2Terminated && !me;
        let status = match of {
            Kind::Real => {
                let mut t = f64::NAN;
                let status = self.guarded(
                    slot,
                    "fmi2GetRealStatus",
                    SIMULATED,
                    kind == fmi2LastSuccessfulTime && !me,
                    |c| unsafe { fmi2GetRealStatus::<M>(c, kind, &mut t) },
                );
                if status == fmi2OK {
                    assert!(
                        kind == fmi2LastSuccessfulTime && t.is_finite(),
                        "real status {kind}: {t}"
                    );
                }
                status
            }
            Kind::Boolean => {
                let mut b = -1;
                let status = self.guarded(
                    slot,
                    "fmi2GetBooleanStatus",
                    SIMULATED,
                    kind == fmi2Terminated && !me,
                    |c| unsafe { fmi2GetBooleanStatus::<M>(c, kind, &mut b) },
                );
                if status == fmi2OK {
                    assert!(
                        kind == fmi2Terminated && (b == fmi2False || b == fmi2True),
                        "boolean status {b}"
                    );
                }
                status
            }
            Kind::Integer => {
                let mut i = 0;
                self.guarded(slot, "fmi2GetIntegerStatus", SIMULATED, known, |c| unsafe {
                    fmi2GetIntegerStatus::<M>(c, kind, &mut i)
                })
            }
            Kind::String => {
                let mut s = null();
                self.guarded(slot, "fmi2GetStringStatus", SIMULATED, known, |c| unsafe {
                    fmi2GetStringStatus::<M>(c, kind, &mut s)
                })
            }
        };
        if !known && self.live(slot).is_some() {
            assert_eq!(
                status, fmi2Error,
                "unknown status kind {kind} (or model exchange)"
            );
        }
    }
}

impl<M: Model> Drop for Session<M> {
    fn drop(&mut self) {
        for k in 0..STATE_SLOTS {
            self.free_state(k);
        }
        for slot in 0..SLOTS as u8 {
            if self.live(slot).is_some() {
                self.free(slot);
            }
        }
    }
}

/// `fmi2Instantiate` of `M` with one bad argument gives NULL.
fn instantiate_bad<M: Model>(bad: BadInstantiate) {
    let callbacks = crate::callbacks();
    let guid = CString::new(guid::<M>()).expect("no NUL");
    let (mut name, mut kind, mut guid_p, mut cb) = (
        c"bad".as_ptr(),
        fmi2CoSimulation,
        guid.as_ptr(),
        &raw const callbacks,
    );
    match bad {
        // (Model exchange, fmuType 0, is a valid instance now: 2 is no FMI 2.0 interface.)
        BadInstantiate::UnknownType => kind = 2,
        BadInstantiate::WrongGuid => guid_p = c"{00000000-0000-0000-0000-000000000000}".as_ptr(),
        BadInstantiate::EmptyName => name = c"".as_ptr(),
        BadInstantiate::NullName => name = null(),
        BadInstantiate::NullGuid => guid_p = null(),
        BadInstantiate::NullCallbacks => cb = null(),
    }
    // SAFETY: every pointer is null or valid for the call.
    let c = unsafe { fmi2Instantiate::<M>(name, kind, guid_p, null(), cb, fmi2False, fmi2True) };
    assert!(c.is_null(), "fmi2Instantiate with {bad:?} gave an instance");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decode_reads_what_encode_writes() {
        for seed in crate::seeds::call_sequences()
            .into_iter()
            .chain(crate::seeds::vehicle_sequences())
        {
            let bytes = encode(&seed.1);
            // Debug, not PartialEq: NaN arguments are equal there.
            assert_eq!(
                format!("{:?}", decode(&bytes)),
                format!("{:?}", seed.1),
                "{}",
                seed.0
            );
        }
    }
}
