//! Golden cases under data/cases/ch3..ch7, run through the CLI: each file
//! names an `ics` command and the values its JSON must contain (see
//! `ics_core::golden` for the format). The device crates run the same files
//! through the libraries in their own `tests/golden.rs`.

mod common;
use common::*;
use ics_core::golden::GoldenCase;

#[test]
fn golden_cases_reproduce() {
    let mut n = 0;
    for ch in ["ch3", "ch4", "ch5", "ch6", "ch7"] {
        let cases = GoldenCase::load_dir(repo().join("data/cases").join(ch)).unwrap();
        assert!(!cases.is_empty(), "no golden case in {ch}");
        for case in cases {
            let args: Vec<&str> = case.args.iter().map(String::as_str).collect();
            let out = json_of(&ics(&args));
            n += case.check(&out).unwrap_or_else(|e| panic!("{e}"));
        }
    }
    assert!(n >= 20, "only {n} golden values checked");
}
