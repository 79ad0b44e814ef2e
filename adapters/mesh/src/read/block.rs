//! A block lexer for the text mesh formats: the file is read in large
//! blocks into one owned buffer, and lines and tokens are slices of that
//! buffer, so nothing is copied per line (docs/robustness.md#reading-speed).
//!
//! The buffer always ends its readable region at a line break: after a
//! refill, `lim` is one past the last `\n` read, and the bytes after it (a
//! partial line) are carried over to the front of the buffer by the next
//! refill. A line's bytes are therefore always contiguous in the buffer, and
//! every scan within a line stops at its `\n` without checking for the end
//! of the buffer. A file whose last line has no line break gets one after
//! its last byte. A line longer than the buffer grows it, up to
//! [`MAX_LINE`]; a longer line is refused (an I/O error of kind
//! `InvalidData` naming the limit), so no file makes the lexer hold more
//! than that beyond one block.
//!
//! Two interfaces share the buffer: whole lines ([`Block::next_line`],
//! [`Block::next_content`], as the OBJ and PLY readers use them) and a
//! cursor that parses numbers in place ([`Block::content_line`],
//! [`Block::float`], [`Block::int`], [`Block::token`], [`Block::skip_line`],
//! as the OFF reader uses it). `#` starts a comment for the cursor.

use std::io::{self, Read};

use super::lex::{parse_int, Int};

/// Size of one block read from the underlying reader (256 KiB: large
/// enough that the read calls cost nothing, small enough for L2).
const BLOCK: usize = 1 << 18;

/// Longest line accepted (64 MiB): a longer one is refused rather than
/// buffered, whatever the file claims.
pub(crate) const MAX_LINE: usize = 1 << 26;

/// Whether `b` separates tokens within a line: space, tab, form feed,
/// carriage return (`u8::is_ascii_whitespace` less the line feed).
#[inline(always)]
fn is_blank(b: u8) -> bool {
    b == b' ' || b == b'\t' || b == b'\r' || b == 0x0c
}

/// Whether `b` ends a token for the cursor: a blank, a line feed or `#`.
#[inline(always)]
fn ends_token(b: u8) -> bool {
    is_blank(b) || b == b'\n' || b == b'#'
}

/// A number read by the cursor.
pub(crate) enum Num<T> {
    /// The line has no further token (or only a comment).
    End,
    /// The token is this number.
    Ok(T),
    /// The token is not such a number; [`Block::last_token`] shows it.
    Bad,
}

/// The lexer: an owned buffer of whole lines read from `reader`.
pub(crate) struct Block<R> {
    reader: R,
    buf: Vec<u8>,
    /// Cursor: the next byte to read.
    pos: usize,
    /// One past the last line break in the buffer (the readable region is
    /// `pos..lim`).
    lim: usize,
    /// End of the bytes read into the buffer.
    end: usize,
    /// Whether the reader has reported its end.
    eof: bool,
    /// The last token the cursor read (for messages).
    last: (usize, usize),
    /// Line breaks consumed so far: the number of the line last completed,
    /// so the cursor is on line `line + 1` and, at the end of the file,
    /// `line` is the number of lines in it. Callers may offset it (a PLY
    /// body starts after its header's lines).
    pub line: usize,
}

impl<R: Read> Block<R> {
    pub(crate) fn new(reader: R) -> Self {
        Block {
            reader,
            buf: Vec::new(),
            pos: 0,
            lim: 0,
            end: 0,
            eof: false,
            last: (0, 0),
            line: 0,
        }
    }

    /// Makes `pos..lim` non-empty if the file has bytes left: carries the
    /// partial line over, reads until a line break arrives (or the end of
    /// the file, which gets one). `false` at the end of the file.
    #[cold]
    fn refill(&mut self) -> io::Result<bool> {
        debug_assert_eq!(self.pos, self.lim);
        self.buf.copy_within(self.lim..self.end, 0);
        self.end -= self.lim;
        self.pos = 0;
        self.lim = 0;
        let mut scanned = 0;
        loop {
            if let Some(k) = self.buf[scanned..self.end]
                .iter()
                .rposition(|&b| b == b'\n')
            {
                self.lim = scanned + k + 1;
                return Ok(true);
            }
            scanned = self.end;
            if self.eof {
                if self.end == 0 {
                    return Ok(false);
                }
                // The last line has no line break: give it one.
                if self.buf.len() == self.end {
                    self.buf.push(b'\n');
                } else {
                    self.buf[self.end] = b'\n';
                }
                self.end += 1;
                self.lim = self.end;
                return Ok(true);
            }
            if self.end == self.buf.len() {
                if self.end >= MAX_LINE {
                    return Err(io::Error::new(
                        io::ErrorKind::InvalidData,
                        format!(
                            "line {} is longer than {} MiB: expected a text mesh file",
                            self.line + 1,
                            MAX_LINE >> 20
                        ),
                    ));
                }
                let grown = (self.buf.len() * 2).clamp(BLOCK, MAX_LINE);
                self.buf.resize(grown, 0);
            }
            match self.reader.read(&mut self.buf[self.end..]) {
                Ok(0) => self.eof = true,
                Ok(n) => self.end += n,
                Err(e) if e.kind() == io::ErrorKind::Interrupted => {}
                Err(e) => return Err(e),
            }
        }
    }

