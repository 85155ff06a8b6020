//! Integration tests of the symbolic engine.

mod canonical;
mod schedule_properties;
