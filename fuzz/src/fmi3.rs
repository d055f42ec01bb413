//! The FMI 3.0 side of the fuzz targets: instances made through the exported `fmi3*`
//! functions in this process, a logger that keeps their messages with FMI 2.0's (in
//! [`crate::take_messages`]), an intermediate-update callback that reads an output and may
//! ask for an early return, and the checks every call must pass.

use crate::Message;
use fmu_interface::fmi3::time_value_reference;
use fmu_interface::{Causality, FmiType};
use raildrive_core::boundary::Model;
use raildrive_core::glue::fmi3::exports::*;
use raildrive_core::glue::fmi3::instantiation_token;
use raildrive_core::glue::fmi3::types::*;
use std::ffi::{CStr, CString, c_char, c_void};
use std::ptr::{null, null_mut};

/// The importer's logger: keeps the message (its text starts with the instance's name).
unsafe extern "C" fn keep(
    _environment: *mut c_void,
    status: fmi3Status,
    category: *const c_char,
    message: *const c_char,
) {
    let text = |p: *const c_char, what: &str| {
        assert!(!p.is_null(), "the logger got a null {what}");
        // SAFETY: non-null, and the FMU passes NUL-terminated strings.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    };
    crate::keep_message(Message {
        instance: String::new(),
        status,
        category: text(category, "category"),
        text: text(message, "message"),
    });
}

/// What the intermediate-update callback of an instance knows: the instance (set once it is
/// made) and whether it asks for an early return at every update.
pub struct Updates {
    pub instance: fmi3Instance,
    pub ask: bool,
    /// Updates seen.
    pub seen: usize,
}

/// Reads `M`'s first Real output from inside the callback (FMI 3.0 allows fmi3GetXXX there)
/// and, if asked to, requests an early return at the update's time.
unsafe extern "C" fn update<M: Model>(
    environment: *mut c_void,
    time: f64,
    _set_requested: bool,
    get_allowed: bool,
    _step_finished: bool,
    can_return_early: bool,
    early_return_requested: *mut bool,
    early_return_time: *mut f64,
) {
    // SAFETY: the environment is the instance's `Updates`, boxed by the session.
    let u = unsafe { &mut *environment.cast::<Updates>() };
    u.seen += 1;
    assert!(time.is_finite(), "an intermediate update at t = {time}");
    assert!(
        get_allowed,
        "fmi3GetXXX is allowed at every update of this FMU"
    );
    let mut m12 = f64::NAN;
    let vr = first_output::<M>();
    // SAFETY: re-entering the FMU for a read, as FMI 3.0 allows; then the FMU's output slots.
    unsafe {
        let status = fmi3GetFloat64::<M>(u.instance, &vr, 1, &mut m12, 1);
        assert_eq!(
            status, fmi3OK,
            "fmi3GetFloat64 in the intermediate-update callback"
        );
        assert!(
            m12.is_finite(),
            "output {vr} = {m12} in the intermediate-update callback"
        );
        if u.ask && can_return_early {
            *early_return_requested = true;
            *early_return_time = time;
        }
    }
}

/// The value reference of `M`'s first Real output.
fn first_output<M: Model>() -> u32 {
    M::interface()
        .of(Causality::Output)
        .find(|(_, v)| v.fmi_type() == FmiType::Real)
        .expect("a Real output")
        .0
}

/// How an instance is made.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Flags {
    pub logging_on: bool,
    pub event_mode: bool,
    pub early_return: bool,
    pub callback: bool,
    /// For model exchange (fmi3InstantiateModelExchange; the other flags are then unused).
    pub model_exchange: bool,
}

/// A new instance named `name`, whose messages this crate keeps; `updates` is its
/// callback's environment. Valid arguments: it must succeed.
pub fn instantiate<M: Model>(name: &str, flags: Flags, updates: *mut Updates) -> fmi3Instance {
    let name = CString::new(name).expect("no NUL");
    let token = CString::new(instantiation_token::<M>()).expect("no NUL");
    if flags.model_exchange {
        // SAFETY: valid strings, callback and environment.
        let c = unsafe {
            fmi3InstantiateModelExchange::<M>(
                name.as_ptr(),
                token.as_ptr(),
                null(),
                false,
                flags.logging_on,
                updates.cast(),
                Some(keep),
            )
        };
        assert!(
            !c.is_null(),
            "fmi3InstantiateModelExchange with valid arguments failed"
        );
        return c;
    }
    // SAFETY: valid strings, callbacks and environment.
    let c = unsafe {
        fmi3InstantiateCoSimulation::<M>(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            false,
            flags.logging_on,
            flags.event_mode,
            flags.early_return,
            null(),
            0,
            updates.cast(),
            Some(keep),
            if flags.callback {
                Some(update::<M>)
            } else {
                None
            },
        )
    };
    assert!(
        !c.is_null(),
        "fmi3InstantiateCoSimulation with valid arguments failed"
    );
    c
}

