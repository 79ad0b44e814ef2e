//! Per-face segment files (`.seg`): one segment id per face per line, the
//! format of the Princeton segmentation benchmark (`seg/N/N_k.seg`).

use std::io::{self, BufRead, Write};

use crate::{Location, MeshError, MeshErrorKind as Kind};

/// Longest accepted line, newline excluded (a segment id needs at most 10
/// digits; this bounds memory on a file that is not a `.seg` file at all).
const MAX_LINE: usize = 4096;

/// Writes one label per line, in face order, as decimal integers (`u32::MAX`,
/// unlabelled, is written as `4294967295`, which [`read_seg`] reads back).
/// Cost O(F).
///
/// # Errors
/// Any I/O error of `w`.
///
/// ```
/// let mut out = Vec::new();
/// bfg_mesh::write::write_seg(&mut out, &[0, 0, 3]).unwrap();
/// assert_eq!(out, b"0\n0\n3\n");
/// ```
pub fn write_seg(mut w: impl Write, face_labels: &[u32]) -> io::Result<()> {
    // Hand-rolled decimal formatting into 64 KiB chunks: about 4x faster
    // than `writeln!` per label.
    const CHUNK: usize = 1 << 16;
    let mut buf = Vec::with_capacity(CHUNK + 11);
    for &l in face_labels {
        let mut digits = [0u8; 11];
        let mut i = 10;
        digits[10] = b'\n';
        let mut v = l;
        loop {
            i -= 1;
            digits[i] = b'0' + (v % 10) as u8;
            v /= 10;
            if v == 0 {
                break;
            }
        }
        buf.extend_from_slice(&digits[i..]);
        if buf.len() >= CHUNK {
            w.write_all(&buf)?;
            buf.clear();
        }
    }
    w.write_all(&buf)?;
    w.flush()
}

/// Reads a `.seg` file: one non-negative integer segment id per line, face
/// by face. Surrounding spaces, tabs and `\r` are allowed, and blank lines
/// are skipped. With `expected_faces`, the file must hold exactly that many
/// ids; reading stops at the first id too many.
///
/// Cost O(file size); memory O(F), never more than the ids actually read.
///
/// # Errors
/// A [`MeshError`] at the 1-based line for: a line that is not a single
/// integer (`1.5`, `a`: [`Kind::InvalidNumber`]; `1 2`:
/// [`Kind::CountMismatch`]; non-UTF-8 bytes), a negative id, an id above
/// `u32::MAX` or a line longer than 4096 bytes ([`Kind::TooLarge`]), more ids
/// than `expected_faces` ([`Kind::CountMismatch`]), and read errors
/// ([`Kind::Io`]). Too few ids is a [`Kind::CountMismatch`] without a
/// location. The error has no path: add it with [`MeshError::with_path`].
///
/// ```
/// use bfg_mesh::{write::read_seg, MeshErrorKind};
/// let labels = read_seg(&b"0\n2\r\n1\n"[..], Some(3)).unwrap();
/// assert_eq!(labels, vec![0, 2, 1]);
/// let err = read_seg(&b"0\n-2\n"[..], None).unwrap_err().with_path("a.seg");
/// assert_eq!(err.kind(), MeshErrorKind::InvalidNumber);
/// assert_eq!(err.to_string(), "a.seg:line 2: expected a non-negative segment id, found `-2`");
/// ```
pub fn read_seg(mut r: impl BufRead, expected_faces: Option<usize>) -> Result<Vec<u32>, MeshError> {
    let mut st = SegReader {
        labels: Vec::with_capacity(expected_faces.unwrap_or(0).min(1 << 16)),
        expected: expected_faces,
        line: 0,
    };
    // Lines are parsed in place in the reader's buffer; only a line split
    // across two buffer fills is copied into `carry`.
    let mut carry = Vec::new();
    loop {
        let chunk = match r.fill_buf() {
            Ok(c) => c,
            Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
            Err(e) => {
                return Err(crate::read::assemble::read_error(
                    Location::Line(st.line + 1),
                    e,
                ))
            }
        };
        if chunk.is_empty() {
            break;
        }
        let mut rest = chunk;
        while let Some(pos) = rest.iter().position(|&b| b == b'\n') {
            if carry.is_empty() {
                st.line(&rest[..pos])?;
            } else {
                carry.extend_from_slice(&rest[..pos]);
                st.line(&carry)?;
                carry.clear();
            }
            rest = &rest[pos + 1..];
        }
        carry.extend_from_slice(rest);
        if carry.len() > MAX_LINE {
            st.line += 1;
            return Err(st.error(too_long()));
        }
        let n = chunk.len();
        r.consume(n);
    }
    if !carry.is_empty() {
        st.line(&carry)?;
    }
    if let Some(n) = expected_faces {
        if st.labels.len() != n {
            return Err(MeshError::new(
                Kind::CountMismatch,
                None,
                format!(
                    "expected {n} segment ids (one per face of the mesh), found {} in {} lines",
                    st.labels.len(),
                    st.line
                ),
            ));
        }
    }
    Ok(st.labels)
}

