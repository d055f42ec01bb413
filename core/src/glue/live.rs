//! [`Live`]: the model an instance simulates, with its real signals computed at most once per
//! state. `fmi2DoStep` checks every output for overflow after the advance and the master's
//! `fmi2GetReal` reads them next: one computation serves both, and every read until the
//! model changes.
//!
//! The model is reached for change only through [`Live::as_mut`], which forgets the
//! signals, so a kept value can never belong to an earlier state: there is nothing to
//! invalidate by hand. The signals are not part of the FMU state (a restored or decoded
//! instance computes them again and gets the same bits).

use crate::boundary::Model;
use serde::{Deserialize, Serialize};
use std::cell::OnceCell;
use std::ops::Deref;

/// The model (from `fmi2ExitInitializationMode` on), read through `Deref` as an
/// `Option<M>`, and its signals once computed.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(transparent, bound = "")]
pub struct Live<M: Model> {
    model: Option<M>,
    #[serde(skip)]
    signals: OnceCell<M::Reals>,
}

impl<M: Model> Default for Live<M> {
    /// No model yet: before initialization.
    fn default() -> Self {
        Live::new(None)
    }
}

impl<M: Model> Live<M> {
    pub fn new(model: Option<M>) -> Live<M> {
        Live {
            model,
            signals: OnceCell::new(),
        }
    }

    /// The model to change; its signals are computed again at the next read.
    pub fn as_mut(&mut self) -> Option<&mut M> {
        self.signals.take();
        self.model.as_mut()
    }

    /// The model's real signals ([`Model::reals`]), computed at the first read after a
    /// change; None without a model.
    pub fn signals(&self) -> Option<&M::Reals> {
        let model = self.model.as_ref()?;
        Some(self.signals.get_or_init(|| model.reals()))
    }
}

impl<M: Model> Deref for Live<M> {
    type Target = Option<M>;

    fn deref(&self) -> &Option<M> {
        &self.model
    }
}
