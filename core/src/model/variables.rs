//! RailDrive's interface: one declaration per variable (name, binding, unit, rule,
//! description, dependencies), in value-reference order, and what the model description says
//! besides (units, the `Mechanism` enumeration, log categories, the default experiment).
//!
//! Start values are the model's defaults ([`Params::default`], [`Inputs::default`]); the
//! checks of parameters and inputs are the rules declared here. Adding a parameter therefore
//! touches the model (a field of [`Params`] and its default) and one line of [`VARIABLES`].

use super::dynamics::{EVENT_INDICATORS, ix};
use super::{Drive, Inputs, Mechanism, Params, Signal, Wheel};
use fmu_interface::{
    DefaultExperiment, EnumType, LogCategory, ModelInterface, Quantities, Rule, Unit, Variable,
    field,
};

impl Quantities for Drive {
    type Params = Params;
    type Inputs = Inputs;
    type Model = Drive;
}

/// The interface of the RailDrive FMU.
pub static RAILDRIVE: ModelInterface<Drive> = ModelInterface {
    name: "RailDrive",
    description: "Rail vehicle drive with a redundant frictional constraint (rigid axle, \
                  self-oscillating) or an ideal differential; Omarov et al., MJSS 5(23), 2014",
    version: env!("CARGO_PKG_VERSION"),
    units: UNITS,
    enumerations: &[&MECHANISM],
    log_categories: LOG_CATEGORIES,
    experiment: DEFAULT_EXPERIMENT,
    variables: VARIABLES,
    event_indicators: EVENT_INDICATORS,
    default_params: Params::default,
    default_inputs: Inputs::default,
};

/// The units of the drive's variables, each named for the vehicle's list to share.
pub(crate) const U_ONE: Unit = Unit {
    name: "1",
    base: &[],
    display: &[],
};

pub(crate) const U_M: Unit = Unit {
    name: "m",
    base: &[("m", 1)],
    display: &[],
};

pub(crate) const U_KG: Unit = Unit {
    name: "kg",
    base: &[("kg", 1)],
    display: &[],
};

pub(crate) const U_KG_M2: Unit = Unit {
    name: "kg.m2",
    base: &[("kg", 1), ("m", 2)],
    display: &[],
};

pub(crate) const U_M_PER_S: Unit = Unit {
    name: "m/s",
    base: &[("m", 1), ("s", -1)],
    display: &[("km/h", 3.6)],
};

pub(crate) const U_RAD: Unit = Unit {
    name: "rad",
    base: &[("rad", 1)],
    display: &[],
};

pub(crate) const U_RAD_PER_S: Unit = Unit {
    name: "rad/s",
    base: &[("s", -1), ("rad", 1)],
    display: &[("rpm", 60.0 / (2.0 * std::f64::consts::PI))],
};

pub(crate) const U_M_PER_S2: Unit = Unit {
    name: "m/s2",
    base: &[("m", 1), ("s", -2)],
    display: &[],
};

pub(crate) const U_RAD_PER_S2: Unit = Unit {
    name: "rad/s2",
    base: &[("s", -2), ("rad", 1)],
    display: &[],
};

pub(crate) const U_W: Unit = Unit {
    name: "W",
    base: &[("kg", 1), ("m", 2), ("s", -3)],
    display: &[("kW", 0.001)],
};

pub(crate) const U_N: Unit = Unit {
    name: "N",
    base: &[("kg", 1), ("m", 1), ("s", -2)],
    display: &[("kN", 0.001)],
};

pub(crate) const U_N_M: Unit = Unit {
    name: "N.m",
    base: &[("kg", 1), ("m", 2), ("s", -2)],
    display: &[("kN.m", 0.001)],
};

pub(crate) const U_N_M_PER_RAD: Unit = Unit {
    name: "N.m/rad",
    base: &[("kg", 1), ("m", 2), ("s", -2), ("rad", -1)],
    display: &[],
};

pub(crate) const U_N_M_S_PER_RAD: Unit = Unit {
    name: "N.m.s/rad",
    base: &[("kg", 1), ("m", 2), ("s", -1), ("rad", -1)],
    display: &[],
};

pub(crate) const U_J: Unit = Unit {
    name: "J",
    base: &[("kg", 1), ("m", 2), ("s", -2)],
    display: &[("kJ", 0.001)],
};

