//! The one JSON writer of every result (docs/json.md, "Conventions").
//!
//! Every command's result is a serde type; it is written here, and only
//! here, with each `f64` rounded to 12 significant digits ([`round12`]) and
//! non-finite values written as `null`. The pretty form keeps arrays of
//! scalars (points, cells, matrix rows) on one line; [`to_line`] writes one
//! compact line (JSON Lines).
//!
//! ```
//! #[derive(serde::Serialize)]
//! struct R { x: f64, p: [f64; 2], v: Vec<[f64; 2]> }
//! let r = R { x: 0.1 + 0.2, p: [1.0, 2.0 / 3.0], v: vec![[1e-20, f64::NAN]] };
//! assert_eq!(ics_core::output::to_line(&r).unwrap(),
//!            r#"{"x":0.3,"p":[1.0,0.666666666667],"v":[[1e-20,null]]}"#);
//! assert_eq!(ics_core::output::to_string_pretty(&r).unwrap(),
//!            "{\n  \"x\": 0.3,\n  \"p\": [1.0, 0.666666666667],\n  \"v\": [\n    [1e-20, null]\n  ]\n}");
//! ```

use crate::math::Real;
use schemars::JsonSchema;
use serde::Serialize;
use serde_json::ser::{CompactFormatter, Formatter};
use std::io::{self, Write};

/// The version of the documented output shapes; every result carries it as
/// `schema_version` (docs/json.md).
pub const SCHEMA_VERSION: u32 = 1;

/// `x` rounded to 12 significant digits (exact decimal, so the shortest
/// representation prints at most 12 digits); `-0` becomes `0`.
///
/// ```
/// use ics_core::output::round12;
/// assert_eq!(round12(0.1 + 0.2), 0.3);
/// assert_eq!(round12(3.646844160107985e-14), 3.64684416011e-14);
/// assert_eq!(round12(123456789012345.0), 123456789012000.0);
/// assert_eq!(round12(-0.0).to_bits(), 0.0f64.to_bits());
/// ```
pub fn round12(x: Real) -> Real {
    if x == 0.0 || !x.is_finite() {
        return if x == 0.0 { 0.0 } else { x };
    }
    let a = x.abs();
    // The decimal exponent e with 10^e ≤ |x| < 10^(e+1). In the common
    // range from the binary exponent b (2^b ≤ |x| < 2^(b+1), so e is
    // ⌊b·log10 2⌋ or one more; one table lookup decides), else from log10.
    let e = if (1e-10..1e12).contains(&a) {
        let b = ((a.to_bits() >> 52) & 0x7ff) as i32 - 1023;
        let e0 = (b as Real * std::f64::consts::LOG10_2).floor() as i32;
        if a >= POW10[(e0 + 1 + 22) as usize] {
            e0 + 1
        } else {
            e0
        }
    } else {
        a.log10().floor() as i32
    };
    let digits = 11 - e;
    let r = if (0..=22).contains(&digits) {
        let p = POW10[(digits + 22) as usize];
        (x * p).round() / p
    } else if (-22..0).contains(&digits) {
        let p = POW10[(22 - digits) as usize];
        (x / p).round() * p
    } else {
        // Tiny or huge: let the formatter do the decimal rounding.
        format!("{x:.11e}").parse().unwrap_or(x)
    };
    if r == 0.0 {
        0.0
    } else {
        r
    }
}

/// `POW10[k] = 10^(k − 22)` for k in 0..=44 (exact for non-negative
/// exponents up to 22).
const POW10: [f64; 45] = [
    1e-22, 1e-21, 1e-20, 1e-19, 1e-18, 1e-17, 1e-16, 1e-15, 1e-14, 1e-13, 1e-12, 1e-11, 1e-10,
    1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7,
    1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// A result document: `schema_version`, `command`, then the result's own
/// keys (docs/json.md, "Conventions").
#[derive(Serialize, JsonSchema)]
pub struct Document<'a, T: Serialize> {
    /// The version of the output shapes (docs/json.md); 1 today.
    pub schema_version: u32,
    /// The subcommand that produced the document, e.g. `"grasp"` or
    /// `"robots plan"`.
    pub command: &'a str,
    /// The result.
    #[serde(flatten)]
    pub result: &'a T,
}

impl<'a, T: Serialize> Document<'a, T> {
    /// Wrap a result for the command `command`.
    ///
    /// ```
    /// #[derive(serde::Serialize, schemars::JsonSchema)]
    /// struct R { answer: u32 }
    /// let d = ics_core::output::Document::new("demo", &R { answer: 42 });
    /// assert_eq!(ics_core::output::to_line(&d).unwrap(),
    ///            r#"{"schema_version":1,"command":"demo","answer":42}"#);
    /// ```
    pub fn new(command: &'a str, result: &'a T) -> Self {
        Document {
            schema_version: SCHEMA_VERSION,
            command,
            result,
        }
    }
}

