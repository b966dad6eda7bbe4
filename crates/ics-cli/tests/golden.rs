//! Golden cases under data/cases/ch3..ch7, run through the CLI: each file
//! names an `ics` command and the values its JSON must contain (dotted
//! paths, array indices as numbers), and says where the values come from
//! (`"source": "thesis"` or `"snapshot"` of this implementation).

mod common;
use common::*;

#[test]
fn golden_cases_reproduce() {
    let mut n = 0;
    for ch in ["ch3", "ch4", "ch5", "ch6", "ch7"] {
        let dir = repo().join("data/cases").join(ch);
        let mut files: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "json"))
            .collect();
        files.sort();
        for f in files {
            let case: serde_json::Value =
                serde_json::from_str(&std::fs::read_to_string(&f).unwrap()).unwrap();
            let args: Vec<String> = case["args"]
                .as_array()
                .unwrap()
                .iter()
                .map(|a| a.as_str().unwrap().to_string())
                .collect();
            let args: Vec<&str> = args.iter().map(String::as_str).collect();
            let src = case["source"].as_str().unwrap_or("");
            assert!(
                src == "thesis" || src == "snapshot",
                "{}: \"source\" must be \"thesis\" or \"snapshot\"",
                f.display()
            );
            let out = json_of(&ics(&args));
            let tol = case["tolerance"].as_f64().unwrap_or(0.0);
            let empty = serde_json::Map::new();
            let texts = case["expect_text"].as_object().unwrap_or(&empty);
            for (path, want) in case["expect"].as_object().unwrap().iter().chain(texts) {
                let mut v = &out;
                for key in path.split('.') {
                    v = match key.parse::<usize>() {
                        Ok(i) => &v[i],
                        Err(_) => &v[key],
                    };
                }
                if let Some(w) = want.as_str() {
                    assert_eq!(v.as_str(), Some(w), "{}: {path}", f.display());
                } else {
                    let want = want.as_f64().unwrap();
                    let got = v
                        .as_f64()
                        .unwrap_or_else(|| panic!("{}: {path} missing", f.display()));
                    assert!(
                        (got - want).abs() <= tol * want.abs().max(1.0),
                        "{}: {path} = {got}, expected {want}",
                        f.display()
                    );
                }
                n += 1;
            }
        }
    }
    assert!(n >= 20, "only {n} golden values checked");
}
