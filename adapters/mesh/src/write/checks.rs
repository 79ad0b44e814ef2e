//! What every writer shares: its output buffer and the checks of its
//! arguments, reported as [`std::io::ErrorKind::InvalidInput`] before
//! anything is written.

use std::io::{self, BufWriter, Write};

/// An `InvalidInput` I/O error (mismatched arguments of a writer).
pub(crate) fn invalid_input(message: String) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidInput, message)
}

/// A writer's internal buffer (64 KiB): writers take `impl Write` that may be
/// unbuffered.
pub(crate) fn buffered<W: Write>(w: W) -> BufWriter<W> {
    BufWriter::with_capacity(1 << 16, w)
}

/// Checks that a label slice has one entry per element.
pub(crate) fn check_len(what: &str, labels: &[u32], expected: usize) -> io::Result<()> {
    if labels.len() == expected {
        Ok(())
    } else {
        Err(invalid_input(format!(
            "expected {expected} {what} labels (one per {what}), got {}",
            labels.len()
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn check_len_message() {
        let e = check_len("face", &[1, 2], 3).unwrap_err();
        assert_eq!(e.kind(), io::ErrorKind::InvalidInput);
        assert_eq!(
            e.to_string(),
            "expected 3 face labels (one per face), got 2"
        );
    }
}
