//! RailVehicle instances are independent and may run in parallel threads: six instances with
//! different parameters (mounting errors, an off-centre load, the dip track file), stepped in
//! six threads, give results bit for bit equal to the same runs one after the other: every
//! output at every communication point, and the serialized FMU state every 0.1 s.

use crate::common::*;
use crate::parallel;
use fmu_interface::{Causality, FmiType};
use raildrive_core::vehicle::variables::RAILVEHICLE;

const INSTANCES: usize = 6;
const STEPS: usize = 150;
const H: f64 = 0.01;

#[derive(PartialEq, Debug)]
struct Record {
    outputs: Vec<Vec<u64>>,
    states: Vec<Vec<u8>>,
}

fn run(k: usize) -> Record {
    let f = Fmu::initializing(&format!("thread {k}"), STEPS as f64 * H);
    assert_eq!(f.set_real("motor.a", 40000.0), OK);
    assert_eq!(f.set_real("e_A2", 0.004 * k as f64), OK);
    assert_eq!(f.set_real("cy", 0.05 * k as f64), OK);
    if k % 2 == 1 {
        let track = root().join("validation/tracks/dip_left.csv");
        assert_eq!(f.set_string("track", track.to_str().expect("UTF-8")), OK);
    }
    assert_eq!(f.exit_initialization(), OK, "{}", f.last());
    let of = |t: FmiType| -> Vec<u32> {
        RAILVEHICLE
            .variables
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
        let mut bits: Vec<u64> = f.get_reals(&reals).iter().map(|x| x.to_bits()).collect();
        bits.extend(f.get_integers(&integers).iter().map(|x| *x as u64));
        bits.extend(f.get_booleans(&booleans).iter().map(|x| *x as u64));
        record.outputs.push(bits);
        if n % 10 == 0 {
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
