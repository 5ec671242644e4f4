//! Operational profiles: `Profile::from_toml` must return Ok or Err on any UTF-8 text.
//!
//! The profile parser resolves each leg's `scatter` through a callback. Here the callback reads
//! no file: `builtin:NAME` goes to the library's built-in climates (as the CLI does) and any
//! other name gets a fixed two-cell scatter, so that the validation after the scatter (hours,
//! consequences, costs) is reached too.
#![no_main]

use libfuzzer_sys::fuzz_target;
use searisk::waves::scatter::{builtin, RawCell, Scatter};

fn scatter(name: &str) -> searisk::Result<Scatter> {
    match name.strip_prefix("builtin:") {
        Some(b) => builtin(b).cloned(),
        None => Scatter::new(
            "fuzz",
            vec![
                RawCell {
                    hs_m: 1.5,
                    tz_s: 5.5,
                    weight: 0.7,
                },
                RawCell {
                    hs_m: 3.5,
                    tz_s: 7.5,
                    weight: 0.3,
                },
            ],
        ),
    }
}

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = searisk::risk::profile::Profile::from_toml(text, scatter);
    }
});
