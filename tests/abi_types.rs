//! The exported functions and C types against the FMI 2.0 headers, as `fmi-sys` renders them
//! with bindgen: a signature that differs from the standard's fails to compile.

use fmi_sys::fmi2 as sys;
use raildrive::fmi::{self, types};
use std::mem::{align_of, offset_of, size_of};

const _: sys::fmi2GetTypesPlatformTYPE = Some(fmi::fmi2GetTypesPlatform);
const _: sys::fmi2GetVersionTYPE = Some(fmi::fmi2GetVersion);
const _: sys::fmi2SetDebugLoggingTYPE = Some(fmi::fmi2SetDebugLogging);
const _: sys::fmi2FreeInstanceTYPE = Some(fmi::fmi2FreeInstance);
const _: sys::fmi2SetupExperimentTYPE = Some(fmi::fmi2SetupExperiment);
const _: sys::fmi2EnterInitializationModeTYPE = Some(fmi::fmi2EnterInitializationMode);
const _: sys::fmi2ExitInitializationModeTYPE = Some(fmi::fmi2ExitInitializationMode);
const _: sys::fmi2TerminateTYPE = Some(fmi::fmi2Terminate);
const _: sys::fmi2ResetTYPE = Some(fmi::fmi2Reset);
const _: sys::fmi2GetRealTYPE = Some(fmi::fmi2GetReal);
const _: sys::fmi2GetIntegerTYPE = Some(fmi::fmi2GetInteger);
const _: sys::fmi2GetBooleanTYPE = Some(fmi::fmi2GetBoolean);
const _: sys::fmi2GetStringTYPE = Some(fmi::fmi2GetString);
const _: sys::fmi2SetRealTYPE = Some(fmi::fmi2SetReal);
const _: sys::fmi2SetIntegerTYPE = Some(fmi::fmi2SetInteger);
const _: sys::fmi2SetBooleanTYPE = Some(fmi::fmi2SetBoolean);
const _: sys::fmi2SetStringTYPE = Some(fmi::fmi2SetString);
const _: sys::fmi2GetFMUstateTYPE = Some(fmi::fmi2GetFMUstate);
const _: sys::fmi2SetFMUstateTYPE = Some(fmi::fmi2SetFMUstate);
const _: sys::fmi2FreeFMUstateTYPE = Some(fmi::fmi2FreeFMUstate);
const _: sys::fmi2SerializedFMUstateSizeTYPE = Some(fmi::fmi2SerializedFMUstateSize);
const _: sys::fmi2SerializeFMUstateTYPE = Some(fmi::fmi2SerializeFMUstate);
const _: sys::fmi2DeSerializeFMUstateTYPE = Some(fmi::fmi2DeSerializeFMUstate);
const _: sys::fmi2GetDirectionalDerivativeTYPE = Some(fmi::fmi2GetDirectionalDerivative);
const _: sys::fmi2SetRealInputDerivativesTYPE = Some(fmi::fmi2SetRealInputDerivatives);
const _: sys::fmi2GetRealOutputDerivativesTYPE = Some(fmi::fmi2GetRealOutputDerivatives);
const _: sys::fmi2DoStepTYPE = Some(fmi::fmi2DoStep);
const _: sys::fmi2CancelStepTYPE = Some(fmi::fmi2CancelStep);
const _: sys::fmi2GetStatusTYPE = Some(fmi::fmi2GetStatus);
const _: sys::fmi2GetRealStatusTYPE = Some(fmi::fmi2GetRealStatus);
const _: sys::fmi2GetIntegerStatusTYPE = Some(fmi::fmi2GetIntegerStatus);
const _: sys::fmi2GetBooleanStatusTYPE = Some(fmi::fmi2GetBooleanStatus);
const _: sys::fmi2GetStringStatusTYPE = Some(fmi::fmi2GetStringStatus);
// Model exchange.
const _: sys::fmi2EnterEventModeTYPE = Some(fmi::fmi2EnterEventMode);
const _: sys::fmi2EnterContinuousTimeModeTYPE = Some(fmi::fmi2EnterContinuousTimeMode);
const _: sys::fmi2CompletedIntegratorStepTYPE = Some(fmi::fmi2CompletedIntegratorStep);
const _: sys::fmi2SetTimeTYPE = Some(fmi::fmi2SetTime);
const _: sys::fmi2SetContinuousStatesTYPE = Some(fmi::fmi2SetContinuousStates);
const _: sys::fmi2GetDerivativesTYPE = Some(fmi::fmi2GetDerivatives);
const _: sys::fmi2GetEventIndicatorsTYPE = Some(fmi::fmi2GetEventIndicators);
const _: sys::fmi2GetContinuousStatesTYPE = Some(fmi::fmi2GetContinuousStates);
const _: sys::fmi2GetNominalsOfContinuousStatesTYPE = Some(fmi::fmi2GetNominalsOfContinuousStates);
// fmi2NewDiscreteStates takes the event info struct, checked as the callbacks are below.
const _: unsafe extern "C" fn(sys::fmi2Component, *mut types::fmi2EventInfo) -> sys::fmi2Status =
    fmi::fmi2NewDiscreteStates;

