//! Subcommands.

pub mod bench;
pub mod bench_fixture;
pub mod demo;
pub mod fixture;
pub mod grasp;
pub mod manipulate;
pub mod mobility;
pub mod part;
pub mod robots;
pub mod view;

/// Parse `--FLAG a,b,...`: exactly `N` comma-separated finite numbers
/// (`form` names them in the error, e.g. `x,y,θ`).
pub fn parse_reals<const N: usize>(s: &str, flag: &str, form: &str) -> anyhow::Result<[f64; N]> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    if parts.len() != N {
        crate::bad_input!("--{flag}: expected {form}, got '{s}'");
    }
    let mut v = [0.0; N];
    for (k, p) in parts.iter().enumerate() {
        v[k] = match p.parse::<f64>() {
            Ok(x) if x.is_finite() => x,
            _ => crate::bad_input!("--{flag}: '{p}' is not a number"),
        };
    }
    Ok(v)
}
