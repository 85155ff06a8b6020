//! `modelDescription.xml` (FMI 2.0) of any model: every parameter as a tunable
//! parameter with unit, description, start value and declared range (a choice parameter
//! as an enumeration of its names), the states with their derivatives, the inputs and
//! outputs, the units used with display units (deg for rad, km/h for m/s), and the model
//! structure with the dependencies of each derivative and output from the sparsity of
//! `∂f/∂x`, `∂f/∂u`, `∂y/∂x` and `∂y/∂u`. The generator's version and the declaration's
//! hash are in `generationTool` and the GUID.

use std::collections::BTreeSet;
use std::io;

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use vehicle::meta::ParamInfo;
use vehicle::DynModel;

use crate::layout::{Layout, Variable};
use crate::model::{guid, MAX_INTERNAL_STEP};

type Xml = Writer<Vec<u8>>;

/// Display units for a unit the model uses: `(unit, display unit, factor)` with
/// `display = factor · value` (FMI 2.0 `DisplayUnit`).
pub const DISPLAY_UNITS: [(&str, &str, f64); 4] = [
    ("rad", "deg", 180.0 / std::f64::consts::PI),
    ("rad/s", "deg/s", 180.0 / std::f64::consts::PI),
    ("m/s", "km/h", 3.6),
    ("Pa", "bar", 1e-5),
];

fn display_unit(unit: &str) -> Option<(&'static str, f64)> {
    DISPLAY_UNITS
        .iter()
        .find(|(name, _, _)| *name == unit)
        .map(|&(_, display, factor)| (display, factor))
}

/// The name of a variable in the description (`der(x)` for the derivative of `x`).
pub fn variable_name(model: &dyn DynModel, variable: Variable) -> String {
    match variable {
        Variable::Param(i) => model.param_table()[i].name.to_owned(),
        Variable::State(i) => model.state_names()[i].to_owned(),
        Variable::Derivative(i) => format!("der({})", model.state_names()[i]),
        Variable::Input(i) => model.input_names()[i].to_owned(),
        Variable::Output(i) => model.output_names()[i].to_owned(),
    }
}

/// The unit of a variable, `None` where the model gives none (or for a choice).
fn variable_unit(model: &dyn DynModel, variable: Variable) -> Option<&'static str> {
    let unit = match variable {
        Variable::Param(i) if model.param_table()[i].is_choice() => return None,
        Variable::Param(i) => model.param_table()[i].unit,
        Variable::State(i) => model.state_units()[i],
        Variable::Input(i) => model.input_units()[i],
        Variable::Output(i) => model.output_units()[i],
        // a derivative's unit would be the state's per second, which the model does
        // not name
        Variable::Derivative(_) => return None,
    };
    (!unit.is_empty()).then_some(unit)
}

/// The description of the binary FMU as XML text.
///
/// # Errors
/// When two variables would have the same name.
pub fn model_description(model: &dyn DynModel) -> Result<String, String> {
    description_of(model, &[])
}

/// The description of the source-code FMU, whose `sources/` directory holds
/// `source_files` (listed under `SourceFiles` of both interfaces; the instance's memory
/// comes from the importer's callbacks there).
///
/// # Errors
/// When two variables would have the same name.
pub fn source_model_description(
    model: &dyn DynModel,
    source_files: &[&str],
) -> Result<String, String> {
    description_of(model, source_files)
}

/// The description, of the source-code FMU if `source_files` are given.
fn description_of(model: &dyn DynModel, source_files: &[&str]) -> Result<String, String> {
    let layout = Layout::of(model);
    let mut names = BTreeSet::new();
    for variable in layout.all() {
        let name = variable_name(model, variable);
        if !names.insert(name.clone()) {
            return Err(format!("two FMU variables would be named `{name}`"));
        }
    }
    let mut xml = Writer::new_with_indent(Vec::new(), b' ', 2);
    write_document(&mut xml, model, layout, source_files)
        .map_err(|error| format!("writing XML: {error}"))?;
    String::from_utf8(xml.into_inner()).map_err(|error| error.to_string())
}

