//! Numerical methods: the Dormand–Prince 5(4) pair with dense output, and the location of
//! zero crossings on the dense output.

pub mod dopri5;
pub mod roots;

pub use dopri5::{Attempt, Controller, DIM, Dense, Rhs, Tolerance, Vector, initial_step};
pub use roots::bracket_crossing;
