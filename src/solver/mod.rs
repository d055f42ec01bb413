//! Numerical methods: the Dormand–Prince 5(4) pair with dense output.
