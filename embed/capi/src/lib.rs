//! `hmmwv-capi`: the published HMMWV model (`vehicle::hmmwv::Hmmwv14Published`) behind
//! plain C functions, for controllers and rigs written in C or anything with a C FFI.
//!
//! Every function returns an [`HmmwvStatus`] (or, for the name tables, a null pointer
//! for an index out of range); pointers are checked for null and every array comes with
//! its length, which must be exactly what the model needs. Each body runs inside
//! [`status::guarded`], so a panic becomes [`HmmwvStatus::Panic`] instead of unwinding
//! into C. The header `include/hmmwv.h` is generated from these sources by cbindgen
//! (`tests/c_api.rs` fails when the committed header is stale).
//!
//! Modules: [`status`] (return codes, null and length checks, the panic guard),
//! [`handle`] (create, free, parameters by name), [`evaluate`] (rhs, Jacobian and its
//! sparsity, outputs, one RK4 step), [`names`] (names and units as C strings).

pub mod evaluate;
pub mod handle;
pub mod names;
pub mod status;

pub use handle::HmmwvModel;
pub use status::HmmwvStatus;

use vehicle::hmmwv::Hmmwv14Published;

// Literals, so that cbindgen can write them into the header; the assertions below keep
// them equal to the generated model's sizes.
/// Number of states.
pub const HMMWV_NX: usize = 28;
/// Number of inputs.
pub const HMMWV_NU: usize = 13;
/// Number of outputs.
pub const HMMWV_NY: usize = 19;

const _: () = assert!(HMMWV_NX == Hmmwv14Published::NX);
const _: () = assert!(HMMWV_NU == Hmmwv14Published::NU);
const _: () = assert!(HMMWV_NY == Hmmwv14Published::NY);
