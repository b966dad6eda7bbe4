//! Units of work, their estimated costs, the processing order and the
//! split into shards (`ics fixture --shard I/N`).
//!
//! A unit is a face assignment and the hole offset and height of its
//! locator 2 (in the canonical quadrant when the symmetry reduction is on).
//! Its cost is estimated from the volumes of the shells its locators 3 and
//! 4 are scanned in (closed-form lens volumes and areas, no scan), in
//! candidate configurations: the estimate drives the progress bar's ETA,
//! the balance of the shards and the work estimate printed before a run.

use crate::assignment::Assignment;
use crate::candidates::{CandidateScan, Grid};
use crate::params::FixtureType;
use ics_core::geometry::DistanceRange;
use ics_core::math::Real;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// One unit of work.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Unit {
    /// Index of the assignment.
    pub asg: u32,
    /// Locator 2: `[column, row, height]` offsets from locator 1.
    pub l2: [i64; 3],
    /// Estimated candidate configurations (at least 1).
    pub cost: u64,
}

/// `I/N`: shard `index` (0-based) of `count`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Shard {
    /// 0 ≤ index < count.
    pub index: usize,
    /// Number of shards (≥ 1).
    pub count: usize,
}

impl Shard {
    /// The whole run as one shard.
    pub const WHOLE: Shard = Shard { index: 0, count: 1 };

    /// Parse `I/N` (0 ≤ I < N).
    ///
    /// ```
    /// use ics_fixture::work::Shard;
    /// assert_eq!("2/4".parse::<Shard>(), Ok(Shard { index: 2, count: 4 }));
    /// assert!("4/4".parse::<Shard>().is_err());
    /// ```
    pub fn parse(s: &str) -> Result<Shard, String> {
        let err = || format!("expected I/N with 0 <= I < N (e.g. 0/4), got '{s}'");
        let (a, b) = s.split_once('/').ok_or_else(err)?;
        let index: usize = a.trim().parse().map_err(|_| err())?;
        let count: usize = b.trim().parse().map_err(|_| err())?;
        if count == 0 || index >= count || count > 1_000_000 {
            return Err(err());
        }
        Ok(Shard { index, count })
    }
}

