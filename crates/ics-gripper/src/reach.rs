//! How far in-hand manipulation reaches (issue 14): the fraction of ordered
//! pairs of configurations on the same bottom face between which a plan
//! exists, computed exactly from the strongly connected components of a
//! planning graph, and the distribution of shortest-plan lengths.
//!
//! Plans never change the bottom face (every move keeps the part on the
//! plate), so pairs are counted per face. A node may be *counted* (an
//! immobilizing configuration, a plan's possible start or goal) or only a
//! waypoint (a caged, non-immobilized state, [`crate::caged`]).
//!
//! * Strongly connected components: Tarjan's algorithm, iterative.
//! * Exact reach: in the condensation (a DAG, components emitted by Tarjan
//!   in reverse topological order), the set of components reachable from a
//!   component is the union of its successors' sets; sets are bitsets over
//!   the components of one face. Node `v` in component `c` reaches every
//!   counted node of every component in `reach(c)`, itself excluded.
//! * Plan lengths: breadth-first search from a seeded sample of counted
//!   nodes (all pairs would cost a search per node).

use ics_core::rng::SplitMix64;
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// A directed graph in compressed sparse row form.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Digraph {
    /// `targets[offsets[a]..offsets[a + 1]]` are the successors of `a`.
    pub offsets: Vec<usize>,
    /// Successor lists.
    pub targets: Vec<u32>,
}

impl Digraph {
    /// The graph of `n` nodes with these edges (duplicates kept).
    pub fn from_edges(n: usize, edges: &[(u32, u32)]) -> Self {
        let mut offsets = vec![0usize; n + 1];
        for &(a, _) in edges {
            offsets[a as usize + 1] += 1;
        }
        for i in 0..n {
            offsets[i + 1] += offsets[i];
        }
        let mut fill = offsets.clone();
        let mut targets = vec![0u32; edges.len()];
        for &(a, b) in edges {
            targets[fill[a as usize]] = b;
            fill[a as usize] += 1;
        }
        for i in 0..n {
            targets[offsets[i]..offsets[i + 1]].sort_unstable();
        }
        Digraph { offsets, targets }
    }
    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.offsets.len().saturating_sub(1)
    }
    /// Whether the graph has no node.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Number of edges.
    pub fn edge_count(&self) -> usize {
        self.targets.len()
    }
    /// Successors of `a`.
    pub fn successors(&self, a: usize) -> &[u32] {
        &self.targets[self.offsets[a]..self.offsets[a + 1]]
    }
    /// Breadth-first distances from `from` (`u32::MAX`: unreachable).
    pub fn distances(&self, from: usize) -> Vec<u32> {
        bfs_distances(self.len(), from, |a| self.successors(a))
    }
    /// A shortest path `from → to` (breadth-first), `from` first.
    pub fn shortest_path(&self, from: usize, to: usize) -> Option<Vec<usize>> {
        bfs_path(self.len(), from, to, |a| self.successors(a))
    }
}

/// Strongly connected components: `comp[v]` for every node, numbered in
/// the order Tarjan's algorithm completes them (reverse topological order
/// of the condensation: every edge `u → v` has `comp[u] ≥ comp[v]`).
pub fn strongly_connected_components(g: &Digraph) -> (Vec<u32>, usize) {
    let n = g.len();
    const UNSEEN: u32 = u32::MAX;
    let mut index = vec![UNSEEN; n];
    let mut low = vec![0u32; n];
    let mut on_stack = vec![false; n];
    let mut comp = vec![UNSEEN; n];
    let mut stack: Vec<u32> = Vec::new();
    let mut call: Vec<(u32, usize)> = Vec::new();
    let mut next = 0u32;
    let mut ncomp = 0usize;
    for root in 0..n {
        if index[root] != UNSEEN {
            continue;
        }
        call.push((root as u32, g.offsets[root]));
        index[root] = next;
        low[root] = next;
        next += 1;
        stack.push(root as u32);
        on_stack[root] = true;
        while let Some(&mut (v, ref mut pos)) = call.last_mut() {
            let v = v as usize;
            if *pos < g.offsets[v + 1] {
                let w = g.targets[*pos] as usize;
                *pos += 1;
                if index[w] == UNSEEN {
                    index[w] = next;
                    low[w] = next;
                    next += 1;
                    stack.push(w as u32);
                    on_stack[w] = true;
                    call.push((w as u32, g.offsets[w]));
                } else if on_stack[w] {
                    low[v] = low[v].min(index[w]);
                }
            } else {
                call.pop();
                if let Some(&(u, _)) = call.last() {
                    let u = u as usize;
                    low[u] = low[u].min(low[v]);
                }
                if low[v] == index[v] {
                    loop {
                        let w = stack.pop().expect("v is on the stack") as usize;
                        on_stack[w] = false;
                        comp[w] = ncomp as u32;
                        if w == v {
                            break;
                        }
                    }
                    ncomp += 1;
                }
            }
        }
    }
    (comp, ncomp)
}

