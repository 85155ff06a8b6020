//! The C header of a model's library, written from the model itself: the sizes, the
//! table numbers, the status codes and the prototypes of the functions
//! [`export!`](crate::export) defines, all named with the library's prefix
//! (`hmmwv_new`, `HmmwvStatus`, `HMMWV_NX`). cbindgen cannot see functions a macro
//! defines, so the library carries its header instead (`<prefix>_c_header`), and
//! `c-header` writes it out.

use std::fmt::Write;

use vehicle::DynModel;

use crate::names::TABLES;
use crate::status::Status;

/// The functions of the library after `<prefix>_`: C return type, name, parameters
/// and what it does.
pub const FUNCTIONS: [(&str, &str, &str, &str); 19] = [
    ("Status", "new", "Model **out", "Creates a model with the default parameters and stores it in `*out`; free it with `<prefix>_free`."),
    ("void", "free", "Model *model", "Releases a model made by `<prefix>_new`; null is ignored."),
    ("Status", "set_param", "Model *model, const char *name, double value", "Sets parameter `name` (as declared) to `value` if the model's parameter table allows it: `NOT_FINITE` for NaN or infinity, `OUT_OF_RANGE` outside the declared range (or not a choice's index)."),
    ("Status", "get_param", "const Model *model, const char *name, double *value", "Stores the value of parameter `name` in `*value`."),
    ("Status", "param_range", "const char *name, double *min, double *max", "Stores the smallest and largest value parameter `name` allows in `*min` and `*max` (both included; `-INFINITY`/`INFINITY` for an open end), as `<prefix>_set_param` checks them. A choice parameter's range spans its indices `0, 1, ...`."),
    ("Status", "rhs", "const Model *model, double t, const double *x, size_t nx, const double *u, size_t nu, double *xdot, size_t nxdot", "Writes `xdot = f(t, x, u)` (`NX` values)."),
    ("Status", "jacobian_x", "const Model *model, double t, const double *x, size_t nx, const double *u, size_t nu, double *jac, size_t njac", "Writes `df/dx` (`NX * NX` values), row-major: entry `(i, j)` at `jac[i * NX + j]`."),
    ("Status", "jacobian_u", "const Model *model, double t, const double *x, size_t nx, const double *u, size_t nu, double *jac, size_t njac", "Writes `df/du` (`NX * NU` values), row-major: entry `(i, j)` at `jac[i * NU + j]`."),
    ("Status", "output_jacobian_x", "const Model *model, double t, const double *x, size_t nx, const double *u, size_t nu, double *jac, size_t njac", "Writes `dg/dx` (`NY * NX` values), row-major: entry `(i, j)` at `jac[i * NX + j]`."),
    ("Status", "output_jacobian_u", "const Model *model, double t, const double *x, size_t nx, const double *u, size_t nu, double *jac, size_t njac", "Writes `dg/du` (`NY * NU` values), row-major: entry `(i, j)` at `jac[i * NU + j]`."),
    ("Status", "jacobian_p", "const Model *model, double t, const double *x, size_t nx, const double *u, size_t nu, double *jac, size_t njac", "Writes the parameter sensitivities `df/dp` (`NX * NP` values, a column per parameter in the order of `<PREFIX>_PARAM_NAMES`), row-major."),
    ("Status", "output_jacobian_p", "const Model *model, double t, const double *x, size_t nx, const double *u, size_t nu, double *jac, size_t njac", "Writes `dg/dp` (`NY * NP` values), row-major."),
    ("size_t", "jacobian_x_nonzeros", "void", "The number of structurally non-zero entries of `df/dx`."),
    ("Status", "jacobian_x_sparsity", "size_t *rows, size_t *cols, size_t n", "Writes the row and column of every structurally non-zero entry of `df/dx`, row-major order (`<prefix>_jacobian_x_nonzeros()` values each)."),
    ("Status", "outputs", "const Model *model, double t, const double *x, size_t nx, const double *u, size_t nu, double *y, size_t ny", "Writes the outputs `y = g(t, x, u)` (`NY` values)."),
    ("Status", "rk4_step", "const Model *model, double t, const double *x, size_t nx, const double *u, size_t nu, double dt, double *x_next, size_t nx_next", "One classic RK4 step of size `dt` with the inputs held; `x_next` may be `x`. `dt` must be finite (`NOT_FINITE`) and positive (`OUT_OF_RANGE`); a non-finite result (a `dt` far beyond the model's fastest modes) is `NON_FINITE_RESULT`. Nothing is written unless the status is OK."),
    ("size_t", "name_count", "uint32_t table", "The number of entries of table `table` (`<PREFIX>_STATE_NAMES`, ...), 0 for an unknown table."),
    ("const char *", "name", "uint32_t table, size_t index", "Entry `index` of table `table`, owned by the library (never free it), or NULL for an unknown table or an index out of range."),
    ("const char *", "c_header", "void", "This header, owned by the library."),
];

