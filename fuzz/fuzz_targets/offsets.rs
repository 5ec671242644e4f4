//! Hull offsets CSV: `parse_offsets` must return Ok or Err on any UTF-8 text, never panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = searisk::hull::offsets::parse_offsets(text, 2.5);
    }
});
