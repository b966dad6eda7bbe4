//! dbg
use ics_fixture::planted::planted_problem;
use ics_fixture::system::solve_by_homotopy;
fn main() {
    let (p, _, _, d) = planted_problem(10);
    let (sols, res) = solve_by_homotopy(&p, &ics_core::homotopy::HomotopyOptions::tight());
    println!("planted {d}; real {} finite {} inf {} failed {}", sols.len(), res.solutions.len(), res.at_infinity, res.failed);
    for s in sols { println!("  {} {:?}", s.delta, s.pose.is_some()); }
    println!("{:?}", res.failures); println!("eigen {:?}", ics_fixture::pose::solve_pose(&p).iter().map(|s| s.delta).collect::<Vec<_>>());
}
