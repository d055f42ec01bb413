//! The serialized form of an [`FmuState`]: self-contained, versioned and checked on load.
//!
//! ```text
//! offset  size  field
//!      0     8  magic "RDFMUST\0"
//!      8     4  format version (u32, little endian)
//!     12    16  FNV-1a 128 of the model description's GUID (u128 LE): the interface it belongs to
//!               (FMI 3.0: of its instantiation token, so that a state goes back only to an
//!               instance of the FMI version that saved it)
//!     28     8  payload length (u64 LE)
//!     36    16  FNV-1a 128 of the payload (u128 LE)
//!     52     -  payload: the FmuState in bincode 1.3 (serde; every f64 bit-exact)
//! ```
//!
//! A blob that fails any check (or whose decoded state is inconsistent) is refused with a
//! message; nothing is ever taken from it half-way.

use super::fmu_state::{FmuState, Interface};
use super::phase::Phase;
use super::{Error, Result, Version};
use crate::boundary::Model;
use bincode::Options;
use fmu_interface::fnv::fnv1a_128;

const MAGIC: &[u8; 8] = b"RDFMUST\0";
/// Bump when the layout of [`FmuState`] (or of a model's state) changes. (2: the drive's
/// evaluation no longer keeps the applied forces; 3: model exchange, the instance's
/// interface and the drive's `external`.)
const FORMAT_VERSION: u32 = 3;
const HEADER_LEN: usize = 52;

fn interface_hash<M: Model>(version: Version) -> u128 {
    let kind = match version {
        Version::Fmi2 => 12,
        Version::Fmi3 => 13,
    };
    super::once_per_model::<M, _>(kind, || fnv1a_128(version.token::<M>().as_bytes()))
}

fn options() -> impl Options {
    bincode::DefaultOptions::new()
}

/// The serialized size of `state`.
pub fn encoded_len<M: Model>(state: &FmuState<M>) -> Result<usize> {
    encoded_len_for(Version::Fmi2, state)
}

pub fn encode<M: Model>(state: &FmuState<M>) -> Result<Vec<u8>> {
    encode_for(Version::Fmi2, state)
}

pub fn decode<M: Model>(blob: &[u8]) -> Result<FmuState<M>> {
    decode_for(Version::Fmi2, blob)
}

/// The serialized size of `state` (the same for both versions).
pub fn encoded_len_for<M: Model>(_version: Version, state: &FmuState<M>) -> Result<usize> {
    let payload = options()
        .serialized_size(state)
        .map_err(|e| Error(format!("cannot serialize the FMU state: {e}")))?;
    Ok(HEADER_LEN + payload as usize)
}

pub fn encode_for<M: Model>(version: Version, state: &FmuState<M>) -> Result<Vec<u8>> {
    // The payload is written in place behind a blank header, which is filled in once the
    // payload's length and checksum are known: one allocation of the final size, no copy.
    let mut out = Vec::with_capacity(encoded_len_for(version, state)?);
    out.resize(HEADER_LEN, 0);
    options()
        .serialize_into(&mut out, state)
        .map_err(|e| Error(format!("cannot serialize the FMU state: {e}")))?;
    let (header, payload) = out.split_at_mut(HEADER_LEN);
    let fields: [&[u8]; 5] = [
        MAGIC,
        &FORMAT_VERSION.to_le_bytes(),
        &interface_hash::<M>(version).to_le_bytes(),
        &(payload.len() as u64).to_le_bytes(),
        &fnv1a_128(payload).to_le_bytes(),
    ];
    let mut at = 0;
    for f in fields {
        header[at..at + f.len()].copy_from_slice(f);
        at += f.len();
    }
    debug_assert_eq!(at, HEADER_LEN);
    Ok(out)
}

/// Reads `N` bytes at `at` of a blob at least [`HEADER_LEN`] long.
fn field<const N: usize>(blob: &[u8], at: usize) -> [u8; N] {
    blob[at..at + N]
        .try_into()
        .expect("the header is long enough")
}

