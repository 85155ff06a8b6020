//! The Bicycle model of `tests/models/bicycle.rs` as an FMI 2.0 FMU library and a C library
//! (`bicycle_new`, ...), by the route every model takes.

include!("../../../../tests/models/bicycle.rs");

model_fmu::export!(Bicycle);
model_capi::export!(Bicycle, "bicycle");
