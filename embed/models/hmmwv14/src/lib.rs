//! The coupled HMMWV model (`vehicle::hmmwv::Hmmwv14`) as an FMI 2.0 FMU library and a
//! C library (`hmmwv14_new`, ...), by the route every model takes.

model_fmu::export!(vehicle::hmmwv::Hmmwv14);
model_capi::export!(vehicle::hmmwv::Hmmwv14, "hmmwv14");