/// Write `value` as pretty JSON (two-space indent, scalar arrays inline).
pub fn to_writer_pretty<W: Write, T: Serialize + ?Sized>(w: W, value: &T) -> io::Result<()> {
    let mut ser = serde_json::Serializer::with_formatter(w, PrettyRounding::default());
    value.serialize(&mut ser).map_err(io::Error::from)
}

/// Write `value` as one compact line (no trailing newline).
pub fn to_writer_line<W: Write, T: Serialize + ?Sized>(w: W, value: &T) -> io::Result<()> {
    let mut ser = serde_json::Serializer::with_formatter(w, CompactRounding);
    value.serialize(&mut ser).map_err(io::Error::from)
}

/// `value` as pretty JSON.
pub fn to_string_pretty<T: Serialize + ?Sized>(value: &T) -> io::Result<String> {
    let mut buf = Vec::new();
    to_writer_pretty(&mut buf, value)?;
    Ok(String::from_utf8(buf).expect("serde_json writes UTF-8"))
}

/// `value` as one compact line (no trailing newline).
pub fn to_line<T: Serialize + ?Sized>(value: &T) -> io::Result<String> {
    let mut buf = Vec::new();
    to_writer_line(&mut buf, value)?;
    Ok(String::from_utf8(buf).expect("serde_json writes UTF-8"))
}

/// `value` as a `serde_json::Value`, rounded like the writers (for tests and
/// programs that post-process a result in memory).
pub fn to_value<T: Serialize + ?Sized>(value: &T) -> io::Result<serde_json::Value> {
    serde_json::from_str(&to_line(value)?).map_err(io::Error::from)
}

/// A result document written while its main array is still being
/// computed, byte for byte as [`to_writer_pretty`] writes the whole
/// [`Document`]: the head's keys, then `key: [...]` item by item, then the
/// tail's keys. Memory stays bounded by one item.
///
/// ```
/// #[derive(serde::Serialize)]
/// struct Head { part: &'static str }
/// #[derive(serde::Serialize)]
/// struct Tail { count: usize }
/// #[derive(serde::Serialize)]
/// struct Whole { part: &'static str, items: Vec<[f64; 2]>, count: usize }
/// let mut buf = Vec::new();
/// let mut s = ics_core::output::JsonArrayStream::begin(&mut buf, "demo", &Head { part: "p" }, "items").unwrap();
/// s.item(&[1.0, 0.5]).unwrap();
/// s.item(&[2.0, 1.0 / 3.0]).unwrap();
/// s.end(&Tail { count: 2 }).unwrap();
/// let whole = Whole { part: "p", items: vec![[1.0, 0.5], [2.0, 1.0 / 3.0]], count: 2 };
/// let expected = ics_core::output::to_string_pretty(&ics_core::output::Document::new("demo", &whole)).unwrap();
/// assert_eq!(String::from_utf8(buf).unwrap(), expected + "\n");
/// ```
pub struct JsonArrayStream<W: Write> {
    w: W,
    any: bool,
}

impl<W: Write> JsonArrayStream<W> {
    /// Write the document's head (`schema_version`, `command`, then the
    /// keys of `head`) and open the array `key`.
    pub fn begin<H: Serialize>(mut w: W, command: &str, head: &H, key: &str) -> io::Result<Self> {
        let h = to_string_pretty(&Document::new(command, head))?;
        let body = h.strip_suffix("\n}").unwrap_or(&h);
        w.write_all(body.as_bytes())?;
        w.write_all(b",\n  ")?;
        serde_json::to_writer(&mut w, key).map_err(io::Error::from)?;
        w.write_all(b": [")?;
        // The head goes out at once: a reader sees the document start.
        w.flush()?;
        Ok(JsonArrayStream { w, any: false })
    }
    /// Append one array item.
    pub fn item<T: Serialize + ?Sized>(&mut self, item: &T) -> io::Result<()> {
        let s = to_string_pretty(item)?;
        self.w.write_all(if self.any { b",\n" } else { b"\n" })?;
        self.any = true;
        for (i, line) in s.split('\n').enumerate() {
            if i > 0 {
                self.w.write_all(b"\n")?;
            }
            self.w.write_all(b"    ")?;
            self.w.write_all(line.as_bytes())?;
        }
        Ok(())
    }
    /// Close the array, write the keys of `tail` and end the document
    /// (with a final newline).
    pub fn end<T: Serialize>(mut self, tail: &T) -> io::Result<W> {
        self.w.write_all(if self.any { b"\n  ]" } else { b"]" })?;
        let t = to_string_pretty(tail)?;
        let inner = t.strip_prefix('{').unwrap_or(&t);
        let inner = inner.strip_suffix('}').unwrap_or(inner);
        let inner = inner.trim_end_matches('\n');
        if !inner.is_empty() {
            self.w.write_all(b",")?;
            self.w.write_all(inner.as_bytes())?;
        }
        self.w.write_all(b"\n}\n")?;
        self.w.flush()?;
        Ok(self.w)
    }
}

