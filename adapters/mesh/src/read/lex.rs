//! Lexing text mesh formats (OFF, OBJ, ASCII PLY): lines with their
//! numbers, whitespace tokens, numbers, positions, and excerpts of bad
//! tokens for messages. Nothing here allocates per token.

use std::io::{self, BufRead};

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
pub(crate) fn tokens(line: &[u8]) -> impl Iterator<Item = &[u8]> {
    line.split(|b| b.is_ascii_whitespace())
        .filter(|t| !t.is_empty())
}

/// A decimal floating-point number (as Rust's `f64` parser accepts it,
/// including `inf` and `NaN`, which callers reject).
#[inline]
pub(crate) fn parse_f64(token: &[u8]) -> Option<f64> {
    std::str::from_utf8(token).ok()?.parse().ok()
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
    if let [b'-', rest @ ..] = token {
        return if !rest.is_empty() && rest.iter().all(u8::is_ascii_digit) {
            Int::Negative
        } else {
            Int::Bad
        };
    }
    let digits = token.strip_prefix(b"+").unwrap_or(token);
    if digits.is_empty() || digits.len() > 19 {
        // 19 digits always fit in a u64; longer tokens are rare: slow path.
        return match std::str::from_utf8(digits).ok().map(str::parse::<u64>) {
            Some(Ok(n)) if !digits.is_empty() && digits.iter().all(u8::is_ascii_digit) => {
                Int::Ok(n)
            }
            _ => Int::Bad,
        };
    }
    let mut n: u64 = 0;
    for &d in digits {
        let v = d.wrapping_sub(b'0');
        if v > 9 {
            return Int::Bad;
        }
        n = n * 10 + u64::from(v);
    }
    Int::Ok(n)
}

/// Line-by-line reading of a text file with one reusable buffer, counting
/// 1-based line numbers.
pub(crate) struct Lines<R> {
    reader: R,
    buf: Vec<u8>,
    /// Number of the line last returned (0 before the first).
    pub line: usize,
}

impl<R: BufRead> Lines<R> {
    pub(crate) fn new(reader: R) -> Self {
        Lines {
            reader,
            buf: Vec::with_capacity(256),
            line: 0,
        }
    }

    /// The next line (without its line break) with its number, or `None` at
    /// the end of the file.
    pub(crate) fn next_line(&mut self) -> io::Result<Option<(usize, &[u8])>> {
        self.buf.clear();
        if self.reader.read_until(b'\n', &mut self.buf)? == 0 {
            return Ok(None);
        }
        self.line += 1;
        let mut s = &self.buf[..];
        if let [rest @ .., b'\n'] = s {
            s = rest;
        }
        if let [rest @ .., b'\r'] = s {
            s = rest;
        }
        Ok(Some((self.line, s)))
    }

    /// The next line that is not blank once the part from `comment` on is
    /// removed, with that part removed, and its number; `None` at the end of
    /// the file.
    pub(crate) fn next_content(&mut self, comment: u8) -> io::Result<Option<(usize, &[u8])>> {
        let end = loop {
            self.buf.clear();
            if self.reader.read_until(b'\n', &mut self.buf)? == 0 {
                return Ok(None);
            }
            self.line += 1;
            // One pass: find the comment and whether anything precedes it.
            let mut end = self.buf.len();
            let mut content = false;
            for (k, &b) in self.buf.iter().enumerate() {
                if b == comment {
                    end = k;
                    break;
                }
                content |= !b.is_ascii_whitespace();
            }
            if content {
                while matches!(self.buf[end - 1], b'\n' | b'\r') {
                    end -= 1;
                }
                break end;
            }
        };
        Ok(Some((self.line, &self.buf[..end])))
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
    }

    #[test]
    fn lines_strip_comments_and_count() {
        let text = b"a # x\r\n\n   # only comment\nb\n";
        let mut l = Lines::new(&text[..]);
        assert_eq!(l.next_content(b'#').unwrap(), Some((1, &b"a "[..])));
        assert_eq!(l.next_content(b'#').unwrap(), Some((4, &b"b"[..])));
        assert_eq!(l.next_content(b'#').unwrap(), None);
    }
}
