//! `hmmwv-fmu`: the published HMMWV model as an FMI 2.0 FMU library. Package it with
//! `fmu-package --library target/release/libhmmwv_fmu.so --out DIR`.

model_fmu::export!(vehicle::hmmwv::Hmmwv14Published);
