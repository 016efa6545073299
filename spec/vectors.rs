//! The vector file of SPEC §5, and the output lines that `raytri golden` and
//! `raytri sim` print for it.
//!
//! Input: one case per line, 15 words of exactly 8 hex digits (the load order
//! of SPEC §3: `O.x O.y O.z D.x D.y D.z V0.x … V2.z`) separated by spaces or
//! tabs; `#` starts a comment anywhere on a line; blank lines are skipped;
//! `\r\n` line ends are accepted.
//!
//! ```text
//! # O                          D                          V0 …
//! 00000000 00000000 bf800000 00000000 00000000 3f800000 …
//! ```
//!
//! Output: one line per case, `<collision 0|1> <data_o as 8 hex digits>
//! <latency in cycles>`, in input order.
//!
//! The parsers read the whole input before returning, so a caller that
//! prints results only after a successful parse never prints results for
//! the lines before a malformed one as if the file were fine. They never
//! panic, whatever the bytes.

use std::fmt;
use std::io::{self, Write};

use crate::{Request, WORDS};

/// A malformed line: its 1-based number and what is wrong with it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseError {
    /// 1-based line number.
    pub line: usize,
    /// What is wrong.
    pub kind: ErrorKind,
}

/// What is wrong with a line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ErrorKind {
    /// The line is not valid UTF-8.
    NotUtf8,
    /// A case line without exactly 15 words.
    WordCount { found: usize },
    /// A word that is not exactly 8 characters long. `word` is 1-based.
    WordLength { word: usize, text: String, len: usize },
    /// A word of 8 characters with a character that is not a hex digit.
    BadHexDigit { word: usize, text: String, digit: char },
    /// An output line without exactly 3 fields.
    FieldCount { found: usize },
    /// An output line whose collision field is not `0` or `1`.
    BadCollision { text: String },
    /// An output line whose latency field is not a decimal `u32`.
    BadLatency { text: String },
}

/// Shorten a word for an error message (a malformed "word" may be a whole
/// line of garbage).
fn shown(text: &str) -> String {
    const MAX: usize = 24;
    if text.chars().count() <= MAX {
        text.to_string()
    } else {
        let mut s: String = text.chars().take(MAX).collect();
        s.push('…');
        s
    }
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let line = self.line;
        match &self.kind {
            ErrorKind::NotUtf8 => write!(f, "line {line}: not valid UTF-8"),
            ErrorKind::WordCount { found } => write!(
                f,
                "line {line}: expected {WORDS} words (O.x O.y O.z D.x D.y D.z V0.x … V2.z), found {found}"
            ),
            ErrorKind::WordLength { word, text, len } => write!(
                f,
                "line {line}, word {word} \"{}\": expected exactly 8 hex digits, found {len} characters{}",
                shown(text),
                if text.starts_with("0x") || text.starts_with("0X") {
                    " (write the digits without 0x)"
                } else {
                    ""
                }
            ),
            ErrorKind::BadHexDigit { word, text, digit } => write!(
                f,
                "line {line}, word {word} \"{}\": {digit:?} is not a hex digit",
                shown(text)
            ),
            ErrorKind::FieldCount { found } => write!(
                f,
                "line {line}: expected 3 fields (<collision 0|1> <data_o as 8 hex digits> <latency>), found {found}"
            ),
            ErrorKind::BadCollision { text } => {
                write!(f, "line {line}: collision \"{}\" is not 0 or 1", shown(text))
            }
            ErrorKind::BadLatency { text } => {
                write!(f, "line {line}: latency \"{}\" is not a number of cycles", shown(text))
            }
        }
    }
}

impl std::error::Error for ParseError {}

/// The content of each line that is not blank once its comment is removed:
/// `(1-based line number, words)`. Fails on the first line that is not UTF-8.
fn content_lines(bytes: &[u8]) -> impl Iterator<Item = Result<(usize, Vec<&str>), ParseError>> {
    bytes.split(|&b| b == b'\n').enumerate().filter_map(|(i, raw)| {
        let line = i + 1;
        let text = match std::str::from_utf8(raw) {
            Ok(t) => t,
            Err(_) => {
                return Some(Err(ParseError {
                    line,
                    kind: ErrorKind::NotUtf8,
                }))
            }
        };
        let text = match text.find('#') {
            Some(k) => &text[..k],
            None => text,
        };
        let words: Vec<&str> = text.split_ascii_whitespace().collect();
        if words.is_empty() {
            None
        } else {
            Some(Ok((line, words)))
        }
    })
}

