//! The problem the solver integrates: y' = f(t, y) with a state of N components.

/// A state vector of N components.
pub type Vector<const N: usize> = [f64; N];

/// Right-hand side y' = f(t, y) of an N-dimensional system.
pub trait Rhs<const N: usize> {
    /// Writes f(t, y) into `dy`.
    fn eval(&self, t: f64, y: &Vector<N>, dy: &mut Vector<N>);
}