/// Writes the finite `x` rounded to 12 significant digits, byte for byte as
/// serde_json writes [`round12`]`(x)`. In the common range 1e-5 ≤ |x| < 1e12
/// the 12 digits are formatted directly from the scaled integer (about
/// twice as fast as rounding and then searching the shortest form: the
/// shortest form of a 12-digit decimal is its own digits, since any other
/// decimal of at most 12 digits lies more than an ulp away); elsewhere
/// through [`round12`] and serde_json.
fn write12<W: ?Sized + Write>(w: &mut W, x: f64) -> io::Result<()> {
    let a = x.abs();
    if !(1e-5..1e12).contains(&a) {
        return CompactFormatter.write_f64(w, round12(x));
    }
    let b = ((a.to_bits() >> 52) & 0x7ff) as i32 - 1023;
    let e0 = (b as Real * std::f64::consts::LOG10_2).floor() as i32;
    let mut e = if a >= POW10[(e0 + 1 + 22) as usize] {
        e0 + 1
    } else {
        e0
    };
    // The same product round12 rounds, so the same 12 digits.
    let mut m = (a * POW10[(11 - e + 22) as usize]).round() as u64;
    if m >= 1_000_000_000_000 {
        // 9.9999999999995 rounds to 10.0000000000.
        m /= 10;
        e += 1;
    }
    if m < 100_000_000_000 {
        return CompactFormatter.write_f64(w, round12(x));
    }
    let mut digits = [0u8; 12];
    for d in digits.iter_mut().rev() {
        *d = b'0' + (m % 10) as u8;
        m /= 10;
    }
    let len = 12 - digits.iter().rev().take_while(|&&d| d == b'0').count();
    let d = &digits[..len];
    // serde_json's (ryu's) layout of digits × 10^k, the point after kk digits.
    let kk = e + 1;
    let k = kk - len as i32;
    let mut out = [0u8; 32];
    let mut n = 0;
    let mut push = |bytes: &[u8]| {
        out[n..n + bytes.len()].copy_from_slice(bytes);
        n += bytes.len();
    };
    if x < 0.0 {
        push(b"-");
    }
    if k >= 0 {
        push(d);
        for _ in 0..k {
            push(b"0");
        }
        push(b".0");
    } else if kk > 0 {
        push(&d[..kk as usize]);
        push(b".");
        push(&d[kk as usize..]);
    } else {
        push(b"0.");
        for _ in 0..-kk {
            push(b"0");
        }
        push(d);
    }
    w.write_all(&out[..n])
}

/// Compact JSON with rounded floats.
struct CompactRounding;

impl Formatter for CompactRounding {
    fn write_f64<W: ?Sized + Write>(&mut self, w: &mut W, value: f64) -> io::Result<()> {
        write12(w, value)
    }
    fn write_f32<W: ?Sized + Write>(&mut self, w: &mut W, value: f32) -> io::Result<()> {
        write12(w, value as f64)
    }
}

/// One open array or object.
#[derive(Clone, Copy)]
struct Frame {
    /// Elements written so far.
    any: bool,
    /// An array whose first element is a scalar: written on one line.
    inline: bool,
}

/// Pretty JSON with rounded floats; an array is written on one line when its
/// first element is a scalar. The separator before an array element is
/// written lazily, once the element's kind is known.
#[derive(Default)]
struct PrettyRounding {
    stack: Vec<Frame>,
    /// `Some(first)`: an array element has begun and nothing is written yet.
    pending: Option<bool>,
}