/// Reach of a planning graph (issue 14).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct ReachStats {
    /// Configurations counted (the total weight).
    pub nodes: usize,
    /// Edges of the graph (moves).
    pub edges: usize,
    /// Strongly connected components.
    pub components: usize,
    /// Configurations in the largest component.
    pub largest_component: usize,
    /// Ordered pairs `(a, b)`, `a ≠ b`, of configurations on the same
    /// bottom face.
    pub pairs: u64,
    /// Of those, the pairs with a plan from `a` to `b`.
    pub connected: u64,
    /// `connected / pairs` (1 when there is no pair).
    pub fraction: f64,
    /// Shortest-plan lengths (moves) over the sampled connected pairs:
    /// `lengths[k]` pairs need `k` moves (`lengths[0]` is always 0).
    pub lengths: Vec<u64>,
    /// Number of sampled start nodes.
    pub sampled_starts: usize,
}

impl ReachStats {
    /// Mean sampled shortest-plan length.
    pub fn mean_length(&self) -> f64 {
        let n: u64 = self.lengths.iter().sum();
        if n == 0 {
            return 0.0;
        }
        self.lengths
            .iter()
            .enumerate()
            .map(|(k, &c)| k as f64 * c as f64)
            .sum::<f64>()
            / n as f64
    }
    /// The `q`-quantile (0..=1) of the sampled shortest-plan lengths.
    pub fn length_quantile(&self, q: f64) -> usize {
        let n: u64 = self.lengths.iter().sum();
        if n == 0 {
            return 0;
        }
        let want = ((q * n as f64).ceil() as u64).clamp(1, n);
        let mut acc = 0;
        for (k, &c) in self.lengths.iter().enumerate() {
            acc += c;
            if acc >= want {
                return k;
            }
        }
        self.lengths.len() - 1
    }
    /// The longest sampled shortest plan.
    pub fn max_length(&self) -> usize {
        self.lengths.iter().rposition(|&c| c > 0).unwrap_or(0)
    }
}

