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
use fmu_interface::LogCategory;
use std::ffi::{CStr, CString};
use std::fmt::Display;

/// The categories the FMU writes messages under (`logAll` only switches them).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    Events,
    StatusDiscard,
    StatusError,
}

impl Category {
    const ALL: [Category; 3] = [
        Category::Events,
        Category::StatusDiscard,
        Category::StatusError,
    ];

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
}

const LOG_ALL: &str = "logAll";

/// Where messages go: the FMI 2.0 logger (a printf format, with the instance name) or the
/// FMI 3.0 one (plain text, no instance name). Statuses have the same numbers in both.
#[derive(Clone, Copy)]
pub enum Sink {
    Fmi2(fmi2CallbackLogger),
    Fmi3(crate::glue::fmi3::types::fmi3LogMessageCallback),
}

/// The importer's logger and what it wants to hear, for one instance.
pub struct Logger {
    sink: Sink,
    environment: fmi2ComponentEnvironment,
    /// The instance's own copy: the importer's string need not outlive `fmi2Instantiate`.
    instance_name: CString,
    /// The model description's categories.
    categories: &'static [LogCategory],
    /// Parallel to `categories`.
    enabled: Vec<bool>,
    /// Where each [`Category`] stands in `categories` (None: the model has no such category).
    written: [Option<usize>; Category::ALL.len()],
}

/// The position of the category `name` in `categories`.
fn position(categories: &[LogCategory], name: &str) -> Option<usize> {
    categories.iter().position(|c| c.name == name)
}

impl Logger {
    pub fn new(
        callbacks: &fmi2CallbackFunctions,
        instance_name: CString,
        logging_on: bool,
        categories: &'static [LogCategory],
    ) -> Logger {
        Logger::with_sink(
            Sink::Fmi2(callbacks.logger),
            callbacks.componentEnvironment,
            instance_name,
            logging_on,
            categories,
        )
    }

    /// A logger writing to `sink`, with the same categories on as [`Logger::new`].
    pub fn with_sink(
        sink: Sink,
        environment: fmi2ComponentEnvironment,
        instance_name: CString,
        logging_on: bool,
        categories: &'static [LogCategory],
    ) -> Logger {
        let enabled = categories
            .iter()
            .map(|c| logging_on || c.name.starts_with("logStatus"))
            .collect();
        Logger {
            sink,
            environment,
            instance_name,
            categories,
            enabled,
            written: Category::ALL.map(|c| position(categories, c.name().to_str().unwrap_or(""))),
        }
    }

    fn index(&self, name: &str) -> Option<usize> {
        position(self.categories, name)
    }

    /// `fmi2SetDebugLogging`: all categories when `categories` is empty, else the named ones.
    /// An unknown name changes nothing and is an error.
    pub fn set_categories(&mut self, on: bool, categories: &[&str]) -> Result<(), String> {
        if let Some(unknown) = categories.iter().find(|c| self.index(c).is_none()) {
            let known: Vec<&str> = self.categories.iter().map(|c| c.name).collect();
            return Err(format!(
                "unknown log category {unknown:?}; the categories are {}",
                known.join(", ")
            ));
        }
        if categories.is_empty() || categories.contains(&LOG_ALL) {
            self.enabled.iter_mut().for_each(|e| *e = on);
        }
        for c in categories {
            let i = self.index(c).expect("checked above");
            self.enabled[i] = on;
        }
        Ok(())
    }

    pub fn is_enabled(&self, category: Category) -> bool {
        // A model without the category never writes under it.
        self.written[category as usize].is_some_and(|i| self.enabled[i])
    }

    /// Sends `message` to the importer if `category` is on.
    pub fn log(&self, category: Category, message: &str) {
        if !self.is_enabled(category) {
            return;
        }
        match self.sink {
            Sink::Fmi2(Some(callback)) => {
                // The message is a printf format for the importer: escape '%', drop NULs.
                let text = CString::new(message.replace('%', "%%").replace('\0', ""))
                    .expect("NUL bytes were removed");
                // SAFETY: the importer's logger with the arguments fmi2CallbackLogger defines;
                // all strings are NUL-terminated and outlive the call, and no variadic argument
                // is passed because the format has no conversions left.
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
            Sink::Fmi3(Some(callback)) => {
                // Plain text in FMI 3.0; it names the instance itself, since the callback
                // does not.
                let text = CString::new(format!(
                    "{}: {}",
                    self.instance_name.to_string_lossy(),
                    message.replace('\0', "")
                ))
                .expect("NUL bytes were removed");
                // SAFETY: the importer's fmi3LogMessageCallback; the strings are
                // NUL-terminated and outlive the call.
                unsafe {
                    callback(
                        self.environment,
                        category.status(),
                        category.name().as_ptr(),
                        text.as_ptr(),
                    )
                }
            }
            Sink::Fmi2(None) | Sink::Fmi3(None) => {}
        }
    }

    /// An event of the model, under `logEvents`.
    pub fn event(&self, e: &impl Display) {
        if self.is_enabled(Category::Events) {
            self.log(Category::Events, &e.to_string());
        }
    }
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
    let categories = crate::model::variables::RAILDRIVE.log_categories;
    Logger::new(&callbacks, instance_name.to_owned(), logging_on, categories)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn logger(logging_on: bool) -> Logger {
        without_callback(c"test", logging_on)
    }

    #[test]
    fn categories_are_those_of_the_model_description() {
        let l = logger(false);
        for c in Category::ALL {
            assert!(l.index(c.name().to_str().unwrap()).is_some(), "{c:?}");
        }
        assert!(l.index(LOG_ALL).is_some());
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
}
