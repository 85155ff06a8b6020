//! `model-capi`: any model declared with `vehicle::model!` behind plain C functions,
//! for controllers and rigs written in C or anything with a C FFI.
//!
//! A library crate (`cdylib` and/or `staticlib`) exports its model with one line,
//! `model_capi::export!(MyModel, "my_vehicle");`, which defines the functions of
//! [`header::FUNCTIONS`] named with the prefix (`my_vehicle_new`, `my_vehicle_rhs`,
//! ...) as calls of the generic bodies here (over [`DynModel`](vehicle::DynModel)), and
//! a Rust function `c_header()` with the library's C header ([`header`]), which the
//! library also returns as `<prefix>_c_header()`; `c-header` writes it out.
//!
//! Every function returns a [`Status`] (or, for the name tables, a null pointer for an
//! index out of range); pointers are checked for null and every array comes with its
//! length, which must be exactly what the model needs. Each body runs inside
//! [`status::guarded`], so a panic becomes [`Status::Panic`] instead of unwinding into
//! C. Parameter values are checked against the model's parameter table.
//!
//! Modules: [`status`] (return codes, null and length checks, the panic guard),
//! [`handle`] (create, free, parameters by name), [`evaluate`] (rhs, Jacobian and its
//! sparsity, outputs, one RK4 step), [`names`] (names and units as C strings),
//! [`header`].

pub mod evaluate;
pub mod handle;
pub mod header;
pub mod names;
pub mod status;

pub use handle::{Handle, NewModel};
pub use status::Status;

#[doc(hidden)]
pub use vehicle as __vehicle;

