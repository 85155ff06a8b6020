//! Derivation checks (validation ladder rungs 1 and 3): textbook equations derived
//! exactly by Kane's method and by Lagrange's equations, and every Jacobian entry
//! against finite differences and dual numbers.

mod checks;
mod free_body;
mod generated_code;
mod jacobians;
mod models;
mod textbook;