/// Every unit a variable uses.
const UNITS: &[Unit] = &[
    U_ONE,
    U_M,
    U_KG,
    U_KG_M2,
    U_M_PER_S,
    U_RAD,
    U_RAD_PER_S,
    U_M_PER_S2,
    U_RAD_PER_S2,
    U_W,
    U_N,
    U_N_M,
    U_N_M_PER_RAD,
    U_N_M_S_PER_RAD,
    U_J,
];

/// The `Mechanism` enumeration; its values are [`Mechanism`]'s discriminants.
pub static MECHANISM: EnumType = EnumType {
    name: "Mechanism",
    items: &[
        (
            "rigid_axle",
            Mechanism::RigidAxle as i32,
            "both branches driven from one rotor angle: statically indeterminate (paper eq. 2)",
        ),
        (
            "differential",
            Mechanism::Differential as i32,
            "ideal massless differential: M12 = M13 at every instant (paper eq. 7)",
        ),
    ],
};

/// Log categories; `logAll` switches all of them.
#[rustfmt::skip]
pub(crate) const LOG_CATEGORIES: &[LogCategory] = &[
    LogCategory { name: "logEvents", description: "every contact-mode and rolling-direction change: time, wheel, old and new mode, force and limit" },
    LogCategory { name: "logStatusWarning", description: "warnings (fmi2Warning)" },
    LogCategory { name: "logStatusDiscard", description: "steps the FMU could not complete (fmi2Discard)" },
    LogCategory { name: "logStatusError", description: "errors (fmi2Error): the function, the variable and the offending value" },
    LogCategory { name: "logAll", description: "all of the above" },
];

