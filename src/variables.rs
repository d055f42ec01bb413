//! The FMU's interface as data: units, the `Mechanism` enumeration, log categories, the
//! default experiment and every variable, in model-description order.
//!
//! This is the single source of truth of INTERFACE.md's names and units: `build.rs` generates
//! `modelDescription.xml` (and its GUID) from it, `fmu-build` generates the documentation from
//! it, and the C API resolves value references through it. It is plain std-only Rust because
//! `build.rs` and `fmu-build` include this very file with `#[path]`; it therefore names the
//! model's quantities with its own small enums ([`Param`], [`Input`], [`Real`]) that
//! `crate::fmi::values` maps onto the model.

/// Name and description of the model, as the model description states them.
pub const MODEL_NAME: &str = "RailDrive";
pub const MODEL_DESCRIPTION: &str = "Rail vehicle drive with a redundant frictional constraint \
(rigid axle, self-oscillating) or an ideal differential; Omarov et al., MJSS 5(23), 2014";

/// A unit with its SI base-unit exponents (kg, m, s, rad) and display units.
pub struct Unit {
    pub name: &'static str,
    pub base: &'static [(&'static str, i32)],
    /// Display units as (name, factor): display value = factor * value.
    pub display: &'static [(&'static str, f64)],
}

/// Every unit a variable uses.
pub const UNITS: &[Unit] = &[
    Unit {
        name: "1",
        base: &[],
        display: &[],
    },
    Unit {
        name: "m",
        base: &[("m", 1)],
        display: &[],
    },
    Unit {
        name: "kg",
        base: &[("kg", 1)],
        display: &[],
    },
    Unit {
        name: "kg.m2",
        base: &[("kg", 1), ("m", 2)],
        display: &[],
    },
    Unit {
        name: "m/s",
        base: &[("m", 1), ("s", -1)],
        display: &[("km/h", 3.6)],
    },
    Unit {
        name: "rad",
        base: &[("rad", 1)],
        display: &[],
    },
    Unit {
        name: "rad/s",
        base: &[("s", -1), ("rad", 1)],
        display: &[("rpm", 60.0 / (2.0 * std::f64::consts::PI))],
    },
    Unit {
        name: "N",
        base: &[("kg", 1), ("m", 1), ("s", -2)],
        display: &[("kN", 0.001)],
    },
    Unit {
        name: "N.m",
        base: &[("kg", 1), ("m", 2), ("s", -2)],
        display: &[("kN.m", 0.001)],
    },
    Unit {
        name: "N.m/rad",
        base: &[("kg", 1), ("m", 2), ("s", -2), ("rad", -1)],
        display: &[],
    },
    Unit {
        name: "N.m.s/rad",
        base: &[("kg", 1), ("m", 2), ("s", -1), ("rad", -1)],
        display: &[],
    },
    Unit {
        name: "J",
        base: &[("kg", 1), ("m", 2), ("s", -2)],
        display: &[("kJ", 0.001)],
    },
];

/// The `Mechanism` enumeration type: (item name, value, description).
pub const MECHANISM_TYPE: &str = "Mechanism";
#[rustfmt::skip]
pub const MECHANISM_ITEMS: &[(&str, i32, &str)] = &[
    ("rigid_axle", 1, "both branches driven from one rotor angle: statically indeterminate (paper eq. 2)"),
    ("differential", 2, "ideal massless differential: M12 = M13 at every instant (paper eq. 7)"),
];

/// Log categories: (name, description). `logAll` switches all of them.
#[rustfmt::skip]
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logEvents", "every contact-mode and rolling-direction change: time, wheel, old and new mode, force and limit"),
    ("logStatusWarning", "warnings (fmi2Warning)"),
    ("logStatusDiscard", "steps the FMU could not complete (fmi2Discard)"),
    ("logStatusError", "errors (fmi2Error): the function, the variable and the offending value"),
    ("logAll", "all of the above"),
];

/// The `DefaultExperiment`: the paper case. Its tolerance, 1e-10, puts the slip events within
/// about 1e-8 s of the converged solution (at 1e-6 they drift by up to 0.3 ms over three
/// wind-up cycles, at 1e-8 by 2 us) for 30 % more integration work than 1e-8 (the paper case's
/// step is mostly limited by stability, not accuracy).
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub tolerance: f64,
    pub step_size: f64,
}

