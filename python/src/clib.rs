//! A model loaded at run time from the C library `model_capi::export!` builds
//! (`libmy_vehicle.so` with `my_vehicle_new`, `my_vehicle_rhs`, ...), as a
//! [`DynModel`], so it is a Python `Model` like the built-in ones.
//!
//! What the library says about itself is read once per library file and kept for
//! the life of the process (a load of the same file again reuses it): names and
//! units from its name tables, the parameter table from its names, units,
//! `_param_range` and the defaults of a new model, the name and declaration hash from
//! its header, the sparsity of `∂f/∂x` from `_jacobian_x_sparsity`. The C interface
//! carries no doc comments and no choice names (choices are set by index), and gives
//! the sparsity of `∂f/∂x` only: the other patterns are reported dense.
//! Evaluations go through the library's exact functions; a call the library refuses
//! (a non-finite result) leaves NaN in the output, which the callers report.

use std::collections::HashMap;
use std::ffi::{c_char, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock};

use libloading::Library;

use vehicle::meta::{ParamError, ParamInfo, Range};
use vehicle::{DynModel, SizeError};

type Evaluate = unsafe extern "C" fn(
    *const c_void,
    f64,
    *const f64,
    usize,
    *const f64,
    usize,
    *mut f64,
    usize,
) -> i32;

/// The library's functions and what it says about its model.
struct Api {
    /// Keeps the functions' code loaded.
    _library: Library,
    new: unsafe extern "C" fn(*mut *mut c_void) -> i32,
    free: unsafe extern "C" fn(*mut c_void),
    set_param: unsafe extern "C" fn(*mut c_void, *const c_char, f64) -> i32,
    get_param: unsafe extern "C" fn(*const c_void, *const c_char, *mut f64) -> i32,
    rhs: Evaluate,
    jacobian_x: Evaluate,
    jacobian_u: Evaluate,
    output_jacobian_x: Evaluate,
    output_jacobian_u: Evaluate,
    jacobian_p: Evaluate,
    output_jacobian_p: Evaluate,
    outputs: Evaluate,
    meta: Meta,
}

struct Meta {
    name: &'static str,
    source_hash: u64,
    tables: [&'static [&'static str]; 8],
    params: &'static [ParamInfo],
    param_names: Vec<CString>,
    jacobian_x_sparsity: &'static [(usize, usize)],
    /// Dense patterns of `∂f/∂u`, `∂g/∂x`, `∂g/∂u`, `∂f/∂p`, `∂g/∂p`.
    dense: [&'static [(usize, usize)]; 5],
}

/// The C name tables, in the order of `model_capi::names::TABLES`.
const STATE_NAMES: usize = 0;
const STATE_UNITS: usize = 1;
const INPUT_NAMES: usize = 2;
const INPUT_UNITS: usize = 3;
const OUTPUT_NAMES: usize = 4;
const PARAM_NAMES: usize = 5;
const PARAM_UNITS: usize = 6;
const OUTPUT_UNITS: usize = 7;

fn leak<T>(values: Vec<T>) -> &'static [T] {
    Box::leak(values.into_boxed_slice())
}

fn leak_str(text: String) -> &'static str {
    Box::leak(text.into_boxed_str())
}

/// The libraries loaded so far, by canonical path.
fn loaded() -> &'static Mutex<HashMap<PathBuf, Arc<Api>>> {
    static LOADED: OnceLock<Mutex<HashMap<PathBuf, Arc<Api>>>> = OnceLock::new();
    LOADED.get_or_init(|| Mutex::new(HashMap::new()))
}

/// The prefix of `libmy_vehicle.so`: `my_vehicle`.
pub fn default_prefix(path: &Path) -> Option<String> {
    let stem = path.file_name()?.to_str()?.split('.').next()?;
    Some(stem.strip_prefix("lib").unwrap_or(stem).to_owned())
}

/// A model of the C library at `path` whose functions are named `prefix_…`.
#[derive(Debug)]
pub struct CLibModel {
    api: Arc<Api>,
    handle: *mut c_void,
}

