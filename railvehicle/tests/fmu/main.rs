//! The RailVehicle FMU's integration tests, in one test binary (one link of the release
//! profile's fat LTO instead of one per file): the committed descriptions against the
//! generated ones, and the packaged binary through its C API (`common`): RailVehicle's rows of
//! the bad-input rules and parallel instances in co-simulation (`bad_input`, `threads`) and in
//! model exchange (`exchange`: its ME bad-input rows, the state machine's spot check, an ME
//! FMU state continued bit for bit, ME instances in threads, over `euler`'s master); and the
//! library's own exports in-process (`direct`): no allocation per step (`alloc`, under the
//! counting global allocator).

mod alloc;
mod bad_input;
mod common;
#[path = "../../../tests/support/counting.rs"]
mod counting;
#[path = "../support/direct.rs"]
mod direct;
#[path = "../../../tests/support/euler.rs"]
mod euler;
mod exchange;
mod model_description;
#[path = "../../../tests/support/parallel.rs"]
mod parallel;
mod threads;
