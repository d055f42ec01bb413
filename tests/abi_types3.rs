//! The exported FMI 3.0 functions and C types against the FMI 3.0 headers, as `fmi-sys`
//! renders them with bindgen (feature `fmi3`): a signature that differs from the standard's
//! fails to compile.

use fmi_sys::fmi3 as sys;
use raildrive::fmi3::{self as fmi, types};

const _: sys::fmi3GetVersionTYPE = Some(fmi::fmi3GetVersion);
const _: sys::fmi3SetDebugLoggingTYPE = Some(fmi::fmi3SetDebugLogging);
const _: sys::fmi3InstantiateModelExchangeTYPE = Some(fmi::fmi3InstantiateModelExchange);
const _: sys::fmi3InstantiateCoSimulationTYPE = Some(fmi::fmi3InstantiateCoSimulation);
const _: sys::fmi3InstantiateScheduledExecutionTYPE = Some(fmi::fmi3InstantiateScheduledExecution);
const _: sys::fmi3FreeInstanceTYPE = Some(fmi::fmi3FreeInstance);
const _: sys::fmi3EnterInitializationModeTYPE = Some(fmi::fmi3EnterInitializationMode);
const _: sys::fmi3ExitInitializationModeTYPE = Some(fmi::fmi3ExitInitializationMode);
const _: sys::fmi3EnterEventModeTYPE = Some(fmi::fmi3EnterEventMode);
const _: sys::fmi3TerminateTYPE = Some(fmi::fmi3Terminate);
const _: sys::fmi3ResetTYPE = Some(fmi::fmi3Reset);
const _: sys::fmi3GetFloat32TYPE = Some(fmi::fmi3GetFloat32);
const _: sys::fmi3GetFloat64TYPE = Some(fmi::fmi3GetFloat64);
const _: sys::fmi3GetInt8TYPE = Some(fmi::fmi3GetInt8);
const _: sys::fmi3GetUInt8TYPE = Some(fmi::fmi3GetUInt8);
const _: sys::fmi3GetInt16TYPE = Some(fmi::fmi3GetInt16);
const _: sys::fmi3GetUInt16TYPE = Some(fmi::fmi3GetUInt16);
const _: sys::fmi3GetInt32TYPE = Some(fmi::fmi3GetInt32);
const _: sys::fmi3GetUInt32TYPE = Some(fmi::fmi3GetUInt32);
const _: sys::fmi3GetInt64TYPE = Some(fmi::fmi3GetInt64);
const _: sys::fmi3GetUInt64TYPE = Some(fmi::fmi3GetUInt64);
const _: sys::fmi3GetBooleanTYPE = Some(fmi::fmi3GetBoolean);
const _: sys::fmi3GetStringTYPE = Some(fmi::fmi3GetString);
const _: sys::fmi3GetBinaryTYPE = Some(fmi::fmi3GetBinary);
const _: sys::fmi3GetClockTYPE = Some(fmi::fmi3GetClock);
const _: sys::fmi3SetFloat32TYPE = Some(fmi::fmi3SetFloat32);
const _: sys::fmi3SetFloat64TYPE = Some(fmi::fmi3SetFloat64);
const _: sys::fmi3SetInt8TYPE = Some(fmi::fmi3SetInt8);
const _: sys::fmi3SetUInt8TYPE = Some(fmi::fmi3SetUInt8);
const _: sys::fmi3SetInt16TYPE = Some(fmi::fmi3SetInt16);
const _: sys::fmi3SetUInt16TYPE = Some(fmi::fmi3SetUInt16);
const _: sys::fmi3SetInt32TYPE = Some(fmi::fmi3SetInt32);
const _: sys::fmi3SetUInt32TYPE = Some(fmi::fmi3SetUInt32);
const _: sys::fmi3SetInt64TYPE = Some(fmi::fmi3SetInt64);
const _: sys::fmi3SetUInt64TYPE = Some(fmi::fmi3SetUInt64);
const _: sys::fmi3SetBooleanTYPE = Some(fmi::fmi3SetBoolean);
const _: sys::fmi3SetStringTYPE = Some(fmi::fmi3SetString);
const _: sys::fmi3SetBinaryTYPE = Some(fmi::fmi3SetBinary);
const _: sys::fmi3SetClockTYPE = Some(fmi::fmi3SetClock);
const _: sys::fmi3GetNumberOfVariableDependenciesTYPE =
    Some(fmi::fmi3GetNumberOfVariableDependencies);