/// One word of exactly 8 hex digits. `word` is its 1-based position.
fn hex_word(line: usize, word: usize, text: &str) -> Result<u32, ParseError> {
    let len = text.chars().count();
    if len != 8 {
        return Err(ParseError {
            line,
            kind: ErrorKind::WordLength {
                word,
                text: text.to_string(),
                len,
            },
        });
    }
    let mut value = 0u32;
    for c in text.chars() {
        let d = c.to_digit(16).ok_or_else(|| ParseError {
            line,
            kind: ErrorKind::BadHexDigit {
                word,
                text: text.to_string(),
                digit: c,
            },
        })?;
        value = (value << 4) | d;
    }
    Ok(value)
}

/// Parse a whole vector file. Returns every case, or the first malformed line.
pub fn parse(bytes: &[u8]) -> Result<Vec<Request>, ParseError> {
    let mut cases = Vec::new();
    for item in content_lines(bytes) {
        let (line, words) = item?;
        if words.len() != WORDS {
            return Err(ParseError {
                line,
                kind: ErrorKind::WordCount { found: words.len() },
            });
        }
        let mut case = [0u32; WORDS];
        for (k, w) in words.iter().enumerate() {
            case[k] = hex_word(line, k + 1, w)?;
        }
        cases.push(case);
    }
    Ok(cases)
}

/// One case as a vector-file line (no line end).
pub fn format_case(case: &Request) -> String {
    let words: Vec<String> = case.iter().map(|w| format!("{w:08x}")).collect();
    words.join(" ")
}

/// Write a vector file: an optional header comment (each of its lines gets a
/// `# `), then one line per case, each with an optional trailing comment.
pub fn write_cases<'a, W: Write>(
    out: &mut W,
    header: &str,
    cases: impl IntoIterator<Item = (&'a Request, Option<&'a str>)>,
) -> io::Result<()> {
    for h in header.lines() {
        writeln!(out, "# {h}")?;
    }
    for (case, comment) in cases {
        match comment {
            // A line end inside a comment would start a malformed line.
            Some(c) => writeln!(out, "{}  # {}", format_case(case), c.replace(['\n', '\r'], " "))?,
            None => writeln!(out, "{}", format_case(case))?,
        }
    }
    Ok(())
}

/// One output line: `<collision 0|1> <data_o as 8 hex digits> <latency in cycles>`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OutputLine {
    pub collision: bool,
    pub data_o: u32,
    pub latency: u32,
}

impl fmt::Display for OutputLine {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} {:08x} {}", u8::from(self.collision), self.data_o, self.latency)
    }
}