    /// The next line (without its line break and a carriage return before
    /// it) with its number, or `None` at the end of the file.
    pub(crate) fn next_line(&mut self) -> io::Result<Option<(usize, &[u8])>> {
        let Some((start, nl)) = self.take_line()? else {
            return Ok(None);
        };
        let mut s = &self.buf[start..nl];
        if let [rest @ .., b'\r'] = s {
            s = rest;
        }
        Ok(Some((self.line, s)))
    }

    /// The next line that is not blank once the part from `comment` on is
    /// removed, with that part and the line break removed, and its number;
    /// `None` at the end of the file.
    pub(crate) fn next_content(&mut self, comment: u8) -> io::Result<Option<(usize, &[u8])>> {
        loop {
            let Some((start, nl)) = self.take_line()? else {
                return Ok(None);
            };
            let line = &self.buf[start..nl];
            let end = line
                .iter()
                .position(|&b| b == comment)
                .unwrap_or(line.len());
            if line[..end].iter().any(|b| !b.is_ascii_whitespace()) {
                let mut end = end;
                while line[end - 1] == b'\r' {
                    end -= 1;
                }
                return Ok(Some((self.line, &self.buf[start..start + end])));
            }
        }
    }

    /// Moves past the next line and returns its start and the offset of its
    /// line break, refilling first when the readable part is used up;
    /// `None` at the end of the file.
    #[inline]
    fn take_line(&mut self) -> io::Result<Option<(usize, usize)>> {
        if self.pos == self.lim && !self.refill()? {
            return Ok(None);
        }
        let start = self.pos;
        let nl = start + self.newline_at(start);
        self.pos = nl + 1;
        self.line += 1;
        Ok(Some((start, nl)))
    }

    /// Offset from `from` of the next line break (there is one before `lim`).
    #[inline]
    fn newline_at(&self, from: usize) -> usize {
        self.buf[from..self.lim]
            .iter()
            .position(|&b| b == b'\n')
            .unwrap_or(self.lim - 1 - from)
    }

    /// Moves the cursor to the first byte of the next line that has a token
    /// (skipping blank lines and comments) and returns that line's number;
    /// `None` at the end of the file.
    pub(crate) fn content_line(&mut self) -> io::Result<Option<usize>> {
        loop {
            if self.pos == self.lim && !self.refill()? {
                return Ok(None);
            }
            match self.buf[self.pos] {
                b'\n' => {
                    self.pos += 1;
                    self.line += 1;
                }
                b'#' => self.skip_line(),
                b if is_blank(b) => self.pos += 1,
                _ => return Ok(Some(self.line + 1)),
            }
        }
    }

    /// Moves the cursor past the rest of its line (tokens, comment and line
    /// break).
    #[inline(always)]
    pub(crate) fn skip_line(&mut self) {
        let b = self.buf[self.pos];
        let nl = if b == b'\n' {
            self.pos
        } else {
            self.pos + self.newline_at(self.pos)
        };
        self.pos = nl + 1;
        self.line += 1;
    }

    /// Skips blanks; whether the line has a further token. The cursor must
    /// be on a line (after [`Block::content_line`], before
    /// [`Block::skip_line`]), so its line break is ahead of it.
    #[inline(always)]
    fn at_token(&mut self) -> bool {
        debug_assert!(self.pos < self.lim, "the cursor is not on a line");
        while is_blank(self.buf[self.pos]) {
            self.pos += 1;
        }
        let b = self.buf[self.pos];
        b != b'\n' && b != b'#'
    }

    /// Takes the token at the cursor (which is at one) as the last token.
    #[inline]
    fn take_token(&mut self) {
        let start = self.pos;
        let mut i = start;
        while !ends_token(self.buf[i]) {
            i += 1;
        }
        self.pos = i;
        self.last = (start, i);
    }