/// The `DefaultExperiment`: the paper case. Its tolerance, 1e-10, puts the slip events within
/// about 1e-8 s of the converged solution (at 1e-6 they drift by up to 0.3 ms over three
/// wind-up cycles, at 1e-8 by 2 us) for 30 % more integration work than 1e-8 (the paper case's
/// step is mostly limited by stability, not accuracy).
pub const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment {
    start_time: 0.0,
    stop_time: 60.0,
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

/// What the rail forces depend on, over all contact modes: a slipping contact's force on its
/// friction coefficient and load, a sticking one's (a constraint reaction) on everything the
/// accelerations do. (The contact modes they decide change only at events.)
const RAIL_FORCE: &[&str] = ACCELERATION;

/// What the rotor's acceleration depends on: the branch moments (twists and speeds) and the
/// motor's torque; no constraint acts on the rotor. Every dependency list is checked against
/// the exact Jacobian in every mode set of both mechanisms (`model::tangent`'s tests).
const ROTOR_ACCELERATION: &[&str] = &["w1", "e2", "w2", "e3", "w3", "tau_ext"];
/// What the wheels' and the vehicle's accelerations depend on, over all contact modes: the
/// branch moments and the sliding elements' forces (friction coefficients and loads).
const ACCELERATION: &[&str] = &["w1", "e2", "w2", "e3", "w3", "f0_2", "f0_3", "P2", "P3"];
/// What the twist rates depend on (the differential's delta' takes all of them).
const TWIST_RATE: &[&str] = &["w1", "e2", "w2", "e3", "w3"];

type V = Variable<Drive>;

/// All variables; a value reference is an index into this table.
#[rustfmt::skip]
pub static VARIABLES: &[V] = &[
    V::enumeration("mechanism", &MECHANISM, |p| p.mechanism as i32, |p, x| Mechanism::from_index(x).map(|m| p.mechanism = m).is_some(), "1 rigid_axle (statically indeterminate, paper eq. 2), 2 differential (paper eq. 7)"),
    V::parameter("J1", field!(Params, j1), "kg.m2", POS, "rotor moment of inertia, reduced to the wheel axis"),
    V::parameter("J2", field!(Params, j2), "kg.m2", POS, "moment of inertia of the left branch (wheel 2)"),
    V::parameter("J3", field!(Params, j3), "kg.m2", POS, "moment of inertia of the right branch (wheel 3)"),
    V::parameter("c12", field!(Params, c12), "N.m/rad", POS, "torsional stiffness of the left branch"),
    V::parameter("c13", field!(Params, c13), "N.m/rad", POS, "torsional stiffness of the right branch"),
    V::parameter("b12", field!(Params, b12), "N.m.s/rad", NONNEG, "damping of the left branch"),
    V::parameter("b13", field!(Params, b13), "N.m.s/rad", NONNEG, "damping of the right branch"),
    V::parameter("motor.a", field!(Params, motor_a), "N.m", ANY, "motor characteristic M = a - b*w1: stall torque a"),
    V::parameter("motor.b", field!(Params, motor_b), "N.m.s/rad", NONNEG, "motor characteristic M = a - b*w1: slope b"),
    V::parameter("r2", field!(Params, r2), "m", POS, "radius of wheel 2 (left)"),
    V::parameter("r3", field!(Params, r3), "m", POS, "radius of wheel 3 (right)"),
    V::parameter("k", field!(Params, k), "m", NONNEG, "coefficient of rolling friction (a length)"),
    V::parameter("fk_ratio", field!(Params, fk_ratio), "1", FRACTION, "kinetic / static friction coefficient, in (0, 1]"),
    V::parameter("m", field!(Params, m), "kg", POS, "mass carried by this drive (half the vehicle)"),
    V::input("tau_ext", field!(Inputs, tau_ext), "N.m", ANY, "external motor torque, added to the characteristic").display("kN.m"),
    V::input("f0_2", field!(Inputs, f0_2), "1", NONNEG, "static friction (adhesion) coefficient of the rail under wheel 2"),
    V::input("f0_3", field!(Inputs, f0_3), "1", NONNEG, "static friction (adhesion) coefficient of the rail under wheel 3"),
    V::input("P2", field!(Inputs, p2), "N", NONNEG, "vertical load on wheel 2; 0 = wheel lifted off the rail"),
    V::input("P3", field!(Inputs, p3), "N", NONNEG, "vertical load on wheel 3; 0 = wheel lifted off the rail"),
    V::output("M12", Signal::M12 as usize, "N.m", "moment in the left branch, elastic plus dissipative (paper M12R)").display("kN.m").depends_on(TWIST_RATE),
    V::output("M13", Signal::M13 as usize, "N.m", "moment in the right branch, elastic plus dissipative (paper M13R)").display("kN.m").depends_on(TWIST_RATE),
    V::output("v20", Signal::V20 as usize, "m/s", "slip velocity of contact 2: v - r2*w2 (> 0 skid, < 0 spin)").depends_on(&["w2", "v"]),
    V::output("v30", Signal::V30 as usize, "m/s", "slip velocity of contact 3: v - r3*w3 (> 0 skid, < 0 spin)").depends_on(&["w3", "v"]),
    V::output("w1", Signal::W1 as usize, "rad/s", "rotor speed, reduced to the wheel axis").display("rpm").depends_on(&["w1"]),
    V::output("w2", Signal::W2 as usize, "rad/s", "speed of wheel 2").display("rpm").depends_on(&["w2"]),
    V::output("w3", Signal::W3 as usize, "rad/s", "speed of wheel 3").display("rpm").depends_on(&["w3"]),
    V::output("v", Signal::V as usize, "m/s", "vehicle velocity, forward positive").depends_on(&["v"]),
    V::output("x", Signal::X as usize, "m", "vehicle position").depends_on(&["x"]),
    V::output("F2", Signal::F2 as usize, "N", "tangential rail force on the vehicle at wheel 2, forward positive").depends_on(RAIL_FORCE),
    V::output("F3", Signal::F3 as usize, "N", "tangential rail force on the vehicle at wheel 3, forward positive").depends_on(RAIL_FORCE),
    V::output("M_motor", Signal::MMotor as usize, "N.m", "total motor torque a - b*w1 + tau_ext").display("kN.m").depends_on(&["w1", "tau_ext"]).initially_depends_on(&["motor.a", "tau_ext"]),
    V::integer_output("mode_2", |d| d.mode(Wheel::Left), "contact mode of wheel 2: 0 stick, +1 skid (v20 > 0), -1 spin (v20 < 0)").on_all_knowns(),
    V::integer_output("mode_3", |d| d.mode(Wheel::Right), "contact mode of wheel 3: 0 stick, +1 skid (v30 > 0), -1 spin (v30 < 0)").on_all_knowns(),
    V::boolean_output("at_rest", Drive::at_rest, "the vehicle is held at rest by rolling resistance").on_all_knowns(),
    V::output("M12_peak", Signal::M12Peak as usize, "N.m", "running maximum of abs(M12) over the internal solution").display("kN.m").on_all_knowns(),
    V::output("M13_peak", Signal::M13Peak as usize, "N.m", "running maximum of abs(M13) over the internal solution").display("kN.m").on_all_knowns(),
    V::integer_output("slips_2", |d| d.slips(Wheel::Left) as i32, "number of stick -> slip transitions of wheel 2").on_all_knowns(),
    V::integer_output("slips_3", |d| d.slips(Wheel::Right) as i32, "number of stick -> slip transitions of wheel 3").on_all_knowns(),
    V::output("W_slip_2", Signal::WSlip2 as usize, "J", "friction work dissipated at contact 2 (a wear indicator)").depends_on(&["W_slip_2"]),
    V::output("W_slip_3", Signal::WSlip3 as usize, "J", "friction work dissipated at contact 3 (a wear indicator)").depends_on(&["W_slip_3"]),
    V::output("E_motor", Signal::EMotor as usize, "J", "work done by the motor").depends_on(&["E_motor"]),
    V::output("E_kinetic", Signal::EKinetic as usize, "J", "kinetic energy of rotor, wheels and vehicle").depends_on(&["w1", "w2", "w3", "v"]),
    V::output("E_elastic", Signal::EElastic as usize, "J", "elastic energy stored in the two branches").depends_on(&["e2", "e3"]),
    V::output("E_damping", Signal::EDamping as usize, "J", "energy dissipated by the branch damping").depends_on(&["E_damping"]),
    V::output("E_rolling", Signal::ERolling as usize, "J", "energy dissipated by rolling resistance").depends_on(&["E_rolling"]),
    V::local("phi1", Signal::Phi1 as usize, "rad", "rotor angle, reduced to the wheel axis"),
    V::local("phi2", Signal::Phi2 as usize, "rad", "angle of wheel 2"),
    V::local("phi3", Signal::Phi3 as usize, "rad", "angle of wheel 3"),
    V::local("delta", Signal::Delta as usize, "rad", "differential: half the angle between its output shafts (0 for the rigid axle)"),
    V::integer_parameter("mechanism_code", (0, 2), |p| p.mechanism_code, Params::set_mechanism_code, "mechanism as a plain Integer, for importers without Enumeration support (libcosim): 0 = as mechanism (default), 1 rigid_axle, 2 differential"),
    V::state("e2", ix::E2, "rad", "twist of branch 2: phi1 + delta - phi2 (a continuous state)"),
    V::state("e3", ix::E3, "rad", "twist of branch 3: phi1 - delta - phi3 (a continuous state)"),
    V::derivative("der(phi1)", (ix::PHI1, "phi1"), "rad/s", &["w1"], "rotor speed, as the derivative of phi1"),
    V::derivative("der(w1)", (ix::W1, "w1"), "rad/s2", ROTOR_ACCELERATION, "rotor acceleration"),
    V::derivative("der(e2)", (ix::E2, "e2"), "rad/s", TWIST_RATE, "twist rate of branch 2"),
    V::derivative("der(w2)", (ix::W2, "w2"), "rad/s2", ACCELERATION, "acceleration of wheel 2"),
    V::derivative("der(e3)", (ix::E3, "e3"), "rad/s", TWIST_RATE, "twist rate of branch 3"),
    V::derivative("der(w3)", (ix::W3, "w3"), "rad/s2", ACCELERATION, "acceleration of wheel 3"),
    V::derivative("der(delta)", (ix::DELTA, "delta"), "rad/s", TWIST_RATE, "rate of the differential's half angle (0 for the rigid axle)"),
    V::derivative("der(x)", (ix::X, "x"), "m/s", &["v"], "vehicle velocity, as the derivative of x"),
    V::derivative("der(v)", (ix::V, "v"), "m/s2", ACCELERATION, "vehicle acceleration"),
    V::derivative("der(E_motor)", (ix::E_MOTOR, "E_motor"), "W", &["w1", "tau_ext"], "motor power"),
    V::derivative("der(W_slip_2)", (ix::W_SLIP2, "W_slip_2"), "W", &["w2", "v", "f0_2", "P2"], "friction power at contact 2"),
    V::derivative("der(W_slip_3)", (ix::W_SLIP3, "W_slip_3"), "W", &["w3", "v", "f0_3", "P3"], "friction power at contact 3"),
    V::derivative("der(E_damping)", (ix::E_DAMP, "E_damping"), "W", TWIST_RATE, "power dissipated by the branch damping"),
    V::derivative("der(E_rolling)", (ix::E_ROLL, "E_rolling"), "W", &["w2", "w3", "P2", "P3"], "power dissipated by rolling resistance"),
];

/// The value reference and declaration of the variable named `name`, if any.
pub fn by_name(name: &str) -> Option<(u32, &'static Variable<Drive>)> {
    RAILDRIVE.by_name(name)
}

/// The declaration of the variable with value reference `vr`, if any.
pub fn by_reference(vr: u32) -> Option<&'static Variable<Drive>> {
    RAILDRIVE.by_reference(vr)
}