/// The state of [`read_seg`].
struct SegReader {
    labels: Vec<u32>,
    expected: Option<usize>,
    /// Lines read so far (the 1-based number of the last one).
    line: usize,
}

impl SegReader {
    fn error(&self, (kind, message): (Kind, String)) -> MeshError {
        MeshError::new(kind, Some(Location::Line(self.line)), message)
    }

    /// One line, without its `\n`.
    fn line(&mut self, bytes: &[u8]) -> Result<(), MeshError> {
        self.line += 1;
        if bytes.len() > MAX_LINE {
            return Err(self.error(too_long()));
        }
        let t = bytes.trim_ascii();
        if t.is_empty() {
            return Ok(());
        }
        // Fast path: up to 9 digits cannot overflow a u32.
        let id = if t.len() <= 9 && t.iter().all(u8::is_ascii_digit) {
            t.iter().fold(0u32, |a, &b| a * 10 + u32::from(b - b'0'))
        } else {
            let Ok(text) = std::str::from_utf8(t) else {
                return Err(self.error((
                    Kind::InvalidNumber,
                    "expected an integer segment id, found non-UTF-8 bytes".into(),
                )));
            };
            parse_id(text).map_err(|m| self.error(m))?
        };
        if let Some(n) = self.expected {
            if self.labels.len() == n {
                return Err(self.error((
                    Kind::CountMismatch,
                    format!("expected {n} segment ids (one per face of the mesh), found more"),
                )));
            }
        }
        self.labels.push(id);
        Ok(())
    }
}

fn too_long() -> (Kind, String) {
    (
        Kind::TooLarge,
        format!("line longer than {MAX_LINE} bytes; expected one segment id per line"),
    )
}

/// One trimmed, non-empty token as a segment id; the error's kind and
/// message.
fn parse_id(text: &str) -> Result<u32, (Kind, String)> {
    if let Ok(id) = text.parse::<u32>() {
        return Ok(id);
    }
    let digits = text.strip_prefix(['-', '+']).unwrap_or(text);
    let all_digits = !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit());
    Err(if all_digits && text.starts_with('-') {
        if digits.bytes().all(|b| b == b'0') {
            // "-0" is zero
            return Ok(0);
        }
        (
            Kind::InvalidNumber,
            format!("expected a non-negative segment id, found `{text}`"),
        )
    } else if all_digits {
        (
            Kind::TooLarge,
            format!("segment id `{text}` is too large (at most {})", u32::MAX),
        )
    } else if text.split_whitespace().nth(1).is_some() {
        (
            Kind::CountMismatch,
            format!(
                "expected one segment id per line, found `{}`",
                shorten(text)
            ),
        )
    } else {
        (
            Kind::InvalidNumber,
            format!("expected an integer segment id, found `{}`", shorten(text)),
        )
    })
}

