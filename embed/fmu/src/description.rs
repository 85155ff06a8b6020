//! `modelDescription.xml` (FMI 2.0) of the exported model: every parameter as a tunable
//! parameter with unit, description, start value and the `min`/`max` of its declared
//! range, the states with their
//! derivatives, the inputs and outputs, the units used, and the model structure with
//! the dependencies of each derivative from the Jacobian's sparsity pattern.

use std::collections::BTreeSet;
use std::io;

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use vehicle::Model;

use crate::exported::{
    guid, param_values, Exported, CO_SIMULATION_MAX_STEP, MODEL_IDENTIFIER, NP, NU, NX, NY,
    PARAM_DOCS, PARAM_NAMES, PARAM_UNITS,
};
use crate::layout::{self, Variable};

type Xml = Writer<Vec<u8>>;

const STATE_NAMES: [&str; NX] = <Exported as Model<NX, NU, NY>>::STATE_NAMES;
const STATE_UNITS: [&str; NX] = <Exported as Model<NX, NU, NY>>::STATE_UNITS;
const INPUT_NAMES: [&str; NU] = <Exported as Model<NX, NU, NY>>::INPUT_NAMES;
const INPUT_UNITS: [&str; NU] = <Exported as Model<NX, NU, NY>>::INPUT_UNITS;
const OUTPUT_NAMES: [&str; NY] = <Exported as Model<NX, NU, NY>>::OUTPUT_NAMES;
const SPARSITY: &[(usize, usize)] = <Exported as Model<NX, NU, NY>>::JACOBIAN_X_SPARSITY;

/// The name of a variable in the description (`der(x)` for the derivative of `x`).
pub fn variable_name(variable: Variable) -> String {
    match variable {
        Variable::Param(i) => PARAM_NAMES[i].to_owned(),
        Variable::State(i) => STATE_NAMES[i].to_owned(),
        Variable::Derivative(i) => format!("der({})", STATE_NAMES[i]),
        Variable::Input(i) => INPUT_NAMES[i].to_owned(),
        Variable::Output(i) => OUTPUT_NAMES[i].to_owned(),
    }
}

/// The unit of a variable (`1` for a dimensionless one), `None` where the model gives
/// none: outputs carry no unit in the model, and derivatives are not given one.
fn variable_unit(variable: Variable) -> Option<&'static str> {
    let unit = match variable {
        Variable::Param(i) => PARAM_UNITS[i],
        Variable::State(i) => STATE_UNITS[i],
        Variable::Input(i) => INPUT_UNITS[i],
        Variable::Derivative(_) | Variable::Output(_) => return None,
    };
    (!unit.is_empty()).then_some(unit)
}

/// The description as XML text.
///
/// # Errors
/// When two variables would have the same name.
pub fn model_description() -> Result<String, String> {
    let mut names = BTreeSet::new();
    for variable in layout::all() {
        let name = variable_name(variable);
        if !names.insert(name.clone()) {
            return Err(format!("two FMU variables would be named `{name}`"));
        }
    }
    let mut xml = Writer::new_with_indent(Vec::new(), b' ', 2);
    write_document(&mut xml).map_err(|error| format!("writing XML: {error}"))?;
    String::from_utf8(xml.into_inner()).map_err(|error| error.to_string())
}

fn write_document(xml: &mut Xml) -> io::Result<()> {
    xml.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let guid = guid();
    // the first paragraph of the model's documentation
    let description = Exported::DOC
        .split("\n\n")
        .next()
        .unwrap_or(MODEL_IDENTIFIER)
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ");
    xml.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "2.0"),
            ("modelName", MODEL_IDENTIFIER),
            ("guid", guid.as_str()),
            ("description", description.as_str()),
            ("generationTool", "hmmwv-fmu (vehicle-dynamics workspace)"),
            ("variableNamingConvention", "flat"),
            ("numberOfEventIndicators", "0"),
        ])
        .write_inner_content(|xml| {
            write_interfaces(xml)?;
            write_units(xml)?;
            write_log_categories(xml)?;
            xml.create_element("DefaultExperiment")
                .with_attributes([
                    ("startTime", "0"),
                    ("stopTime", "10"),
                    ("stepSize", &CO_SIMULATION_MAX_STEP.to_string()[..]),
                ])
                .write_empty()?;
            write_variables(xml)?;
            write_structure(xml)
        })?;
    Ok(())
}

fn write_interfaces(xml: &mut Xml) -> io::Result<()> {
    let common = [
        ("modelIdentifier", MODEL_IDENTIFIER),
        ("providesDirectionalDerivative", "true"),
        ("canGetAndSetFMUstate", "false"),
        ("canSerializeFMUstate", "false"),
        ("canNotUseMemoryManagementFunctions", "true"),
    ];
    xml.create_element("ModelExchange")
        .with_attributes(common)
        .with_attribute(("completedIntegratorStepNotNeeded", "true"))
        .write_empty()?;
    xml.create_element("CoSimulation")
        .with_attributes(common)
        .with_attribute(("canHandleVariableCommunicationStepSize", "true"))
        .write_empty()?;
    Ok(())
}

