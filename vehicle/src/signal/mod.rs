//! Signal processing for ride analysis: the ISO 2631-1 frequency weightings with their
//! weighted RMS and vibration dose value (`no_std`), and the Welch estimate of a power
//! spectral density and the delay of one signal against another by cross-correlation
//! (`std`, FFT by `rustfft`).

mod iso2631;
#[cfg(feature = "std")]
mod lag;
#[cfg(feature = "std")]
mod welch;

pub use iso2631::{rms, vibration_dose_value, Weighting, WeightingFilter};
#[cfg(feature = "std")]
pub use lag::correlation_lag;
#[cfg(feature = "std")]
pub use welch::{welch_psd, Psd};