fn write_document(
    xml: &mut Xml,
    model: &dyn DynModel,
    layout: Layout,
    source_files: &[&str],
) -> io::Result<()> {
    xml.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let guid = guid(model);
    let tool = format!(
        "model-fmu {} (model! generator {}, declaration hash {:016x})",
        env!("CARGO_PKG_VERSION"),
        model.generator_version(),
        model.source_hash()
    );
    let description = format!(
        "{} ({} states, {} inputs, {} outputs)",
        model.name(),
        layout.nx,
        layout.nu,
        layout.ny
    );
    xml.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "2.0"),
            ("modelName", model.name()),
            ("guid", guid.as_str()),
            ("description", description.as_str()),
            ("generationTool", tool.as_str()),
            ("variableNamingConvention", "flat"),
            ("numberOfEventIndicators", "0"),
        ])
        .write_inner_content(|xml| {
            write_interfaces(xml, model.name(), source_files)?;
            write_units(xml, model, layout)?;
            write_types(xml, model)?;
            write_log_categories(xml)?;
            xml.create_element("DefaultExperiment")
                .with_attributes([
                    ("startTime", "0"),
                    ("stopTime", "10"),
                    ("stepSize", number(MAX_INTERNAL_STEP).as_str()),
                ])
                .write_empty()?;
            write_variables(xml, model, layout)?;
            write_structure(xml, model, layout)
        })?;
    Ok(())
}

fn write_interfaces(xml: &mut Xml, identifier: &str, source_files: &[&str]) -> io::Result<()> {
    // the binary allocates with Rust's allocator, the source with the importer's
    let own_memory = if source_files.is_empty() {
        "true"
    } else {
        "false"
    };
    let common = [
        ("modelIdentifier", identifier),
        ("providesDirectionalDerivative", "true"),
        ("canGetAndSetFMUstate", "false"),
        ("canSerializeFMUstate", "false"),
        ("canNotUseMemoryManagementFunctions", own_memory),
    ];
    let interfaces = [
        (
            "ModelExchange",
            ("completedIntegratorStepNotNeeded", "true"),
        ),
        (
            "CoSimulation",
            ("canHandleVariableCommunicationStepSize", "true"),
        ),
    ];
    for (interface, attribute) in interfaces {
        let element = xml
            .create_element(interface)
            .with_attributes(common)
            .with_attribute(attribute);
        if source_files.is_empty() {
            element.write_empty()?;
        } else {
            element.write_inner_content(|xml| {
                xml.create_element("SourceFiles")
                    .write_inner_content(|xml| {
                        for file in source_files {
                            xml.create_element("File")
                                .with_attribute(("name", *file))
                                .write_empty()?;
                        }
                        Ok(())
                    })?;
                Ok(())
            })?;
        }
    }
    Ok(())
}

fn write_units(xml: &mut Xml, model: &dyn DynModel, layout: Layout) -> io::Result<()> {
    let units: BTreeSet<&str> = layout
        .all()
        .filter_map(|variable| variable_unit(model, variable))
        .collect();
    xml.create_element("UnitDefinitions")
        .write_inner_content(|xml| {
            for unit in units {
                let element = xml.create_element("Unit").with_attribute(("name", unit));
                match display_unit(unit) {
                    None => {
                        element.write_empty()?;
                    }
                    Some((display, factor)) => {
                        element.write_inner_content(|xml| {
                            xml.create_element("DisplayUnit")
                                .with_attributes([
                                    ("name", display),
                                    ("factor", number(factor).as_str()),
                                ])
                                .write_empty()?;
                            Ok(())
                        })?;
                    }
                }
            }
            Ok(())
        })?;
    Ok(())
}

/// The name of the enumeration type of choice parameter `param`.
fn choice_type(param: &ParamInfo) -> String {
    format!("{}_choice", param.name)
}