/// At most 40 characters of `s`, for messages.
fn shorten(s: &str) -> String {
    match s.char_indices().nth(40) {
        Some((i, _)) => format!("{}…", &s[..i]),
        None => s.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(text: &[u8], expected: Option<usize>) -> Result<Vec<u32>, MeshError> {
        read_seg(text, expected)
    }

    fn err(text: &[u8], expected: Option<usize>) -> (Option<Location>, String) {
        let e = read(text, expected).unwrap_err();
        assert_eq!(e.path(), None);
        (e.location(), e.message().to_string())
    }

    fn kind(text: &[u8], expected: Option<usize>) -> Kind {
        read(text, expected).unwrap_err().kind()
    }

    #[test]
    fn error_kinds() {
        assert_eq!(kind(b"1.5\n", None), Kind::InvalidNumber);
        assert_eq!(kind(b"-4\n", None), Kind::InvalidNumber);
        assert_eq!(kind(b"\xff\n", None), Kind::InvalidNumber);
        assert_eq!(kind(b"1 2\n", None), Kind::CountMismatch);
        assert_eq!(kind(b"4294967296\n", None), Kind::TooLarge);
        assert_eq!(kind(&[b'7'; 5000], None), Kind::TooLarge);
        assert_eq!(kind(b"0\n1\n", Some(1)), Kind::CountMismatch);
        assert_eq!(kind(b"0\n", Some(2)), Kind::CountMismatch);
    }

    #[test]
    fn round_trip() {
        let labels = vec![0, 5, 5, 1, u32::MAX, 17];
        let mut out = Vec::new();
        write_seg(&mut out, &labels).unwrap();
        assert_eq!(out, b"0\n5\n5\n1\n4294967295\n17\n");
        assert_eq!(read(&out, Some(6)).unwrap(), labels);
        assert_eq!(read(&out, None).unwrap(), labels);
    }

    #[test]
    fn write_matches_display_across_chunks() {
        // > 64 KiB of output, with every digit count from 1 to 10.
        let labels: Vec<u32> = (0..30_000u32)
            .map(|i| i.wrapping_mul(2_654_435_761) >> (i % 32))
            .chain([0, 9, 10, 999_999_999, 1_000_000_000, u32::MAX])
            .collect();
        let mut out = Vec::new();
        write_seg(&mut out, &labels).unwrap();
        let expected: String = labels.iter().map(|l| format!("{l}\n")).collect();
        assert!(expected.len() > 1 << 16);
        assert_eq!(String::from_utf8(out).unwrap(), expected);
    }

    #[test]
    fn lines_split_across_buffer_fills() {
        // A 4-byte BufReader splits most ids across two fills.
        let text = b"12345\n678\n\n  90\r\n4294967295";
        let r = io::BufReader::with_capacity(4, &text[..]);
        let got = read_seg(r, Some(4)).unwrap();
        assert_eq!(got, vec![12345, 678, 90, u32::MAX]);
        let r = io::BufReader::with_capacity(3, &b"1\n2\nx7\n"[..]);
        let e = read_seg(r, None).unwrap_err();
        assert_eq!(e.location(), Some(Location::Line(3)));
    }

    #[test]
    fn lenient_whitespace() {
        let text = b"  3\t\r\n\n4\r\n   \n5";
        assert_eq!(read(text, Some(3)).unwrap(), vec![3, 4, 5]);
        assert_eq!(read(b"", None).unwrap(), Vec::<u32>::new());
        assert_eq!(read(b"-0\n+2\n", None).unwrap(), vec![0, 2]);
    }

    #[test]
    fn bad_tokens() {
        assert_eq!(
            err(b"1\n2\n1.5\n", None),
            (
                Some(Location::Line(3)),
                "expected an integer segment id, found `1.5`".into()
            )
        );
        assert_eq!(
            err(b"1\n\n-4\n", None),
            (
                Some(Location::Line(3)),
                "expected a non-negative segment id, found `-4`".into()
            )
        );
        assert_eq!(
            err(b"1 2\n", None),
            (
                Some(Location::Line(1)),
                "expected one segment id per line, found `1 2`".into()
            )
        );
        assert_eq!(
            err(b"4294967296\n", None),
            (
                Some(Location::Line(1)),
                "segment id `4294967296` is too large (at most 4294967295)".into()
            )
        );
        assert_eq!(
            err(b"0\n\xff\xfe\n", None),
            (
                Some(Location::Line(2)),
                "expected an integer segment id, found non-UTF-8 bytes".into()
            )
        );
        let long = vec![b'7'; 5000];
        assert_eq!(err(&long, None).0, Some(Location::Line(1)));
        let (_, m) = err(&[b'x'; 100], None);
        let x40 = "x".repeat(40);
        assert_eq!(m, format!("expected an integer segment id, found `{x40}…`"));
    }

    #[test]
    fn count_mismatch() {
        assert_eq!(
            err(b"0\n1\n2\n", Some(2)),
            (
                Some(Location::Line(3)),
                "expected 2 segment ids (one per face of the mesh), found more".into()
            )
        );
        assert_eq!(
            err(b"0\n1\n\n", Some(4)),
            (
                None,
                "expected 4 segment ids (one per face of the mesh), found 2 in 3 lines".into()
            )
        );
        let e = read(b"0\n", Some(2)).unwrap_err().with_path("m.seg");
        assert_eq!(
            e.to_string(),
            "m.seg: expected 2 segment ids (one per face of the mesh), found 1 in 1 lines"
        );
    }

    #[test]
    fn huge_expected_count_does_not_allocate_up_front() {
        // Would abort with capacity overflow / OOM if trusted.
        assert!(read(b"1\n", Some(usize::MAX)).is_err());
    }

    use std::io::Read;

    /// A reader that fails after the first line.
    struct Failing(bool);
    impl Read for Failing {
        fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
            if self.0 {
                Err(io::Error::other("disk on fire"))
            } else {
                self.0 = true;
                buf[..2].copy_from_slice(b"1\n");
                Ok(2)
            }
        }
    }

    #[test]
    fn read_error_has_line_and_source() {
        let r = io::BufReader::new(Failing(false));
        let e = read_seg(r, None).unwrap_err().with_path("x.seg");
        assert_eq!(e.location(), Some(Location::Line(2)));
        assert_eq!(e.kind(), Kind::Io);
        assert!(std::error::Error::source(&e).is_some());
        assert_eq!(e.to_string(), "x.seg:line 2: read error: disk on fire");
    }
}