pub const DEFAULT_EXPERIMENT: Experiment = Experiment {
    start_time: 0.0,
    stop_time: 60.0,
    tolerance: 1e-10,
    step_size: 0.001,
};

/// A parameter of the drive (the model's `Params`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Param {
    Mechanism,
    J1,
    J2,
    J3,
    C12,
    C13,
    B12,
    B13,
    MotorA,
    MotorB,
    R2,
    R3,
    K,
    FkRatio,
    M,
}

/// A time-varying input (the model's `Inputs`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    TauExt,
    F0_2,
    F0_3,
    P2,
    P3,
}

/// A real-valued output or local the drive computes (the model's `Signal`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Real {
    M12,
    M13,
    V20,
    V30,
    W1,
    W2,
    W3,
    V,
    X,
    F2,
    F3,
    MMotor,
    M12Peak,
    M13Peak,
    WSlip2,
    WSlip3,
    EMotor,
    EKinetic,
    EElastic,
    EDamping,
    ERolling,
    Phi1,
    Phi2,
    Phi3,
    Delta,
}

/// Wheel 2 (left) or 3 (right).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wheel {
    Left,
    Right,
}

/// What a variable reads or writes; its FMI type and causality follow from it (see
/// [`Variable::fmi_type`], [`Variable::causality`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Binding {
    Param(Param),
    Input(Input),
    Output(Real),
    Local(Real),
    /// Integer output: contact mode 0 stick, +1 skid, -1 spin.
    Mode(Wheel),
    /// Integer output: number of stick -> slip transitions.
    Slips(Wheel),
    /// Boolean output: the vehicle is held at rest.
    AtRest,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FmiType {
    Real,
    Integer,
    Boolean,
    Enumeration,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    Local,
}

/// One scalar variable. Its value reference is its position in [`VARIABLES`].
pub struct Variable {
    pub name: &'static str,
    pub binding: Binding,
    /// Unit name (one of [`UNITS`]), for Real variables.
    pub unit: Option<&'static str>,
    /// Preferred display unit (one of the unit's display units).
    pub display_unit: Option<&'static str>,
    /// Start value of parameters and inputs (the paper case).
    pub start: Option<f64>,
    pub description: &'static str,
    /// Outputs: the inputs the output depends on directly, within one instant (its
    /// `ModelStructure/Outputs` dependencies). Empty: a function of the state only. Both lists
    /// are checked against the model by perturbing every known (`fmi::values` tests).
    pub depends_on: &'static [&'static str],
    /// Outputs: the parameters and inputs the output's value at the start of the simulation
    /// depends on (its `InitialUnknowns` dependencies). The drive starts at rest with untwisted
    /// shafts, which fixes most outputs at zero whatever the parameters.
    pub initially_depends_on: &'static [&'static str],
}

impl Variable {
    pub fn fmi_type(&self) -> FmiType {
        match self.binding {
            Binding::Param(Param::Mechanism) => FmiType::Enumeration,
            Binding::Param(_) | Binding::Input(_) | Binding::Output(_) | Binding::Local(_) => {
                FmiType::Real
            }
            Binding::Mode(_) | Binding::Slips(_) => FmiType::Integer,
            Binding::AtRest => FmiType::Boolean,
        }
    }

    pub fn causality(&self) -> Causality {
        match self.binding {
            Binding::Param(_) => Causality::Parameter,
            Binding::Input(_) => Causality::Input,
            Binding::Local(_) => Causality::Local,
            Binding::Output(_) | Binding::Mode(_) | Binding::Slips(_) | Binding::AtRest => {
                Causality::Output
            }
        }
    }
}

/// The variable with value reference `vr`, if any.
pub fn by_reference(vr: u32) -> Option<&'static Variable> {
    VARIABLES.get(vr as usize)
}

/// The value reference and variable named `name`, if any.
pub fn by_name(name: &str) -> Option<(u32, &'static Variable)> {
    let vr = VARIABLES.iter().position(|v| v.name == name)?;
    Some((vr as u32, &VARIABLES[vr]))
}