impl std::str::FromStr for Shard {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Shard::parse(s)
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// Volume of the intersection of two balls of radii `a`, `b` whose centres
/// are `d` apart.
fn lens_volume(a: Real, b: Real, d: Real) -> Real {
    let (a, b) = (a.max(0.0), b.max(0.0));
    if d >= a + b {
        return 0.0;
    }
    if d <= (a - b).abs() {
        let r = a.min(b);
        return 4.0 / 3.0 * PI * r * r * r;
    }
    PI * (a + b - d).powi(2) * (d * d + 2.0 * d * (a + b) - 3.0 * (a - b).powi(2)) / (12.0 * d)
}

/// Volume of the intersection of two spherical shells (inclusion–exclusion
/// over the four ball–ball lenses).
fn shell_shell_volume(r1: &DistanceRange, r2: &DistanceRange, d: Real) -> Real {
    (lens_volume(r1.max, r2.max, d)
        - lens_volume(r1.min, r2.max, d)
        - lens_volume(r1.max, r2.min, d)
        + lens_volume(r1.min, r2.min, d))
    .max(0.0)
}

/// Area of the intersection of two discs of radii `a`, `b` whose centres
/// are `d` apart.
fn lens_area(a: Real, b: Real, d: Real) -> Real {
    let (a, b) = (a.max(0.0), b.max(0.0));
    if d >= a + b {
        return 0.0;
    }
    if d <= (a - b).abs() {
        let r = a.min(b);
        return PI * r * r;
    }
    let ca = ((d * d + a * a - b * b) / (2.0 * d * a)).clamp(-1.0, 1.0);
    let cb = ((d * d + b * b - a * a) / (2.0 * d * b)).clamp(-1.0, 1.0);
    let k = (-d + a + b) * (d + a - b) * (d - a + b) * (d + a + b);
    a * a * ca.acos() + b * b * cb.acos() - 0.5 * k.max(0.0).sqrt()
}

/// The estimated number of candidate configurations of one unit.
pub fn unit_cost(
    kind: FixtureType,
    grid: &Grid,
    ranges: Option<&[[DistanceRange; 4]; 4]>,
    l2: [i64; 3],
) -> u64 {
    let cell2 = grid.pitch * grid.pitch;
    let cell3 = cell2 * grid.step;
    let k = (2 * grid.cells + 1) as Real;
    let hh = (2 * grid.heights + 1) as Real;
    let c2 = [
        l2[0] as Real * grid.pitch,
        l2[1] as Real * grid.pitch,
        l2[2] as Real * grid.step,
    ];
    let d12 = (c2[0] * c2[0] + c2[1] * c2[1] + c2[2] * c2[2]).sqrt();
    let d12h = (c2[0] * c2[0] + c2[1] * c2[1]).sqrt();
    let est = match (kind, ranges) {
        (_, None) => match kind {
            FixtureType::II => (k * k * hh) * (k * k),
            FixtureType::I => (k * k) * (k * k * hh),
        },
        (FixtureType::II, Some(r)) => {
            let n3 = (shell_shell_volume(&r[0][2], &r[1][2], d12) / cell3).min(k * k * hh);
            let n4 = [r[0][3].max, r[1][3].max, r[2][3].max]
                .iter()
                .map(|&b| PI * b * b / cell2)
                .fold(k * k, Real::min);
            n3 * n4
        }
        (FixtureType::I, Some(r)) => {
            let n3 = (lens_area(r[0][2].max, r[1][2].max, d12h) / cell2).min(k * k);
            let s = &r[2][3];
            let n4 = (4.0 / 3.0 * PI * (s.max.powi(3) - s.min.powi(3)) / cell3).min(k * k * hh);
            n3 * n4
        }
    };
    (est.ceil() as u64).max(1)
}

/// The units of some assignments, in the default processing order:
/// round robin over the assignments (the first locator-2 position of every
/// assignment, then the second, ...), so that the first results come from
/// many assignments at once.
pub fn units(asg: &[Assignment], scans: &[Option<CandidateScan<'_>>]) -> Vec<Unit> {
    let lists: Vec<Vec<[i64; 3]>> = scans
        .iter()
        .map(|s| s.as_ref().map(|s| s.second_locators()).unwrap_or_default())
        .collect();
    let longest = lists.iter().map(Vec::len).max().unwrap_or(0);
    let mut out = Vec::with_capacity(lists.iter().map(Vec::len).sum());
    for k in 0..longest {
        for (i, l) in lists.iter().enumerate() {
            if let (Some(l2), Some(scan)) = (l.get(k), scans[i].as_ref()) {
                out.push(Unit {
                    asg: i as u32,
                    l2: *l2,
                    cost: unit_cost(asg[i].kind, &scan.grid, scan.ranges, *l2),
                });
            }
        }
    }
    out
}

/// The units of one shard: a deterministic split balanced by estimated
/// cost (largest first, each to the least-loaded shard, ties to the lower
/// shard index), returned as indices into `units` in processing order.
///
/// ```
/// use ics_fixture::work::{shard_units, Shard, Unit};
/// let u: Vec<Unit> = (0..10).map(|i| Unit { asg: 0, l2: [i, 0, 0], cost: 1 + i as u64 }).collect();
/// let a = shard_units(&u, Shard { index: 0, count: 2 });
/// let b = shard_units(&u, Shard { index: 1, count: 2 });
/// assert_eq!(a.len() + b.len(), 10);
/// let load = |s: &[usize]| s.iter().map(|&i| u[i].cost).sum::<u64>();
/// assert!((load(&a) as i64 - load(&b) as i64).abs() <= 1);
/// ```
pub fn shard_units(units: &[Unit], shard: Shard) -> Vec<usize> {
    if shard.count == 1 {
        return (0..units.len()).collect();
    }
    let mut by_cost: Vec<usize> = (0..units.len()).collect();
    by_cost.sort_by(|&a, &b| units[b].cost.cmp(&units[a].cost).then(a.cmp(&b)));
    // Least-loaded shard: a binary heap keyed by (load, shard index).
    let mut heap: std::collections::BinaryHeap<std::cmp::Reverse<(u64, usize)>> = (0..shard.count)
        .map(|s| std::cmp::Reverse((0, s)))
        .collect();
    let mut mine = Vec::new();
    for i in by_cost {
        let std::cmp::Reverse((load, s)) = heap.pop().expect("at least one shard");
        if s == shard.index {
            mine.push(i);
        }
        heap.push(std::cmp::Reverse((load + units[i].cost, s)));
    }
    mine.sort_unstable();
    mine
}

/// A 64-bit FNV-1a hash, written as 16 hex digits: the fingerprint of a
/// run's inputs in shard files.
pub fn fingerprint(bytes: &[u8]) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{h:016x}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lens_formulas_match_sampling() {
        let mut rng = ics_core::rng::SplitMix64::new(2);
        for _ in 0..20 {
            let (a, b, d) = (
                rng.uniform(0.5, 2.0),
                rng.uniform(0.5, 2.0),
                rng.uniform(0.0, 3.0),
            );
            let n = 200_000;
            let (mut hit3, mut hit2) = (0, 0);
            for _ in 0..n {
                let p = [
                    rng.uniform(-2.0, 2.0),
                    rng.uniform(-2.0, 2.0),
                    rng.uniform(-2.0, 2.0),
                ];
                let in_a = p[0] * p[0] + p[1] * p[1] + p[2] * p[2] <= a * a;
                let in_b = (p[0] - d).powi(2) + p[1] * p[1] + p[2] * p[2] <= b * b;
                hit3 += (in_a && in_b) as u32;
                let in_a2 = p[0] * p[0] + p[1] * p[1] <= a * a;
                let in_b2 = (p[0] - d).powi(2) + p[1] * p[1] <= b * b;
                hit2 += (in_a2 && in_b2) as u32;
            }
            let v = hit3 as Real / n as Real * 64.0;
            let s = hit2 as Real / n as Real * 16.0;
            assert!(
                (v - lens_volume(a, b, d)).abs() < 0.08,
                "{a} {b} {d}: {v} {}",
                lens_volume(a, b, d)
            );
            assert!(
                (s - lens_area(a, b, d)).abs() < 0.05,
                "{a} {b} {d}: {s} {}",
                lens_area(a, b, d)
            );
        }
    }

    #[test]
    fn shards_partition_the_units() {
        let u: Vec<Unit> = (0..1000)
            .map(|i| Unit {
                asg: (i % 7) as u32,
                l2: [i, 1, 0],
                cost: 1 + (i as u64 * 7919) % 1000,
            })
            .collect();
        for n in [1, 2, 3, 8] {
            let mut seen = vec![0; u.len()];
            let mut loads = Vec::new();
            for s in 0..n {
                let mine = shard_units(&u, Shard { index: s, count: n });
                loads.push(mine.iter().map(|&i| u[i].cost).sum::<u64>());
                for i in mine {
                    seen[i] += 1;
                }
            }
            assert!(seen.iter().all(|&c| c == 1));
            let (lo, hi) = (loads.iter().min().unwrap(), loads.iter().max().unwrap());
            assert!(hi - lo <= 1000, "{loads:?}");
        }
    }
}
