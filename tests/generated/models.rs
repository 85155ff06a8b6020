//! Models declared with the macro: the textbook models of the derivation tests
//! (quarter car, half car, 7-DOF ride), each with an output, and a quarter car given by
//! tables, and a model with first-order states.

include!("../models/quarter_car.rs");
include!("../models/half_car.rs");
include!("../models/ride7.rs");
include!("../models/table_car.rs");
include!("../models/lag_car.rs");
