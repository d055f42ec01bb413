//! What the fuzz targets share: instances of a model `M` driven through the glue's `fmi2*`
//! functions (and `fmi3*`, [`fmi3`]) in this process, a logger that keeps every message, and
//! the checks every call must pass. The glue's functions are generic over the model; an FMU
//! crate's exported symbols only forward to them for its one model (`export_fmi2!`,
//! `export_fmi3!`), so calling `raildrive_core::glue::exports::fmi2DoStep::<M>` runs the code
//! the shipped binary of `M` has, built with the sanitizer, and one fuzz binary holds both
//! FMUs (two FMU crates could not be linked into one: each exports every `fmi2*` name).
//!
//! A panic inside the FMU aborts the fuzzer even where the FMU catches it at its boundary:
//! libfuzzer-sys installs a panic hook that aborts. So a caught panic, which an importer only
//! sees as `fmi2Error` and an "internal error" message, is a finding here too.
//!
//! [`Input`] is the call-sequence target's first byte (version and FMU), [`ops`] its input
//! format and oracle for FMI 2.0, [`ops3`] for FMI 3.0; [`tracks`] the track files its String
//! sets choose from; [`seeds`] the seed corpus of both targets.

#![feature(c_variadic)] // the importer's logger is a C variadic function
// The C API's constants, matched by name.
#![allow(non_upper_case_globals)]
// The instances and states passed on are opaque handles the glue looks up in its registries
// (a null, stale or foreign one is refused: the oracles pass such on purpose), not pointers
// it dereferences unchecked.
#![allow(clippy::not_unsafe_ptr_arg_deref)]

pub mod fmi3;
pub mod me;
pub mod ops;
pub mod ops3;
pub mod seeds;
pub mod tracks;

use fmu_interface::FmiType;
use raildrive_core::boundary::Model;
use raildrive_core::glue::exports::*;
use raildrive_core::glue::types::*;
use std::cell::RefCell;
use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};

/// RailDrive's model.
pub use raildrive_core::model::Drive;
/// RailVehicle's model.
pub use raildrive_core::vehicle::Vehicle;

/// The 128-bit FNV-1a hash of the serialized state's header (the interface crate's).
pub use fmu_interface::fnv::fnv1a_128;

/// A call-sequence input: its first byte chooses the version and the FMU, the rest is the
/// calls (`ops::decode`, `ops3::decode`).
#[derive(Clone, Copy, Debug)]
pub struct Input<'a> {
    /// FMI 3.0 (bit 7 of the first byte), else FMI 2.0.
    pub fmi3: bool,
    /// RailVehicle (bit 6), else RailDrive.
    pub vehicle: bool,
    pub calls: &'a [u8],
}

impl<'a> Input<'a> {
    pub const FMI3: u8 = 0x80;
    pub const VEHICLE: u8 = 0x40;

    /// `None` for the empty input.
    pub fn parse(data: &'a [u8]) -> Option<Input<'a>> {
        let (&first, calls) = data.split_first()?;
        Some(Input {
            fmi3: first & Self::FMI3 != 0,
            vehicle: first & Self::VEHICLE != 0,
            calls,
        })
    }

    /// The first byte of an input of this version and FMU.
    pub fn header(fmi3: bool, vehicle: bool) -> u8 {
        (if fmi3 { Self::FMI3 } else { 0 }) | (if vehicle { Self::VEHICLE } else { 0 })
    }
}

/// One message of the FMU's logger.
#[derive(Clone, Debug)]
pub struct Message {
    pub instance: String,
    pub status: fmi2Status,
    pub category: String,
    pub text: String,
}

thread_local! {
    static MESSAGES: RefCell<Vec<Message>> = const { RefCell::new(Vec::new()) };
}

/// Every message logged since the last call, in order.
pub fn take_messages() -> Vec<Message> {
    MESSAGES.with_borrow_mut(std::mem::take)
}

/// The number of messages logged since the last [`take_messages`].
pub fn message_count() -> usize {
    MESSAGES.with_borrow(Vec::len)
}

/// The messages from position `from` on.
pub fn messages_since(from: usize) -> Vec<Message> {
    MESSAGES.with_borrow(|m| m[from.min(m.len())..].to_vec())
}

/// The importer's logger: keeps the message. The FMU escapes `%`, so the message needs no
/// formatting; its strings must be valid (a null one is a finding).
unsafe extern "C" fn keep(
    _environment: fmi2ComponentEnvironment,
    instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
    _args: ...
) {
    let text = |p: fmi2String, what: &str| {
        assert!(!p.is_null(), "the logger got a null {what}");
        // SAFETY: non-null, and the FMU passes NUL-terminated strings.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    };
    let m = Message {
        instance: text(instance, "instance name"),
        status,
        category: text(category, "category"),
        text: text(message, "message"),
    };
    keep_message(m);
}

/// Keeps one message of either version's logger.
pub(crate) fn keep_message(m: Message) {
    MESSAGES.with_borrow_mut(|all| all.push(m));
}

/// The value reference of `M`'s variable `name`.
pub fn vr<M: Model>(name: &str) -> u32 {
    M::interface()
        .by_name(name)
        .expect("a variable of the FMU")
        .0
}

pub fn callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: Some(keep),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    }
}

