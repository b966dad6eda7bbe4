//! Real-size meshes load in time linear in their size (issue: a 1M-triangle
//! STL once took minutes). The full 1M-triangle figure is measured by
//! `ics bench load`; this test checks a 200k-triangle block and the scaling.

use std::time::Instant;

fn load_box(n: usize, dir: &std::path::Path) -> (f64, ics_io::Part) {
    let (v, f) = ics_io::synth::tessellated_box(120.0, 80.0, 46.0, n);
    let p = dir.join(format!("box-{n}.stl"));
    std::fs::write(&p, ics_io::synth::binary_stl(&v, &f)).unwrap();
    let t = Instant::now();
    let part = ics_io::load_part(p.to_str().unwrap()).unwrap();
    (t.elapsed().as_secs_f64(), part)
}

#[test]
fn a_tessellated_block_merges_to_six_faces_in_linear_time() {
    let dir = std::env::temp_dir().join(format!("ics-big-mesh-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (t_small, small) = load_box(32, &dir); // 12k triangles
    let (t_big, big) = load_box(128, &dir); // 197k triangles
    std::fs::remove_dir_all(&dir).ok();
    for p in [&small, &big] {
        let s = p.as_polyhedron().unwrap();
        assert_eq!(s.face_count(), 6);
        assert_eq!(s.vertices().len(), 8);
        assert!((s.volume() - 120.0 * 80.0 * 46.0).abs() < 1e-2);
    }
    // 16× the triangles: a quadratic loader would take 256× as long.
    assert!(
        t_big < 40.0 * t_small.max(1e-3),
        "small {t_small:.3} s, big {t_big:.3} s"
    );
    assert!(t_big < 5.0, "197k triangles took {t_big:.2} s");
}
