//! The human body's response to ship motion, as pure functions of frequency and acceleration:
//! the ISO 2631 / BS 6841 frequency weightings and the motion sickness incidence formulas
//! (docs/criteria.md, docs/decisions.md#d-cr-1 to #d-cr-3). They sit below the seakeeping model
//! (which offers the W_f-weighted acceleration as a response), the statistics and the criteria
//! sets, and depend on none of them.

pub mod sickness;
pub mod weighting;

pub use weighting::Weighting;