/// Checks that `status` is one FMI 3.0 allows a co-simulation function to return here:
/// fmi3Fatal never (instances share nothing).
pub fn checked(function: &str, status: fmi3Status) -> fmi3Status {
    assert!(
        matches!(status, fmi3OK | fmi3Warning | fmi3Discard | fmi3Error),
        "{function} returned status {status}"
    );
    status
}

/// The serialized form of `state`; serializing a live state must succeed.
pub fn serialize<M: Model>(c: fmi3Instance, state: fmi3FMUState) -> Vec<u8> {
    let mut size = 0;
    // SAFETY: a live state and an output slot, then a buffer of `size` bytes.
    unsafe {
        let status = fmi3SerializedFMUStateSize::<M>(c, state, &mut size);
        assert_eq!(status, fmi3OK, "fmi3SerializedFMUStateSize of a live state");
        let mut blob = vec![0u8; size];
        let status = fmi3SerializeFMUState::<M>(c, state, blob.as_mut_ptr(), size);
        assert_eq!(status, fmi3OK, "fmi3SerializeFMUState of a live state");
        blob
    }
}

/// Everything `c` simulates, serialized; `None` where no FMU state can be taken.
pub fn snapshot<M: Model>(c: fmi3Instance) -> Option<Vec<u8>> {
    let mut state: fmi3FMUState = null_mut();
    // SAFETY: an output slot holding NULL.
    if unsafe { fmi3GetFMUState::<M>(c, &mut state) } != fmi3OK {
        return None;
    }
    let blob = serialize::<M>(c, state);
    // SAFETY: the state just taken.
    assert_eq!(unsafe { fmi3FreeFMUState::<M>(c, &mut state) }, fmi3OK);
    Some(blob)
}

/// Every Float64 variable of `c`, if it can be read now; when the read is OK, every value
/// must be finite.
pub fn read_floats<M: Model>(c: fmi3Instance) -> Option<Vec<f64>> {
    let vrs = crate::real_references::<M>();
    let mut values = vec![f64::NAN; vrs.len()];
    // SAFETY: arrays of vrs.len() elements.
    let status = unsafe {
        fmi3GetFloat64::<M>(
            c,
            vrs.as_ptr(),
            vrs.len(),
            values.as_mut_ptr(),
            values.len(),
        )
    };
    if checked("fmi3GetFloat64", status) != fmi3OK {
        return None;
    }
    for (vr, x) in vrs.iter().zip(&values) {
        let name = M::interface().variables[*vr as usize].name;
        assert!(
            x.is_finite(),
            "fmi3GetFloat64 returned OK with {name} = {x}"
        );
    }
    Some(values)
}

/// The instance's time (the independent variable), if it can be read now.
pub fn time<M: Model>(c: fmi3Instance) -> Option<f64> {
    let (vr, mut t) = (time_value_reference(M::interface()), f64::NAN);
    // SAFETY: one reference, one value.
    let status = unsafe { fmi3GetFloat64::<M>(c, &vr, 1, &mut t, 1) };
    (checked("fmi3GetFloat64", status) == fmi3OK).then(|| {
        assert!(t.is_finite(), "time = {t}");
        t
    })
}

/// The serialized-state header of this binary's FMI 3.0 states (as
/// [`crate::header_prefix`] for FMI 2.0: tagged with the instantiation token).
pub fn header_prefix<M: Model>() -> Vec<u8> {
    let c = instantiate::<M>("header3", Flags::default(), null_mut());
    let blob = snapshot::<M>(c).expect("a new instance gives its state");
    // SAFETY: the instance just made.
    unsafe { fmi3FreeInstance::<M>(c) };
    blob[..28].to_vec()
}
