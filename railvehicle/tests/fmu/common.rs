//! The packaged RailVehicle binary under test, called through its C API with the `fmi-sys`
//! bindings: each test binary packages the FMU once (`cargo run --release -p fmu-build --
//! --fmu RailVehicle --no-experiment`, cheap when nothing changed), unpacks it and loads its
//! shared library; an instance with its log messages (through fmi-sys's logger and the `log`
//! facade) and its FMU state as bytes.

use fmi_sys::fmi2 as sys;
use log::Level;
use raildrive_core::vehicle::variables::RAILVEHICLE;
use std::ffi::CString;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::ptr::{null, null_mut};
use std::sync::{Mutex, Once, OnceLock};
pub use sys::{fmi2Component, fmi2FMUstate, fmi2Status};

pub const OK: fmi2Status = sys::fmi2Status_fmi2OK;
pub const ERROR: fmi2Status = sys::fmi2Status_fmi2Error;

/// The workspace root (this crate's parent).
pub fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("railvehicle/ sits in the workspace")
}

/// The packaged FMI 2.0 FMU, built for the tests.
pub fn fmu() -> &'static Path {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| {
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
        let path = dir.join("RailVehicle.fmu");
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        let status = Command::new(cargo)
            .current_dir(root())
            .args(["run", "--release", "--quiet", "-p", "fmu-build", "--"])
            .args(["--fmu", "RailVehicle", "--no-experiment", "--output"])
            .arg(&path)
            .arg("--output3")
            .arg(dir.join("fmi3/RailVehicle.fmu"))
            .status()
            .expect("run cargo");
        assert!(status.success(), "packaging the FMU with fmu-build failed");
        path
    })
}

/// The FMU unpacked into `unpacked-<test binary>`.
pub fn unpacked() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let exe = std::env::current_exe().expect("the test binary's path");
        let name = exe.file_stem().expect("a file name").to_string_lossy();
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("unpacked-{name}"));
        let _ = std::fs::remove_dir_all(&dir);
        fmi_rs::zip::extract_zip_archive(fmu(), &dir).expect("unpack the FMU");
        dir
    })
}

pub fn lib() -> &'static sys::Fmi2Binding {
    static LIB: OnceLock<sys::Fmi2Binding> = OnceLock::new();
    LIB.get_or_init(|| {
        let so = unpacked().join("binaries/linux64/RailVehicle.so");
        // SAFETY: the FMU binary has no initialization side effects.
        unsafe { sys::Fmi2Binding::new(so) }.expect("load the FMU binary")
    })
}

/// The value reference of a variable.
pub fn vr(name: &str) -> u32 {
    RAILVEHICLE
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .0
}

/// Every log record, as (instance name, level, message).
struct Capture(Mutex<Vec<(String, Level, String)>>);

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, r: &log::Record) {
        self.0.lock().unwrap_or_else(|e| e.into_inner()).push((
            r.target().into(),
            r.level(),
            r.args().to_string(),
        ));
    }
    fn flush(&self) {}
}

static CAPTURE: Capture = Capture(Mutex::new(Vec::new()));

fn capture_log() {
    static INSTALL: Once = Once::new();
    INSTALL.call_once(|| {
        log::set_logger(&CAPTURE).expect("no other logger");
        log::set_max_level(log::LevelFilter::Trace);
    });
}

/// One instance (co-simulation unless made by [`Fmu::model_exchange`]), named uniquely per
/// test so that its log can be told apart.
pub struct Fmu {
    pub c: fmi2Component,
    pub name: String,
}

/// RailVehicle's numbers of continuous states and event indicators (Model Exchange), checked
/// against the model's description by `exchange`'s tests.
pub const NX: usize = 32;
pub const NZ: usize = 26;

impl Fmu {
    pub fn new(name: &str) -> Fmu {
        Fmu::instantiate(name, sys::fmi2Type_fmi2CoSimulation)
    }

    /// A model-exchange instance, just instantiated.
    pub fn model_exchange(name: &str) -> Fmu {
        Fmu::instantiate(name, sys::fmi2Type_fmi2ModelExchange)
    }

