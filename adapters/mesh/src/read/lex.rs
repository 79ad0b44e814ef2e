//! Lexing text mesh formats (OFF, OBJ, ASCII PLY): lines with their
//! numbers, whitespace tokens, numbers, positions, and excerpts of bad
//! tokens for messages. Nothing here allocates per token. Reading the
//! lines themselves is [`super::block`].

use crate::MeshErrorKind;

/// A readable excerpt of a token for messages (lossy UTF-8, at most 40 chars).
pub(crate) fn show(token: &[u8]) -> String {
    let s = String::from_utf8_lossy(token);
    if s.chars().count() > 40 {
        let cut: String = s.chars().take(40).collect();
        format!("{cut}…")
    } else {
        s.into_owned()
    }
}

/// Whitespace-separated tokens of a line.
#[inline]
pub(crate) fn tokens(line: &[u8]) -> Tokens<'_> {
    Tokens { rest: line }
}

/// Whether `b` separates tokens: space, tab, line feed, form feed,
/// carriage return (as `u8::is_ascii_whitespace`), by one table-free test.
#[inline(always)]
fn is_space(b: u8) -> bool {
    b <= b' ' && (b == b' ' || (b'\t'..=b'\r').contains(&b) && b != 0x0b)
}

/// The iterator of [`tokens`]: skips separators, then takes the bytes up to
/// the next one.
pub(crate) struct Tokens<'a> {
    rest: &'a [u8],
}

impl<'a> Iterator for Tokens<'a> {
    type Item = &'a [u8];
    #[inline]
    fn next(&mut self) -> Option<&'a [u8]> {
        let mut i = 0;
        let r = self.rest;
        while i < r.len() && is_space(r[i]) {
            i += 1;
        }
        if i == r.len() {
            self.rest = &[];
            return None;
        }
        let start = i;
        while i < r.len() && !is_space(r[i]) {
            i += 1;
        }
        self.rest = &r[i..];
        Some(&r[start..i])
    }
}

/// A decimal floating-point number: the whole token, with the grammar and
/// the correctly rounded result of Rust's `str::parse::<f64>` (an optional
/// sign, digits with an optional point, an optional exponent; `inf`,
/// `infinity` and `nan` in any case, which callers reject), parsed by
/// `fast-float2` (Eisel–Lemire, as std's parser): on bytes, so without
/// the UTF-8 check, and 16–29% faster than `str::parse` on mesh
/// coordinates (docs/robustness.md#reading-speed). The property
/// test `fast_float_agrees_with_std` checks the two agree.
#[inline]
pub(crate) fn parse_f64(token: &[u8]) -> Option<f64> {
    fast_float2::parse(token).ok()
}

/// The position of vertex `i` from the first three of `tokens` (the rest
/// are left unread), or the error's kind and message: fewer than three
/// tokens, one that is not a number, or one that is not finite.
#[inline]
pub(crate) fn parse_position<'a>(
    i: u64,
    tokens: &mut impl Iterator<Item = &'a [u8]>,
) -> Result<[f64; 3], (MeshErrorKind, String)> {
    let mut p = [0.0; 3];
    for (k, c) in p.iter_mut().enumerate() {
        let Some(tok) = tokens.next() else {
            return Err((
                MeshErrorKind::CountMismatch,
                format!("vertex {i}: expected 3 coordinates, found {k}"),
            ));
        };
        *c = match parse_f64(tok) {
            Some(x) if x.is_finite() => x,
            Some(_) => {
                return Err((
                    MeshErrorKind::NonFiniteCoordinate,
                    format!(
                        "vertex {i}: coordinate '{}' is not finite (expected a finite number)",
                        show(tok)
                    ),
                ))
            }
            None => {
                return Err((
                    MeshErrorKind::InvalidNumber,
                    format!("vertex {i}: expected a number, found '{}'", show(tok)),
                ))
            }
        };
    }
    Ok(p)
}

/// What a token that should be a non-negative integer is.
pub(crate) enum Int {
    /// A non-negative integer.
    Ok(u64),
    /// A negative integer (its absolute value may not fit).
    Negative,
    /// Not an integer at all (or one beyond `u64`).
    Bad,
}

/// Parses a decimal integer token, telling negative numbers apart.
#[inline]
pub(crate) fn parse_int(token: &[u8]) -> Int {
    // Fast path: 1 to 19 plain digits (always fits in a u64).
    if !token.is_empty() && token.len() <= 19 {
        let mut n: u64 = 0;
        let mut ok = true;
        for &d in token {
            let v = d.wrapping_sub(b'0');
            ok &= v <= 9;
            n = n.wrapping_mul(10).wrapping_add(u64::from(v));
        }
        if ok {
            return Int::Ok(n);
        }
    }
    parse_int_slow(token)
}

