//! Fixtures shared by the integration tests and the validation example.

pub mod pdstrip;