/// Defines the C functions of `$model` (a model declared with `vehicle::model!`) named
/// `$prefix_…`, and `pub fn c_header() -> String` with their header. Several models
/// can share a library under different prefixes only in different modules (each
/// invocation defines `c_header`).
///
/// ```ignore
/// model_capi::export!(my_vehicle::QuarterCar, "quarter_car");
/// ```
#[macro_export]
macro_rules! export {
    ($model:ty, $prefix:literal) => {
        /// The C header of this library's functions.
        pub fn c_header() -> ::std::string::String {
            $crate::header::c_header(__model_capi::model(), $prefix)
        }

        #[doc(hidden)]
        mod __model_capi {
            use super::*;
            use ::core::ffi::c_char;
            use $crate::__vehicle::DynModel;
            use $crate::{Handle, Status};

            fn new_model() -> ::std::boxed::Box<dyn DynModel> {
                ::std::boxed::Box::new(<$model as ::core::default::Default>::default())
            }

            /// The model with its default parameters, for what needs no handle.
            pub fn model() -> &'static dyn DynModel {
                static MODEL: ::std::sync::OnceLock<$model> = ::std::sync::OnceLock::new();
                MODEL.get_or_init(<$model as ::core::default::Default>::default)
            }

            static TABLES: $crate::names::Tables = $crate::names::Tables::new();

            /// # Safety
            /// See the header.
            #[export_name = concat!($prefix, "_new")]
            pub unsafe extern "C" fn new(out: *mut *mut Handle) -> Status {
                $crate::handle::new(new_model, out)
            }

            /// # Safety
            /// See the header.
            #[export_name = concat!($prefix, "_free")]
            pub unsafe extern "C" fn free(model: *mut Handle) {
                $crate::handle::free(model)
            }

            /// # Safety
            /// See the header.
            #[export_name = concat!($prefix, "_set_param")]
            pub unsafe extern "C" fn set_param(
                model: *mut Handle,
                name: *const c_char,
                value: f64,
            ) -> Status {
                $crate::handle::set_param(model, name, value)
            }

            /// # Safety
            /// See the header.
            #[export_name = concat!($prefix, "_get_param")]
            pub unsafe extern "C" fn get_param(
                model: *const Handle,
                name: *const c_char,
                value: *mut f64,
            ) -> Status {
                $crate::handle::get_param(model, name, value)
            }

            /// # Safety
            /// See the header.
            #[export_name = concat!($prefix, "_param_range")]
            pub unsafe extern "C" fn param_range(
                name: *const c_char,
                min: *mut f64,
                max: *mut f64,
            ) -> Status {
                $crate::handle::param_range(model(), name, min, max)
            }

            /// # Safety
            /// See the header.
            #[export_name = concat!($prefix, "_rhs")]
            #[allow(clippy::too_many_arguments)]
            pub unsafe extern "C" fn rhs(
                model: *const Handle,
                t: f64,
                x: *const f64,
                nx: usize,
                u: *const f64,
                nu: usize,
                xdot: *mut f64,
                nxdot: usize,
            ) -> Status {
                $crate::evaluate::rhs(model, t, x, nx, u, nu, xdot, nxdot)
            }

            /// # Safety
            /// See the header.
            #[export_name = concat!($prefix, "_jacobian_x")]
            #[allow(clippy::too_many_arguments)]
            pub unsafe extern "C" fn jacobian_x(
                model: *const Handle,
                t: f64,
                x: *const f64,
                nx: usize,
                u: *const f64,
                nu: usize,
                jac: *mut f64,
                njac: usize,
            ) -> Status {
                $crate::evaluate::jacobian_x(model, t, x, nx, u, nu, jac, njac)
            }

            /// # Safety
            /// See the header.
            #[export_name = concat!($prefix, "_jacobian_u")]
            #[allow(clippy::too_many_arguments)]
            pub unsafe extern "C" fn jacobian_u(
                model: *const Handle,
                t: f64,
                x: *const f64,
                nx: usize,
                u: *const f64,
                nu: usize,
                jac: *mut f64,
                njac: usize,
            ) -> Status {
                $crate::evaluate::jacobian_u(model, t, x, nx, u, nu, jac, njac)
            }

            /// # Safety
            /// See the header.
            #[export_name = concat!($prefix, "_output_jacobian_x")]
            #[allow(clippy::too_many_arguments)]
            pub unsafe extern "C" fn output_jacobian_x(
                model: *const Handle,
                t: f64,
                x: *const f64,
                nx: usize,
                u: *const f64,
                nu: usize,
                jac: *mut f64,
                njac: usize,
            ) -> Status {
                $crate::evaluate::output_jacobian_x(model, t, x, nx, u, nu, jac, njac)
            }

            /// # Safety
            /// See the header.
            #[export_name = concat!($prefix, "_output_jacobian_u")]
            #[allow(clippy::too_many_arguments)]
            pub unsafe extern "C" fn output_jacobian_u(
                model: *const Handle,
                t: f64,
                x: *const f64,
                nx: usize,
                u: *const f64,
                nu: usize,
                jac: *mut f64,
                njac: usize,
            ) -> Status {
                $crate::evaluate::output_jacobian_u(model, t, x, nx, u, nu, jac, njac)
            }

            /// # Safety
            /// See the header.
            #[export_name = concat!($prefix, "_jacobian_p")]
            #[allow(clippy::too_many_arguments)]
            pub unsafe extern "C" fn jacobian_p(
                model: *const Handle,
                t: f64,
                x: *const f64,
                nx: usize,
                u: *const f64,
                nu: usize,
                jac: *mut f64,
                njac: usize,
            ) -> Status {
                $crate::evaluate::jacobian_p(model, t, x, nx, u, nu, jac, njac)
            }

            /// # Safety
            /// See the header.
            #[export_name = concat!($prefix, "_output_jacobian_p")]
            #[allow(clippy::too_many_arguments)]
            pub unsafe extern "C" fn output_jacobian_p(
                model: *const Handle,
                t: f64,
                x: *const f64,
                nx: usize,
                u: *const f64,
                nu: usize,
                jac: *mut f64,
                njac: usize,
            ) -> Status {
                $crate::evaluate::output_jacobian_p(model, t, x, nx, u, nu, jac, njac)
            }

            #[export_name = concat!($prefix, "_jacobian_x_nonzeros")]
            pub extern "C" fn jacobian_x_nonzeros() -> usize {
                $crate::evaluate::jacobian_x_nonzeros(model())
            }

            /// # Safety
            /// See the header.
            #[export_name = concat!($prefix, "_jacobian_x_sparsity")]
            pub unsafe extern "C" fn jacobian_x_sparsity(
                rows: *mut usize,
                cols: *mut usize,
                n: usize,
            ) -> Status {
                $crate::evaluate::jacobian_x_sparsity(model(), rows, cols, n)
            }

            /// # Safety
            /// See the header.
            #[export_name = concat!($prefix, "_outputs")]
            #[allow(clippy::too_many_arguments)]
            pub unsafe extern "C" fn outputs(
                model: *const Handle,
                t: f64,
                x: *const f64,
                nx: usize,
                u: *const f64,
                nu: usize,
                y: *mut f64,
                ny: usize,
            ) -> Status {
                $crate::evaluate::outputs(model, t, x, nx, u, nu, y, ny)
            }

            /// # Safety
            /// See the header.
            #[export_name = concat!($prefix, "_rk4_step")]
            #[allow(clippy::too_many_arguments)]
            pub unsafe extern "C" fn rk4_step(
                model: *const Handle,
                t: f64,
                x: *const f64,
                nx: usize,
                u: *const f64,
                nu: usize,
                dt: f64,
                x_next: *mut f64,
                nx_next: usize,
            ) -> Status {
                $crate::evaluate::rk4_step(model, t, x, nx, u, nu, dt, x_next, nx_next)
            }

            #[export_name = concat!($prefix, "_name_count")]
            pub extern "C" fn name_count(table: u32) -> usize {
                $crate::names::name_count(model(), &TABLES, table)
            }

            #[export_name = concat!($prefix, "_name")]
            pub extern "C" fn name(table: u32, index: usize) -> *const c_char {
                $crate::names::name(model(), &TABLES, table, index)
            }

            #[export_name = concat!($prefix, "_c_header")]
            pub extern "C" fn c_header() -> *const c_char {
                static TEXT: ::std::sync::OnceLock<::std::ffi::CString> =
                    ::std::sync::OnceLock::new();
                TEXT.get_or_init(|| {
                    // the header has no NUL
                    ::std::ffi::CString::new(super::c_header()).unwrap_or_default()
                })
                .as_ptr()
            }
        }
    };
}
