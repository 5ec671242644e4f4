//! Operational profiles: `Profile::from_toml` must return Ok or Err on any UTF-8 text.
//!
//! The profile parser resolves each leg's `scatter` through a callback. Here the callback reads
//! no file: `builtin:NAME` goes to the library's built-in climates (as the CLI does) and any
//! other name gets a fixed two-cell scatter, so that the validation after the scatter (hours,
//! consequences, costs) is reached too.
#![no_main]

use libfuzzer_sys::fuzz_target;
use searisk::criteria::operability::ScatterCell;

fn scatter(name: &str) -> searisk::Result<Vec<ScatterCell>> {
    match name.strip_prefix("builtin:") {
        Some(b) => searisk::risk::scatter::builtin(b),
        None => Ok(vec![
            ScatterCell {
                hs: 1.5,
                tz: 5.5,
                probability: 0.7,
            },
            ScatterCell {
                hs: 3.5,
                tz: 7.5,
                probability: 0.3,
            },
        ]),
    }
}

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = searisk::risk::profile::Profile::from_toml(text, scatter);
    }
});