const fn param(
    name: &'static str,
    p: Param,
    unit: &'static str,
    start: f64,
    description: &'static str,
) -> Variable {
    let unit = if matches!(p, Param::Mechanism) {
        None
    } else {
        Some(unit)
    };
    Variable {
        name,
        binding: Binding::Param(p),
        unit,
        display_unit: None,
        start: Some(start),
        description,
        depends_on: &[],
        initially_depends_on: &[],
    }
}

const fn input(
    name: &'static str,
    i: Input,
    unit: &'static str,
    display_unit: Option<&'static str>,
    start: f64,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        binding: Binding::Input(i),
        unit: Some(unit),
        display_unit,
        start: Some(start),
        description,
        depends_on: &[],
        initially_depends_on: &[],
    }
}

/// A Real output or local, or (with `unit` None) an Integer or Boolean output.
const fn computed(
    name: &'static str,
    binding: Binding,
    unit: Option<&'static str>,
    display_unit: Option<&'static str>,
    description: &'static str,
    depends_on: &'static [&'static str],
    initially_depends_on: &'static [&'static str],
) -> Variable {
    Variable {
        name,
        binding,
        unit,
        display_unit,
        start: None,
        description,
        depends_on,
        initially_depends_on,
    }
}

/// The inputs the rail forces depend on directly. (The contact modes they decide change only
/// inside steps: the model decides them when time next advances.)
const FRICTION_INPUTS: &[&str] = &["f0_2", "f0_3", "P2", "P3"];
const KNM: Option<&str> = Some("kN.m");
const RPM: Option<&str> = Some("rpm");

