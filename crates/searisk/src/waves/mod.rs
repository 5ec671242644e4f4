//! Ocean waves: one-sided frequency spectra, directional spreading and period relations.

pub mod periods;
pub mod spectrum;
pub mod spreading;

pub use spectrum::Spectrum;
pub use spreading::Spreading;
