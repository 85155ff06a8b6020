//! Models declared with the macro: the textbook models of the derivation tests
//! (quarter car, half car, 7-DOF ride), each with an output.

include!("../models/quarter_car.rs");
include!("../models/half_car.rs");
include!("../models/ride7.rs");
