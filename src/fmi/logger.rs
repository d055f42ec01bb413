//! Logging through the importer's callback, filtered by the log categories of the model
//! description.
//!
//! Which categories are on:
//! - the status categories (`logStatusWarning`, `logStatusDiscard`, `logStatusError`) from the
//!   start, whatever `loggingOn` says: `loggingOn` switches *debug* logging, and every
//!   `fmi2Error` must reach the importer with its reason;
//! - everything (`logEvents` too) when `fmi2Instantiate` gets `loggingOn = fmi2True`;
//! - afterwards exactly what `fmi2SetDebugLogging` sets (it may switch the status categories
//!   off, too). `logAll` stands for every category.

use super::types::{
    fmi2CallbackFunctions, fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Discard, fmi2Error,
    fmi2OK, fmi2Status,
};
use crate::model::{EventKind, ModeEvent, Num, Wheel};
use crate::variables::LOG_CATEGORIES;
use std::ffi::{CStr, CString};

/// The categories the FMU writes messages under (`logAll` only switches them).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    Events,
    StatusDiscard,
    StatusError,
}

impl Category {
    fn name(self) -> &'static CStr {
        match self {
            Category::Events => c"logEvents",
            Category::StatusDiscard => c"logStatusDiscard",
            Category::StatusError => c"logStatusError",
        }
    }

    fn status(self) -> fmi2Status {
        match self {
            Category::Events => fmi2OK,
            Category::StatusDiscard => fmi2Discard,
            Category::StatusError => fmi2Error,
        }
    }

    fn index(self) -> usize {
        let name = self.name().to_str().unwrap_or_default();
        category_index(name).expect("every Category is one of LOG_CATEGORIES")
    }
}

const LOG_ALL: &str = "logAll";

fn category_index(name: &str) -> Option<usize> {
    LOG_CATEGORIES.iter().position(|(n, _)| *n == name)
}

/// The importer's logger and what it wants to hear, for one instance.
pub struct Logger {
    callback: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    /// The instance's own copy: the importer's string need not outlive `fmi2Instantiate`.
    instance_name: CString,
    /// Parallel to [`LOG_CATEGORIES`].
    enabled: Vec<bool>,
}

impl Logger {
    pub fn new(
        callbacks: &fmi2CallbackFunctions,
        instance_name: CString,
        logging_on: bool,
    ) -> Logger {
        let enabled = LOG_CATEGORIES
            .iter()
            .map(|(name, _)| logging_on || name.starts_with("logStatus"))
            .collect();
        Logger {
            callback: callbacks.logger,
            environment: callbacks.componentEnvironment,
            instance_name,
            enabled,
        }
    }

    /// `fmi2SetDebugLogging`: all categories when `categories` is empty, else the named ones.
    /// An unknown name changes nothing and is an error.
    pub fn set_categories(&mut self, on: bool, categories: &[&str]) -> Result<(), String> {
        if let Some(unknown) = categories.iter().find(|c| category_index(c).is_none()) {
            let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
            return Err(format!(
                "unknown log category {unknown:?}; the categories are {}",
                known.join(", ")
            ));
        }
        if categories.is_empty() || categories.contains(&LOG_ALL) {
            self.enabled.iter_mut().for_each(|e| *e = on);
        }
        for c in categories {
            self.enabled[category_index(c).expect("checked above")] = on;
        }
        Ok(())
    }

    pub fn is_enabled(&self, category: Category) -> bool {
        self.enabled[category.index()]
    }

    /// Sends `message` to the importer if `category` is on.
    pub fn log(&self, category: Category, message: &str) {
        let Some(callback) = self.callback else {
            return;
        };
        if !self.is_enabled(category) {
            return;
        }
        // The message is a printf format for the importer: escape '%', drop NULs.
        let text = CString::new(message.replace('%', "%%").replace('\0', ""))
            .expect("NUL bytes were removed");
        // SAFETY: the importer's logger with the arguments fmi2CallbackLogger defines; all
        // strings are NUL-terminated and outlive the call, and no variadic argument is
        // passed because the format has no conversions left.
        unsafe {
            callback(
                self.environment,
                self.instance_name.as_ptr(),
                category.status(),
                category.name().as_ptr(),
                text.as_ptr(),
            )
        }
    }

    /// A contact-mode or rolling-direction change, under `logEvents`.
    pub fn event(&self, e: &ModeEvent) {
        if self.is_enabled(Category::Events) {
            self.log(Category::Events, &describe_event(e));
        }
    }
}

/// `t = 25.31 s: wheel 2 contact stick -> skid (force -103000 N, limit 103000 N)`
pub fn describe_event(e: &ModeEvent) -> String {
    let wheel = match e.wheel {
        Wheel::Left => 2,
        Wheel::Right => 3,
    };
    let (what, names, unit) = match e.kind {
        EventKind::Contact => ("contact", ["spin", "stick", "skid"], "N"),
        EventKind::Rotation => ("rotation", ["backward", "held", "forward"], "N.m"),
    };
    let name = |m: i8| {
        names
            .get((i32::from(m) + 1) as usize)
            .copied()
            .unwrap_or("?")
    };
    format!(
        "t = {} s: wheel {wheel} {what} {} -> {} (force {} {unit}, limit {} {unit})",
        Num(e.time),
        name(e.old),
        name(e.new),
        Num(e.force),
        Num(e.limit)
    )
}

/// For tests: a logger of an importer that gave no logger callback.
#[cfg(test)]
pub fn without_callback(instance_name: &CStr, logging_on: bool) -> Logger {
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    Logger::new(&callbacks, instance_name.to_owned(), logging_on)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn logger(logging_on: bool) -> Logger {
        without_callback(c"test", logging_on)
    }

    #[test]
    fn categories_are_those_of_the_model_description() {
        for c in [
            Category::Events,
            Category::StatusDiscard,
            Category::StatusError,
        ] {
            assert!(
                category_index(c.name().to_str().unwrap()).is_some(),
                "{c:?}"
            );
        }
        assert!(category_index(LOG_ALL).is_some());
    }

    #[test]
    fn status_categories_are_on_without_logging_on() {
        let l = logger(false);
        assert!(l.is_enabled(Category::StatusError));
        assert!(l.is_enabled(Category::StatusDiscard));
        assert!(!l.is_enabled(Category::Events));
        assert!(logger(true).is_enabled(Category::Events));
    }

    #[test]
    fn set_debug_logging_semantics() {
        let mut l = logger(false);
        l.set_categories(true, &["logEvents"]).unwrap();
        assert!(l.is_enabled(Category::Events));
        l.set_categories(false, &[]).unwrap();
        assert!(!l.is_enabled(Category::StatusError));
        l.set_categories(true, &["logAll"]).unwrap();
        assert!(l.is_enabled(Category::Events) && l.is_enabled(Category::StatusError));
        let err = l
            .set_categories(false, &["logEvents", "logNonsense"])
            .unwrap_err();
        assert!(err.contains("logNonsense"), "{err}");
        assert!(
            l.is_enabled(Category::Events),
            "an invalid call changes nothing"
        );
    }

    #[test]
    fn events_name_the_wheel_modes_force_and_limit() {
        let e = ModeEvent {
            time: 25.3,
            kind: EventKind::Contact,
            wheel: Wheel::Left,
            old: 0,
            new: 1,
            force: -103000.0,
            limit: 103000.0,
        };
        assert_eq!(
            describe_event(&e),
            "t = 25.3 s: wheel 2 contact stick -> skid (force -103000 N, limit 103000 N)"
        );
    }
}
