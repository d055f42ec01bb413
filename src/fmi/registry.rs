//! The pointers this binary handed out (instances, FMU states) and has not freed yet.
//!
//! Every function checks a pointer it is given against its registry before it dereferences
//! it, so a null, foreign, stale or doubly freed pointer is an `fmi2Error`, not undefined
//! behaviour. Shared by all instances (an FMU state may be restored into any instance),
//! hence the mutex; it is held only for the look-up.

use std::collections::BTreeSet;
use std::ffi::c_void;
use std::sync::{Mutex, PoisonError};

pub struct Registry(Mutex<BTreeSet<usize>>);

impl Registry {
    pub const fn new() -> Registry {
        Registry(Mutex::new(BTreeSet::new()))
    }

    fn with<R>(&self, f: impl FnOnce(&mut BTreeSet<usize>) -> R) -> R {
        f(&mut self.0.lock().unwrap_or_else(PoisonError::into_inner))
    }

    pub fn insert(&self, p: *mut c_void) {
        self.with(|s| s.insert(p as usize));
    }

    pub fn contains(&self, p: *mut c_void) -> bool {
        !p.is_null() && self.with(|s| s.contains(&(p as usize)))
    }

    /// Removes `p`; false if it was not registered.
    pub fn remove(&self, p: *mut c_void) -> bool {
        self.with(|s| s.remove(&(p as usize)))
    }
}

/// Live instances (`fmi2Component`).
pub static INSTANCES: Registry = Registry::new();
/// Live FMU states (`fmi2FMUstate`).
pub static STATES: Registry = Registry::new();
