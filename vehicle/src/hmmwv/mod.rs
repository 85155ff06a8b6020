//! The HMMWV (M998) 14-DOF ride and handling models of the source study, declared with
//! `model!` from the parameters, tire and equations of
//! `shared/reference/model-reference.md`.

mod coupled;
mod published;

pub use coupled::{Hmmwv14, Hmmwv14Params};
pub use published::{Hmmwv14Published, Hmmwv14PublishedParams};
