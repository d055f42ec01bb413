//! The variable table as Markdown, as the README shows it between the markers
//! `<!-- variables:begin (generated from the variable declarations) -->` and
//! `<!-- variables:end -->` (`fmu-build --write-model-description` writes it there).

use crate::fmi2::format_start;
use crate::interface::ModelInterface;
use crate::variable::Quantities;
use std::fmt::Write;

pub fn variable_table<Q: Quantities>(m: &ModelInterface<Q>) -> String {
    let (params, inputs) = ((m.default_params)(), (m.default_inputs)());
    let mut t = String::from(
        "| name | causality | type | unit | start | description |\n|---|---|---|---|---|---|\n",
    );
    for v in m.variables {
        let _ = writeln!(
            t,
            "| `{}` | {} | {} | {} | {} | {} |",
            v.name,
            v.causality().name(),
            v.type_name(),
            v.unit.unwrap_or("-"),
            format_start(v, &params, &inputs).unwrap_or_default(),
            v.description
        );
    }
    t
}
