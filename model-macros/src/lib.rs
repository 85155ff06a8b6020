//! The `model!` procedural macro (work in progress: see ARCHITECTURE.md).