/// A new co-simulation instance of `M` named `name`, whose messages this crate keeps.
pub fn instantiate<M: Model>(name: &str, logging_on: bool) -> fmi2Component {
    instantiate_for::<M>(fmi2CoSimulation, name, logging_on)
}

/// A new model-exchange instance of `M` named `name`, whose messages this crate keeps.
pub fn instantiate_me<M: Model>(name: &str, logging_on: bool) -> fmi2Component {
    instantiate_for::<M>(fmi2ModelExchange, name, logging_on)
}

/// A new instance of `M` for the interface `kind`: valid arguments, so it must succeed.
fn instantiate_for<M: Model>(kind: fmi2Type, name: &str, logging_on: bool) -> fmi2Component {
    let name = CString::new(name).expect("no NUL in the name");
    let guid = CString::new(guid::<M>()).expect("no NUL in the GUID");
    let callbacks = callbacks();
    // SAFETY: valid strings and callbacks for the duration of the call (the FMU copies them).
    let c = unsafe {
        fmi2Instantiate::<M>(
            name.as_ptr(),
            kind,
            guid.as_ptr(),
            null(),
            &callbacks,
            fmi2False,
            logging_on.into(),
        )
    };
    assert!(!c.is_null(), "fmi2Instantiate with valid arguments failed");
    c
}

/// The GUID of `M`'s FMI 2.0 model description.
pub fn guid<M: Model>() -> &'static str {
    raildrive_core::glue::guid::<M>()
}

/// Checks that `status` is one FMI 2.0 allows a co-simulation function to return here:
/// fmi2Pending never (fmi2DoStep is synchronous), fmi2Fatal never (instances share nothing,
/// README "Behaviour at the interface").
pub fn checked(function: &str, status: fmi2Status) -> fmi2Status {
    assert!(
        matches!(status, fmi2OK | fmi2Warning | fmi2Discard | fmi2Error),
        "{function} returned status {status}"
    );
    status
}

/// How a version's error messages name the function: FMI 2.0's start with "{function}: ",
/// FMI 3.0's carry ": {function}: " after the instance name.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Naming {
    Prefix,
    AfterInstance,
}

/// What both call-sequence oracles check of a call on a live instance that returned `error`
/// (`status`, of either version): the messages since message `logged` include an error that
/// names the function (`naming`; `None`: the importer switched error messages off), one of
/// them reporting an illegal call sequence if the call was not `legal` in its phase; and the
/// instance's FMU state, `snapshot()` after the call, is `before`, byte for byte.
#[allow(clippy::too_many_arguments)]
pub fn check_refusal<S>(
    function: &str,
    status: S,
    error: S,
    legal: bool,
    naming: Option<Naming>,
    logged: usize,
    before: &[u8],
    snapshot: impl FnOnce() -> Option<Vec<u8>>,
) where
    S: Copy + PartialEq + std::fmt::Debug,
    fmi2Status: PartialEq<S>,
{
    if status != error {
        return;
    }
    if let Some(naming) = naming {
        let new = messages_since(logged);
        let names = |m: &Message| match naming {
            Naming::Prefix => m.text.starts_with(&format!("{function}: ")),
            Naming::AfterInstance => m.text.contains(&format!(": {function}: ")),
        };
        assert!(
            new.iter().any(|m| m.status == error && names(m)),
            "{function} returned {error:?} (an error) with no message: {new:?}"
        );
        if !legal {
            assert!(new.iter().any(|m| m.text.contains("illegal call sequence")));
        }
    }
    let after = snapshot().expect("a refused call leaves the error state alone");
    assert!(
        before == after.as_slice(),
        "{function} returned {error:?} (an error) but changed the instance"
    );
}

/// What both versions check of a String read with OK (`values`, C strings): each is the path
/// of the prepared track file `track` ([`tracks::track_file`]), the one the String parameter
/// was set to last (RailVehicle's `track` is the only String variable of either model).
///
/// # Safety
/// Each value is a NUL-terminated string.
pub unsafe fn check_strings_read_back(values: &[*const std::ffi::c_char], track: u8) {
    let expected = &tracks::track_file(track).path;
    for p in values {
        assert!(!p.is_null(), "a String read with OK is a null pointer");
        // SAFETY: as the caller vouches.
        let got = unsafe { CStr::from_ptr(*p) };
        assert_eq!(got, expected.as_c_str(), "the String read back");
    }
}

