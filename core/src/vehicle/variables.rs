//! RailVehicle's interface: one declaration per variable of docs/vehicle.md section 7 (name,
//! binding, unit, rule, description), in value-reference order, and what the model
//! description says besides. Units, the `Mechanism` enumeration and the log categories are
//! the drive's ([`crate::model::variables`]).
//!
//! Start values are the model's defaults ([`VehicleParams::default`],
//! [`VehicleInputs::default`]); the checks of parameters and inputs are the rules declared
//! here.

use super::Vehicle;
use super::outputs::signal::{self, group, wheel};
use super::params::VehicleParams;
use super::rhs::VehicleInputs;
use super::rhs::ix;
use super::switching::COUNT;
use crate::model::Mechanism;
use crate::model::variables::{
    LOG_CATEGORIES, MECHANISM, U_J, U_KG, U_KG_M2, U_M, U_M_PER_S, U_M_PER_S2, U_N, U_N_M,
    U_N_M_PER_RAD, U_N_M_S_PER_RAD, U_ONE, U_RAD, U_RAD_PER_S, U_RAD_PER_S2, U_W,
};
use fmu_interface::{
    DefaultExperiment, ModelInterface, Quantities, Rule, Unit, Variable, field, text_field,
};

impl Quantities for Vehicle {
    type Params = VehicleParams;
    type Inputs = VehicleInputs;
    type Model = Vehicle;
}

/// The interface of the RailVehicle FMU.
pub static RAILVEHICLE: ModelInterface<Vehicle> = ModelInterface {
    name: "RailVehicle",
    description: "Rail vehicle with two redundancies: a rigid frame on four unilateral \
                  wheel contacts and two drive groups with a redundant frictional constraint \
                  each; Omarov et al., MJSS 5(23), 2014",
    version: env!("CARGO_PKG_VERSION"),
    units: UNITS,
    enumerations: &[&MECHANISM],
    log_categories: LOG_CATEGORIES,
    experiment: DEFAULT_EXPERIMENT,
    variables: VARIABLES,
    event_indicators: COUNT,
    default_params: VehicleParams::default,
    default_inputs: VehicleInputs::default,
};

/// Every unit a variable uses: the drive's and the track's stiffness and damping.
const UNITS: &[Unit] = &[
    U_ONE,
    U_M,
    U_KG,
    U_KG_M2,
    U_M_PER_S,
    U_RAD_PER_S,
    U_N,
    U_N_M,
    U_N_M_PER_RAD,
    U_N_M_S_PER_RAD,
    U_J,
    U_RAD,
    U_RAD_PER_S2,
    U_M_PER_S2,
    U_W,
    Unit {
        name: "1/s",
        base: &[("s", -1)],
        display: &[],
    },
    Unit {
        name: "1/s2",
        base: &[("s", -2)],
        display: &[],
    },
    Unit {
        name: "N/m",
        base: &[("kg", 1), ("s", -2)],
        display: &[("kN/mm", 1e-6)],
    },
    Unit {
        name: "N.s/m",
        base: &[("kg", 1), ("s", -1)],
        display: &[],
    },
];

/// The `DefaultExperiment`: the reference's cases (docs/vehicle.md section 9) run 3 to 8 s
/// at rtol 1e-10 with 1 ms outputs.
pub const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment {
    start_time: 0.0,
    stop_time: 3.0,
    tolerance: 1e-10,
    step_size: 0.001,
};

/// The kinetic / static friction ratio lies in (0, 1].
const FRACTION: Rule = Rule {
    ok: |v| v > 0.0 && v <= 1.0,
    text: "must lie in (0, 1]",
};
const POS: Rule = Rule::POSITIVE;
const NONNEG: Rule = Rule::NON_NEGATIVE;
const ANY: Rule = Rule::FINITE;

type V = Variable<Vehicle>;
type P = VehicleParams;
type I = VehicleInputs;

