//! Integration tests of the symbolic engine.

mod canonical;
mod codegen_compiled;
mod codegen_snapshots;
mod printing;
mod schedule_properties;
mod schedule_sharing;
