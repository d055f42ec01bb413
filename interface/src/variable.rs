//! One variable's declaration: what it is called, what it binds to in the model, its unit and
//! rule; its FMI type, causality and variability follow from the binding.

use crate::interface::EnumType;
use crate::value::Rule;

/// The model-side types a model's variables bind to.
pub trait Quantities: 'static {
    /// The parameters, fixed from initialization on.
    type Params;
    /// The time-varying inputs (one value per Real input).
    type Inputs;
    /// The simulated model, whose state the computed variables read.
    type Model;
}

/// A Real field of a parameter or input struct: read it, or get a slot to write it.
pub struct Field<S> {
    pub get: fn(&S) -> f64,
    pub slot: fn(&mut S) -> &mut f64,
}

/// `field!(Type, name)`: the [`Field`] of `Type`'s f64 field `name`; a nested field or an
/// array element as `field!(Type, outer.inner)` or `field!(Type, outer.array[2])`.
#[macro_export]
macro_rules! field {
    ($S:ty, $($f:ident).+ $([$i:expr])?) => {
        $crate::Field::<$S> {
            get: |s| s.$($f).+ $([$i])?,
            slot: |s| &mut s.$($f).+ $([$i])?,
        }
    };
}

/// A String field of a parameter struct: read it, or get a slot to write it.
pub struct TextField<S> {
    pub get: fn(&S) -> &str,
    pub slot: fn(&mut S) -> &mut String,
}

/// `text_field!(Type, name)`: the [`TextField`] of `Type`'s String field `name`.
#[macro_export]
macro_rules! text_field {
    ($S:ty, $($f:ident).+) => {
        $crate::TextField::<$S> {
            get: |s| s.$($f).+.as_str(),
            slot: |s| &mut s.$($f).+,
        }
    };
}

