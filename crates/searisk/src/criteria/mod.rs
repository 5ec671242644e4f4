//! Human-response and operability criteria (docs/criteria.md): ISO 2631 weightings, motion sickness
//! incidence, motion-induced interruptions, the NORDFORSK 1987 and STANAG 4154 criteria sets,
//! user sets, and limiting wave heights for operability.

pub mod weighting;

pub use weighting::Weighting;
pub mod check;
pub mod interruptions;
pub mod operability;
pub mod sets;
pub mod sickness;
