//! Record CSV files: `parse_record` must return Ok or Err on any UTF-8 text, never panic.
//!
//! The first byte picks the resampling frequency of the second call (0.125 to 32 Hz, as
//! `--resample` would give); the rest is the CSV text, parsed once without and once with
//! resampling.
#![no_main]

use libfuzzer_sys::fuzz_target;
use searisk_cli::io::records::parse_record;

fuzz_target!(|data: &[u8]| {
    let Some((&first, rest)) = data.split_first() else {
        return;
    };
    let Ok(text) = std::str::from_utf8(rest) else {
        return;
    };
    let _ = parse_record(text, "fuzz", None);
    let fs = (f64::from(first) + 1.0) / 8.0;
    let _ = parse_record(text, "fuzz", Some(fs));
});