/// One enumeration type per choice parameter, its items valued by their index.
fn write_types(xml: &mut Xml, model: &dyn DynModel) -> io::Result<()> {
    let choices: Vec<&ParamInfo> = model
        .param_table()
        .iter()
        .filter(|p| p.is_choice())
        .collect();
    if choices.is_empty() {
        return Ok(());
    }
    xml.create_element("TypeDefinitions")
        .write_inner_content(|xml| {
            for param in choices {
                xml.create_element("SimpleType")
                    .with_attribute(("name", choice_type(param).as_str()))
                    .write_inner_content(|xml| {
                        xml.create_element("Enumeration")
                            .write_inner_content(|xml| {
                                for (value, item) in param.choices.iter().enumerate() {
                                    xml.create_element("Item")
                                        .with_attributes([
                                            ("name", *item),
                                            ("value", value.to_string().as_str()),
                                        ])
                                        .write_empty()?;
                                }
                                Ok(())
                            })?;
                        Ok(())
                    })?;
            }
            Ok(())
        })?;
    Ok(())
}

fn write_log_categories(xml: &mut Xml) -> io::Result<()> {
    xml.create_element("LogCategories")
        .write_inner_content(|xml| {
            for (name, description) in crate::fmi2::LOG_CATEGORIES {
                xml.create_element("Category")
                    .with_attributes([("name", name), ("description", description)])
                    .write_empty()?;
            }
            Ok(())
        })?;
    Ok(())
}

fn write_variables(xml: &mut Xml, model: &dyn DynModel, layout: Layout) -> io::Result<()> {
    xml.create_element("ModelVariables")
        .write_inner_content(|xml| {
            for variable in layout.all() {
                write_variable(xml, model, layout, variable)?;
            }
            Ok(())
        })?;
    Ok(())
}

/// The shortest text that reads back as exactly `value`.
fn number(value: f64) -> String {
    format!("{value:?}")
}

/// `doc`, or `fallback` when the model documents nothing.
fn or<'a>(doc: &'a str, fallback: &'a str) -> &'a str {
    if doc.trim().is_empty() {
        fallback
    } else {
        doc.trim()
    }
}

fn write_variable(
    xml: &mut Xml,
    model: &dyn DynModel,
    layout: Layout,
    variable: Variable,
) -> io::Result<()> {
    let name = variable_name(model, variable);
    let reference = layout.reference(variable).to_string();
    let (causality, variability, initial, description) = match variable {
        Variable::Param(i) => (
            "parameter",
            "tunable",
            Some("exact"),
            or(model.param_table()[i].doc, "parameter"),
        ),
        Variable::State(i) => (
            "local",
            "continuous",
            Some("exact"),
            or(model.state_docs()[i], "state"),
        ),
        Variable::Derivative(_) => (
            "local",
            "continuous",
            Some("calculated"),
            "state derivative",
        ),
        Variable::Input(i) => (
            "input",
            "continuous",
            None,
            or(model.input_docs()[i], "input"),
        ),
        Variable::Output(i) => (
            "output",
            "continuous",
            Some("calculated"),
            or(model.output_docs()[i], "output"),
        ),
    };
    let mut element = xml.create_element("ScalarVariable").with_attributes([
        ("name", name.as_str()),
        ("valueReference", reference.as_str()),
        ("description", description),
        ("causality", causality),
        ("variability", variability),
    ]);
    if let Some(initial) = initial {
        element = element.with_attribute(("initial", initial));
    }
    element.write_inner_content(|xml| {
        if let Variable::Param(i) = variable {
            let param = &model.param_table()[i];
            if param.is_choice() {
                // an enumeration, read and set through fmi2GetInteger/fmi2SetInteger
                let start = (param.default as i64).to_string();
                xml.create_element("Enumeration")
                    .with_attributes([
                        ("declaredType", choice_type(param).as_str()),
                        ("start", start.as_str()),
                    ])
                    .write_empty()?;
                return Ok(());
            }
        }
        let mut attributes: Vec<(&str, String)> = Vec::new();
        match variable {
            Variable::Param(i) => {
                let param = &model.param_table()[i];
                attributes.push(("start", number(param.default)));
                if param.range.min.is_finite() {
                    attributes.push(("min", number(param.range.min)));
                }
                if param.range.max.is_finite() {
                    attributes.push(("max", number(param.range.max)));
                }
            }
            // the declared defaults: the model declares no start state, so zero
            Variable::State(_) | Variable::Input(_) => attributes.push(("start", number(0.0))),
            Variable::Derivative(_) | Variable::Output(_) => {}
        }
        if let Some(unit) = variable_unit(model, variable) {
            attributes.push(("unit", unit.to_owned()));
            if let Some((display, _)) = display_unit(unit) {
                attributes.push(("displayUnit", display.to_owned()));
            }
        }
        if let Variable::Derivative(i) = variable {
            attributes.push(("derivative", layout.index(Variable::State(i)).to_string()));
        }
        xml.create_element("Real")
            .with_attributes(attributes.iter().map(|(k, v)| (*k, v.as_str())))
            .write_empty()?;
        Ok(())
    })?;
    Ok(())
}

