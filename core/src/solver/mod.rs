//! Numerical methods, generic over the state dimension N and knowing nothing of the drive:
//! the Dormand–Prince 5(4) pair with its continuous extension, and the location of zero
//! crossings on that extension.
//!
//! - [`rhs`]: the problem y' = f(t, y), [`Rhs<N>`] on [`Vector<N>`] = `[f64; N]`;
//! - `tableau`: the Dormand–Prince coefficients;
//! - [`dopri5`]: one step ([`Controller::attempt`]), the step-size controller and
//!   [`initial_step`];
//! - [`dense`]: the continuous extension of an accepted step, [`Dense<N>`];
//! - [`tolerance`]: the error norm, [`Tolerance<N>`];
//! - [`roots`]: [`bracket_crossing`], a downward zero crossing of a scalar function;
//! - `serde_array`: serde for `[T; N]` at any N, so that [`Dense<N>`] and
//!   [`Tolerance<N>`] serialize exactly as fixed arrays always did.
//!
//! The tests in `tests.rs` check the method alone against known solutions: its order, the
//! accuracy of the dense output, the rejection path and event location.

pub mod dense;
pub mod dopri5;
pub mod rhs;
pub mod roots;
mod serde_array;
mod tableau;
pub mod tolerance;

#[cfg(test)]
mod tests;

pub use dense::Dense;
pub use dopri5::{Attempt, Controller, initial_step};
pub use rhs::{Rhs, Vector};
pub use roots::bracket_crossing;
pub use tolerance::Tolerance;
