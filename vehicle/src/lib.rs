//! `vehicle`: the crate users depend on (work in progress: see ARCHITECTURE.md).
#![cfg_attr(not(feature = "std"), no_std)]