/// All variables; a value reference is an index into this table.
#[rustfmt::skip]
pub static VARIABLES: &[Variable] = &[
    param("mechanism", Param::Mechanism, "", 1.0, "1 rigid_axle (statically indeterminate, paper eq. 2), 2 differential (paper eq. 7)"),
    param("J1", Param::J1, "kg.m2", 850.0, "rotor moment of inertia, reduced to the wheel axis"),
    param("J2", Param::J2, "kg.m2", 400.0, "moment of inertia of the left branch (wheel 2)"),
    param("J3", Param::J3, "kg.m2", 400.0, "moment of inertia of the right branch (wheel 3)"),
    param("c12", Param::C12, "N.m/rad", 4e6, "torsional stiffness of the left branch"),
    param("c13", Param::C13, "N.m/rad", 4e6, "torsional stiffness of the right branch"),
    param("b12", Param::B12, "N.m.s/rad", 1e4, "damping of the left branch"),
    param("b13", Param::B13, "N.m.s/rad", 1e4, "damping of the right branch"),
    param("motor.a", Param::MotorA, "N.m", 7200.0, "motor characteristic M = a - b*w1: stall torque a"),
    param("motor.b", Param::MotorB, "N.m.s/rad", 25400.0, "motor characteristic M = a - b*w1: slope b"),
    param("r2", Param::R2, "m", 0.4989, "radius of wheel 2 (left)"),
    param("r3", Param::R3, "m", 0.5011, "radius of wheel 3 (right)"),
    param("k", Param::K, "m", 0.0012, "coefficient of rolling friction (a length)"),
    param("fk_ratio", Param::FkRatio, "1", 0.6, "kinetic / static friction coefficient, in (0, 1]"),
    param("m", Param::M, "kg", 95000.0, "mass carried by this drive (half the vehicle)"),
    input("tau_ext", Input::TauExt, "N.m", KNM, 0.0, "external motor torque, added to the characteristic"),
    input("f0_2", Input::F0_2, "1", None, 0.25, "static friction (adhesion) coefficient of the rail under wheel 2"),
    input("f0_3", Input::F0_3, "1", None, 0.25, "static friction (adhesion) coefficient of the rail under wheel 3"),
    input("P2", Input::P2, "N", None, 412000.0, "vertical load on wheel 2; 0 = wheel lifted off the rail"),
    input("P3", Input::P3, "N", None, 412000.0, "vertical load on wheel 3; 0 = wheel lifted off the rail"),
    computed("M12", Binding::Output(Real::M12), Some("N.m"), KNM, "moment in the left branch, elastic plus dissipative (paper M12R)", &[], &[]),
    computed("M13", Binding::Output(Real::M13), Some("N.m"), KNM, "moment in the right branch, elastic plus dissipative (paper M13R)", &[], &[]),
    computed("v20", Binding::Output(Real::V20), Some("m/s"), None, "slip velocity of contact 2: v - r2*w2 (> 0 skid, < 0 spin)", &[], &[]),
    computed("v30", Binding::Output(Real::V30), Some("m/s"), None, "slip velocity of contact 3: v - r3*w3 (> 0 skid, < 0 spin)", &[], &[]),
    computed("w1", Binding::Output(Real::W1), Some("rad/s"), RPM, "rotor speed, reduced to the wheel axis", &[], &[]),
    computed("w2", Binding::Output(Real::W2), Some("rad/s"), RPM, "speed of wheel 2", &[], &[]),
    computed("w3", Binding::Output(Real::W3), Some("rad/s"), RPM, "speed of wheel 3", &[], &[]),
    computed("v", Binding::Output(Real::V), Some("m/s"), None, "vehicle velocity, forward positive", &[], &[]),
    computed("x", Binding::Output(Real::X), Some("m"), None, "vehicle position", &[], &[]),
    computed("F2", Binding::Output(Real::F2), Some("N"), None, "tangential rail force on the vehicle at wheel 2, forward positive", FRICTION_INPUTS, &[]),
    computed("F3", Binding::Output(Real::F3), Some("N"), None, "tangential rail force on the vehicle at wheel 3, forward positive", FRICTION_INPUTS, &[]),
    computed("M_motor", Binding::Output(Real::MMotor), Some("N.m"), KNM, "total motor torque a - b*w1 + tau_ext", &["tau_ext"], &["motor.a", "tau_ext"]),
    computed("mode_2", Binding::Mode(Wheel::Left), None, None, "contact mode of wheel 2: 0 stick, +1 skid (v20 > 0), -1 spin (v20 < 0)", &[], &[]),
    computed("mode_3", Binding::Mode(Wheel::Right), None, None, "contact mode of wheel 3: 0 stick, +1 skid (v30 > 0), -1 spin (v30 < 0)", &[], &[]),
    computed("at_rest", Binding::AtRest, None, None, "the vehicle is held at rest by rolling resistance", &[], &[]),
    computed("M12_peak", Binding::Output(Real::M12Peak), Some("N.m"), KNM, "running maximum of abs(M12) over the internal solution", &[], &[]),
    computed("M13_peak", Binding::Output(Real::M13Peak), Some("N.m"), KNM, "running maximum of abs(M13) over the internal solution", &[], &[]),
    computed("slips_2", Binding::Slips(Wheel::Left), None, None, "number of stick -> slip transitions of wheel 2", &[], &[]),
    computed("slips_3", Binding::Slips(Wheel::Right), None, None, "number of stick -> slip transitions of wheel 3", &[], &[]),
    computed("W_slip_2", Binding::Output(Real::WSlip2), Some("J"), None, "friction work dissipated at contact 2 (a wear indicator)", &[], &[]),
    computed("W_slip_3", Binding::Output(Real::WSlip3), Some("J"), None, "friction work dissipated at contact 3 (a wear indicator)", &[], &[]),
    computed("E_motor", Binding::Output(Real::EMotor), Some("J"), None, "work done by the motor", &[], &[]),
    computed("E_kinetic", Binding::Output(Real::EKinetic), Some("J"), None, "kinetic energy of rotor, wheels and vehicle", &[], &[]),
    computed("E_elastic", Binding::Output(Real::EElastic), Some("J"), None, "elastic energy stored in the two branches", &[], &[]),
    computed("E_damping", Binding::Output(Real::EDamping), Some("J"), None, "energy dissipated by the branch damping", &[], &[]),
    computed("E_rolling", Binding::Output(Real::ERolling), Some("J"), None, "energy dissipated by rolling resistance", &[], &[]),
    computed("phi1", Binding::Local(Real::Phi1), Some("rad"), None, "rotor angle, reduced to the wheel axis", &[], &[]),
    computed("phi2", Binding::Local(Real::Phi2), Some("rad"), None, "angle of wheel 2", &[], &[]),
    computed("phi3", Binding::Local(Real::Phi3), Some("rad"), None, "angle of wheel 3", &[], &[]),
    computed("delta", Binding::Local(Real::Delta), Some("rad"), None, "differential: half the angle between its output shafts (0 for the rigid axle)", &[], &[]),
];
