//! `model_params!`: how generated code declares its params struct, so that the serde
//! derives follow this crate's `std` feature rather than the user crate's features.

/// Declares a generated params struct, with serde derives when `vehicle/std` is on.
#[cfg(feature = "std")]
#[doc(hidden)]
#[macro_export]
macro_rules! model_params {
    ($(#[$meta:meta])* $vis:vis struct $name:ident { $($body:tt)* }) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, $crate::__private::serde::Serialize, $crate::__private::serde::Deserialize)]
        #[serde(crate = "::vehicle::__private::serde", deny_unknown_fields)]
        $vis struct $name { $($body)* }
    };
}

/// Declares a generated params struct (no serde without `std`).
#[cfg(not(feature = "std"))]
#[doc(hidden)]
#[macro_export]
macro_rules! model_params {
    ($(#[$meta:meta])* $vis:vis struct $name:ident { $($body:tt)* }) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq)]
        $vis struct $name { $($body)* }
    };
}
