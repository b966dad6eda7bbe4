//! The directed edges of a polygon mesh, indexed by their start vertex
//! (compressed rows): O(1) expected lookups without hashing, so meshes of
//! millions of faces are checked in linear time.

/// Directed edge `a → b` of face `f` for every face loop `[…, a, b, …]`.
pub(crate) struct EdgeIndex {
    /// Row `a` is `start[a]..start[a + 1]` in `to`/`face`.
    start: Vec<usize>,
    to: Vec<usize>,
    face: Vec<usize>,
}

impl EdgeIndex {
    /// Index the edges of `faces` over `nv` vertices. Returns the first
    /// directed edge that occurs twice (`Err((a, b))`): two faces wound the
    /// same way along it, or more than two faces sharing it.
    pub(crate) fn new(nv: usize, faces: &[Vec<usize>]) -> Result<Self, (usize, usize)> {
        let mut count = vec![0usize; nv + 1];
        for f in faces {
            for &a in f {
                count[a + 1] += 1;
            }
        }
        for i in 0..nv {
            count[i + 1] += count[i];
        }
        let total = count[nv];
        let mut fill = count.clone();
        let mut to = vec![0usize; total];
        let mut face = vec![0usize; total];
        for (fi, f) in faces.iter().enumerate() {
            for k in 0..f.len() {
                let (a, b) = (f[k], f[(k + 1) % f.len()]);
                let slot = fill[a];
                to[slot] = b;
                face[slot] = fi;
                fill[a] += 1;
            }
        }
        // Sort each row by end vertex (O(d log d) for a vertex of degree d,
        // so a fan of a million triangles stays fast) and find repeats.
        let mut pairs: Vec<(usize, usize)> = Vec::new();
        for a in 0..nv {
            let r = count[a]..count[a + 1];
            pairs.clear();
            pairs.extend(
                to[r.clone()]
                    .iter()
                    .copied()
                    .zip(face[r.clone()].iter().copied()),
            );
            pairs.sort_unstable();
            if let Some(w) = pairs.windows(2).find(|w| w[0].0 == w[1].0) {
                return Err((a, w[0].0));
            }
            for (k, &(b, f)) in pairs.iter().enumerate() {
                to[r.start + k] = b;
                face[r.start + k] = f;
            }
        }
        Ok(EdgeIndex {
            start: count,
            to,
            face,
        })
    }

    /// The face holding the directed edge `a → b`.
    pub(crate) fn face(&self, a: usize, b: usize) -> Option<usize> {
        let r = self.start[a]..self.start[a + 1];
        self.to[r.clone()]
            .binary_search(&b)
            .ok()
            .map(|i| self.face[r.start + i])
    }

    /// Every directed edge `(a, b, face)`, by start vertex.
    pub(crate) fn iter(&self) -> impl Iterator<Item = (usize, usize, usize)> + '_ {
        (0..self.start.len() - 1).flat_map(move |a| {
            (self.start[a]..self.start[a + 1]).map(move |s| (a, self.to[s], self.face[s]))
        })
    }

    /// The number of directed edges.
    pub(crate) fn len(&self) -> usize {
        self.to.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lookups_and_duplicates() {
        let faces = vec![vec![0, 2, 1], vec![0, 1, 3], vec![1, 2, 3], vec![2, 0, 3]];
        let e = EdgeIndex::new(4, &faces).unwrap();
        assert_eq!(e.len(), 12);
        assert_eq!(e.face(0, 2), Some(0));
        assert_eq!(e.face(2, 0), Some(3));
        assert_eq!(e.face(0, 0), None);
        for (a, b, f) in e.iter() {
            assert_eq!(e.face(a, b), Some(f));
            assert!(e.face(b, a).is_some());
        }
        let bad = vec![vec![0, 1, 2], vec![0, 1, 3]];
        assert_eq!(EdgeIndex::new(4, &bad).err(), Some((0, 1)));
    }
}
