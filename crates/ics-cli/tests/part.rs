//! `ics part show|list`.

mod common;
use common::*;

#[test]
fn part_show_json_has_the_documented_keys() {
    let v = doc(&["part", "show", "tetrahedron", "--json"]);
    assert_eq!(v["command"], "part show");
    let p = &v["part"];
    assert_eq!(p["name"], "tetrahedron");
    assert_eq!(p["kind"], "polyhedron");
    assert_eq!(p["vertices"].as_array().unwrap().len(), 4);
    assert_eq!(p["faces"].as_array().unwrap().len(), 4);
    for n in p["normals"].as_array().unwrap() {
        let n: Vec<f64> = n
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert!((n.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 1e-9);
    }
    let v = doc(&["part", "show", "data/parts/hexagon.json", "--json"]);
    assert_eq!(v["part"]["kind"], "polygon");
    assert_eq!(v["part"]["faces"].as_array().unwrap().len(), 6);
}

#[test]
fn part_list_names_every_builtin() {
    let v = doc(&["part", "list", "--json"]);
    let names: Vec<&str> = v["parts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["name"].as_str().unwrap())
        .collect();
    for n in ["tetrahedron", "decahedron", "cube", "triangle"] {
        assert!(names.contains(&n), "{names:?}");
    }
    let o = ics(&["part", "list"]);
    assert!(stdout(&o).contains("decahedron"));
}

/// Parts in µm, mm, m and km behave the same; beyond the documented range
/// the error names the range.
#[test]
fn parts_at_every_scale_load_and_out_of_range_is_named() {
    let dir = temp("scales");
    for (s, ok) in [
        (2e-5, true),
        (1e-3, true),
        (25.0, true),
        (1e6, true),
        (2e100, false),
    ] {
        let r = 0.5 * s;
        let off = format!(
            "OFF\n4 4 0\n{r} {r} {r}\n{r} -{r} -{r}\n-{r} {r} -{r}\n-{r} -{r} {r}\n3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n"
        );
        let p = dir.join(format!("tet-{s:e}.off"));
        std::fs::write(&p, off).unwrap();
        let o = ics(&["part", "show", p.to_str().unwrap(), "--json"]);
        if ok {
            let v = json_of(&o);
            assert_eq!(v["part"]["faces"].as_array().unwrap().len(), 4, "{s}");
        } else {
            assert_eq!(o.status.code(), Some(2));
            assert!(stderr(&o).contains("accepted range"), "{}", stderr(&o));
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn polygon_problems_are_named_precisely() {
    let dir = temp("polygons");
    let cases = [
        ("bowtie", "[[0,0],[1,1],[1,0],[0,1]]", "self-intersecting"),
        (
            "collinear",
            "[[0,0],[2,0],[2,1],[2,2],[0,2]]",
            "vertex 2 is collinear",
        ),
        (
            "collinear3",
            "[[0,0],[2,0],[2,2],[1,2.0000000000001],[0,2]]",
            "vertex 3 is collinear",
        ),
        ("line", "[[0,0],[1,0],[2,0]]", "zero area"),
    ];
    for (name, v, what) in cases {
        let p = dir.join(format!("{name}.json"));
        std::fs::write(&p, format!("{{\"vertices\": {v}}}")).unwrap();
        assert_fails(&["part", "show", p.to_str().unwrap()], 2, &[what, name]);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn file_problems_get_the_operating_systems_reason() {
    let dir = temp("fileerrors");
    // A symbolic-link loop and an over-long name are not "no such file".
    let a = dir.join("a.off");
    let b = dir.join("b.off");
    std::os::unix::fs::symlink(&b, &a).unwrap();
    std::os::unix::fs::symlink(&a, &b).unwrap();
    assert_fails(
        &["part", "show", a.to_str().unwrap()],
        2,
        &["a.off", "symbolic links"],
    );
    let long = dir.join(format!("{}.off", "x".repeat(300)));
    assert_fails(
        &["part", "show", long.to_str().unwrap()],
        2,
        &["name too long"],
    );
    // A folder.
    assert_fails(&["part", "show", dir.to_str().unwrap()], 2, &["folder"]);
    // Above the size cap (lowered for the test), before reading it.
    let big = dir.join("big.stl");
    std::fs::write(&big, vec![b' '; 5000]).unwrap();
    assert_fails(
        &[
            "part",
            "show",
            big.to_str().unwrap(),
            "--max-file-size",
            "1000",
        ],
        2,
        &["big.stl", "larger than the cap"],
    );
    // A device through a symbolic link is read only up to the cap.
    let zero = dir.join("zero.stl");
    std::os::unix::fs::symlink("/dev/zero", &zero).unwrap();
    assert_fails(
        &[
            "part",
            "show",
            zero.to_str().unwrap(),
            "--max-file-size",
            "100000",
        ],
        2,
        &["zero.stl", "larger than the cap"],
    );
    if !is_root() {
        let locked = dir.join("locked");
        std::fs::create_dir(&locked).unwrap();
        std::fs::write(locked.join("p.off"), "OFF").unwrap();
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o000)).unwrap();
        assert_fails(
            &["part", "show", locked.join("p.off").to_str().unwrap()],
            2,
            &["ermission denied"],
        );
        std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o755)).unwrap();
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn control_characters_in_names_are_escaped() {
    let dir = temp("names");
    let p = dir.join("named.json");
    std::fs::write(
        &p,
        "{\"name\": \"evil\\u001b[31mred\", \"vertices\": [[0,0],[1,0],[0,1]]}",
    )
    .unwrap();
    let o = ics(&["part", "show", p.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let s = stdout(&o);
    assert!(!s.contains('\u{1b}'), "raw escape printed: {s:?}");
    assert!(s.contains("\\u{1b}"), "{s:?}");
    let _ = std::fs::remove_dir_all(&dir);
}