/// What a variable reads or writes in the model.
pub enum Access<Q: Quantities> {
    /// A Real parameter: a field of the parameters.
    Parameter(Field<Q::Params>),
    /// An Enumeration parameter, as its item's value: `set` refuses a value that is not one of
    /// the type's items (false).
    EnumParameter {
        ty: &'static EnumType,
        get: fn(&Q::Params) -> i32,
        set: fn(&mut Q::Params, i32) -> bool,
    },
    /// An Integer parameter in `[min, max]`; `set` applies a value in that range.
    IntegerParameter {
        min: i32,
        max: i32,
        get: fn(&Q::Params) -> i32,
        set: fn(&mut Q::Params, i32),
    },
    /// A String parameter: a field of the parameters (a file's path, say).
    StringParameter(TextField<Q::Params>),
    /// A Real input: a field of the inputs.
    Input(Field<Q::Inputs>),
    /// A Real output: the model's real signal with this index.
    Output(usize),
    /// A Real local (inspectable, not an output): the model's real signal with this index.
    Local(usize),
    /// A Real local that is component `.0` of the model's continuous-state vector (a state
    /// that no output or signal shows).
    State(usize),
    /// A Real local: the time derivative of component `state` of the continuous-state
    /// vector, whose variable is named `of` (FMI 2.0's `derivative` attribute). Its
    /// `depends_on` lists the states and inputs it depends on (`ModelStructure/Derivatives`).
    Derivative { state: usize, of: &'static str },
    /// An Integer output.
    IntegerOutput(fn(&Q::Model) -> i32),
    /// A Boolean output.
    BooleanOutput(fn(&Q::Model) -> bool),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FmiType {
    Real,
    Integer,
    Boolean,
    Enumeration,
    String,
}

impl FmiType {
    /// The FMI 2.0 element name.
    pub fn name(self) -> &'static str {
        match self {
            FmiType::Real => "Real",
            FmiType::Integer => "Integer",
            FmiType::Boolean => "Boolean",
            FmiType::Enumeration => "Enumeration",
            FmiType::String => "String",
        }
    }

    /// The FMI 3.0 element name (Enumerations are read and written as Int64 there).
    pub fn fmi3_name(self) -> &'static str {
        match self {
            FmiType::Real => "Float64",
            FmiType::Integer => "Int32",
            FmiType::Boolean => "Boolean",
            FmiType::Enumeration => "Enumeration",
            FmiType::String => "String",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    Local,
}

impl Causality {
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Parameters: set before initialization, fixed after it.
    Fixed,
    /// Changes only at events (Integer and Boolean outputs).
    Discrete,
    Continuous,
}

impl Variability {
    pub fn name(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// One scalar variable. Its value reference is its position in the model's table.
pub struct Variable<Q: Quantities> {
    pub name: &'static str,
    pub access: Access<Q>,
    /// Unit name (one of the interface's units), for Real variables.
    pub unit: Option<&'static str>,
    /// Preferred display unit (one of the unit's display units).
    pub display_unit: Option<&'static str>,
    pub description: &'static str,
    /// What a value of a Real parameter or input must satisfy.
    pub rule: Rule,
    /// Outputs: the knowns the output depends on (its `ModelStructure/Outputs`
    /// dependencies): the inputs it depends on directly, within one instant, and, for a model
    /// with continuous states, the states it is a function of (FMI 2.0 2.2.8: the knowns are
    /// the inputs, the continuous states and time). Empty: it depends on none of them.
    /// Derivatives: the states and inputs it depends on (`ModelStructure/Derivatives`).
    pub depends_on: &'static [&'static str],
    /// Outputs: declared to depend on all knowns (no `dependencies` attribute), for an output
    /// that is not a function of the present knowns (a running peak, a counter, a mode):
    /// `depends_on` is then what the output's own tests check, not what is written.
    pub on_all_knowns: bool,
    /// Outputs: the parameters and inputs the output's value at the start depends on (its
    /// `InitialUnknowns` dependencies).
    pub initially_depends_on: &'static [&'static str],
}

impl<Q: Quantities> Variable<Q> {
    const fn new(name: &'static str, access: Access<Q>, description: &'static str) -> Self {
        Variable {
            name,
            access,
            unit: None,
            display_unit: None,
            description,
            rule: Rule::FINITE,
            depends_on: &[],
            on_all_knowns: false,
            initially_depends_on: &[],
        }
    }

    /// A Real variable with its unit and rule.
    const fn real(
        name: &'static str,
        access: Access<Q>,
        unit: &'static str,
        rule: Rule,
        description: &'static str,
    ) -> Self {
        Variable {
            unit: Some(unit),
            rule,
            ..Self::new(name, access, description)
        }
    }

    /// A Real parameter.
    pub const fn parameter(
        name: &'static str,
        field: Field<Q::Params>,
        unit: &'static str,
        rule: Rule,
        description: &'static str,
    ) -> Self {
        Self::real(name, Access::Parameter(field), unit, rule, description)
    }

    /// An Enumeration parameter of type `ty`.
    pub const fn enumeration(
        name: &'static str,
        ty: &'static EnumType,
        get: fn(&Q::Params) -> i32,
        set: fn(&mut Q::Params, i32) -> bool,
        description: &'static str,
    ) -> Self {
        Self::new(name, Access::EnumParameter { ty, get, set }, description)
    }

    /// An Integer parameter in `[min, max]`.
    pub const fn integer_parameter(
        name: &'static str,
        (min, max): (i32, i32),
        get: fn(&Q::Params) -> i32,
        set: fn(&mut Q::Params, i32),
        description: &'static str,
    ) -> Self {
        Self::new(
            name,
            Access::IntegerParameter { min, max, get, set },
            description,
        )
    }

    /// A String parameter.
    pub const fn string_parameter(
        name: &'static str,
        field: TextField<Q::Params>,
        description: &'static str,
    ) -> Self {
        Self::new(name, Access::StringParameter(field), description)
    }

    /// A Real input.
    pub const fn input(
        name: &'static str,
        field: Field<Q::Inputs>,
        unit: &'static str,
        rule: Rule,
        description: &'static str,
    ) -> Self {
        Self::real(name, Access::Input(field), unit, rule, description)
    }

    /// A Real output: the model's real signal `signal`.
    pub const fn output(
        name: &'static str,
        signal: usize,
        unit: &'static str,
        description: &'static str,
    ) -> Self {
        Self::real(
            name,
            Access::Output(signal),
            unit,
            Rule::FINITE,
            description,
        )
    }

    /// A Real local: the model's real signal `signal`.
    pub const fn local(
        name: &'static str,
        signal: usize,
        unit: &'static str,
        description: &'static str,
    ) -> Self {
        Self::real(name, Access::Local(signal), unit, Rule::FINITE, description)
    }

    /// A Real local: component `index` of the continuous-state vector.
    pub const fn state(
        name: &'static str,
        index: usize,
        unit: &'static str,
        description: &'static str,
    ) -> Self {
        Self::real(name, Access::State(index), unit, Rule::FINITE, description)
    }

    /// A Real local: the derivative of continuous state `state`, the variable named `of`,
    /// depending on the states and inputs `depends_on`.
    pub const fn derivative(
        name: &'static str,
        (state, of): (usize, &'static str),
        unit: &'static str,
        depends_on: &'static [&'static str],
        description: &'static str,
    ) -> Self {
        Self::real(
            name,
            Access::Derivative { state, of },
            unit,
            Rule::FINITE,
            description,
        )
        .depends_on(depends_on)
    }

    pub const fn integer_output(
        name: &'static str,
        get: fn(&Q::Model) -> i32,
        description: &'static str,
    ) -> Self {
        Self::new(name, Access::IntegerOutput(get), description)
    }

    pub const fn boolean_output(
        name: &'static str,
        get: fn(&Q::Model) -> bool,
        description: &'static str,
    ) -> Self {
        Self::new(name, Access::BooleanOutput(get), description)
    }

    /// With the display unit `unit`.
    pub const fn display(self, unit: &'static str) -> Self {
        Variable {
            display_unit: Some(unit),
            ..self
        }
    }

    /// With the dependencies `knowns`: inputs and states (outputs and derivatives).
    pub const fn depends_on(self, knowns: &'static [&'static str]) -> Self {
        Variable {
            depends_on: knowns,
            ..self
        }
    }

    /// Declared to depend on all knowns: no `dependencies` attribute (outputs only).
    pub const fn on_all_knowns(self) -> Self {
        Variable {
            on_all_knowns: true,
            ..self
        }
    }

    /// With the initial dependencies `knowns` (outputs only).
    pub const fn initially_depends_on(self, knowns: &'static [&'static str]) -> Self {
        Variable {
            initially_depends_on: knowns,
            ..self
        }
    }