/// Parse the output of `raytri golden` / `raytri sim` (same comment and
/// blank-line rules as the vector file), e.g. to compare two runs.
pub fn parse_outputs(bytes: &[u8]) -> Result<Vec<OutputLine>, ParseError> {
    let mut lines = Vec::new();
    for item in content_lines(bytes) {
        let (line, fields) = item?;
        if fields.len() != 3 {
            return Err(ParseError {
                line,
                kind: ErrorKind::FieldCount { found: fields.len() },
            });
        }
        let collision = match fields[0] {
            "0" => false,
            "1" => true,
            other => {
                return Err(ParseError {
                    line,
                    kind: ErrorKind::BadCollision {
                        text: other.to_string(),
                    },
                })
            }
        };
        let data_o = hex_word(line, 2, fields[1])?;
        let latency = fields[2]
            .parse::<u32>()
            .ok()
            .filter(|_| fields[2].bytes().all(|b| b.is_ascii_digit()))
            .ok_or_else(|| ParseError {
                line,
                kind: ErrorKind::BadLatency {
                    text: fields[2].to_string(),
                },
            })?;
        lines.push(OutputLine {
            collision,
            data_o,
            latency,
        });
    }
    Ok(lines)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use proptest::test_runner::FileFailurePersistence;

    const LINE: &str = "00000000 00000001 0000000a 0000000F 7f800000 7FC00000 80000000 ffffffff \
                        3f800000 bf800000 00000002 00000003 00000004 00000005 12345678";

    fn expected_line_words() -> Request {
        [
            0,
            1,
            0xa,
            0xf,
            0x7f80_0000,
            0x7fc0_0000,
            0x8000_0000,
            0xffff_ffff,
            0x3f80_0000,
            0xbf80_0000,
            2,
            3,
            4,
            5,
            0x1234_5678,
        ]
    }

    fn err(text: &str) -> ParseError {
        parse(text.as_bytes()).expect_err("should be rejected")
    }

    #[test]
    fn parses_words_comments_blank_lines_and_crlf() {
        let text = format!("# header\n\n   \n{LINE}   # trailing comment\r\n\t{LINE}\r\n#{LINE}\n");
        let cases = parse(text.as_bytes()).unwrap();
        assert_eq!(cases, vec![expected_line_words(), expected_line_words()]);
    }

    #[test]
    fn empty_input_has_no_cases() {
        assert_eq!(parse(b"").unwrap(), Vec::<Request>::new());
        assert_eq!(parse(b"# only a comment\n\n").unwrap(), Vec::<Request>::new());
    }

    #[test]
    fn too_few_and_too_many_words() {
        let short: Vec<&str> = LINE.split(' ').take(14).collect();
        let e = err(&format!("{LINE}\n\n{}\n", short.join(" ")));
        assert_eq!(
            e,
            ParseError {
                line: 3,
                kind: ErrorKind::WordCount { found: 14 }
            }
        );
        assert!(e.to_string().starts_with("line 3: expected 15 words"), "{e}");
        let e = err(&format!("{LINE} 00000000\n"));
        assert_eq!(
            e,
            ParseError {
                line: 1,
                kind: ErrorKind::WordCount { found: 16 }
            }
        );
    }

    #[test]
    fn a_comment_can_cut_a_line_short() {
        let (head, tail) = LINE.split_at(LINE.find(" 12345678").unwrap());
        let e = err(&format!("{head} #{tail}\n"));
        assert_eq!(e.kind, ErrorKind::WordCount { found: 14 });
    }

    #[test]
    fn wrong_word_length() {
        let e = err(&LINE.replacen("0000000a", "a", 1));
        assert_eq!(
            e,
            ParseError {
                line: 1,
                kind: ErrorKind::WordLength {
                    word: 3,
                    text: "a".into(),
                    len: 1
                }
            }
        );
        assert!(e.to_string().contains("word 3"), "{e}");
        let e = err(&LINE.replacen("12345678", "0x12345678", 1));
        assert_eq!(
            e.kind,
            ErrorKind::WordLength {
                word: 15,
                text: "0x12345678".into(),
                len: 10
            }
        );
        assert!(e.to_string().contains("without 0x"), "{e}");
        // Length counts characters, not bytes.
        let e = err(&LINE.replacen("12345678", "1234567é", 1));
        assert_eq!(
            e.kind,
            ErrorKind::BadHexDigit {
                word: 15,
                text: "1234567é".into(),
                digit: 'é'
            }
        );
    }

    #[test]
    fn bad_hex_digit() {
        let e = err(&format!("{LINE}\n{}", LINE.replacen("00000002", "0000g002", 1)));
        assert_eq!(
            e,
            ParseError {
                line: 2,
                kind: ErrorKind::BadHexDigit {
                    word: 11,
                    text: "0000g002".into(),
                    digit: 'g'
                }
            }
        );
        assert_eq!(e.to_string(), "line 2, word 11 \"0000g002\": 'g' is not a hex digit");
        // A sign is not a digit.
        assert!(matches!(
            err(&LINE.replacen("00000003", "+0000003", 1)).kind,
            ErrorKind::BadHexDigit { digit: '+', .. }
        ));
    }

    #[test]
    fn not_utf8() {
        let mut bytes = format!("{LINE}\n").into_bytes();
        bytes.extend_from_slice(b"\xff\xfe\n");
        assert_eq!(
            parse(&bytes),
            Err(ParseError {
                line: 2,
                kind: ErrorKind::NotUtf8
            })
        );
    }

    #[test]
    fn the_first_malformed_line_is_reported() {
        let e = err(&format!("{LINE}\nzz\n{LINE} 1\n"));
        assert_eq!(e.line, 2);
    }

    #[test]
    fn long_garbage_is_shortened_in_the_message() {
        let garbage = "x".repeat(1000);
        let e = err(&format!(
            "{} {garbage}",
            LINE.split(' ').take(14).collect::<Vec<_>>().join(" ")
        ));
        assert!(e.to_string().len() < 200, "{e}");
    }

    #[test]
    fn writer_output_parses_back() {
        let a = expected_line_words();
        let mut b = a;
        b.reverse();
        let mut out = Vec::new();
        write_cases(
            &mut out,
            "two cases\nsecond header line",
            [(&a, Some("first\nwith a line end")), (&b, None)],
        )
        .unwrap();
        let text = String::from_utf8(out).unwrap();
        assert!(text.starts_with("# two cases\n# second header line\n"), "{text}");
        assert_eq!(parse(text.as_bytes()).unwrap(), vec![a, b]);
    }

    #[test]
    fn output_lines_format_and_parse() {
        let l = OutputLine {
            collision: true,
            data_o: 0x3e4c_cccd,
            latency: 796,
        };
        assert_eq!(l.to_string(), "1 3e4ccccd 796");
        let m = OutputLine {
            collision: false,
            data_o: 0x7f80_0000,
            latency: 0,
        };
        let text = format!("# out\n{l}\r\n{m}\n");
        assert_eq!(parse_outputs(text.as_bytes()).unwrap(), vec![l, m]);
        assert_eq!(
            parse_outputs(b"2 00000000 1").unwrap_err().kind,
            ErrorKind::BadCollision { text: "2".into() }
        );
        assert_eq!(
            parse_outputs(b"1 00000000").unwrap_err().kind,
            ErrorKind::FieldCount { found: 2 }
        );
        assert_eq!(
            parse_outputs(b"1 00000000 -1").unwrap_err().kind,
            ErrorKind::BadLatency { text: "-1".into() }
        );
        assert_eq!(
            parse_outputs(b"1 00000000 +1").unwrap_err().kind,
            ErrorKind::BadLatency { text: "+1".into() }
        );
        assert!(matches!(
            parse_outputs(b"1 0000000 1").unwrap_err().kind,
            ErrorKind::WordLength { word: 2, .. }
        ));
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 2000, failure_persistence: Some(Box::new(FileFailurePersistence::Direct(concat!(env!("CARGO_MANIFEST_DIR"), "/../testbench/proptest-regressions/vectors.txt")))), ..ProptestConfig::default() })]

        #[test]
        fn never_panics_on_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
            let r = parse(&bytes);
            if let Err(e) = &r { let _ = e.to_string(); }
            let _ = parse_outputs(&bytes);
        }

        #[test]
        fn never_panics_on_strings(text in "\\PC*") {
            let _ = parse(text.as_bytes()).map_err(|e| e.to_string());
            let _ = parse_outputs(text.as_bytes()).map_err(|e| e.to_string());
        }

        /// Near-valid files: real lines with single-character damage.
        #[test]
        fn damaged_lines_are_rejected_or_parsed_never_panic(
            cases in proptest::collection::vec(proptest::array::uniform15(any::<u32>()), 1..5),
            pos in any::<prop::sample::Index>(),
            ch in proptest::char::any(),
        ) {
            let mut text = String::new();
            for c in &cases { text.push_str(&format_case(c)); text.push('\n'); }
            // Round trip first.
            prop_assert_eq!(&parse(text.as_bytes()).unwrap(), &cases);
            let mut chars: Vec<char> = text.chars().collect();
            let i = pos.index(chars.len());
            chars[i] = ch;
            let damaged: String = chars.into_iter().collect();
            match parse(damaged.as_bytes()) {
                Ok(parsed) => {
                    // Only harmless damage parses: a hex digit for a hex digit, whitespace
                    // for whitespace, or a comment that hides a whole line.
                    prop_assert!(parsed.len() <= cases.len() && parsed.len() + 1 >= cases.len());
                }
                Err(e) => {
                    let line = damaged[..damaged.char_indices().nth(i).unwrap().0].matches('\n').count() + 1;
                    // A line end put in splits the damaged line: the error is in either half.
                    prop_assert!(
                        e.line == line || (ch == '\n' && e.line == line + 1),
                        "error at line {} for damage at line {}", e.line, line
                    );
                }
            }
        }
    }
}