impl std::fmt::Debug for Api {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Api({})", self.meta.name)
    }
}

// SAFETY: the handle is owned by this value alone; the library's functions that take
// `const Model *` only read the model (evaluations), so concurrent calls through `&self`
// are sound, and the only mutating call (`set_param`) needs `&mut self`.
unsafe impl Send for CLibModel {}
// SAFETY: as above.
unsafe impl Sync for CLibModel {}

impl CLibModel {
    /// Loads (or reuses) the library and makes a model with its default parameters.
    pub fn load(path: &Path, prefix: &str) -> Result<Self, String> {
        let canonical = path
            .canonicalize()
            .map_err(|error| format!("`{}`: {error}", path.display()))?;
        let api = {
            let mut cache = loaded()
                .lock()
                .map_err(|_| "the library cache is poisoned")?;
            match cache.get(&canonical) {
                Some(api) => api.clone(),
                None => {
                    let api = Arc::new(open(&canonical, prefix)?);
                    cache.insert(canonical, api.clone());
                    api
                }
            }
        };
        Self::new(api)
    }

    fn new(api: Arc<Api>) -> Result<Self, String> {
        let mut handle = std::ptr::null_mut();
        // SAFETY: `new` stores a fresh model in `handle` or returns an error status.
        let status = unsafe { (api.new)(&mut handle) };
        if status != 0 || handle.is_null() {
            return Err(format!("the library's `_new` failed (status {status})"));
        }
        Ok(Self { api, handle })
    }

    fn param_cname(&self, name: &str) -> Option<&CStr> {
        let meta = &self.api.meta;
        let index = meta.params.iter().position(|p| p.name == name)?;
        Some(&meta.param_names[index])
    }

    fn evaluate(
        &self,
        function: Evaluate,
        t: f64,
        x: &[f64],
        u: &[f64],
        out: &mut [f64],
        len: usize,
    ) -> Result<(), SizeError> {
        vehicle::dyn_model::check_len("x", x, self.nx())?;
        vehicle::dyn_model::check_len("u", u, self.nu())?;
        vehicle::dyn_model::check_len("out", out, len)?;
        // SAFETY: every pointer points to as many values as its length says.
        let status = unsafe {
            function(
                self.handle,
                t,
                x.as_ptr(),
                x.len(),
                u.as_ptr(),
                u.len(),
                out.as_mut_ptr(),
                out.len(),
            )
        };
        if status != 0 {
            // refused (a non-finite input or result): nothing was written
            out.fill(f64::NAN);
        }
        Ok(())
    }
}

impl Clone for CLibModel {
    fn clone(&self) -> Self {
        let mut copy = match Self::new(self.api.clone()) {
            Ok(copy) => copy,
            // the library made one model already; a second failing is out of memory
            Err(message) => panic!("{message}"),
        };
        for info in self.api.meta.params {
            if let Some(value) = self.param_value(info.name) {
                let _ = copy.set_param_value(info.name, value);
            }
        }
        copy
    }
}

impl Drop for CLibModel {
    fn drop(&mut self) {
        // SAFETY: the handle came from `new` and is freed once.
        unsafe { (self.api.free)(self.handle) }
    }
}

