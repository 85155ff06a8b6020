//! Integration tests of the symbolic engine.

mod canonical;