fn write_units(xml: &mut Xml) -> io::Result<()> {
    let units: BTreeSet<&str> = layout::all().filter_map(variable_unit).collect();
    xml.create_element("UnitDefinitions")
        .write_inner_content(|xml| {
            for unit in units {
                xml.create_element("Unit")
                    .with_attribute(("name", unit))
                    .write_empty()?;
            }
            Ok(())
        })?;
    Ok(())
}

fn write_log_categories(xml: &mut Xml) -> io::Result<()> {
    xml.create_element("LogCategories")
        .write_inner_content(|xml| {
            for (name, description) in [
                (
                    "logStatusError",
                    "Calls that return fmi2Error, with the reason",
                ),
                ("logAll", "Everything the FMU logs"),
            ] {
                xml.create_element("Category")
                    .with_attributes([("name", name), ("description", description)])
                    .write_empty()?;
            }
            Ok(())
        })?;
    Ok(())
}

fn write_variables(xml: &mut Xml) -> io::Result<()> {
    let starts = param_values(&Exported::default());
    xml.create_element("ModelVariables")
        .write_inner_content(|xml| {
            for variable in layout::all() {
                write_variable(xml, variable, &starts)?;
            }
            Ok(())
        })?;
    Ok(())
}

/// The shortest text that reads back as exactly `value`.
fn number(value: f64) -> String {
    format!("{value:?}")
}

fn write_variable(xml: &mut Xml, variable: Variable, starts: &[f64; NP]) -> io::Result<()> {
    let name = variable_name(variable);
    let reference = variable.reference().to_string();
    let (causality, variability, initial, description) = match variable {
        Variable::Param(i) => ("parameter", "tunable", Some("exact"), PARAM_DOCS[i]),
        Variable::State(_) => ("local", "continuous", Some("exact"), "state"),
        Variable::Derivative(_) => (
            "local",
            "continuous",
            Some("calculated"),
            "state derivative",
        ),
        Variable::Input(_) => ("input", "continuous", None, "input"),
        Variable::Output(_) => ("output", "continuous", Some("calculated"), "output"),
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
        let mut real = xml.create_element("Real");
        let start = match variable {
            Variable::Param(i) => Some(number(starts[i])),
            Variable::State(_) | Variable::Input(_) => Some(number(0.0)),
            Variable::Derivative(_) | Variable::Output(_) => None,
        };
        if let Some(start) = &start {
            real = real.with_attribute(("start", start.as_str()));
        }
        if let Some(unit) = variable_unit(variable) {
            real = real.with_attribute(("unit", unit));
        }
        if let Variable::Param(i) = variable {
            // the range fmi2SetReal enforces, where it has an end
            let range = <Exported as Model<NX, NU, NY>>::PARAMS[i].range;
            for (attribute, bound) in [("min", range.min), ("max", range.max)] {
                if bound.is_finite() {
                    real = real.with_attribute((attribute, number(bound).as_str()));
                }
            }
        }
        if let Variable::Derivative(i) = variable {
            let state = Variable::State(i).index().to_string();
            real = real.with_attribute(("derivative", state.as_str()));
        }
        real.write_empty()?;
        Ok(())
    })?;
    Ok(())
}

/// Indices of the knowns each derivative depends on: the states of its row of the
/// Jacobian's sparsity pattern, and every input (the generated code has no sparsity
/// pattern of `∂f/∂u`, so the inputs are listed conservatively).
fn derivative_dependencies() -> Vec<String> {
    let mut rows: Vec<Vec<usize>> = vec![Vec::new(); NX];
    for &(row, col) in SPARSITY {
        rows[row].push(Variable::State(col).index());
    }
    rows.into_iter()
        .map(|mut row| {
            row.extend((0..NU).map(|i| Variable::Input(i).index()));
            row.iter()
                .map(usize::to_string)
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect()
}

fn write_structure(xml: &mut Xml) -> io::Result<()> {
    let dependencies = derivative_dependencies();
    xml.create_element("ModelStructure")
        .write_inner_content(|xml| {
            xml.create_element("Outputs").write_inner_content(|xml| {
                for i in 0..NY {
                    let index = Variable::Output(i).index().to_string();
                    xml.create_element("Unknown")
                        .with_attribute(("index", index.as_str()))
                        .write_empty()?;
                }
                Ok(())
            })?;
            xml.create_element("Derivatives")
                .write_inner_content(|xml| {
                    for (i, depends_on) in dependencies.iter().enumerate() {
                        let index = Variable::Derivative(i).index().to_string();
                        xml.create_element("Unknown")
                            .with_attributes([
                                ("index", index.as_str()),
                                ("dependencies", depends_on.as_str()),
                            ])
                            .write_empty()?;
                    }
                    Ok(())
                })?;
            // derivatives and outputs are calculated at initialisation; in index order
            xml.create_element("InitialUnknowns")
                .write_inner_content(|xml| {
                    let unknowns = (0..NX)
                        .map(Variable::Derivative)
                        .chain((0..NY).map(Variable::Output));
                    for variable in unknowns {
                        let index = variable.index().to_string();
                        xml.create_element("Unknown")
                            .with_attribute(("index", index.as_str()))
                            .write_empty()?;
                    }
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}
