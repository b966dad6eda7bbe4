//! Every input the fuzzers ever crashed on (fuzz/regressions/<target>/),
//! and the seed corpus, replayed through the fuzz targets' functions: none
//! may panic.

use std::path::PathBuf;

fn replay(target: &str, f: &dyn Fn(&[u8])) -> usize {
    let root: PathBuf = [env!("CARGO_MANIFEST_DIR"), "..", "..", "fuzz"]
        .iter()
        .collect();
    let mut n = 0;
    for sub in ["regressions", "seeds"] {
        let dir = root.join(sub).join(target);
        let Ok(rd) = std::fs::read_dir(&dir) else {
            continue;
        };
        let mut files: Vec<PathBuf> = rd.map(|e| e.unwrap().path()).collect();
        files.sort();
        for p in files {
            let data = std::fs::read(&p).unwrap();
            let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| f(&data)));
            assert!(r.is_ok(), "{} panics", p.display());
            n += 1;
        }
    }
    n
}

#[test]
fn fuzz_regressions_and_seeds_do_not_panic() {
    let mut total = 0;
    for ext in ["off", "obj", "stl", "json"] {
        total += replay(&format!("part_{ext}"), &|d| ics_io::fuzzing::part(d, ext));
    }
    total += replay("obstacles", &ics_io::fuzzing::obstacles);
    total += replay("contact_case", &ics_io::fuzzing::contact_case);
    assert!(total >= 10, "only {total} inputs replayed");
}