/// All variables; a value reference is an index into this table.
#[rustfmt::skip]
pub static VARIABLES: &[V] = &[
    V::enumeration("mechanism", &MECHANISM, |p| p.drive.mechanism as i32, |p, x| Mechanism::from_index(x).map(|m| p.drive.mechanism = m).is_some(), "both drive groups: 1 rigid_axle (statically indeterminate, paper eq. 2), 2 differential (paper eq. 7)"),
    V::parameter("J1", field!(P, drive.j1), "kg.m2", POS, "rotor moment of inertia of each drive group, reduced to the wheel axis"),
    V::parameter("J2", field!(P, drive.j2), "kg.m2", POS, "moment of inertia of each group's left branch (wheel 2)"),
    V::parameter("J3", field!(P, drive.j3), "kg.m2", POS, "moment of inertia of each group's right branch (wheel 3)"),
    V::parameter("c12", field!(P, drive.c12), "N.m/rad", POS, "torsional stiffness of each group's left branch"),
    V::parameter("c13", field!(P, drive.c13), "N.m/rad", POS, "torsional stiffness of each group's right branch"),
    V::parameter("b12", field!(P, drive.b12), "N.m.s/rad", NONNEG, "damping of each group's left branch"),
    V::parameter("b13", field!(P, drive.b13), "N.m.s/rad", NONNEG, "damping of each group's right branch"),
    V::parameter("motor.a", field!(P, drive.motor_a), "N.m", ANY, "motor characteristic M = a - b*w1 of each group: stall torque a"),
    V::parameter("motor.b", field!(P, drive.motor_b), "N.m.s/rad", NONNEG, "motor characteristic M = a - b*w1 of each group: slope b"),
    V::parameter("r_A2", field!(P, r[0]), "m", POS, "radius of wheel A2 (front left)"),
    V::parameter("r_A3", field!(P, r[1]), "m", POS, "radius of wheel A3 (front right)"),
    V::parameter("r_B2", field!(P, r[2]), "m", POS, "radius of wheel B2 (rear left)"),
    V::parameter("r_B3", field!(P, r[3]), "m", POS, "radius of wheel B3 (rear right)"),
    V::parameter("k", field!(P, drive.k), "m", NONNEG, "coefficient of rolling friction (a length)"),
    V::parameter("fk_ratio", field!(P, drive.fk_ratio), "1", FRACTION, "kinetic / static friction coefficient, in (0, 1]"),
    V::parameter("M", field!(P, frame.m), "kg", POS, "mass of the frame with everything it carries (assumption: four loads of 412 kN)"),
    V::parameter("Iy", field!(P, frame.iy), "kg.m2", POS, "pitch moment of inertia about the centre of mass (assumption)"),
    V::parameter("Ix", field!(P, frame.ix), "kg.m2", POS, "roll moment of inertia about the centre of mass (assumption)"),
    V::parameter("a", field!(P, frame.a), "m", POS, "half wheel base: wheel pairs at x = +a (A) and -a (B) (assumption)"),
    V::parameter("b", field!(P, frame.b), "m", POS, "half track gauge: left wheels at y = +b, right at -b (assumption)"),
    V::parameter("cx", field!(P, frame.cx), "m", ANY, "centre of mass ahead of the wheel rectangle's centre; |cx| < a"),
    V::parameter("cy", field!(P, frame.cy), "m", ANY, "centre of mass left of the wheel rectangle's centre; |cy| < b"),
    V::parameter("h", field!(P, frame.h), "m", NONNEG, "height of the centre of mass above rail level (weight transfer)"),
    V::parameter("kv", field!(P, frame.kv), "N/m", POS, "vertical stiffness of each wheel's track and suspension (assumption)"),
    V::parameter("dv", field!(P, frame.dv), "N.s/m", NONNEG, "vertical damping of each wheel's track and suspension (assumption)"),
    V::parameter("e_A2", field!(P, frame.e[0]), "m", ANY, "mounting error of wheel A2: positive, the wheel sits lower"),
    V::parameter("e_A3", field!(P, frame.e[1]), "m", ANY, "mounting error of wheel A3: positive, the wheel sits lower"),
    V::parameter("e_B2", field!(P, frame.e[2]), "m", ANY, "mounting error of wheel B2: positive, the wheel sits lower"),
    V::parameter("e_B3", field!(P, frame.e[3]), "m", ANY, "mounting error of wheel B3: positive, the wheel sits lower"),
    V::string_parameter("track", text_field!(P, track), "track file: CSV with the header s,z2,z3 (track position, left and right rail height, m; s increasing; linear between rows, constant beyond), an absolute path or one relative to the working directory; empty: a perfect track. Read at initialization"),
    V::input("A.tau_ext", field!(I, tau_ext[0]), "N.m", ANY, "external motor torque of drive group A, added to its characteristic").display("kN.m"),
    V::input("B.tau_ext", field!(I, tau_ext[1]), "N.m", ANY, "external motor torque of drive group B, added to its characteristic").display("kN.m"),
    V::input("A2.f0", field!(I, f0[0]), "1", NONNEG, "static friction (adhesion) coefficient of the rail under wheel A2"),
    V::input("A3.f0", field!(I, f0[1]), "1", NONNEG, "static friction (adhesion) coefficient of the rail under wheel A3"),
    V::input("B2.f0", field!(I, f0[2]), "1", NONNEG, "static friction (adhesion) coefficient of the rail under wheel B2"),
    V::input("B3.f0", field!(I, f0[3]), "1", NONNEG, "static friction (adhesion) coefficient of the rail under wheel B3"),
    V::input("A2.zr", field!(I, zr[0]), "m", ANY, "rail height offset under wheel A2, added to the track profile"),
    V::input("A3.zr", field!(I, zr[1]), "m", ANY, "rail height offset under wheel A3, added to the track profile"),
    V::input("B2.zr", field!(I, zr[2]), "m", ANY, "rail height offset under wheel B2, added to the track profile"),
    V::input("B3.zr", field!(I, zr[3]), "m", ANY, "rail height offset under wheel B3, added to the track profile"),
    V::input("A2.zr_rate", field!(I, zr_rate[0]), "m/s", ANY, "rate of A2.zr for model exchange, which has no input derivatives: the rail under wheel A2 moves at A2.zr_rate plus the input derivative of A2.zr (co-simulation's); give one of the two"),
    V::input("A3.zr_rate", field!(I, zr_rate[1]), "m/s", ANY, "rate of A3.zr for model exchange, which has no input derivatives: the rail under wheel A3 moves at A3.zr_rate plus the input derivative of A3.zr (co-simulation's); give one of the two"),
    V::input("B2.zr_rate", field!(I, zr_rate[2]), "m/s", ANY, "rate of B2.zr for model exchange, which has no input derivatives: the rail under wheel B2 moves at B2.zr_rate plus the input derivative of B2.zr (co-simulation's); give one of the two"),
    V::input("B3.zr_rate", field!(I, zr_rate[3]), "m/s", ANY, "rate of B3.zr for model exchange, which has no input derivatives: the rail under wheel B3 moves at B3.zr_rate plus the input derivative of B3.zr (co-simulation's); give one of the two"),
    V::output("A.M12", group(0, signal::M12), "N.m", "moment in group A's left branch, elastic plus dissipative").display("kN.m").depends_on(TWIST_A),
    V::output("A.M13", group(0, signal::M13), "N.m", "moment in group A's right branch, elastic plus dissipative").display("kN.m").depends_on(TWIST_A),
    V::output("A.w1", group(0, signal::W1), "rad/s", "rotor speed of group A, reduced to the wheel axis").display("rpm").depends_on(&["A.w1"]),
    V::output("A.M_motor", group(0, signal::M_MOTOR), "N.m", "motor torque of group A: a - b*w1 + tau_ext").display("kN.m").depends_on(&["A.w1", "A.tau_ext"]).initially_depends_on(&["motor.a", "A.tau_ext"]),
    V::output("A.M12_peak", group(0, signal::M12_PEAK), "N.m", "running maximum of abs(A.M12) over the internal solution").display("kN.m").on_all_knowns(),
    V::output("A.M13_peak", group(0, signal::M13_PEAK), "N.m", "running maximum of abs(A.M13) over the internal solution").display("kN.m").on_all_knowns(),
    V::output("B.M12", group(1, signal::M12), "N.m", "moment in group B's left branch, elastic plus dissipative").display("kN.m").depends_on(TWIST_B),
    V::output("B.M13", group(1, signal::M13), "N.m", "moment in group B's right branch, elastic plus dissipative").display("kN.m").depends_on(TWIST_B),
    V::output("B.w1", group(1, signal::W1), "rad/s", "rotor speed of group B, reduced to the wheel axis").display("rpm").depends_on(&["B.w1"]),
    V::output("B.M_motor", group(1, signal::M_MOTOR), "N.m", "motor torque of group B: a - b*w1 + tau_ext").display("kN.m").depends_on(&["B.w1", "B.tau_ext"]).initially_depends_on(&["motor.a", "B.tau_ext"]),
    V::output("B.M12_peak", group(1, signal::M12_PEAK), "N.m", "running maximum of abs(B.M12) over the internal solution").display("kN.m").on_all_knowns(),
    V::output("B.M13_peak", group(1, signal::M13_PEAK), "N.m", "running maximum of abs(B.M13) over the internal solution").display("kN.m").on_all_knowns(),
    V::output("A2.P", wheel(0, signal::P), "N", "vertical load on wheel A2; 0 while lifted").display("kN").depends_on(LOAD_A2).initially_depends_on(REST),
    V::output("A2.F", wheel(0, signal::F), "N", "tangential rail force on the vehicle at wheel A2, forward positive").display("kN").depends_on(ACCELERATION).initially_depends_on(DECISION),
    V::output("A2.v0", wheel(0, signal::V0), "m/s", "slip velocity of wheel A2: v - r_A2*w (> 0 skid, < 0 spin)").depends_on(&["v", "A2.w"]),
    V::output("A2.w", wheel(0, signal::W), "rad/s", "speed of wheel A2").display("rpm").depends_on(&["A2.w"]),
    V::output("A2.P_peak", wheel(0, signal::P_PEAK), "N", "running maximum of A2.P over the internal solution (touch-down shocks)").display("kN").on_all_knowns().initially_depends_on(REST),
    V::output("A2.P_min", wheel(0, signal::P_MIN), "N", "running minimum of A2.P over the internal solution").display("kN").on_all_knowns().initially_depends_on(REST),
    V::output("A2.W_slip", wheel(0, signal::W_SLIP), "J", "friction work dissipated at wheel A2 (a wear indicator)").depends_on(&["A2.W_slip"]),
    V::output("A3.P", wheel(1, signal::P), "N", "vertical load on wheel A3; 0 while lifted").display("kN").depends_on(LOAD_A3).initially_depends_on(REST),
    V::output("A3.F", wheel(1, signal::F), "N", "tangential rail force on the vehicle at wheel A3, forward positive").display("kN").depends_on(ACCELERATION).initially_depends_on(DECISION),
    V::output("A3.v0", wheel(1, signal::V0), "m/s", "slip velocity of wheel A3: v - r_A3*w (> 0 skid, < 0 spin)").depends_on(&["v", "A3.w"]),
    V::output("A3.w", wheel(1, signal::W), "rad/s", "speed of wheel A3").display("rpm").depends_on(&["A3.w"]),
    V::output("A3.P_peak", wheel(1, signal::P_PEAK), "N", "running maximum of A3.P over the internal solution (touch-down shocks)").display("kN").on_all_knowns().initially_depends_on(REST),
    V::output("A3.P_min", wheel(1, signal::P_MIN), "N", "running minimum of A3.P over the internal solution").display("kN").on_all_knowns().initially_depends_on(REST),
    V::output("A3.W_slip", wheel(1, signal::W_SLIP), "J", "friction work dissipated at wheel A3 (a wear indicator)").depends_on(&["A3.W_slip"]),
    V::output("B2.P", wheel(2, signal::P), "N", "vertical load on wheel B2; 0 while lifted").display("kN").depends_on(LOAD_B2).initially_depends_on(REST),
    V::output("B2.F", wheel(2, signal::F), "N", "tangential rail force on the vehicle at wheel B2, forward positive").display("kN").depends_on(ACCELERATION).initially_depends_on(DECISION),
    V::output("B2.v0", wheel(2, signal::V0), "m/s", "slip velocity of wheel B2: v - r_B2*w (> 0 skid, < 0 spin)").depends_on(&["v", "B2.w"]),
    V::output("B2.w", wheel(2, signal::W), "rad/s", "speed of wheel B2").display("rpm").depends_on(&["B2.w"]),
    V::output("B2.P_peak", wheel(2, signal::P_PEAK), "N", "running maximum of B2.P over the internal solution (touch-down shocks)").display("kN").on_all_knowns().initially_depends_on(REST),
    V::output("B2.P_min", wheel(2, signal::P_MIN), "N", "running minimum of B2.P over the internal solution").display("kN").on_all_knowns().initially_depends_on(REST),
    V::output("B2.W_slip", wheel(2, signal::W_SLIP), "J", "friction work dissipated at wheel B2 (a wear indicator)").depends_on(&["B2.W_slip"]),
    V::output("B3.P", wheel(3, signal::P), "N", "vertical load on wheel B3; 0 while lifted").display("kN").depends_on(LOAD_B3).initially_depends_on(REST),
    V::output("B3.F", wheel(3, signal::F), "N", "tangential rail force on the vehicle at wheel B3, forward positive").display("kN").depends_on(ACCELERATION).initially_depends_on(DECISION),
    V::output("B3.v0", wheel(3, signal::V0), "m/s", "slip velocity of wheel B3: v - r_B3*w (> 0 skid, < 0 spin)").depends_on(&["v", "B3.w"]),
    V::output("B3.w", wheel(3, signal::W), "rad/s", "speed of wheel B3").display("rpm").depends_on(&["B3.w"]),
    V::output("B3.P_peak", wheel(3, signal::P_PEAK), "N", "running maximum of B3.P over the internal solution (touch-down shocks)").display("kN").on_all_knowns().initially_depends_on(REST),
    V::output("B3.P_min", wheel(3, signal::P_MIN), "N", "running minimum of B3.P over the internal solution").display("kN").on_all_knowns().initially_depends_on(REST),
    V::output("B3.W_slip", wheel(3, signal::W_SLIP), "J", "friction work dissipated at wheel B3 (a wear indicator)").depends_on(&["B3.W_slip"]),
    V::integer_output("A2.mode", |m| m.wheel_mode(0), "contact mode of wheel A2: 0 stick, +1 skid, -1 spin; lifted: the sign of A2.v0").on_all_knowns().initially_depends_on(DECISION),
    V::integer_output("A3.mode", |m| m.wheel_mode(1), "contact mode of wheel A3: 0 stick, +1 skid, -1 spin; lifted: the sign of A3.v0").on_all_knowns().initially_depends_on(DECISION),
    V::integer_output("B2.mode", |m| m.wheel_mode(2), "contact mode of wheel B2: 0 stick, +1 skid, -1 spin; lifted: the sign of B2.v0").on_all_knowns().initially_depends_on(DECISION),
    V::integer_output("B3.mode", |m| m.wheel_mode(3), "contact mode of wheel B3: 0 stick, +1 skid, -1 spin; lifted: the sign of B3.v0").on_all_knowns().initially_depends_on(DECISION),
    V::boolean_output("A2.contact", |m| m.contact(0), "wheel A2 is in contact with its rail").on_all_knowns().initially_depends_on(REST),
    V::boolean_output("A3.contact", |m| m.contact(1), "wheel A3 is in contact with its rail").on_all_knowns().initially_depends_on(REST),
    V::boolean_output("B2.contact", |m| m.contact(2), "wheel B2 is in contact with its rail").on_all_knowns().initially_depends_on(REST),
    V::boolean_output("B3.contact", |m| m.contact(3), "wheel B3 is in contact with its rail").on_all_knowns().initially_depends_on(REST),
    V::integer_output("A2.slips", |m| m.slips(0) as i32, "number of stick -> slip transitions of wheel A2 (a touch-down in slip is not one)").on_all_knowns().initially_depends_on(DECISION),
    V::integer_output("A3.slips", |m| m.slips(1) as i32, "number of stick -> slip transitions of wheel A3 (a touch-down in slip is not one)").on_all_knowns().initially_depends_on(DECISION),
    V::integer_output("B2.slips", |m| m.slips(2) as i32, "number of stick -> slip transitions of wheel B2 (a touch-down in slip is not one)").on_all_knowns().initially_depends_on(DECISION),
    V::integer_output("B3.slips", |m| m.slips(3) as i32, "number of stick -> slip transitions of wheel B3 (a touch-down in slip is not one)").on_all_knowns().initially_depends_on(DECISION),
    V::integer_output("A2.lift_offs", |m| m.lift_offs(0) as i32, "number of lift-offs of wheel A2").on_all_knowns().initially_depends_on(REST),
    V::integer_output("A3.lift_offs", |m| m.lift_offs(1) as i32, "number of lift-offs of wheel A3").on_all_knowns().initially_depends_on(REST),
    V::integer_output("B2.lift_offs", |m| m.lift_offs(2) as i32, "number of lift-offs of wheel B2").on_all_knowns().initially_depends_on(REST),
    V::integer_output("B3.lift_offs", |m| m.lift_offs(3) as i32, "number of lift-offs of wheel B3").on_all_knowns().initially_depends_on(REST),
    V::output("v", signal::V, "m/s", "vehicle velocity, forward positive").depends_on(&["v"]),
    V::output("x", signal::X, "m", "vehicle position along the track").depends_on(&["x"]),
    V::output("z", signal::Z, "m", "heave of the wheel rectangle's centre, from the unloaded perfect track").depends_on(&["z"]).initially_depends_on(REST),
    V::output("sx", signal::SX, "1", "pitch slope of the frame, front up positive").depends_on(&["sx"]).initially_depends_on(REST),
    V::output("sy", signal::SY, "1", "roll slope of the frame, left up positive").depends_on(&["sy"]).initially_depends_on(REST),
    V::boolean_output("at_rest", Vehicle::at_rest, "the vehicle is held at rest by rolling resistance").on_all_knowns().initially_depends_on(DECISION),
    V::output("E_motor", signal::E_MOTOR, "J", "work done by both motors").depends_on(&["E_motor"]),
    V::output("E_kinetic", signal::E_KINETIC, "J", "kinetic energy: rotating parts, translation, frame heave, pitch and roll").depends_on(KINETIC),
    V::output("E_elastic", signal::E_ELASTIC, "J", "elastic energy: the shafts and the track springs in contact").depends_on(ELASTIC).initially_depends_on(REST),
    V::output("E_potential", signal::E_POTENTIAL, "J", "change of the frame's gravity potential since the start").depends_on(&["z", "sx", "sy"]),
    V::output("E_damping", signal::E_DAMPING, "J", "energy dissipated by the shaft and track damping").depends_on(&["E_damping_shafts", "E_damping_track"]),
    V::output("E_rolling", signal::E_ROLLING, "J", "energy dissipated by rolling resistance").depends_on(&["E_rolling"]),
    V::output("E_released", signal::E_RELEASED, "J", "track spring energy released at lift-offs, less that taken up at touch-downs").on_all_knowns(),
    V::output("W_rail", signal::W_RAIL, "J", "work of the moving rails (rail-height inputs and the profile under a moving wheel)").depends_on(&["W_rail"]),
    V::output("W_transfer", signal::W_TRANSFER, "J", "work of the weight-transfer term h*F_total on the frame's pitch").depends_on(&["W_transfer"]),
    V::state("A.phi1", ix::PHI1, "rad", "rotor angle of group A, reduced to the wheel axis (a continuous state)"),
    V::state("A.q2", ix::Q2, "rad", "twist of group A's left branch (a continuous state)"),
    V::state("A.q3", ix::Q3, "rad", "twist of group A's right branch (a continuous state)"),
    V::state("A.delta", ix::DELTA, "rad", "differential of group A: half the angle between its output shafts, 0 for the rigid axle (a continuous state)"),
    V::state("B.phi1", ix::GROUP + ix::PHI1, "rad", "rotor angle of group B, reduced to the wheel axis (a continuous state)"),
    V::state("B.q2", ix::GROUP + ix::Q2, "rad", "twist of group B's left branch (a continuous state)"),
    V::state("B.q3", ix::GROUP + ix::Q3, "rad", "twist of group B's right branch (a continuous state)"),
    V::state("B.delta", ix::GROUP + ix::DELTA, "rad", "differential of group B: half the angle between its output shafts, 0 for the rigid axle (a continuous state)"),
    V::state("z_rate", ix::DQ, "m/s", "heave rate of the frame (a continuous state)"),
    V::state("sx_rate", ix::DQ + 1, "1/s", "pitch rate of the frame (a continuous state)"),
    V::state("sy_rate", ix::DQ + 2, "1/s", "roll rate of the frame (a continuous state)"),
    V::state("E_damping_shafts", ix::E_SHAFT, "J", "energy dissipated by the shaft damping (a continuous state; E_damping less the track's)"),
    V::state("E_damping_track", ix::E_TRACK, "J", "energy dissipated by the track damping (a continuous state)"),
    V::derivative("der(A.phi1)", (ix::PHI1, "A.phi1"), "rad/s", &["A.w1"], "rotor speed of group A"),
    V::derivative("der(A.w1)", (ix::W1, "A.w1"), "rad/s2", ROTOR_A, "rotor acceleration of group A"),
    V::derivative("der(A.q2)", (ix::Q2, "A.q2"), "rad/s", TWIST_A, "twist rate of group A's left branch"),
    V::derivative("der(A2.w)", (ix::W2, "A2.w"), "rad/s2", ACCELERATION, "acceleration of wheel A2"),
    V::derivative("der(A.q3)", (ix::Q3, "A.q3"), "rad/s", TWIST_A, "twist rate of group A's right branch"),
    V::derivative("der(A3.w)", (ix::W3, "A3.w"), "rad/s2", ACCELERATION, "acceleration of wheel A3"),
    V::derivative("der(A.delta)", (ix::DELTA, "A.delta"), "rad/s", TWIST_A, "rate of group A's differential half angle"),
    V::derivative("der(B.phi1)", (ix::GROUP + ix::PHI1, "B.phi1"), "rad/s", &["B.w1"], "rotor speed of group B"),
    V::derivative("der(B.w1)", (ix::GROUP + ix::W1, "B.w1"), "rad/s2", ROTOR_B, "rotor acceleration of group B"),
    V::derivative("der(B.q2)", (ix::GROUP + ix::Q2, "B.q2"), "rad/s", TWIST_B, "twist rate of group B's left branch"),
    V::derivative("der(B2.w)", (ix::GROUP + ix::W2, "B2.w"), "rad/s2", ACCELERATION, "acceleration of wheel B2"),
    V::derivative("der(B.q3)", (ix::GROUP + ix::Q3, "B.q3"), "rad/s", TWIST_B, "twist rate of group B's right branch"),
    V::derivative("der(B3.w)", (ix::GROUP + ix::W3, "B3.w"), "rad/s2", ACCELERATION, "acceleration of wheel B3"),
    V::derivative("der(B.delta)", (ix::GROUP + ix::DELTA, "B.delta"), "rad/s", TWIST_B, "rate of group B's differential half angle"),
    V::derivative("der(x)", (ix::X, "x"), "m/s", &["v"], "vehicle velocity, as the derivative of x"),
    V::derivative("der(v)", (ix::V, "v"), "m/s2", ACCELERATION, "vehicle acceleration"),
    V::derivative("der(z)", (ix::Q, "z"), "m/s", &["z_rate"], "heave rate"),
    V::derivative("der(sx)", (ix::Q + 1, "sx"), "1/s", &["sx_rate"], "pitch rate"),
    V::derivative("der(sy)", (ix::Q + 2, "sy"), "1/s", &["sy_rate"], "roll rate"),
    V::derivative("der(z_rate)", (ix::DQ, "z_rate"), "m/s2", ACCELERATION, "heave acceleration"),
    V::derivative("der(sx_rate)", (ix::DQ + 1, "sx_rate"), "1/s2", ACCELERATION, "pitch acceleration"),
    V::derivative("der(sy_rate)", (ix::DQ + 2, "sy_rate"), "1/s2", LOADS, "roll acceleration"),
    V::derivative("der(E_motor)", (ix::E_MOTOR, "E_motor"), "W", &["A.w1", "B.w1", "A.tau_ext", "B.tau_ext"], "power of both motors"),
    V::derivative("der(E_damping_shafts)", (ix::E_SHAFT, "E_damping_shafts"), "W", TWISTS, "power dissipated by the shaft damping"),
    V::derivative("der(E_rolling)", (ix::E_ROLL, "E_rolling"), "W", ROLLING, "power dissipated by rolling resistance"),
    V::derivative("der(A2.W_slip)", (ix::W_SLIP, "A2.W_slip"), "W", SLIP_A2, "friction power at wheel A2"),
    V::derivative("der(A3.W_slip)", (ix::W_SLIP + 1, "A3.W_slip"), "W", SLIP_A3, "friction power at wheel A3"),
    V::derivative("der(B2.W_slip)", (ix::W_SLIP + 2, "B2.W_slip"), "W", SLIP_B2, "friction power at wheel B2"),
    V::derivative("der(B3.W_slip)", (ix::W_SLIP + 3, "B3.W_slip"), "W", SLIP_B3, "friction power at wheel B3"),
    V::derivative("der(E_damping_track)", (ix::E_TRACK, "E_damping_track"), "W", LOADS, "power dissipated by the track damping"),
    V::derivative("der(W_rail)", (ix::W_RAIL, "W_rail"), "W", LOADS, "power of the moving rails"),
    V::derivative("der(W_transfer)", (ix::W_TRANSFER, "W_transfer"), "W", ACCELERATION, "power of the weight-transfer term"),
];