/// The reach of `g`: `face[v]` is node `v`'s bottom face and `weight_of[v]`
/// the number of configurations it stands for (1 for an immobilizing
/// configuration, 0 for a waypoint; a node of the ICSU graph may stand for
/// several configurations, all connected to each other). Pairs of
/// configurations of one node count as connected. Lengths are sampled from
/// `samples` seeded starts among the nodes of positive weight (all of them
/// when fewer), each reached node counted once.
pub fn reach(
    g: &Digraph,
    face: &[u32],
    weight_of: &[u64],
    samples: usize,
    seed: u64,
) -> ReachStats {
    let n = g.len();
    assert_eq!(face.len(), n);
    assert_eq!(weight_of.len(), n);
    let (comp, ncomp) = strongly_connected_components(g);
    let mut weight = vec![0u64; ncomp];
    let mut comp_face = vec![u32::MAX; ncomp];
    for v in 0..n {
        weight[comp[v] as usize] += weight_of[v];
        comp_face[comp[v] as usize] = face[v];
    }
    // Condensation edges, per component.
    let mut cedges: Vec<(u32, u32)> = Vec::new();
    for a in 0..n {
        for &b in g.successors(a) {
            let (ca, cb) = (comp[a], comp[b as usize]);
            if ca != cb {
                cedges.push((ca, cb));
            }
        }
    }
    cedges.sort_unstable();
    cedges.dedup();
    let cg = Digraph::from_edges(ncomp, &cedges);
    // Per face: components, local numbering, bitset reach in the order
    // Tarjan emitted them (successors first).
    let mut faces: Vec<u32> = comp_face.clone();
    faces.sort_unstable();
    faces.dedup();
    let mut local = vec![u32::MAX; ncomp];
    let mut connected: u64 = 0;
    let mut pairs: u64 = 0;
    for &f in &faces {
        let members: Vec<usize> = (0..ncomp).filter(|&c| comp_face[c] == f).collect();
        for (i, &c) in members.iter().enumerate() {
            local[c] = i as u32;
        }
        let nf: u64 = members.iter().map(|&c| weight[c]).sum();
        pairs += nf * nf.saturating_sub(1);
        let words = members.len().div_ceil(64);
        let mut bits = vec![0u64; words * members.len()];
        for (i, &c) in members.iter().enumerate() {
            let (head, tail) = bits.split_at_mut(i * words);
            let me = &mut tail[..words];
            me[i / 64] |= 1 << (i % 64);
            for &d in cg.successors(c) {
                let j = local[d as usize];
                if j == u32::MAX || comp_face[d as usize] != f {
                    continue;
                }
                let j = j as usize;
                debug_assert!(j < i, "Tarjan emits successors first");
                let other = &head[j * words..(j + 1) * words];
                for (x, y) in me.iter_mut().zip(other) {
                    *x |= *y;
                }
            }
            let mut r: u64 = 0;
            for (w, &word) in me.iter().enumerate() {
                let mut x = word;
                while x != 0 {
                    let b = x.trailing_zeros() as usize;
                    x &= x - 1;
                    r += weight[members[w * 64 + b]];
                }
            }
            if weight[c] > 0 {
                connected += weight[c] * (r - 1);
            }
        }
    }
    let largest_component = weight.iter().copied().max().unwrap_or(0) as usize;
    // Sampled plan lengths.
    let starts: Vec<usize> = (0..n).filter(|&v| weight_of[v] > 0).collect();
    let mut chosen = starts.clone();
    if chosen.len() > samples {
        let mut rng = SplitMix64::new(seed);
        for i in 0..samples {
            let j = i + (rng.next_u64() % (chosen.len() - i) as u64) as usize;
            chosen.swap(i, j);
        }
        chosen.truncate(samples);
    }
    let mut lengths: Vec<u64> = vec![0];
    for &s in &chosen {
        for (v, &d) in g.distances(s).iter().enumerate() {
            if d == u32::MAX || d == 0 || weight_of[v] == 0 || face[v] != face[s] {
                continue;
            }
            let d = d as usize;
            if lengths.len() <= d {
                lengths.resize(d + 1, 0);
            }
            lengths[d] += 1;
        }
    }
    ReachStats {
        nodes: weight_of.iter().sum::<u64>() as usize,
        edges: g.edge_count(),
        components: ncomp,
        largest_component,
        pairs,
        connected,
        fraction: if pairs == 0 {
            1.0
        } else {
            connected as f64 / pairs as f64
        },
        lengths,
        sampled_starts: chosen.len(),
    }
}

/// Breadth-first distances from `from` over `n` nodes whose successors
/// are `succ` (`u32::MAX`: unreachable); shared by [`Digraph`] and
/// [`crate::CaptureGraph`] (thesis §4.4.3).
pub(crate) fn bfs_distances<'a>(
    n: usize,
    from: usize,
    succ: impl Fn(usize) -> &'a [u32],
) -> Vec<u32> {
    let mut dist = vec![u32::MAX; n];
    let mut q = VecDeque::new();
    dist[from] = 0;
    q.push_back(from);
    while let Some(a) = q.pop_front() {
        for &b in succ(a) {
            if dist[b as usize] == u32::MAX {
                dist[b as usize] = dist[a] + 1;
                q.push_back(b as usize);
            }
        }
    }
    dist
}

/// A shortest path `from → to` (breadth-first) over `n` nodes whose
/// successors are `succ`, `from` first.
pub(crate) fn bfs_path<'a>(
    n: usize,
    from: usize,
    to: usize,
    succ: impl Fn(usize) -> &'a [u32],
) -> Option<Vec<usize>> {
    let mut prev = vec![u32::MAX; n];
    let mut q = VecDeque::new();
    prev[from] = from as u32;
    q.push_back(from);
    while let Some(a) = q.pop_front() {
        if a == to {
            let mut path = vec![to];
            let mut c = to;
            while c != from {
                c = prev[c] as usize;
                path.push(c);
            }
            path.reverse();
            return Some(path);
        }
        for &b in succ(a) {
            if prev[b as usize] == u32::MAX {
                prev[b as usize] = a as u32;
                q.push_back(b as usize);
            }
        }
    }
    None
}
