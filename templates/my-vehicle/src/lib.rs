//! `my-vehicle`: a vehicle model of your own (`src/model.rs`) as an FMI 2.0 FMU library
//! and a C library, each from one line, and its command line (`src/main.rs`).
//!
//! ```text
//! cargo build --release
//! target/release/my-vehicle run --initial zero --input zr=0.05 --duration 2 --out out/step.csv
//! fmu-package --library target/release/libmy_vehicle.so --out .   # MyQuarterCar.fmu
//! fmu-package --library target/release/libmy_vehicle.so --out . --source
//!                                                    # MyQuarterCar.source.fmu (C sources)
//! c-header --library target/release/libmy_vehicle.so --prefix my_vehicle --out my_vehicle.h
//! target/release/my-vehicle export-c c/              # c/my_quarter_car.h and .c (C99)
//! ```

include!("model.rs");

model_fmu::export!(MyQuarterCar);
model_capi::export!(MyQuarterCar, "my_vehicle");