/// Opens the library and reads what it says about its model.
fn open(path: &Path, prefix: &str) -> Result<Api, String> {
    // SAFETY: loading runs the library's initialisers; a library built by
    // `model_capi::export!` has none beyond Rust's.
    let library = unsafe { Library::new(path) }
        .map_err(|error| format!("cannot load `{}`: {error}", path.display()))?;
    macro_rules! symbol {
        ($name:literal, $type:ty) => {{
            let name = format!("{prefix}_{}", $name);
            // SAFETY: the symbol of a `model_capi::export!` library has this type.
            let symbol = unsafe { library.get::<$type>(name.as_bytes()) }.map_err(|_| {
                format!(
                    "`{}` has no function `{name}`: not a C library of model_capi::export! with prefix `{prefix}` (pass prefix=...)",
                    path.display()
                )
            })?;
            *symbol
        }};
    }
    let name_count = symbol!("name_count", unsafe extern "C" fn(u32) -> usize);
    let name = symbol!("name", unsafe extern "C" fn(u32, usize) -> *const c_char);
    let param_range = symbol!(
        "param_range",
        unsafe extern "C" fn(*const c_char, *mut f64, *mut f64) -> i32
    );
    let header = symbol!("c_header", unsafe extern "C" fn() -> *const c_char);
    let nonzeros = symbol!("jacobian_x_nonzeros", unsafe extern "C" fn() -> usize);
    let sparsity = symbol!(
        "jacobian_x_sparsity",
        unsafe extern "C" fn(*mut usize, *mut usize, usize) -> i32
    );
    let text = |pointer: *const c_char| -> String {
        if pointer.is_null() {
            String::new()
        } else {
            // SAFETY: the library's strings are NUL-terminated and live as long as it.
            unsafe { CStr::from_ptr(pointer) }
                .to_string_lossy()
                .into_owned()
        }
    };
    let tables: Vec<&'static [&'static str]> = (0..8)
        .map(|table| {
            // SAFETY: plain calls with in-range indices.
            let count = unsafe { name_count(table as u32) };
            leak(
                (0..count)
                    .map(|k| leak_str(text(unsafe { name(table as u32, k) })))
                    .collect(),
            )
        })
        .collect();
    let header_text = text(unsafe { header() });
    let model_name = header_text
        .split("C interface of the model ")
        .nth(1)
        .and_then(|rest| rest.split_whitespace().next())
        .unwrap_or(prefix)
        .to_owned();
    let source_hash = header_text
        .split("declaration hash ")
        .nth(1)
        .and_then(|rest| u64::from_str_radix(rest.get(..16)?, 16).ok())
        .unwrap_or(0);
    let mut api = Api {
        new: symbol!("new", unsafe extern "C" fn(*mut *mut c_void) -> i32),
        free: symbol!("free", unsafe extern "C" fn(*mut c_void)),
        set_param: symbol!(
            "set_param",
            unsafe extern "C" fn(*mut c_void, *const c_char, f64) -> i32
        ),
        get_param: symbol!(
            "get_param",
            unsafe extern "C" fn(*const c_void, *const c_char, *mut f64) -> i32
        ),
        rhs: symbol!("rhs", Evaluate),
        jacobian_x: symbol!("jacobian_x", Evaluate),
        jacobian_u: symbol!("jacobian_u", Evaluate),
        output_jacobian_x: symbol!("output_jacobian_x", Evaluate),
        output_jacobian_u: symbol!("output_jacobian_u", Evaluate),
        jacobian_p: symbol!("jacobian_p", Evaluate),
        output_jacobian_p: symbol!("output_jacobian_p", Evaluate),
        outputs: symbol!("outputs", Evaluate),
        meta: Meta {
            name: leak_str(model_name),
            source_hash,
            tables: [&[]; 8],
            params: &[],
            param_names: Vec::new(),
            jacobian_x_sparsity: &[],
            dense: [&[]; 5],
        },
        _library: library,
    };
    let param_names: Vec<CString> = tables[PARAM_NAMES]
        .iter()
        .map(|n| CString::new(*n).unwrap_or_default())
        .collect();
    let mut defaults = std::ptr::null_mut();
    // SAFETY: as in `CLibModel::new`; freed below.
    if unsafe { (api.new)(&mut defaults) } != 0 || defaults.is_null() {
        return Err(format!("`{}`: the library's `_new` failed", path.display()));
    }
    let params: Vec<ParamInfo> = tables[PARAM_NAMES]
        .iter()
        .zip(tables[PARAM_UNITS].iter())
        .zip(&param_names)
        .map(|((&name, &unit), cname)| {
            let (mut min, mut max, mut default) = (f64::NEG_INFINITY, f64::INFINITY, f64::NAN);
            // SAFETY: NUL-terminated name, valid out-pointers.
            unsafe {
                param_range(cname.as_ptr(), &mut min, &mut max);
                (api.get_param)(defaults, cname.as_ptr(), &mut default);
            }
            ParamInfo {
                name,
                unit,
                doc: "",
                default,
                range: Range { min, max },
                choices: &[],
            }
        })
        .collect();
    // SAFETY: made by `new` above, freed once.
    unsafe { (api.free)(defaults) };
    // SAFETY: two arrays of the count the library gives.
    let n = unsafe { nonzeros() };
    let (mut rows, mut cols) = (vec![0_usize; n], vec![0_usize; n]);
    unsafe { sparsity(rows.as_mut_ptr(), cols.as_mut_ptr(), n) };
    let (nx, nu, ny) = (
        tables[STATE_NAMES].len(),
        tables[INPUT_NAMES].len(),
        tables[OUTPUT_NAMES].len(),
    );
    let dense =
        |r: usize, c: usize| leak((0..r).flat_map(|i| (0..c).map(move |j| (i, j))).collect());
    api.meta.tables = tables.try_into().unwrap_or([&[]; 8]);
    let np = params.len();
    api.meta.params = leak(params);
    api.meta.param_names = param_names;
    api.meta.jacobian_x_sparsity = leak(rows.into_iter().zip(cols).collect());
    api.meta.dense = [
        dense(nx, nu),
        dense(ny, nx),
        dense(ny, nu),
        dense(nx, np),
        dense(ny, np),
    ];
    Ok(api)
}

