//! The OFF format: `OFF`, then `nv nf ne`, then vertices, then faces as
//! `k i1 ... ik` (optional trailing colour values are ignored). `#` starts a
//! comment.

use crate::error::IoError;
use ics_core::math::Point3;

pub(crate) fn parse(bytes: &[u8], path: &str) -> Result<(Vec<Point3>, Vec<Vec<usize>>), IoError> {
    let text =
        std::str::from_utf8(bytes).map_err(|_| IoError::parse(path, None, "not a text file"))?;
    // Tokens with their line numbers, comments removed.
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.split('#').next().unwrap_or("").trim()))
        .filter(|(_, l)| !l.is_empty());
    let (hl, header) = lines
        .next()
        .ok_or_else(|| IoError::parse(path, None, "no OFF header"))?;
    let mut counts_line: Option<(usize, String)> = None;
    if let Some(rest) = header.strip_prefix("OFF") {
        let rest = rest.trim();
        if !rest.is_empty() {
            counts_line = Some((hl, rest.to_string()));
        }
    } else if header.chars().next().is_some_and(|c| c.is_ascii_digit()) {
        // Headerless OFF: the first line is the counts line.
        counts_line = Some((hl, header.to_string()));
    } else {
        return Err(IoError::parse(
            path,
            Some(hl),
            format!("expected the OFF header, found '{header}'"),
        ));
    }
    let (cl, counts) = match counts_line {
        Some(c) => c,
        None => {
            let (l, s) = lines
                .next()
                .ok_or_else(|| IoError::parse(path, None, "missing the vertex and face counts"))?;
            (l, s.to_string())
        }
    };
    let nums: Vec<&str> = counts.split_whitespace().collect();
    if nums.len() < 2 {
        return Err(IoError::parse(
            path,
            Some(cl),
            "expected 'vertices faces [edges]' counts",
        ));
    }
    let parse_count = |s: &str| -> Result<usize, IoError> {
        s.parse::<usize>()
            .map_err(|_| IoError::parse(path, Some(cl), format!("'{s}' is not a count")))
    };
    let nv = parse_count(nums[0])?;
    let nf = parse_count(nums[1])?;
    if nv > 10_000_000 || nf > 10_000_000 {
        return Err(IoError::parse(path, Some(cl), "implausibly large counts"));
    }
    let mut vertices = Vec::with_capacity(nv);
    for i in 0..nv {
        let (l, s) = lines.next().ok_or_else(|| {
            IoError::parse(
                path,
                None,
                format!("the file ends after {i} of {nv} vertices"),
            )
        })?;
        let xs: Vec<&str> = s.split_whitespace().collect();
        if xs.len() < 3 {
            return Err(IoError::parse(
                path,
                Some(l),
                format!("vertex {i} needs three coordinates"),
            ));
        }
        let mut c = [0.0; 3];
        for k in 0..3 {
            c[k] = xs[k].parse::<f64>().map_err(|_| {
                IoError::parse(path, Some(l), format!("'{}' is not a number", xs[k]))
            })?;
        }
        vertices.push(Point3::new(c[0], c[1], c[2]));
    }
    let mut faces = Vec::with_capacity(nf);
    for fi in 0..nf {
        let (l, s) = lines.next().ok_or_else(|| {
            IoError::parse(
                path,
                None,
                format!("the file ends after {fi} of {nf} faces"),
            )
        })?;
        let xs: Vec<&str> = s.split_whitespace().collect();
        let k: usize = xs.first().and_then(|v| v.parse().ok()).ok_or_else(|| {
            IoError::parse(
                path,
                Some(l),
                format!("face {fi} must start with its vertex count"),
            )
        })?;
        if xs.len() <= k {
            return Err(IoError::parse(
                path,
                Some(l),
                format!("face {fi} lists fewer than {k} vertices"),
            ));
        }
        let mut f = Vec::with_capacity(k);
        for x in &xs[1..=k] {
            f.push(x.parse::<usize>().map_err(|_| {
                IoError::parse(path, Some(l), format!("'{x}' is not a vertex index"))
            })?);
        }
        faces.push(f);
    }
    Ok((vertices, faces))
}