/// The lists below joined, at compile time: `N` must be the sum of their lengths.
const fn union<const N: usize>(parts: &[&[&'static str]]) -> [&'static str; N] {
    let mut out = [""; N];
    let (mut k, mut i) = (0, 0);
    while i < parts.len() {
        let mut j = 0;
        while j < parts[i].len() {
            out[k] = parts[i][j];
            (k, j) = (k + 1, j + 1);
        }
        i += 1;
    }
    assert!(k == N, "the length of a dependency union");
    out
}

/// The arguments of drive group A's branch moments and twist rates: its rotor and wheel
/// speeds and its twists (`model::dynamics::branches`; with the differential both moments
/// and the rates of both twists take all five). The angles and the energy integrals enter no
/// equation.
const TWIST_A: &[&str] = &["A.w1", "A.q2", "A2.w", "A.q3", "A3.w"];
const TWIST_B: &[&str] = &["B.w1", "B.q2", "B2.w", "B.q3", "B3.w"];
/// The rotor's acceleration: the branch moments and the motor torque (no constraint acts
/// on the rotor).
const ROTOR_A: &[&str] = &union::<6>(&[TWIST_A, &["A.tau_ext"]]);
const ROTOR_B: &[&str] = &union::<6>(&[TWIST_B, &["B.tau_ext"]]);
/// The shaft damping's power: both groups' twist rates.
const TWISTS: &[&str] = &union::<10>(&[TWIST_A, TWIST_B]);
/// The frame's position along the track (the profile under each wheel), speed, coordinates
/// and their rates.
const FRAME: &[&str] = &["x", "v", "z", "sx", "sy", "z_rate", "sx_rate", "sy_rate"];
/// The rail-height inputs and their rates.
const ZR: &[&str] = &["A2.zr", "A3.zr", "B2.zr", "B3.zr"];
const ZR_RATE: &[&str] = &["A2.zr_rate", "A3.zr_rate", "B2.zr_rate", "B3.zr_rate"];
/// The friction coefficients.
const F0: &[&str] = &["A2.f0", "A3.f0", "B2.f0", "B3.f0"];
/// What the loads P_j = kv d_j + dv d_j' take (docs/vehicle.md section 2): the frame's
/// coordinates and rates, the rail heights and their rate inputs, and the profile under the
/// wheel at its track position x + x_j, whose rate is the slope times v. The roll
/// acceleration takes the loads only: the traction's moment h F_total acts on the pitch
/// (section 3), and about the centre of mass the roll sees none of it. The track damping's
/// power and the rails' work take the compressions, their rates and the loads.
const LOADS: &[&str] = &union::<16>(&[FRAME, ZR, ZR_RATE]);
/// The wheels' and the vehicle's accelerations, the rail forces, the frame's heave and pitch
/// accelerations and the weight transfer's power, over all modes: a moving vehicle's v'
/// couples every sticking wheel of both groups (their branch moments and rolling resistances
/// k P_j), a sticking wheel's force is what is left of its branch moment, the slipping
/// wheels' kinetic forces take f0_j P_j, and F_total = M v' drives the pitch. Not the motor
/// torques: they reach the wheels through the twists only.
const ACCELERATION: &[&str] = &union::<30>(&[TWISTS, F0, LOADS]);
/// The rolling losses R_j w_j: a turning wheel's R_j = k P_j s_j takes its load; where
/// R_j takes the branch moments and the friction (a held wheel, the shared moments at
/// rest) the wheel stands, w_j = 0.
const ROLLING: &[&str] = &union::<20>(&[&["A2.w", "A3.w", "B2.w", "B3.w"], LOADS]);
/// One wheel's load P_j = max(kv d_j + dv d_j', 0) while in contact: the frame's position
/// (the profile under the wheel), speed, coordinates and rates, and its own rail's height and
/// rate inputs.
const LOAD_A2: &[&str] = &union::<10>(&[FRAME, &["A2.zr", "A2.zr_rate"]]);
const LOAD_A3: &[&str] = &union::<10>(&[FRAME, &["A3.zr", "A3.zr_rate"]]);
const LOAD_B2: &[&str] = &union::<10>(&[FRAME, &["B2.zr", "B2.zr_rate"]]);
const LOAD_B3: &[&str] = &union::<10>(&[FRAME, &["B3.zr", "B3.zr_rate"]]);
/// A wheel's friction power -F_j v0_j while it slips: F_j = -c_j fk_ratio f0_j P_j, its own
/// load, and v0_j = v - r_j w_j.
const SLIP_A2: &[&str] = &union::<12>(&[&["A2.w", "A2.f0"], LOAD_A2]);
const SLIP_A3: &[&str] = &union::<12>(&[&["A3.w", "A3.f0"], LOAD_A3]);
const SLIP_B2: &[&str] = &union::<12>(&[&["B2.w", "B2.f0"], LOAD_B2]);
const SLIP_B3: &[&str] = &union::<12>(&[&["B3.w", "B3.f0"], LOAD_B3]);
/// The kinetic energy: the vehicle's speed, the frame's rates (its mass matrix) and the six
/// rotating speeds.
const KINETIC: &[&str] = &[
    "v", "z_rate", "sx_rate", "sy_rate", "A.w1", "A2.w", "A3.w", "B.w1", "B2.w", "B3.w",
];
/// The elastic energy: the four twists and the compressions of the springs in contact,
/// d_j = zeta_j - X_j . q + e_j with the rail height zeta_j under the wheel (the profile at
/// its track position, the rail-height input); not the rates.
const ELASTIC: &[&str] =
    &union::<12>(&[&["A.q2", "A.q3", "B.q2", "B.q3", "x", "z", "sx", "sy"], ZR]);

/// What the static start depends on (docs/vehicle.md section 5): the frame, its contacts
/// and the rails under them. The loads, the frame's coordinates and the contacts at the
/// start follow from these.
const REST: &[&str] = &union::<17>(&[
    &[
        "M", "Iy", "Ix", "a", "b", "cx", "cy", "kv", "dv", "e_A2", "e_A3", "e_B2", "e_B3",
    ],
    ZR,
]);
/// What the start's mode decision depends on besides: the drives, the friction and the
/// motor torques (a wheel at zero load slips at once, a motor beyond the rolling capacity
/// moves the vehicle off).
const DECISION: &[&str] = &union::<39>(&[
    REST,
    &[
        "mechanism",
        "J1",
        "J2",
        "J3",
        "c12",
        "c13",
        "b12",
        "b13",
        "motor.a",
        "motor.b",
        "r_A2",
        "r_A3",
        "r_B2",
        "r_B3",
        "k",
        "fk_ratio",
    ],
    F0,
    &["A.tau_ext", "B.tau_ext"],
]);

#[cfg(test)]
mod tests;
