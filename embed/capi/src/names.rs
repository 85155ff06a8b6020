//! Names and units of the states, inputs, outputs and parameters as NUL-terminated C
//! strings that live as long as the program, indexed like the arrays of the other
//! functions.

use std::ffi::{c_char, CString};
use std::sync::OnceLock;

use vehicle::hmmwv::{Hmmwv14Published, Hmmwv14PublishedParams};
use vehicle::Model;

use crate::{HMMWV_NU, HMMWV_NX, HMMWV_NY};

/// Table of state names (`x`), for `hmmwv_name` and `hmmwv_name_count`.
pub const HMMWV_STATE_NAMES: u32 = 0;
/// Table of state units.
pub const HMMWV_STATE_UNITS: u32 = 1;
/// Table of input names (`u`).
pub const HMMWV_INPUT_NAMES: u32 = 2;
/// Table of input units.
pub const HMMWV_INPUT_UNITS: u32 = 3;
/// Table of output names (`y`).
pub const HMMWV_OUTPUT_NAMES: u32 = 4;
/// Table of parameter names, as `hmmwv_set_param` takes them.
pub const HMMWV_PARAM_NAMES: u32 = 5;
/// Table of parameter units.
pub const HMMWV_PARAM_UNITS: u32 = 6;

/// The model's text constants, in the order of the table numbers.
fn source_tables() -> [&'static [&'static str]; 7] {
    [
        &<Hmmwv14Published as Model<HMMWV_NX, HMMWV_NU, HMMWV_NY>>::STATE_NAMES,
        &<Hmmwv14Published as Model<HMMWV_NX, HMMWV_NU, HMMWV_NY>>::STATE_UNITS,
        &<Hmmwv14Published as Model<HMMWV_NX, HMMWV_NU, HMMWV_NY>>::INPUT_NAMES,
        &<Hmmwv14Published as Model<HMMWV_NX, HMMWV_NU, HMMWV_NY>>::INPUT_UNITS,
        &<Hmmwv14Published as Model<HMMWV_NX, HMMWV_NU, HMMWV_NY>>::OUTPUT_NAMES,
        &Hmmwv14PublishedParams::NAMES,
        &Hmmwv14PublishedParams::UNITS,
    ]
}

/// The tables as C strings, built on first use.
fn tables() -> &'static [Vec<CString>; 7] {
    static TABLES: OnceLock<[Vec<CString>; 7]> = OnceLock::new();
    TABLES.get_or_init(|| {
        source_tables().map(|table| {
            table
                .iter()
                // declared names and units never contain NUL
                .map(|text| CString::new(*text).unwrap_or_default())
                .collect()
        })
    })
}

/// The number of entries of table `table` (`HMMWV_STATE_NAMES`, ...), 0 for an unknown
/// table.
#[no_mangle]
pub extern "C" fn hmmwv_name_count(table: u32) -> usize {
    std::panic::catch_unwind(|| tables().get(table as usize).map_or(0, Vec::len)).unwrap_or(0)
}

/// Entry `index` of table `table` as a NUL-terminated string owned by the library
/// (never free it), or null for an unknown table or an index out of range.
#[no_mangle]
pub extern "C" fn hmmwv_name(table: u32, index: usize) -> *const c_char {
    std::panic::catch_unwind(|| {
        tables()
            .get(table as usize)
            .and_then(|entries| entries.get(index))
            .map_or(std::ptr::null(), |entry| entry.as_ptr())
    })
    .unwrap_or(std::ptr::null())
}
