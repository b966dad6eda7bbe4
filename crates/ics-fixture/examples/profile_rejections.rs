//! Why solved candidates yield no fixture (issue 15 profiling): classify
//! every solved candidate of the block by the furthest check its best
//! pose reaches. Run from the repository root:
//! `cargo run --release -p ics-fixture --example profile_rejections 4`
//! (the argument is K; the device is issue 15's: 25 mm pitch, 6 heights
//! 10 mm apart, locator radius 6 mm). Stages: no real pose; every pose
//! has a plate face turned the wrong way; a contact outside its face; the
//! part outside the plates; not immobile; a fixture.
use ics_core::math::{Point3, Vector3};
use ics_fixture::engine::{plan, RunOptions};
use ics_fixture::enumerate::{check_pose, plate_levels, pose_problem, CheckContext};
use ics_fixture::pose::solve_pose;
use ics_fixture::{FixtureParams, Pruning, SearchOptions};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let k: usize = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(4);
    let (_, part) = ics_io::load_polyhedron("data/parts/block.stl").unwrap();
    let params = FixtureParams {
        grid: k,
        heights: 6,
        pitch: 25.0,
        height_step: 10.0,
        locator_radius: 6.0,
        ..FixtureParams::default()
    };
    let opts = SearchOptions::default();
    let run = RunOptions::for_pruning(Pruning::Full);
    let p = plan(&part, &params, &opts, &run).unwrap();
    let ctx = CheckContext::new(&part, &params);
    // stage: 0 no pose, 1 orientation, 2 contact outside face, 3 between plates, 4 margin, 5 ok
    let mut hist = [0u64; 6];
    let mut face_fail = [0u64; 4];
    let mut outs = [[0u64; 4]; 2];
    let mut per_kind = [[0u64; 6]; 2];
    let mut per_asg: std::collections::BTreeMap<usize, (u64, u64)> = Default::default();
    for &u in &p.order {
        let unit = &p.units[u];
        let a = &p.asg[unit.asg as usize];
        let scan = p.scan(unit.asg as usize);
        scan.for_each(unit.l2, &mut |c| {
            let sols = solve_pose(&pose_problem(a, c));
            let mut best = 0;
            let mut ff = None;
            for s in &sols {
                let mut st = 1;
                let rt = s.pose.rotation.transpose();
                let ori = (0..4).all(|i| {
                    let m = s.pose.rotation * a.normals[i];
                    let up = if a.plate2[i] { -m.z } else { m.z };
                    up > params.tol.angle
                });
                if ori {
                    st = 2;
                    let mut inside = true;
                    for i in 0..4 {
                        let ci = if a.plate2[i] {
                            c.base[i] + Vector3::z() * s.delta
                        } else {
                            c.base[i]
                        };
                        let x = Point3::from(rt * (ci.coords - s.pose.translation));
                        let q = x + a.normals[i] * params.locator_radius;
                        if !part.face_contains(a.faces[i], &q, ctx.tol_len) {
                            if inside && best <= 2 {
                                ff = Some(i);
                            }
                            inside = false;
                            outs[(a.kind == ics_fixture::FixtureType::II) as usize][i] += 1;
                        }
                    }
                    if inside {
                        st = 3;
                        let [lo, hi] = plate_levels(&c.locators, s.delta, &params);
                        let ok = hi > lo
                            && part.vertices().iter().all(|v| {
                                let z = s.pose.apply(v).z;
                                z >= lo - ctx.tol_len && z <= hi + ctx.tol_len
                            });
                        if ok {
                            st = 4;
                            if check_pose(&ctx, a, c, s).is_some() {
                                st = 5;
                            }
                        }
                    }
                }
                best = best.max(st);
            }
            hist[best] += 1;
            let e = per_asg.entry(unit.asg as usize).or_default();
            e.0 += 1;
            if best == 5 {
                e.1 += 1;
            }
            per_kind[(a.kind == ics_fixture::FixtureType::II) as usize][best] += 1;
            if best == 2 {
                if let Some(i) = ff {
                    face_fail[i] += 1;
                }
            }
        });
    }
    println!("K={k} stages [no pose, orientation, outside face, plates, margin, ok]: {hist:?}");
    println!("per kind I: {:?}  II: {:?}", per_kind[0], per_kind[1]);
    let mut v: Vec<_> = per_asg.iter().collect();
    v.sort_by_key(|x| std::cmp::Reverse(x.1 .0));
    for (i, (n, f)) in v.iter().take(25) {
        let a = &p.asg[**i];
        println!(
            "asg {i} {:?} faces {:?} plate2 {:?} solved {n} ok {f}",
            a.kind, a.faces, a.plate2
        );
    }
    println!("outside per locator I {:?} II {:?}", outs[0], outs[1]);
    println!("first face failing (best stage 2): {face_fail:?}");
}
