//! Support shared by the workspace-wide integration tests (`tests/`) and criterion
//! benches (`benches/`): derivation helpers and independent, hand-written reference
//! implementations that the derived models are checked and timed against.

pub mod derived;
pub mod dual;
pub mod reference;
pub mod rng;
pub mod text;
