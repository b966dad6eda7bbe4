//! Text output helpers.

/// `s` with control characters escaped (`\u{1b}` → `\x1b`), so that a part
/// name or a file name from the user cannot drive the terminal.
///
/// ```ignore
/// assert_eq!(printable("a\x1b[31mb"), "a\\x1b[31mb");
/// ```
pub fn printable(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    #[test]
    fn control_characters_are_escaped() {
        assert_eq!(super::printable("a\u{1b}[31mb\n"), "a\\u{1b}[31mb\\n");
        assert_eq!(super::printable("plain näme"), "plain näme");
    }
}