impl DynModel for CLibModel {
    fn name(&self) -> &'static str {
        self.api.meta.name
    }
    fn nx(&self) -> usize {
        self.api.meta.tables[STATE_NAMES].len()
    }
    fn nu(&self) -> usize {
        self.api.meta.tables[INPUT_NAMES].len()
    }
    fn ny(&self) -> usize {
        self.api.meta.tables[OUTPUT_NAMES].len()
    }
    fn state_names(&self) -> &'static [&'static str] {
        self.api.meta.tables[STATE_NAMES]
    }
    fn state_units(&self) -> &'static [&'static str] {
        self.api.meta.tables[STATE_UNITS]
    }
    fn state_docs(&self) -> &'static [&'static str] {
        &[]
    }
    fn input_names(&self) -> &'static [&'static str] {
        self.api.meta.tables[INPUT_NAMES]
    }
    fn input_units(&self) -> &'static [&'static str] {
        self.api.meta.tables[INPUT_UNITS]
    }
    fn input_docs(&self) -> &'static [&'static str] {
        &[]
    }
    fn output_names(&self) -> &'static [&'static str] {
        self.api.meta.tables[OUTPUT_NAMES]
    }
    fn output_units(&self) -> &'static [&'static str] {
        self.api.meta.tables[OUTPUT_UNITS]
    }
    fn output_docs(&self) -> &'static [&'static str] {
        &[]
    }
    fn param_table(&self) -> &'static [ParamInfo] {
        self.api.meta.params
    }
    fn source_hash(&self) -> u64 {
        self.api.meta.source_hash
    }
    fn source(&self) -> &'static str {
        ""
    }
    fn generator_version(&self) -> &'static str {
        ""
    }
    /// A compiled library does not carry the C it was generated from.
    fn c_source(&self) -> Option<vehicle::CSource> {
        None
    }
    fn jacobian_x_sparsity(&self) -> &'static [(usize, usize)] {
        self.api.meta.jacobian_x_sparsity
    }
    fn jacobian_u_sparsity(&self) -> &'static [(usize, usize)] {
        self.api.meta.dense[0]
    }
    fn output_jacobian_x_sparsity(&self) -> &'static [(usize, usize)] {
        self.api.meta.dense[1]
    }
    fn output_jacobian_u_sparsity(&self) -> &'static [(usize, usize)] {
        self.api.meta.dense[2]
    }
    fn jacobian_p_sparsity(&self) -> &'static [(usize, usize)] {
        self.api.meta.dense[3]
    }
    fn output_jacobian_p_sparsity(&self) -> &'static [(usize, usize)] {
        self.api.meta.dense[4]
    }
    fn jacobian_p_into(
        &self,
        t: f64,
        x: &[f64],
        u: &[f64],
        out: &mut [f64],
    ) -> Result<(), SizeError> {
        let np = self.api.meta.params.len();
        self.evaluate(self.api.jacobian_p, t, x, u, out, self.nx() * np)
    }
    fn output_jacobian_p_into(
        &self,
        t: f64,
        x: &[f64],
        u: &[f64],
        out: &mut [f64],
    ) -> Result<(), SizeError> {
        let np = self.api.meta.params.len();
        self.evaluate(self.api.output_jacobian_p, t, x, u, out, self.ny() * np)
    }
    fn jacobian_x_values_into(
        &self,
        t: f64,
        x: &[f64],
        u: &[f64],
        out: &mut [f64],
    ) -> Result<(), SizeError> {
        let pattern = self.api.meta.jacobian_x_sparsity;
        vehicle::dyn_model::check_len("out", out, pattern.len())?;
        let nx = self.nx();
        let mut dense = vec![0.0; nx * nx];
        self.jacobian_x_into(t, x, u, &mut dense)?;
        for (slot, &(row, col)) in out.iter_mut().zip(pattern) {
            *slot = dense[row * nx + col];
        }
        Ok(())
    }
    fn param_value(&self, name: &str) -> Option<f64> {
        let cname = self.param_cname(name)?;
        let mut value = f64::NAN;
        // SAFETY: a live handle, a NUL-terminated name and a valid out-pointer.
        let status = unsafe { (self.api.get_param)(self.handle, cname.as_ptr(), &mut value) };
        (status == 0).then_some(value)
    }
    fn set_param_value(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        let info = self
            .api
            .meta
            .params
            .iter()
            .find(|p| p.name == name)
            .ok_or(ParamError::Unknown)?;
        info.check(value)?;
        let cname = self.param_cname(name).ok_or(ParamError::Unknown)?;
        // SAFETY: a live handle owned by `self` and a NUL-terminated name.
        let status = unsafe { (self.api.set_param)(self.handle, cname.as_ptr(), value) };
        if status == 0 {
            Ok(())
        } else {
            Err(ParamError::OutOfRange { param: info, value })
        }
    }
    fn rhs_into(&self, t: f64, x: &[f64], u: &[f64], out: &mut [f64]) -> Result<(), SizeError> {
        self.evaluate(self.api.rhs, t, x, u, out, self.nx())
    }
    fn jacobian_x_into(
        &self,
        t: f64,
        x: &[f64],
        u: &[f64],
        out: &mut [f64],
    ) -> Result<(), SizeError> {
        self.evaluate(self.api.jacobian_x, t, x, u, out, self.nx() * self.nx())
    }
    fn jacobian_u_into(
        &self,
        t: f64,
        x: &[f64],
        u: &[f64],
        out: &mut [f64],
    ) -> Result<(), SizeError> {
        self.evaluate(self.api.jacobian_u, t, x, u, out, self.nx() * self.nu())
    }
    fn outputs_into(&self, t: f64, x: &[f64], u: &[f64], out: &mut [f64]) -> Result<(), SizeError> {
        self.evaluate(self.api.outputs, t, x, u, out, self.ny())
    }
    fn output_jacobian_x_into(
        &self,
        t: f64,
        x: &[f64],
        u: &[f64],
        out: &mut [f64],
    ) -> Result<(), SizeError> {
        self.evaluate(
            self.api.output_jacobian_x,
            t,
            x,
            u,
            out,
            self.ny() * self.nx(),
        )
    }
    fn output_jacobian_u_into(
        &self,
        t: f64,
        x: &[f64],
        u: &[f64],
        out: &mut [f64],
    ) -> Result<(), SizeError> {
        self.evaluate(
            self.api.output_jacobian_u,
            t,
            x,
            u,
            out,
            self.ny() * self.nu(),
        )
    }
}
