//! What a Python `Model` holds: any model behind [`Backend`], the object-safe
//! [`DynModel`] view plus the two things a binding needs beyond it (a copy for each
//! batch job, and the concrete type for HMMWV-only functions), and the built-in models.

use std::any::Any;

use vehicle::hmmwv::{Hmmwv14, Hmmwv14DamperTable, Hmmwv14Mf, Hmmwv14Published};
use vehicle::DynModel;

include!("../../tests/models/bicycle.rs");

/// A model of any size that a Python object can own and share across threads.
pub trait Backend: DynModel + Send + Sync {
    /// A copy with the same parameter values.
    fn clone_box(&self) -> Box<dyn Backend>;
    /// The concrete model, for downcasting.
    fn as_any(&self) -> &dyn Any;
}

impl<T: DynModel + Clone + Send + Sync + 'static> Backend for T {
    fn clone_box(&self) -> Box<dyn Backend> {
        Box::new(self.clone())
    }

    fn as_any(&self) -> &dyn Any {
        self
    }
}

/// The built-in models by the names `vehicle_dynamics` gives them.
pub fn builtin(name: &str) -> Option<Box<dyn Backend>> {
    Some(match name {
        "hmmwv" | "published" => Box::new(Hmmwv14Published::default()),
        "coupled" => Box::new(Hmmwv14::default()),
        "mf" => Box::new(Hmmwv14Mf::default()),
        "damper-table" => Box::new(Hmmwv14DamperTable::default()),
        "bicycle" => Box::new(Bicycle::default()),
        _ => return None,
    })
}
