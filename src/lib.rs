//! Support shared by the workspace-wide integration tests (`tests/`) and criterion
//! benches (`benches/`): independent, hand-written reference implementations that the
//! derived models are checked and timed against.