/// For each of `rows` rows, the indices of the states and inputs it depends on: the
/// columns of its entries in `by_state` and `by_input` (sparsity patterns).
fn dependencies(
    layout: Layout,
    rows: usize,
    by_state: &[(usize, usize)],
    by_input: &[(usize, usize)],
) -> Vec<String> {
    let mut depends: Vec<Vec<usize>> = vec![Vec::new(); rows];
    for &(row, col) in by_state {
        depends[row].push(layout.index(Variable::State(col)));
    }
    for &(row, col) in by_input {
        depends[row].push(layout.index(Variable::Input(col)));
    }
    depends
        .into_iter()
        .map(|mut row| {
            row.sort_unstable();
            row.dedup();
            row.iter()
                .map(usize::to_string)
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect()
}

fn write_unknowns(
    xml: &mut Xml,
    element: &str,
    layout: Layout,
    unknowns: impl Iterator<Item = (Variable, Option<String>)>,
) -> io::Result<()> {
    xml.create_element(element).write_inner_content(|xml| {
        for (variable, depends_on) in unknowns {
            let index = layout.index(variable).to_string();
            let mut unknown = xml
                .create_element("Unknown")
                .with_attribute(("index", index.as_str()));
            if let Some(depends_on) = &depends_on {
                unknown = unknown.with_attribute(("dependencies", depends_on.as_str()));
            }
            unknown.write_empty()?;
        }
        Ok(())
    })?;
    Ok(())
}

fn write_structure(xml: &mut Xml, model: &dyn DynModel, layout: Layout) -> io::Result<()> {
    let outputs = dependencies(
        layout,
        layout.ny,
        model.output_jacobian_x_sparsity(),
        model.output_jacobian_u_sparsity(),
    );
    let derivatives = dependencies(
        layout,
        layout.nx,
        model.jacobian_x_sparsity(),
        model.jacobian_u_sparsity(),
    );
    xml.create_element("ModelStructure")
        .write_inner_content(|xml| {
            write_unknowns(
                xml,
                "Outputs",
                layout,
                outputs
                    .into_iter()
                    .enumerate()
                    .map(|(i, d)| (Variable::Output(i), Some(d))),
            )?;
            write_unknowns(
                xml,
                "Derivatives",
                layout,
                derivatives
                    .into_iter()
                    .enumerate()
                    .map(|(i, d)| (Variable::Derivative(i), Some(d))),
            )?;
            // derivatives and outputs are calculated at initialisation; in index order
            write_unknowns(
                xml,
                "InitialUnknowns",
                layout,
                (0..layout.nx)
                    .map(Variable::Derivative)
                    .chain((0..layout.ny).map(Variable::Output))
                    .map(|v| (v, None)),
            )
        })?;
    Ok(())
}
