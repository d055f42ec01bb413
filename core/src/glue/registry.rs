//! The pointers this binary handed out (instances, FMU states) and has not freed yet.
//!
//! Every function checks a pointer it is given against its registry before it dereferences
//! it, so a null, foreign, stale or doubly freed pointer is an `fmi2Error`, not undefined
//! behaviour. Shared by all instances (an FMU state may be restored into any instance),
//! hence the mutex; it is held only for the look-up.
//!
//! A master calls one instance many times in a row (`fmi2DoStep`, `fmi2GetReal`, ... every
//! communication step), and often gets or sets one FMU state over and over (`fmi2GetFMUstate`
//! into the same state, `fmi2SetFMUstate` from it), so each thread remembers the last pointer
//! it found in each registry, with the number of removals from any registry at that time:
//! while no pointer has been removed since, the pointer is still registered, and the check
//! needs neither the lock nor the set. Any removal sends every thread back to the set once.
//! (A pointer freed by one thread while another uses it is outside FMI's rules either way:
//! the lock did not make that safe either.)

use std::cell::Cell;
use std::collections::BTreeSet;
use std::ffi::c_void;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, PoisonError};

pub struct Registry {
    set: Mutex<BTreeSet<usize>>,
    /// Where this thread remembers its last hit in this registry, in [`LAST_FOUND`].
    slot: usize,
}

/// Removals from any registry so far; changed under the registry's lock.
static REMOVALS: AtomicU64 = AtomicU64::new(0);

/// Remembered look-ups per thread: one per registry (the four below). Registries that share
/// a slot (the tests' own) only cost each other look-ups, never a wrong hit: a remembered
/// hit names its registry.
const SLOTS: usize = 4;

thread_local! {
    /// This thread's last confirmed look-ups: (registry, pointer, removals then), in the
    /// registry's slot.
    static LAST_FOUND: [Cell<(usize, usize, u64)>; SLOTS] =
        const { [const { Cell::new((0, 0, u64::MAX)) }; SLOTS] };
}

impl Registry {
    /// An empty registry remembering hits in `slot` (below [`SLOTS`]).
    pub const fn new(slot: usize) -> Registry {
        assert!(slot < SLOTS);
        Registry {
            set: Mutex::new(BTreeSet::new()),
            slot,
        }
    }

    fn with<R>(&self, f: impl FnOnce(&mut BTreeSet<usize>) -> R) -> R {
        f(&mut self.set.lock().unwrap_or_else(PoisonError::into_inner))
    }

    fn key(&self) -> usize {
        self as *const Registry as usize
    }

    pub fn insert(&self, p: *mut c_void) {
        self.with(|s| s.insert(p as usize));
    }

    pub fn contains(&self, p: *mut c_void) -> bool {
        if p.is_null() {
            return false;
        }
        let removals = REMOVALS.load(Ordering::Acquire);
        let slot = self.slot;
        if LAST_FOUND.with(|l| l[slot].get()) == (self.key(), p as usize, removals) {
            return true;
        }
        // Read under the lock, so that it is the count of the set the look-up sees.
        let (found, removals) =
            self.with(|s| (s.contains(&(p as usize)), REMOVALS.load(Ordering::Acquire)));
        if found {
            LAST_FOUND.with(|l| l[slot].set((self.key(), p as usize, removals)));
        }
        found
    }

    /// Removes `p`; false if it was not registered.
    pub fn remove(&self, p: *mut c_void) -> bool {
        self.with(|s| {
            let removed = s.remove(&(p as usize));
            if removed {
                REMOVALS.fetch_add(1, Ordering::AcqRel);
            }
            removed
        })
    }
}

/// Live instances (`fmi2Component`).
pub static INSTANCES: Registry = Registry::new(0);
/// Live FMU states (`fmi2FMUstate`).
pub static STATES: Registry = Registry::new(1);
/// Live FMI 3.0 instances (`fmi3Instance`): another type than FMI 2.0's, so a registry of
/// their own, and a pointer of one version is an error in the other.
pub static INSTANCES3: Registry = Registry::new(2);
/// Live FMI 3.0 FMU states (`fmi3FMUState`).
pub static STATES3: Registry = Registry::new(3);

#[cfg(test)]
mod tests {
    use super::*;

    fn ptr(n: usize) -> *mut c_void {
        n as *mut c_void
    }

    #[test]
    fn a_removed_pointer_is_not_found_even_right_after_a_hit() {
        let r = Registry::new(0);
        r.insert(ptr(16));
        assert!(r.contains(ptr(16)));
        assert!(r.contains(ptr(16)), "the cached hit");
        assert!(r.remove(ptr(16)));
        assert!(!r.contains(ptr(16)));
        assert!(!r.remove(ptr(16)), "a double free is reported");
        assert!(!r.contains(ptr(0)));
    }

    #[test]
    fn a_hit_in_one_registry_is_not_a_hit_in_another() {
        let (a, b) = (Registry::new(0), Registry::new(0));
        a.insert(ptr(32));
        assert!(a.contains(ptr(32)));
        assert!(!b.contains(ptr(32)));
    }

    #[test]
    fn hits_in_two_registries_are_remembered_side_by_side() {
        let (a, b) = (Registry::new(0), Registry::new(1));
        a.insert(ptr(64));
        b.insert(ptr(80));
        assert!(a.contains(ptr(64)) && b.contains(ptr(80)));
        assert!(!a.contains(ptr(80)) && !b.contains(ptr(64)));
        assert!(a.remove(ptr(64)));
        assert!(!a.contains(ptr(64)), "a removal voids every remembered hit");
        assert!(b.contains(ptr(80)));
    }

    #[test]
    fn a_removal_on_another_thread_is_seen() {
        static R: Registry = Registry::new(0);
        R.insert(ptr(48));
        assert!(R.contains(ptr(48)));
        std::thread::spawn(|| assert!(R.remove(ptr(48))))
            .join()
            .unwrap();
        assert!(!R.contains(ptr(48)));
    }
}