    fn instantiate(name: &str, kind: sys::fmi2Type) -> Fmu {
        capture_log();
        let guid = railvehicle::fmi::guid();
        let (cname, cguid) = (CString::new(name).unwrap(), CString::new(guid).unwrap());
        let callbacks = sys::fmi2CallbackFunctions {
            logger: Some(sys::logger::callback_logger_handler),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: null_mut(),
        };
        // SAFETY: valid strings and callbacks for the duration of the call (the FMU copies
        // the callbacks).
        let c = unsafe {
            lib().fmi2Instantiate(
                cname.as_ptr(),
                kind,
                cguid.as_ptr(),
                null(),
                &callbacks,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "instantiate {name}");
        Fmu {
            c,
            name: name.into(),
        }
    }

    /// An instance in initialization mode (experiment from 0, stop time `stop`).
    pub fn initializing(name: &str, stop: f64) -> Fmu {
        let f = Fmu::new(name);
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(lib().fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 1, stop), OK);
            assert_eq!(lib().fmi2EnterInitializationMode(f.c), OK);
        }
        f
    }

    pub fn exit_initialization(&self) -> fmi2Status {
        // SAFETY: a live instance.
        unsafe { lib().fmi2ExitInitializationMode(self.c) }
    }

    pub fn messages(&self) -> Vec<(Level, String)> {
        let all = CAPTURE.0.lock().unwrap_or_else(|e| e.into_inner());
        all.iter()
            .filter(|(n, _, _)| *n == self.name)
            .map(|(_, l, m)| (*l, m.clone()))
            .collect()
    }

    pub fn last(&self) -> String {
        self.messages()
            .last()
            .map(|(_, m)| m.clone())
            .unwrap_or_default()
    }

    pub fn set_real(&self, name: &str, value: f64) -> fmi2Status {
        // SAFETY: one value reference and one value.
        unsafe { lib().fmi2SetReal(self.c, &vr(name), 1, &value) }
    }

    pub fn set_integer(&self, name: &str, value: i32) -> fmi2Status {
        // SAFETY: one value reference and one value.
        unsafe { lib().fmi2SetInteger(self.c, &vr(name), 1, &value) }
    }

    pub fn set_string(&self, name: &str, value: &str) -> fmi2Status {
        let value = CString::new(value).expect("no NUL");
        let ptr = value.as_ptr();
        // SAFETY: one value reference and one string, live for the call.
        unsafe { lib().fmi2SetString(self.c, &vr(name), 1, &ptr) }
    }

    pub fn get_reals(&self, vrs: &[u32]) -> Vec<f64> {
        let mut v = vec![f64::NAN; vrs.len()];
        // SAFETY: arrays of vrs.len() elements.
        let status = unsafe { lib().fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        assert_eq!(status, OK, "fmi2GetReal: {}", self.last());
        v
    }

    pub fn get_integers(&self, vrs: &[u32]) -> Vec<i32> {
        let mut v = vec![0; vrs.len()];
        // SAFETY: arrays of vrs.len() elements.
        let status =
            unsafe { lib().fmi2GetInteger(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        assert_eq!(status, OK, "fmi2GetInteger: {}", self.last());
        v
    }

    pub fn get_booleans(&self, vrs: &[u32]) -> Vec<i32> {
        let mut v = vec![0; vrs.len()];
        // SAFETY: arrays of vrs.len() elements.
        let status =
            unsafe { lib().fmi2GetBoolean(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        assert_eq!(status, OK, "fmi2GetBoolean: {}", self.last());
        v
    }

    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: a live instance.
        unsafe { lib().fmi2DoStep(self.c, t, h, 1) }
    }

    /// Everything the instance simulates, as bytes (its serialized FMU state).
    pub fn snapshot(&self) -> Vec<u8> {
        let l = lib();
        let mut s: fmi2FMUstate = null_mut();
        let mut size = 0;
        // SAFETY: a live instance, output slots, a buffer of `size` bytes, the state freed.
        unsafe {
            assert_eq!(l.fmi2GetFMUstate(self.c, &mut s), OK);
            assert_eq!(l.fmi2SerializedFMUstateSize(self.c, s, &mut size), OK);
            let mut blob = vec![0u8; size];
            let status = l.fmi2SerializeFMUstate(self.c, s, blob.as_mut_ptr().cast(), size);
            assert_eq!(status, OK);
            assert_eq!(l.fmi2FreeFMUstate(self.c, &mut s), OK);
            blob
        }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        unsafe { lib().fmi2FreeInstance(self.c) }
    }
}