/// What both versions check of leaving Initialization Mode with the prepared track file
/// `track`: a bad one is `refused`, and (with error messages on) a message logged since
/// message `logged` that is about a track file names its path. (A refusal may be for
/// something checked before the file is read, another parameter or their proportions; its
/// message then says nothing of the track.)
pub fn check_track_refused(track: u8, refused: bool, errors_logged: bool, logged: usize) {
    let file = tracks::track_file(track);
    if file.valid {
        return;
    }
    assert!(refused, "the track file {} was accepted", file.name);
    let path = file.path.to_str().expect("a UTF-8 path");
    if errors_logged {
        let said = messages_since(logged);
        assert!(
            said.iter()
                .filter(|m| m.text.contains("track file"))
                .all(|m| m.text.contains(path)),
            "the refusal of track file {} names another: {said:?}",
            file.name
        );
    }
}

/// The value references of all of `M`'s Real variables.
pub fn real_references<M: Model>() -> Vec<u32> {
    let variables = M::interface().variables;
    (0..variables.len() as u32)
        .filter(|&vr| variables[vr as usize].fmi_type() == FmiType::Real)
        .collect()
}

/// Every Real variable of `c`, if it can be read now; when the read is OK, every value must be
/// finite.
pub fn read_reals<M: Model>(c: fmi2Component) -> Option<Vec<f64>> {
    let vrs = real_references::<M>();
    let mut values = vec![f64::NAN; vrs.len()];
    // SAFETY: arrays of vrs.len() elements.
    let status = unsafe { fmi2GetReal::<M>(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
    if checked("fmi2GetReal", status) != fmi2OK {
        return None;
    }
    for (vr, x) in vrs.iter().zip(&values) {
        let name = M::interface().variables[*vr as usize].name;
        assert!(x.is_finite(), "fmi2GetReal returned OK with {name} = {x}");
    }
    Some(values)
}

/// `fmi2LastSuccessfulTime`, if it can be asked now; finite when the call is OK.
pub fn last_successful_time<M: Model>(c: fmi2Component) -> Option<f64> {
    let mut t = f64::NAN;
    // SAFETY: an output slot.
    let status = unsafe { fmi2GetRealStatus::<M>(c, fmi2LastSuccessfulTime, &mut t) };
    (checked("fmi2GetRealStatus", status) == fmi2OK).then(|| {
        assert!(t.is_finite(), "fmi2LastSuccessfulTime = {t}");
        t
    })
}

/// The serialized form of `state` (through `c`); serializing a live state must succeed.
pub fn serialize<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> Vec<u8> {
    let mut size = 0;
    // SAFETY: a live state and an output slot.
    let status = unsafe { fmi2SerializedFMUstateSize::<M>(c, state, &mut size) };
    assert_eq!(status, fmi2OK, "fmi2SerializedFMUstateSize of a live state");
    let mut blob = vec![0u8; size];
    // SAFETY: a buffer of `size` bytes.
    let status = unsafe { fmi2SerializeFMUstate::<M>(c, state, blob.as_mut_ptr().cast(), size) };
    assert_eq!(status, fmi2OK, "fmi2SerializeFMUstate of a live state");
    blob
}

/// Everything `c` simulates, serialized: what a refused call must leave unchanged. `None` in
/// a phase where no FMU state can be taken.
pub fn snapshot<M: Model>(c: fmi2Component) -> Option<Vec<u8>> {
    let mut state: fmi2FMUstate = null_mut();
    // SAFETY: an output slot holding NULL (a new state).
    if unsafe { fmi2GetFMUstate::<M>(c, &mut state) } != fmi2OK {
        return None;
    }
    let blob = serialize::<M>(c, state);
    // SAFETY: the state just taken.
    let status = unsafe { fmi2FreeFMUstate::<M>(c, &mut state) };
    assert_eq!(status, fmi2OK, "fmi2FreeFMUstate of a live state");
    Some(blob)
}

/// The serialized-state header of `M`'s binary (magic, format version, interface hash): the
/// first 28 bytes of any blob it writes.
pub fn header_prefix<M: Model>() -> Vec<u8> {
    let c = instantiate::<M>("header", false);
    let blob = snapshot::<M>(c).expect("a new instance gives its state");
    // SAFETY: the instance just made.
    unsafe { fmi2FreeInstance::<M>(c) };
    blob[..28].to_vec()
}

/// `payload` in a frame this binary accepts (length and checksum right), so that the fuzzer's
/// bytes reach the payload decoder and the state checks instead of the header checks.
pub fn framed(prefix: &[u8], payload: &[u8]) -> Vec<u8> {
    let mut blob = prefix.to_vec();
    blob.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    blob.extend_from_slice(&fnv1a_128(payload).to_le_bytes());
    blob.extend_from_slice(payload);
    blob
}

/// Header length of a serialized state (prefix, payload length, checksum).
pub const HEADER_LEN: usize = 52;