impl PrettyRounding {
    fn indent<W: ?Sized + Write>(&self, w: &mut W) -> io::Result<()> {
        const SPACES: &[u8; 64] =
            b"                                                                ";
        let mut n = 2 * self.stack.len();
        while n > 0 {
            let k = n.min(SPACES.len());
            w.write_all(&SPACES[..k])?;
            n -= k;
        }
        Ok(())
    }
    /// Write the separator of a pending array element of the given kind.
    fn element<W: ?Sized + Write>(&mut self, w: &mut W, scalar: bool) -> io::Result<()> {
        let Some(first) = self.pending.take() else {
            return Ok(());
        };
        let top = self.stack.last_mut().expect("an open array");
        top.any = true;
        if first {
            top.inline = scalar;
        } else if top.inline {
            return w.write_all(b", ");
        } else {
            w.write_all(b",")?;
        }
        if !top.inline {
            w.write_all(b"\n")?;
            self.indent(w)?;
        }
        Ok(())
    }
}

macro_rules! scalar {
    ($name:ident, $t:ty) => {
        fn $name<W: ?Sized + Write>(&mut self, w: &mut W, value: $t) -> io::Result<()> {
            self.element(w, true)?;
            CompactFormatter.$name(w, value)
        }
    };
}

impl Formatter for PrettyRounding {
    fn write_null<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.element(w, true)?;
        w.write_all(b"null")
    }
    scalar!(write_bool, bool);
    scalar!(write_i8, i8);
    scalar!(write_i16, i16);
    scalar!(write_i32, i32);
    scalar!(write_i64, i64);
    scalar!(write_i128, i128);
    scalar!(write_u8, u8);
    scalar!(write_u16, u16);
    scalar!(write_u32, u32);
    scalar!(write_u64, u64);
    scalar!(write_u128, u128);
    fn write_f32<W: ?Sized + Write>(&mut self, w: &mut W, value: f32) -> io::Result<()> {
        self.element(w, true)?;
        write12(w, value as f64)
    }
    fn write_f64<W: ?Sized + Write>(&mut self, w: &mut W, value: f64) -> io::Result<()> {
        self.element(w, true)?;
        write12(w, value)
    }
    fn write_number_str<W: ?Sized + Write>(&mut self, w: &mut W, value: &str) -> io::Result<()> {
        self.element(w, true)?;
        w.write_all(value.as_bytes())
    }
    fn begin_string<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.element(w, true)?;
        w.write_all(b"\"")
    }
    fn write_raw_fragment<W: ?Sized + Write>(&mut self, w: &mut W, f: &str) -> io::Result<()> {
        self.element(w, true)?;
        w.write_all(f.as_bytes())
    }
    fn begin_array<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.element(w, false)?;
        self.stack.push(Frame {
            any: false,
            inline: false,
        });
        w.write_all(b"[")
    }
    fn end_array<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        let f = self.stack.pop().expect("an open array");
        if f.any && !f.inline {
            w.write_all(b"\n")?;
            self.indent(w)?;
        }
        w.write_all(b"]")
    }
    fn begin_array_value<W: ?Sized + Write>(&mut self, _w: &mut W, first: bool) -> io::Result<()> {
        self.pending = Some(first);
        Ok(())
    }
    fn end_array_value<W: ?Sized + Write>(&mut self, _w: &mut W) -> io::Result<()> {
        Ok(())
    }
    fn begin_object<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.element(w, false)?;
        self.stack.push(Frame {
            any: false,
            inline: false,
        });
        w.write_all(b"{")
    }
    fn end_object<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        let f = self.stack.pop().expect("an open object");
        if f.any {
            w.write_all(b"\n")?;
            self.indent(w)?;
        }
        w.write_all(b"}")
    }
    fn begin_object_key<W: ?Sized + Write>(&mut self, w: &mut W, first: bool) -> io::Result<()> {
        let top = self.stack.last_mut().expect("an open object");
        top.any = true;
        w.write_all(if first { b"\n" } else { b",\n" })?;
        self.indent(w)
    }
    fn end_object_key<W: ?Sized + Write>(&mut self, _w: &mut W) -> io::Result<()> {
        Ok(())
    }
    fn begin_object_value<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        w.write_all(b": ")
    }
    fn end_object_value<W: ?Sized + Write>(&mut self, _w: &mut W) -> io::Result<()> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn pretty_output_parses_back_to_the_rounded_value() {
        let v = json!({
            "a": [], "b": {}, "c": [[1, 2], [3.25, 4]], "d": [{"x": 1.0/3.0}, {"y": [true, null, "s\"q"]}],
            "e": "text", "f": [[], [[]]], "g": -0.0, "h": 1e300, "i": [1, {"k": 2}]
        });
        let s = to_string_pretty(&v).unwrap();
        let back: serde_json::Value = serde_json::from_str(&s).unwrap();
        assert_eq!(back["d"][0]["x"].as_f64().unwrap(), 0.333333333333);
        assert_eq!(back["c"], json!([[1, 2], [3.25, 4]]));
        assert_eq!(back["d"][1]["y"], json!([true, null, "s\"q"]));
        assert_eq!(back["f"], json!([[], [[]]]));
        assert_eq!(back["i"], json!([1, {"k": 2}]));
        assert!(
            s.contains("\"c\": [\n    [1, 2],\n    [3.25, 4]\n  ]"),
            "{s}"
        );
        assert!(s.contains("\"g\": 0.0"), "{s}");
        let line = to_line(&v).unwrap();
        assert!(!line.contains('\n'));
        assert_eq!(
            serde_json::from_str::<serde_json::Value>(&line).unwrap(),
            back
        );
    }

    /// The direct 12-digit formatting writes exactly what serde_json writes
    /// for `round12(x)`, over and around the whole fast range.
    #[test]
    fn write12_is_serde_json_of_round12() {
        let mut xs = vec![1e-5, 1e12, 9.9999999999995, 999999999999.5, 0.1, 1.0, 123.0];
        for k in -6..=13 {
            let p: f64 = format!("1e{k}").parse().unwrap();
            for f in [
                1.0,
                9.9999999999995,
                9.99999999999949,
                1.00000000000049,
                5.5,
                2.0,
            ] {
                let x = p * f;
                xs.extend([
                    x,
                    f64::from_bits(x.to_bits() - 1),
                    f64::from_bits(x.to_bits() + 1),
                ]);
            }
        }
        let mut rng = crate::rng::SplitMix64::new(5);
        for _ in 0..300_000 {
            xs.push(rng.uniform(-1.0, 1.0) * 10f64.powf(rng.uniform(-6.0, 13.0)));
        }
        // Short decimals (few digits, trailing zeros).
        for _ in 0..50_000 {
            let m = (rng.uniform(0.0, 1e6)).round();
            xs.push(m * 10f64.powi(rng.uniform(-10.0, 10.0) as i32));
        }
        for x in xs {
            for x in [x, -x] {
                let mut fast = Vec::new();
                write12(&mut fast, x).unwrap();
                let want = serde_json::to_string(&round12(x)).unwrap();
                assert_eq!(String::from_utf8(fast).unwrap(), want, "{x:e}");
            }
        }
    }

    /// The exponent shortcut of the common range against the digits that
    /// `format!` prints, at and around every power of ten and at random.
    #[test]
    fn round12_common_range_matches_the_formatter() {
        let mut xs = Vec::new();
        for k in -10..=12 {
            let p: f64 = format!("1e{k}").parse().unwrap();
            for x in [
                p,
                f64::from_bits(p.to_bits() - 1),
                f64::from_bits(p.to_bits() + 1),
            ] {
                xs.extend([x, -x, 9.999999999995 * p / 10.0, 1.2345678901234 * p]);
            }
        }
        let mut rng = crate::rng::SplitMix64::new(11);
        for _ in 0..50000 {
            xs.push(rng.uniform(-1.0, 1.0) * 10f64.powf(rng.uniform(-10.0, 12.0)));
        }
        for x in xs {
            let exact: f64 = format!("{x:.11e}").parse().unwrap();
            let r = round12(x);
            let unit = 10f64.powi(x.abs().log10().floor() as i32 - 11);
            assert!(
                (r - exact).abs() <= 1.01 * unit,
                "{x:e}: {r:e} vs {exact:e}"
            );
        }
    }

    #[test]
    fn round12_keeps_twelve_digits_over_the_whole_range() {
        let mut rng = crate::rng::SplitMix64::new(7);
        for _ in 0..20000 {
            let e = rng.uniform(-300.0, 300.0);
            let x = rng.uniform(-1.0, 1.0) * 10f64.powf(e);
            let r = round12(x);
            let exact: f64 = format!("{x:.11e}").parse().unwrap();
            // At most one unit in the 12th digit apart (ties near .5).
            let unit = 10f64.powi(x.abs().log10().floor() as i32 - 11);
            assert!(
                (r - exact).abs() <= 1.01 * unit,
                "{x:e}: {r:e} vs {exact:e}"
            );
            let s = serde_json::to_string(&r).unwrap();
            let digits = s
                .split(['e', 'E'])
                .next()
                .unwrap()
                .chars()
                .filter(|c| c.is_ascii_digit())
                .collect::<String>();
            let sig = digits.trim_start_matches('0').trim_end_matches('0');
            assert!(sig.len() <= 12, "{x:e} printed as {s}");
        }
    }
}