    /// The next token of the cursor's line, or `None` at its end.
    pub(crate) fn token(&mut self) -> Option<&[u8]> {
        if !self.at_token() {
            return None;
        }
        self.take_token();
        Some(self.last_token())
    }

    /// The token the cursor read last (for messages).
    pub(crate) fn last_token(&self) -> &[u8] {
        &self.buf[self.last.0..self.last.1]
    }

    /// The next token as a floating-point number, with the grammar and
    /// rounding of [`super::lex::parse_f64`] (so `inf` and `nan` are
    /// numbers, which callers reject), parsed in place.
    #[inline(always)]
    pub(crate) fn float(&mut self) -> Num<f64> {
        if !self.at_token() {
            return Num::End;
        }
        let start = self.pos;
        if let Ok((x, n)) = fast_float2::parse_partial::<f64, _>(&self.buf[start..self.lim]) {
            if ends_token(self.buf[start + n]) {
                self.pos = start + n;
                self.last = (start, start + n);
                return Num::Ok(x);
            }
        }
        self.take_token();
        Num::Bad
    }

    /// The next token as an integer (see [`parse_int`]), parsed in place:
    /// up to 7 digits at once from one 8-byte load ([`swar_digits`]), longer
    /// or signed tokens digit by digit.
    #[inline(always)]
    pub(crate) fn int(&mut self) -> Num<Int> {
        if !self.at_token() {
            return Num::End;
        }
        let start = self.pos;
        if let Some(word) = self.buf.get(start..start + 8) {
            let word = u64::from_le_bytes(word.try_into().unwrap_or_default());
            if let Some((n, len)) = swar_digits(word) {
                // The byte after the digits is before the line break.
                if ends_token(self.buf[start + len]) {
                    self.pos = start + len;
                    self.last = (start, start + len);
                    return Num::Ok(Int::Ok(n));
                }
            }
        }
        self.int_slow(start)
    }

    /// [`Block::int`] digit by digit.
    #[inline(never)]
    fn int_slow(&mut self, start: usize) -> Num<Int> {
        let mut i = start;
        let mut n: u64 = 0;
        loop {
            let d = self.buf[i].wrapping_sub(b'0');
            if d > 9 {
                break;
            }
            n = n.wrapping_mul(10).wrapping_add(u64::from(d));
            i += 1;
        }
        if i > start && i - start <= 19 && ends_token(self.buf[i]) {
            self.pos = i;
            self.last = (start, i);
            return Num::Ok(Int::Ok(n));
        }
        self.take_token();
        Num::Ok(parse_int(self.last_token()))
    }
}

