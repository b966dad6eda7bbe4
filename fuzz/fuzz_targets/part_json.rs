//! Fuzz the JSON part parser and everything a loaded part is used for
//! by `ics part show`.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    ics_io::fuzzing::part(data, "json");
});
