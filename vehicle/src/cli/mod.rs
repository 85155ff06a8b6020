//! The command line of a model: the pieces every program built on the generic layer
//! shares (the `hmmwv` program among them): failures and their exit codes, printing
//! that ends quietly when the reader closes standard output, stated ranges of numeric
//! options, output paths checked before a run, and Ctrl-C.

mod failure;
mod interrupt;
mod outputs;
mod ranges;

pub use failure::{print, println, Failure};
pub use interrupt::ctrl_c_flag;
pub use outputs::OutputPaths;
pub use ranges::OptionRange;
