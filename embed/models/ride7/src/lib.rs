//! The Ride7 model of `tests/models/ride7.rs` as an FMI 2.0 FMU library and a C library
//! (`ride7_new`, ...), by the route every model takes.

include!("../../../../tests/models/ride7.rs");

model_fmu::export!(Ride7);
model_capi::export!(Ride7, "ride7");