/// [`parse_int`] for signs, long tokens and non-digits.
#[cold]
fn parse_int_slow(token: &[u8]) -> Int {
    if let [b'-', rest @ ..] = token {
        return if !rest.is_empty() && rest.iter().all(u8::is_ascii_digit) {
            Int::Negative
        } else {
            Int::Bad
        };
    }
    let digits = token.strip_prefix(b"+").unwrap_or(token);
    if digits.is_empty() || !digits.iter().all(u8::is_ascii_digit) {
        return Int::Bad;
    }
    match std::str::from_utf8(digits).ok().map(str::parse::<u64>) {
        Some(Ok(n)) => Int::Ok(n),
        _ => Int::Bad,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integer_tokens() {
        assert!(matches!(parse_int(b"42"), Int::Ok(42)));
        assert!(matches!(parse_int(b"+3"), Int::Ok(3)));
        assert!(matches!(parse_int(b"-3"), Int::Negative));
        assert!(matches!(parse_int(b"3.0"), Int::Bad));
        assert!(matches!(parse_int(b"-"), Int::Bad));
        assert!(matches!(parse_int(b"99999999999999999999999"), Int::Bad));
        assert!(matches!(
            parse_int(b"18446744073709551615"),
            Int::Ok(u64::MAX)
        ));
        assert!(matches!(parse_int(b"18446744073709551616"), Int::Bad));
        assert!(matches!(parse_int(b"0000000000000000000042"), Int::Ok(42)));
        assert!(matches!(parse_int(b"1a"), Int::Bad));
        assert!(matches!(parse_int(b""), Int::Bad));
    }

    #[test]
    fn tokens_split_on_ascii_whitespace_only() {
        let line = b" a\tbb\x0c c\r\x0bd \xc2\xa0e ";
        let t: Vec<&[u8]> = tokens(line).collect();
        let std: Vec<&[u8]> = line
            .split(u8::is_ascii_whitespace)
            .filter(|t| !t.is_empty())
            .collect();
        assert_eq!(t, std);
        for b in 0..=255u8 {
            assert_eq!(is_space(b), b.is_ascii_whitespace(), "{b}");
        }
    }

    #[test]
    fn float_tokens() {
        assert_eq!(parse_f64(b"1.5e3"), Some(1500.0));
        assert_eq!(parse_f64(b"+.5"), Some(0.5));
        assert_eq!(parse_f64(b"-0"), Some(-0.0));
        assert!(parse_f64(b"-inf").is_some_and(|x| x == f64::NEG_INFINITY));
        assert!(parse_f64(b"NaN").is_some_and(f64::is_nan));
        for bad in [
            &b""[..],
            b".",
            b"1e",
            b"1.2.3",
            b"0x10",
            b"1,5",
            b"--1",
            b"e5",
            b"1 ",
        ] {
            assert_eq!(parse_f64(bad), None, "{}", show(bad));
        }
    }

    proptest::proptest! {
        /// The fast parser accepts exactly the tokens `str::parse` accepts
        /// and gives the same bits (NaN: any NaN).
        #[test]
        fn fast_float_agrees_with_std(t in "[-+]?[0-9]{0,25}[.]?[0-9]{0,25}([eE][-+]?[0-9]{0,4})?|[-+]?(inf|infinity|nan|INF|NaN|Infinity|in|na)|[0-9eE.+-]{1,12}") {
            let std: Option<f64> = t.parse().ok();
            let fast = parse_f64(t.as_bytes());
            match (std, fast) {
                (Some(a), Some(b)) if a.is_nan() => proptest::prop_assert!(b.is_nan()),
                (a, b) => proptest::prop_assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits), "{}", t),
            }
        }

        /// Any finite `f64`, printed by Rust, parses back to the same bits.
        #[test]
        fn round_trips(x in proptest::num::f64::NORMAL | proptest::num::f64::SUBNORMAL | proptest::num::f64::ZERO) {
            proptest::prop_assert_eq!(parse_f64(x.to_string().as_bytes()).map(f64::to_bits), Some(x.to_bits()));
            proptest::prop_assert_eq!(parse_f64(format!("{x:e}").as_bytes()).map(f64::to_bits), Some(x.to_bits()));
        }
    }
}