pub fn decode_for<M: Model>(fmi: Version, blob: &[u8]) -> Result<FmuState<M>> {
    let refuse = |why: String| Err(Error(format!("refused the serialized FMU state: {why}")));
    if blob.len() < HEADER_LEN {
        return refuse(format!(
            "{} bytes are fewer than the {HEADER_LEN}-byte header",
            blob.len()
        ));
    }
    if &field::<8>(blob, 0) != MAGIC {
        return refuse(format!(
            "it is not a {} FMU state (wrong magic bytes)",
            M::interface().name
        ));
    }
    let version = u32::from_le_bytes(field(blob, 8));
    if version != FORMAT_VERSION {
        return refuse(format!(
            "format version {version} is not supported (this binary reads version {FORMAT_VERSION})"
        ));
    }
    if u128::from_le_bytes(field(blob, 12)) != interface_hash::<M>(fmi) {
        return refuse(format!(
            "it belongs to another version of the {} interface, or to its FMI {} FMU \
             (GUID / instantiation token)",
            M::interface().name,
            fmi.other()
        ));
    }
    let payload = &blob[HEADER_LEN..];
    let declared = u64::from_le_bytes(field(blob, 28));
    if declared != payload.len() as u64 {
        return refuse(format!(
            "the header declares {declared} payload bytes but {} follow it",
            payload.len()
        ));
    }
    if u128::from_le_bytes(field(blob, 36)) != fnv1a_128(payload) {
        return refuse("checksum mismatch: the serialized state is corrupt".into());
    }
    let state: FmuState<M> = match options().with_limit(declared).deserialize(payload) {
        Ok(state) => state,
        Err(e) => return refuse(format!("the payload does not decode: {e}")),
    };
    match validate(fmi, &state) {
        Ok(()) => Ok(state),
        Err(why) => refuse(format!("the decoded state is inconsistent: {why}")),
    }
}

