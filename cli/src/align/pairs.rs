//! The PAIRS file of `bfg align-batch`: one `SOURCE_PATH TARGET_PATH` pair a
//! line.

/// One pair of a PAIRS file: the two paths exactly as written, and the
/// 1-based line they are on.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Pair {
    /// 1-based line number in the PAIRS file.
    pub line: usize,
    /// The source mesh, as written.
    pub source: String,
    /// The target mesh, as written.
    pub target: String,
}

/// Parses the text of a PAIRS file named `name` (for messages): one pair of
/// whitespace-separated paths a line; blank lines are skipped, and so is
/// everything from a word starting with `#` to the end of its line (so a
/// path may contain `#`, but not start with it, nor contain whitespace).
///
/// # Errors
/// Every malformed line (one path, or more than two), each as
/// `NAME:LINE: ...`, one a line.
pub fn parse_pairs(text: &str, name: &str) -> Result<Vec<Pair>, String> {
    let mut pairs = Vec::new();
    let mut errors = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let words: Vec<&str> = raw
            .split_whitespace()
            .take_while(|w| !w.starts_with('#'))
            .collect();
        match words[..] {
            [] => {}
            [source, target] => pairs.push(Pair {
                line: i + 1,
                source: source.to_string(),
                target: target.to_string(),
            }),
            _ => errors.push(format!(
                "{name}:{}: expected two paths, SOURCE TARGET, found {} word{}: {:?}",
                i + 1,
                words.len(),
                if words.len() == 1 { "" } else { "s" },
                raw.trim()
            )),
        }
    }
    if errors.is_empty() {
        Ok(pairs)
    } else {
        Err(errors.join("\n"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pairs_comments_and_blank_lines() {
        let text = "# header\n\na.off  b/c.ply\n\t./x#1.obj y.stl   # a note\n   \n#a b\n";
        let p = parse_pairs(text, "P").unwrap();
        assert_eq!(
            p,
            vec![
                Pair {
                    line: 3,
                    source: "a.off".into(),
                    target: "b/c.ply".into()
                },
                Pair {
                    line: 4,
                    source: "./x#1.obj".into(),
                    target: "y.stl".into()
                },
            ]
        );
        assert_eq!(parse_pairs("", "P").unwrap(), vec![]);
        // Windows line ends.
        assert_eq!(parse_pairs("a b\r\n", "P").unwrap()[0].target, "b");
    }

    #[test]
    fn malformed_lines_are_named() {
        let e = parse_pairs("a b\nonly\na b c # x\nd e\n", "list.txt").unwrap_err();
        assert_eq!(
            e,
            "list.txt:2: expected two paths, SOURCE TARGET, found 1 word: \"only\"\n\
             list.txt:3: expected two paths, SOURCE TARGET, found 3 words: \"a b c # x\""
        );
    }
}
