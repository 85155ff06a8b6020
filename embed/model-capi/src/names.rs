//! Names and units of the states, inputs, outputs and parameters as NUL-terminated C
//! strings that live as long as the program, indexed like the arrays of the other
//! functions; table `k` is [`TABLES`]`[k]`.

use std::ffi::{c_char, CString};
use std::panic::AssertUnwindSafe;
use std::sync::OnceLock;

use vehicle::DynModel;

/// The tables, in the order of their numbers: the header's name (after `<PREFIX>_`)
/// and what each lists.
pub const TABLES: [(&str, &str); 8] = [
    ("STATE_NAMES", "state names (`x`)"),
    ("STATE_UNITS", "state units"),
    ("INPUT_NAMES", "input names (`u`)"),
    ("INPUT_UNITS", "input units"),
    ("OUTPUT_NAMES", "output names (`y`)"),
    (
        "PARAM_NAMES",
        "parameter names, as `<prefix>_set_param` takes them",
    ),
    ("PARAM_UNITS", "parameter units"),
    ("OUTPUT_UNITS", "output units"),
];

/// The C strings of one model's tables, built on first use (`export!` gives each model
/// its own).
pub type Tables = OnceLock<Vec<Vec<CString>>>;

/// The model's text tables, in the order of [`TABLES`].
fn source_tables(model: &dyn DynModel) -> Vec<Vec<&'static str>> {
    let params = model.param_table();
    vec![
        model.state_names().to_vec(),
        model.state_units().to_vec(),
        model.input_names().to_vec(),
        model.input_units().to_vec(),
        model.output_names().to_vec(),
        params.iter().map(|p| p.name).collect(),
        params.iter().map(|p| p.unit).collect(),
        model.output_units().to_vec(),
    ]
}

fn tables<'a>(model: &dyn DynModel, cache: &'a Tables) -> &'a [Vec<CString>] {
    cache.get_or_init(|| {
        source_tables(model)
            .into_iter()
            .map(|table| {
                table
                    .into_iter()
                    // declared names and units never contain NUL
                    .map(|text| CString::new(text).unwrap_or_default())
                    .collect()
            })
            .collect()
    })
}

/// `<prefix>_name_count`: the number of entries of table `table`, 0 for an unknown
/// table.
pub fn name_count(model: &'static dyn DynModel, cache: &'static Tables, table: u32) -> usize {
    std::panic::catch_unwind(AssertUnwindSafe(|| {
        tables(model, cache).get(table as usize).map_or(0, Vec::len)
    }))
    .unwrap_or(0)
}

/// `<prefix>_name`: entry `index` of table `table` as a NUL-terminated string owned
/// by the library (never free it), or null for an unknown table or an index out of
/// range.
pub fn name(
    model: &'static dyn DynModel,
    cache: &'static Tables,
    table: u32,
    index: usize,
) -> *const c_char {
    std::panic::catch_unwind(AssertUnwindSafe(|| {
        tables(model, cache)
            .get(table as usize)
            .and_then(|entries| entries.get(index))
            .map_or(std::ptr::null(), |entry| entry.as_ptr())
    }))
    .unwrap_or(std::ptr::null())
}