/// `my_vehicle` → `MyVehicle`.
fn camel(prefix: &str) -> String {
    prefix
        .split('_')
        .map(|word| {
            let mut chars = word.chars();
            chars.next().map_or_else(String::new, |first| {
                first.to_uppercase().chain(chars).collect()
            })
        })
        .collect()
}

/// `text` with the placeholders of [`FUNCTIONS`] and the status docs filled in.
fn fill(text: &str, prefix: &str, camel: &str, upper: &str) -> String {
    text.replace("<prefix>", prefix)
        .replace("<PREFIX>", upper)
        .replace("`NX", &format!("`{upper}_NX"))
        .replace("`NY", &format!("`{upper}_NY"))
        .replace("`NOT_FINITE`", &format!("`{upper}_STATUS_NOT_FINITE`"))
        .replace("`OUT_OF_RANGE`", &format!("`{upper}_STATUS_OUT_OF_RANGE`"))
        .replace(
            "`NON_FINITE_RESULT`",
            &format!("`{upper}_STATUS_NON_FINITE_RESULT`"),
        )
        .replace("[i * NX", &format!("[i * {upper}_NX"))
        .replace("Model", &format!("{camel}Model"))
}

/// The C header of the library of `model` whose functions start with `prefix_`.
pub fn c_header(model: &dyn DynModel, prefix: &str) -> String {
    let camel = camel(prefix);
    let upper = prefix.to_uppercase();
    let mut h = String::new();
    // writing to a String cannot fail
    let _ = write_header(&mut h, model, prefix, &camel, &upper);
    h
}

fn write_header(
    h: &mut String,
    model: &dyn DynModel,
    prefix: &str,
    camel: &str,
    upper: &str,
) -> std::fmt::Result {
    writeln!(
        h,
        "/* C interface of the model {} ({} states, {} inputs, {} outputs, {} parameters;\n * declaration hash {:016x}), written by model_capi::export!: do not edit. */",
        model.name(),
        model.nx(),
        model.nu(),
        model.ny(),
        model.param_table().len(),
        model.source_hash()
    )?;
    writeln!(h, "#ifndef {upper}_H\n#define {upper}_H\n")?;
    writeln!(h, "#include <stddef.h>\n#include <stdint.h>\n")?;
    for (name, value, doc) in [
        ("NX", model.nx(), "Number of states."),
        ("NU", model.nu(), "Number of inputs."),
        ("NY", model.ny(), "Number of outputs."),
        ("NP", model.param_table().len(), "Number of parameters."),
    ] {
        writeln!(h, "/** {doc} */\n#define {upper}_{name} {value}\n")?;
    }
    for (number, (name, doc)) in TABLES.iter().enumerate() {
        let doc = fill(doc, prefix, camel, upper);
        writeln!(
            h,
            "/** Table of {doc}, for `{prefix}_name` and `{prefix}_name_count`. */\n#define {upper}_{name} {number}\n"
        )?;
    }
    writeln!(
        h,
        "/** The result of every function. */\ntypedef enum {camel}Status {{"
    )?;
    for (status, name, doc) in Status::ALL {
        let doc = fill(doc, prefix, camel, upper);
        writeln!(
            h,
            "    /** {doc} */\n    {upper}_STATUS_{name} = {},",
            status as i32
        )?;
    }
    writeln!(h, "}} {camel}Status;\n")?;
    writeln!(
        h,
        "/** A model with its parameters; opaque. */\ntypedef struct {camel}Model {camel}Model;\n"
    )?;
    writeln!(h, "#ifdef __cplusplus\nextern \"C\" {{\n#endif\n")?;
    for (returns, name, params, doc) in FUNCTIONS {
        let returns = match returns {
            "Status" => format!("{camel}Status "),
            "const char *" => returns.to_owned(),
            other => format!("{other} "),
        };
        writeln!(
            h,
            "/** {} */\n{returns}{prefix}_{name}({});\n",
            fill(doc, prefix, camel, upper),
            fill(params, prefix, camel, upper)
        )?;
    }
    writeln!(
        h,
        "#ifdef __cplusplus\n}}\n#endif\n\n#endif /* {upper}_H */"
    )
}

#[cfg(test)]
mod tests {
    use super::camel;

    #[test]
    fn prefixes_become_type_names() {
        assert_eq!(camel("hmmwv"), "Hmmwv");
        assert_eq!(camel("my_vehicle"), "MyVehicle");
    }
}