    pub fn fmi_type(&self) -> FmiType {
        match self.access {
            Access::EnumParameter { .. } => FmiType::Enumeration,
            Access::Parameter(_)
            | Access::Input(_)
            | Access::Output(_)
            | Access::Local(_)
            | Access::State(_)
            | Access::Derivative { .. } => FmiType::Real,
            Access::IntegerParameter { .. } | Access::IntegerOutput(_) => FmiType::Integer,
            Access::BooleanOutput(_) => FmiType::Boolean,
            Access::StringParameter(_) => FmiType::String,
        }
    }

    /// The type a table shows: the declared type of an enumeration, else the FMI type.
    pub fn type_name(&self) -> &'static str {
        match &self.access {
            Access::EnumParameter { ty, .. } => ty.name,
            _ => self.fmi_type().name(),
        }
    }

    pub fn causality(&self) -> Causality {
        match self.access {
            Access::Parameter(_)
            | Access::EnumParameter { .. }
            | Access::IntegerParameter { .. }
            | Access::StringParameter(_) => Causality::Parameter,
            Access::Input(_) => Causality::Input,
            Access::Local(_) | Access::State(_) | Access::Derivative { .. } => Causality::Local,
            Access::Output(_) | Access::IntegerOutput(_) | Access::BooleanOutput(_) => {
                Causality::Output
            }
        }
    }

    /// Parameters are fixed; inputs and real outputs continuous; integer and boolean outputs
    /// change only at events.
    pub fn variability(&self) -> Variability {
        match (self.causality(), self.fmi_type()) {
            (Causality::Parameter, _) => Variability::Fixed,
            (_, FmiType::Real) => Variability::Continuous,
            _ => Variability::Discrete,
        }
    }

    /// Computed by the model (outputs and locals), not set by the importer.
    pub fn is_computed(&self) -> bool {
        matches!(self.causality(), Causality::Output | Causality::Local)
    }

    /// The start value of a String parameter: its value in the model's defaults.
    pub fn start_text<'p>(&self, params: &'p Q::Params) -> Option<&'p str> {
        match &self.access {
            Access::StringParameter(f) => Some((f.get)(params)),
            _ => None,
        }
    }

    /// The start value of a numeric parameter or input: its value in the model's defaults.
    pub fn start(&self, params: &Q::Params, inputs: &Q::Inputs) -> Option<f64> {
        match &self.access {
            Access::Parameter(f) => Some((f.get)(params)),
            Access::EnumParameter { get, .. } | Access::IntegerParameter { get, .. } => {
                Some(f64::from(get(params)))
            }
            Access::Input(f) => Some((f.get)(inputs)),
            _ => None,
        }
    }
}