/// The invariants of every state `fmi2GetFMUstate` can produce.
fn validate<M: Model>(version: Version, s: &FmuState<M>) -> std::result::Result<(), String> {
    let e = &s.experiment;
    let finite = e.tolerance.is_finite()
        && e.start_time.is_finite()
        && e.stop_time
            .is_none_or(|t| t.is_finite() && t >= e.start_time);
    if !finite {
        return Err(format!("experiment {e:?}"));
    }
    M::validate_ramp(&s.ramp).map_err(|e| format!("input {e}"))?;
    // Each interface's own phases: stepping for co-simulation (FMI 3.0's Event Mode too),
    // Event and Continuous-Time Mode for model exchange (the same in FMI 2.0 and 3.0).
    let initialized = match (version, s.interface) {
        (_, Interface::CoSimulation) => {
            matches!(
                s.phase,
                Phase::StepComplete | Phase::StepFailed | Phase::Terminated
            ) || (version == Version::Fmi3 && s.phase == Phase::EventMode)
        }
        (_, Interface::ModelExchange) => matches!(
            s.phase,
            Phase::EventMode | Phase::ContinuousTimeMode | Phase::Terminated
        ),
    };
    match s.model.as_ref() {
        Some(model) if initialized => {
            // The model's check covers its parameters (the costly part: the solvability of
            // the constraints), so the instance's, equal to them, need no second one.
            if model.params() != &s.params {
                return Err("the model's parameters differ from the instance's".into());
            }
            // Its outputs are not checked: an instance can hold a state whose outputs
            // overflow while its state is finite (inputs set in Event Mode, a discarded
            // step), and what fmi*GetFMUState gives must restore; reading such an output
            // is refused after the restore as before it.
            model.validate().map_err(|e| format!("model: {e}"))?;
            // The step limit bounds the time of every fmi2DoStep: a blob must not raise it.
            if model.settings() != &s.settings() {
                return Err(format!(
                    "the model's solver settings {:?} are not the experiment's {:?}",
                    model.settings(),
                    s.settings()
                ));
            }
        }
        None if matches!(s.phase, Phase::Instantiated | Phase::InitializationMode) => {
            if let Some(bad) = M::interface().non_finite_param(&s.params) {
                return Err(format!("parameter {bad} is not finite"));
            }
        }
        _ => {
            return Err(format!(
                "phase {:?} with model {}",
                s.phase,
                s.model.is_some()
            ));
        }
    }
    if s.failure.is_some() != (s.phase == Phase::StepFailed) {
        return Err(format!("phase {:?} with failure {:?}", s.phase, s.failure));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::glue::live::Live;
    use crate::model::{Drive, Settings};

    type FmuState = super::FmuState<Drive>;

    fn decode(blob: &[u8]) -> Result<FmuState> {
        super::decode(blob)
    }

    fn blob() -> Vec<u8> {
        let mut s = FmuState::default();
        s.params.j1 = 1234.5;
        encode(&s).unwrap()
    }

    #[test]
    fn round_trip_is_exact() {
        let s = decode(&blob()).unwrap();
        assert_eq!(s.params.j1, 1234.5);
        assert_eq!(encode(&s).unwrap(), blob());
        assert_eq!(encoded_len(&s).unwrap(), blob().len());
    }

    fn refused(b: &[u8], why: &str) {
        let Error(msg) = decode(b).unwrap_err();
        assert!(msg.contains(why), "{msg:?} should say {why:?}");
    }

    #[test]
    fn every_check_refuses_a_bad_blob() {
        let good = blob();
        refused(&good[..10], "header");
        let mut b = good.clone();
        b[0] ^= 1;
        refused(&b, "magic");
        let mut b = good.clone();
        b[8] = 9;
        refused(&b, "version");
        let mut b = good.clone();
        b[12] ^= 1;
        refused(&b, "interface");
        refused(&good[..good.len() - 1], "payload bytes");
        let mut b = good.clone();
        *b.last_mut().unwrap() ^= 0x40;
        refused(&b, "checksum");
    }

    #[test]
    fn a_well_framed_but_inconsistent_state_is_refused() {
        let s = FmuState {
            phase: Phase::StepComplete,
            ..FmuState::default()
        }; // but no drive
        refused(&encode(&s).unwrap(), "inconsistent");
        let mut s = FmuState::default();
        s.ramp.value.p2 = -1.0;
        refused(&encode(&s).unwrap(), "P2");
    }

    #[test]
    fn a_state_with_other_solver_settings_is_refused() {
        let mut s = FmuState::default();
        s.enter_initialization_mode();
        s.exit_initialization_mode().unwrap();
        let unbounded = Settings {
            max_steps_per_advance: u64::MAX,
            ..s.settings()
        };
        let drive = s.model.as_ref().unwrap();
        let other = Drive::new(s.params, drive.inputs(), unbounded, 0.0, None).unwrap();
        s.model = Live::new(Some(other));
        refused(&encode(&s).unwrap(), "solver settings");
    }

    /// An initialized state with J1 = 1234.5 (a value found only as J1's bytes), encoded.
    fn initialized_blob() -> (FmuState, Vec<u8>) {
        let mut s = FmuState::default();
        s.params.j1 = 1234.5;
        s.enter_initialization_mode();
        s.exit_initialization_mode().unwrap();
        let b = encode(&s).unwrap();
        (s, b)
    }

    /// `blob` with every J1 of its payload replaced by `j1`, framed again (length, checksum).
    fn with_j1(blob: &[u8], j1: f64) -> Vec<u8> {
        let (old, new) = (1234.5f64.to_le_bytes(), j1.to_le_bytes());
        let mut payload = blob[HEADER_LEN..].to_vec();
        let mut replaced = 0;
        for at in 0..payload.len() - 8 {
            if payload[at..at + 8] == old {
                payload[at..at + 8].copy_from_slice(&new);
                replaced += 1;
            }
        }
        assert_eq!(replaced, 2, "J1 of the instance and of the model");
        let mut b = blob[..HEADER_LEN].to_vec();
        b[36..52].copy_from_slice(&fnv1a_128(&payload).to_le_bytes());
        b.extend_from_slice(&payload);
        b
    }

    #[test]
    fn a_state_whose_parameters_differ_from_its_models_is_refused() {
        let (mut s, _) = initialized_blob();
        s.params.j1 = 1000.0;
        refused(
            &encode(&s).unwrap(),
            "the model's parameters differ from the instance's",
        );
    }

    #[test]
    fn a_state_with_invalid_parameters_is_refused() {
        let (_, good) = initialized_blob();
        assert!(decode(&good).is_ok());
        refused(&with_j1(&good, -1.0), "J1 = -1");
        // (NaN is unequal to itself: the instance's and the model's J1 "differ".)
        refused(&with_j1(&good, f64::NAN), "inconsistent");
    }

    #[test]
    fn undecodable_payload_with_a_valid_frame_is_refused() {
        let payload = [0xffu8; 7];
        let mut b = blob()[..HEADER_LEN].to_vec();
        b[28..36].copy_from_slice(&(payload.len() as u64).to_le_bytes());
        b[36..52].copy_from_slice(&fnv1a_128(&payload).to_le_bytes());
        b.extend_from_slice(&payload);
        refused(&b, "does not decode");
    }
}
