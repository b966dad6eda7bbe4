//! Fuzz the obstacle-file parser.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    ics_io::fuzzing::obstacles(data);
});
