//! Instances are independent and may run in parallel threads (docs/interface.md): eight
//! instances with different parameters, stepped in eight threads, give results bit for bit
//! equal to the same runs one after the other — every output at every communication point,
//! and the serialized FMU state every second.

mod capi;
mod packaged;
#[path = "support/parallel.rs"]
mod parallel;

use capi::*;
use fmu_interface::{Causality, FmiType};
use packaged::vr;
use raildrive::model::variables::VARIABLES;

const INSTANCES: usize = 8;
const STEPS: usize = 6000;
const H: f64 = 0.01;

/// What one run produced: the bits of every output after every step, and serialized states.
#[derive(PartialEq, Debug)]
struct Record {
    outputs: Vec<Vec<u64>>,
    states: Vec<Vec<u8>>,
}

/// Run `k`: wheel radius r3 and the motor torque differ per instance, so that the wheels slip
/// at different times.
fn run(k: usize) -> Record {
    let r3 = 0.5011 + 2e-4 * k as f64;
    let tau = 500.0 * k as f64;
    let f = Fmu::initialized(
        &format!("thread {k}"),
        &[("r3", r3), ("tau_ext", tau)],
        None,
    );
    let of = |t: FmiType| -> Vec<u32> {
        VARIABLES
            .iter()
            .filter(|v| v.causality() == Causality::Output && v.fmi_type() == t)
            .map(|v| vr(v.name))
            .collect()
    };
    let (reals, integers, booleans) = (
        of(FmiType::Real),
        of(FmiType::Integer),
        of(FmiType::Boolean),
    );
    let mut record = Record {
        outputs: vec![],
        states: vec![],
    };
    for n in 1..=STEPS {
        assert_eq!(
            f.step((n - 1) as f64 * H, H),
            OK,
            "run {k} step {n}: {}",
            f.last()
        );
        let mut bits: Vec<u64> = f
            .get_reals(&reals)
            .expect("outputs")
            .iter()
            .map(|x| x.to_bits())
            .collect();
        let mut ints = vec![0; integers.len() + booleans.len()];
        let (i, b) = ints.split_at_mut(integers.len());
        // SAFETY: arrays of the references' lengths.
        unsafe {
            assert_eq!(
                lib().fmi2GetInteger(f.c, integers.as_ptr(), i.len(), i.as_mut_ptr()),
                OK
            );
            assert_eq!(
                lib().fmi2GetBoolean(f.c, booleans.as_ptr(), b.len(), b.as_mut_ptr()),
                OK
            );
        }
        bits.extend(ints.iter().map(|x| *x as u64));
        record.outputs.push(bits);
        if n % 100 == 0 {
            record.states.push(f.snapshot());
        }
    }
    record
}

#[test]
fn parallel_instances_equal_serial_ones_bit_for_bit() {
    parallel::assert_parallel_runs_equal_serial_ones(INSTANCES, run, |r: &Record| {
        r.outputs.last().cloned()
    });
}
