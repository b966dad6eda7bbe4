//! Fuzz the mobility case parser and the mobility tests run on what it
//! accepts (where huge coordinates once panicked inside nalgebra).
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    ics_io::fuzzing::contact_case(data);
});