/// The leading decimal digits of the 8 bytes `word` (little-endian: the
/// first byte is the first digit) as a number and their count, when there
/// are 1 to 7 of them (so the byte after them is in `word`): one test for
/// the first non-digit and three multiplications for the value, as in
/// fast_float's eight-digit parser.
#[inline(always)]
fn swar_digits(word: u64) -> Option<(u64, usize)> {
    const ONES: u64 = 0x0101_0101_0101_0101;
    // High bit set in each byte that is not '0'..='9'. Carries and borrows
    // only move to later bytes, so the first flagged byte is exact.
    let flags = (word.wrapping_add(0x46 * ONES) | word.wrapping_sub(0x30 * ONES)) & (0x80 * ONES);
    let len = (flags.trailing_zeros() / 8) as usize;
    if len == 0 || len == 8 {
        return None;
    }
    // The digits' values, moved to the last bytes (leading zero digits).
    let mut v = word.wrapping_sub(0x30 * ONES) << (8 * (8 - len));
    v = v.wrapping_mul(10).wrapping_add(v >> 8);
    let v1 = (v & 0x0000_00FF_0000_00FF).wrapping_mul(0x000F_4240_0000_0064);
    let v2 = ((v >> 16) & 0x0000_00FF_0000_00FF).wrapping_mul(0x0000_2710_0000_0001);
    Some((u64::from((v1.wrapping_add(v2) >> 32) as u32), len))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A reader that hands out at most `n` bytes per call, to put block
    /// boundaries everywhere.
    struct Trickle<'a>(&'a [u8], usize);
    impl Read for Trickle<'_> {
        fn read(&mut self, out: &mut [u8]) -> io::Result<usize> {
            let n = self.0.len().min(self.1).min(out.len());
            out[..n].copy_from_slice(&self.0[..n]);
            self.0 = &self.0[n..];
            Ok(n)
        }
    }

    #[test]
    fn lines_strip_comments_and_count() {
        let text = b"a # x\r\n\n   # only comment\nb\n";
        let mut l = Block::new(&text[..]);
        assert_eq!(l.next_content(b'#').unwrap(), Some((1, &b"a "[..])));
        assert_eq!(l.next_content(b'#').unwrap(), Some((4, &b"b"[..])));
        assert_eq!(l.next_content(b'#').unwrap(), None);
        assert_eq!(l.line, 4);
    }

    #[test]
    fn next_line_keeps_blank_lines_and_a_last_line_without_break() {
        for chunk in [1, 2, 3, 1000] {
            let mut l = Block::new(Trickle(b"ab\r\n\n c\nlast", chunk));
            let mut got = Vec::new();
            while let Some((n, s)) = l.next_line().unwrap() {
                got.push((n, s.to_vec()));
            }
            assert_eq!(
                got,
                vec![
                    (1, b"ab".to_vec()),
                    (2, vec![]),
                    (3, b" c".to_vec()),
                    (4, b"last".to_vec())
                ],
                "{chunk}"
            );
        }
    }

    #[test]
    fn cursor_parses_in_place_across_block_boundaries() {
        let text = b"# c\n\n  1.5\t-2e1 7 # x\r\n3 0012 -4 x 9z\n\n99999999999999999999 1.5.2";
        for chunk in [1, 2, 5, 7, 1 << 20] {
            let mut l = Block::new(Trickle(text, chunk));
            assert_eq!(l.content_line().unwrap(), Some(3));
            assert!(matches!(l.float(), Num::Ok(x) if x == 1.5));
            assert!(matches!(l.float(), Num::Ok(x) if x == -20.0));
            assert!(matches!(l.int(), Num::Ok(Int::Ok(7))));
            assert!(matches!(l.int(), Num::End));
            l.skip_line();
            assert_eq!(l.content_line().unwrap(), Some(4));
            assert!(matches!(l.int(), Num::Ok(Int::Ok(3))));
            assert!(matches!(l.int(), Num::Ok(Int::Ok(12))));
            assert!(matches!(l.int(), Num::Ok(Int::Negative)));
            assert!(matches!(l.int(), Num::Ok(Int::Bad)));
            assert_eq!(l.last_token(), b"x");
            assert!(matches!(l.float(), Num::Bad));
            assert_eq!(l.last_token(), b"9z");
            assert_eq!(l.token(), None);
            l.skip_line();
            assert_eq!(l.content_line().unwrap(), Some(6));
            assert!(matches!(l.int(), Num::Ok(Int::Bad)));
            assert!(matches!(l.float(), Num::Bad));
            assert_eq!(l.last_token(), b"1.5.2");
            l.skip_line();
            assert_eq!(l.content_line().unwrap(), None);
            assert_eq!(l.line, 6, "{chunk}");
        }
    }

    #[test]
    fn swar_digits_match_a_digit_loop() {
        for text in [
            &b"0 "[..],
            b"7\n",
            b"12#",
            b"1234567\n",
            b"12345678",
            b"x1",
            b"-12",
            b"00042 ",
            b"9999999\r",
            b"1\xff",
            b"3/4 ",
            b"5:",
            b"0/",
            b"12345678901",
        ] {
            let mut w = [b'\n'; 8];
            let n = text.len().min(8);
            w[..n].copy_from_slice(&text[..n]);
            let got = swar_digits(u64::from_le_bytes(w));
            let len = w.iter().take_while(|b| b.is_ascii_digit()).count();
            let want = (1..8).contains(&len).then(|| {
                let s = std::str::from_utf8(&w[..len]).unwrap();
                (s.parse::<u64>().unwrap(), len)
            });
            assert_eq!(got, want, "{}", String::from_utf8_lossy(text));
        }
    }

    proptest::proptest! {
        /// Any 8 bytes: the same digits and value as a digit loop.
        #[test]
        fn swar_digits_on_any_bytes(w in proptest::array::uniform8(proptest::prelude::any::<u8>())) {
            let len = w.iter().take_while(|b| b.is_ascii_digit()).count();
            let want = (1..8).contains(&len).then(|| {
                (w[..len].iter().fold(0u64, |n, d| n * 10 + u64::from(d - b'0')), len)
            });
            proptest::prop_assert_eq!(swar_digits(u64::from_le_bytes(w)), want);
        }
    }

    #[test]
    fn overlong_line_is_refused() {
        let big = vec![b'1'; MAX_LINE + 10];
        let mut l = Block::new(&big[..]);
        let e = l.content_line().unwrap_err();
        assert_eq!(e.kind(), io::ErrorKind::InvalidData);
        assert!(e.to_string().contains("longer than 64 MiB"), "{e}");
    }
}