/// Compiles only if the two event info structs have the same fields with the same types.
const fn _same_event_info_fields(e: types::fmi2EventInfo) -> sys::fmi2EventInfo {
    sys::fmi2EventInfo {
        newDiscreteStatesNeeded: e.newDiscreteStatesNeeded,
        terminateSimulation: e.terminateSimulation,
        nominalsOfContinuousStatesChanged: e.nominalsOfContinuousStatesChanged,
        valuesOfContinuousStatesChanged: e.valuesOfContinuousStatesChanged,
        nextEventTimeDefined: e.nextEventTimeDefined,
        nextEventTime: e.nextEventTime,
    }
}

const _: () = {
    type A = types::fmi2EventInfo;
    type B = sys::fmi2EventInfo;
    assert!(size_of::<A>() == size_of::<B>() && align_of::<A>() == align_of::<B>());
    assert!(offset_of!(A, nextEventTime) == offset_of!(B, nextEventTime));
    assert!(
        offset_of!(A, valuesOfContinuousStatesChanged)
            == offset_of!(B, valuesOfContinuousStatesChanged)
    );
};

// fmi2Instantiate takes the callbacks struct, a distinct Rust type in each crate: its
// signature is checked with the crate's own struct, and the struct field by field below.
const _: unsafe extern "C" fn(
    sys::fmi2String,
    sys::fmi2Type,
    sys::fmi2String,
    sys::fmi2String,
    *const types::fmi2CallbackFunctions,
    sys::fmi2Boolean,
    sys::fmi2Boolean,
) -> sys::fmi2Component = fmi::fmi2Instantiate;

/// Compiles only if the two structs have the same fields with the same types.
const fn _same_callback_fields(c: types::fmi2CallbackFunctions) -> sys::fmi2CallbackFunctions {
    sys::fmi2CallbackFunctions {
        logger: c.logger,
        allocateMemory: c.allocateMemory,
        freeMemory: c.freeMemory,
        stepFinished: c.stepFinished,
        componentEnvironment: c.componentEnvironment,
    }
}

macro_rules! same_layout {
    ($($field:ident),*) => {
        const _: () = {
            type A = types::fmi2CallbackFunctions;
            type B = sys::fmi2CallbackFunctions;
            assert!(size_of::<A>() == size_of::<B>() && align_of::<A>() == align_of::<B>());
            $(assert!(offset_of!(A, $field) == offset_of!(B, $field));)*
        };
    };
}
same_layout!(
    logger,
    allocateMemory,
    freeMemory,
    stepFinished,
    componentEnvironment
);

#[test]
fn enumeration_constants_are_the_standard_values() {
    assert_eq!(
        [
            types::fmi2OK,
            types::fmi2Warning,
            types::fmi2Discard,
            types::fmi2Error,
            types::fmi2Fatal,
            types::fmi2Pending
        ],
        [
            sys::fmi2Status_fmi2OK,
            sys::fmi2Status_fmi2Warning,
            sys::fmi2Status_fmi2Discard,
            sys::fmi2Status_fmi2Error,
            sys::fmi2Status_fmi2Fatal,
            sys::fmi2Status_fmi2Pending
        ]
    );
    assert_eq!(
        [types::fmi2ModelExchange, types::fmi2CoSimulation],
        [
            sys::fmi2Type_fmi2ModelExchange,
            sys::fmi2Type_fmi2CoSimulation
        ]
    );
    assert_eq!(
        [
            types::fmi2DoStepStatus,
            types::fmi2PendingStatus,
            types::fmi2LastSuccessfulTime,
            types::fmi2Terminated
        ],
        [
            sys::fmi2StatusKind_fmi2DoStepStatus,
            sys::fmi2StatusKind_fmi2PendingStatus,
            sys::fmi2StatusKind_fmi2LastSuccessfulTime,
            sys::fmi2StatusKind_fmi2Terminated
        ]
    );
    assert_eq!(
        [types::fmi2True as u32, types::fmi2False as u32],
        [sys::fmi2True, sys::fmi2False]
    );
}

#[test]
fn version_and_platform_strings() {
    use std::ffi::CStr;
    // SAFETY: both return static NUL-terminated strings.
    let (version, platform) = unsafe {
        (
            CStr::from_ptr(fmi::fmi2GetVersion()),
            CStr::from_ptr(fmi::fmi2GetTypesPlatform()),
        )
    };
    assert_eq!(version.to_bytes_with_nul(), sys::fmi2Version);
    assert_eq!(platform.to_bytes_with_nul(), sys::fmi2TypesPlatform);
}