const _: sys::fmi3GetVariableDependenciesTYPE = Some(fmi::fmi3GetVariableDependencies);
const _: sys::fmi3GetFMUStateTYPE = Some(fmi::fmi3GetFMUState);
const _: sys::fmi3SetFMUStateTYPE = Some(fmi::fmi3SetFMUState);
const _: sys::fmi3FreeFMUStateTYPE = Some(fmi::fmi3FreeFMUState);
const _: sys::fmi3SerializedFMUStateSizeTYPE = Some(fmi::fmi3SerializedFMUStateSize);
const _: sys::fmi3SerializeFMUStateTYPE = Some(fmi::fmi3SerializeFMUState);
const _: sys::fmi3DeserializeFMUStateTYPE = Some(fmi::fmi3DeserializeFMUState);
const _: sys::fmi3GetDirectionalDerivativeTYPE = Some(fmi::fmi3GetDirectionalDerivative);
const _: sys::fmi3GetAdjointDerivativeTYPE = Some(fmi::fmi3GetAdjointDerivative);
const _: sys::fmi3EnterConfigurationModeTYPE = Some(fmi::fmi3EnterConfigurationMode);
const _: sys::fmi3ExitConfigurationModeTYPE = Some(fmi::fmi3ExitConfigurationMode);
const _: sys::fmi3GetIntervalDecimalTYPE = Some(fmi::fmi3GetIntervalDecimal);
const _: sys::fmi3GetIntervalFractionTYPE = Some(fmi::fmi3GetIntervalFraction);
const _: sys::fmi3GetShiftDecimalTYPE = Some(fmi::fmi3GetShiftDecimal);
const _: sys::fmi3GetShiftFractionTYPE = Some(fmi::fmi3GetShiftFraction);
const _: sys::fmi3SetIntervalDecimalTYPE = Some(fmi::fmi3SetIntervalDecimal);
const _: sys::fmi3SetIntervalFractionTYPE = Some(fmi::fmi3SetIntervalFraction);
const _: sys::fmi3SetShiftDecimalTYPE = Some(fmi::fmi3SetShiftDecimal);
const _: sys::fmi3SetShiftFractionTYPE = Some(fmi::fmi3SetShiftFraction);
const _: sys::fmi3EvaluateDiscreteStatesTYPE = Some(fmi::fmi3EvaluateDiscreteStates);
const _: sys::fmi3UpdateDiscreteStatesTYPE = Some(fmi::fmi3UpdateDiscreteStates);
const _: sys::fmi3EnterStepModeTYPE = Some(fmi::fmi3EnterStepMode);
const _: sys::fmi3GetOutputDerivativesTYPE = Some(fmi::fmi3GetOutputDerivatives);
const _: sys::fmi3DoStepTYPE = Some(fmi::fmi3DoStep);
const _: sys::fmi3EnterContinuousTimeModeTYPE = Some(fmi::fmi3EnterContinuousTimeMode);
const _: sys::fmi3CompletedIntegratorStepTYPE = Some(fmi::fmi3CompletedIntegratorStep);
const _: sys::fmi3SetTimeTYPE = Some(fmi::fmi3SetTime);
const _: sys::fmi3SetContinuousStatesTYPE = Some(fmi::fmi3SetContinuousStates);
const _: sys::fmi3GetContinuousStateDerivativesTYPE = Some(fmi::fmi3GetContinuousStateDerivatives);
const _: sys::fmi3GetEventIndicatorsTYPE = Some(fmi::fmi3GetEventIndicators);
const _: sys::fmi3GetContinuousStatesTYPE = Some(fmi::fmi3GetContinuousStates);
const _: sys::fmi3GetNominalsOfContinuousStatesTYPE = Some(fmi::fmi3GetNominalsOfContinuousStates);
const _: sys::fmi3GetNumberOfEventIndicatorsTYPE = Some(fmi::fmi3GetNumberOfEventIndicators);
const _: sys::fmi3GetNumberOfContinuousStatesTYPE = Some(fmi::fmi3GetNumberOfContinuousStates);
const _: sys::fmi3ActivateModelPartitionTYPE = Some(fmi::fmi3ActivateModelPartition);

#[test]
fn status_values_and_version_are_the_standard_ones() {
    assert_eq!(
        [
            types::fmi3OK,
            types::fmi3Warning,
            types::fmi3Discard,
            types::fmi3Error,
            types::fmi3Fatal
        ],
        [
            sys::fmi3Status_fmi3OK,
            sys::fmi3Status_fmi3Warning,
            sys::fmi3Status_fmi3Discard,
            sys::fmi3Status_fmi3Error,
            sys::fmi3Status_fmi3Fatal
        ]
    );
    // SAFETY: a static NUL-terminated string.
    let version = unsafe { std::ffi::CStr::from_ptr(fmi::fmi3GetVersion()) };
    assert_eq!(version.to_bytes_with_nul(), sys::fmi3Version);
}
