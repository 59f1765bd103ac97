//! Where things are in the XML text: a well-formedness pre-pass that records the byte span of every
//! element by its path, so that rule violations found later can name a line.

use std::collections::HashMap;

use quick_xml::events::Event;
use quick_xml::Reader;

/// The byte range of one element, from its `<` to just past its end tag.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Span {
    pub start: usize,
    pub end: usize,
}

/// Element spans by path below the root (e.g. `ModelVariables/ScalarVariable`; the root itself is ``),
/// in document order, plus a byte → line table.
#[derive(Debug, Default)]
pub(crate) struct Locator {
    line_starts: Vec<usize>,
    spans: HashMap<String, Vec<Span>>,
}

/// A well-formedness error at a byte offset.
#[derive(Debug)]
pub(crate) struct SyntaxError {
    pub offset: usize,
    pub message: String,
}

impl Locator {
    /// Scans `xml` once; fails on the first well-formedness error.
    pub fn scan(xml: &str) -> Result<Locator, SyntaxError> {
        let mut line_starts = vec![0];
        line_starts.extend(xml.match_indices('\n').map(|(i, _)| i + 1));
        let mut spans: HashMap<String, Vec<Span>> = HashMap::new();
        let mut reader = Reader::from_str(xml);
        reader.config_mut().check_end_names = true;
        // The open elements: (name, start offset).
        let mut open: Vec<(String, usize)> = Vec::new();
        let mut roots = 0usize;
        loop {
            let before = to_usize(reader.buffer_position());
            let event = reader.read_event().map_err(|e| SyntaxError {
                offset: to_usize(reader.error_position()),
                message: e.to_string(),
            })?;
            let after = to_usize(reader.buffer_position());
            match event {
                Event::Start(e) => {
                    if open.is_empty() {
                        roots += 1;
                    }
                    open.push((
                        String::from_utf8_lossy(e.local_name().as_ref()).into_owned(),
                        before,
                    ));
                }
                Event::Empty(e) => {
                    if open.is_empty() {
                        roots += 1;
                    }
                    let name = String::from_utf8_lossy(e.local_name().as_ref()).into_owned();
                    let path = path_of(&open, &name);
                    spans.entry(path).or_default().push(Span {
                        start: before,
                        end: after,
                    });
                }
                Event::End(_) => {
                    if let Some((name, start)) = open.pop() {
                        let path = path_of(&open, &name);
                        spans.entry(path).or_default().push(Span { start, end: after });
                    }
                }
                Event::Eof => break,
                _ => {}
            }
            if roots > 1 {
                return Err(SyntaxError {
                    offset: before,
                    message: "more than one root element".to_string(),
                });
            }
        }
        if let Some((name, start)) = open.last() {
            return Err(SyntaxError {
                offset: *start,
                message: format!("element <{name}> is never closed"),
            });
        }
        if roots == 0 {
            return Err(SyntaxError {
                offset: 0,
                message: "no root element".to_string(),
            });
        }
        Ok(Locator { line_starts, spans })
    }

    /// The 1-based line of a byte offset.
    pub fn line_of(&self, offset: usize) -> usize {
        match self.line_starts.binary_search(&offset) {
            Ok(i) => i + 1,
            Err(i) => i,
        }
    }

    /// The spans of all elements at `path` (below the root), in document order.
    pub fn spans(&self, path: &str) -> &[Span] {
        self.spans.get(path).map(Vec::as_slice).unwrap_or(&[])
    }

    /// The line of the `index`-th (0-based) element at `path`.
    pub fn line(&self, path: &str, index: usize) -> Option<usize> {
        self.spans(path).get(index).map(|s| self.line_of(s.start))
    }
}

fn path_of(open: &[(String, usize)], name: &str) -> String {
    // Skip the root element: paths are relative to it, and the root itself is "".
    if open.is_empty() {
        return String::new();
    }
    let mut path = String::new();
    for (parent, _) in open.iter().skip(1) {
        path.push_str(parent);
        path.push('/');
    }
    path.push_str(name);
    path
}

fn to_usize(position: u64) -> usize {
    usize::try_from(position).unwrap_or(usize::MAX)
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]
mod tests {
    use super::*;

    #[test]
    fn records_paths_and_lines() {
        let xml = "<?xml version=\"1.0\"?>\n<root a=\"1\">\n  <A>\n    <B/>\n    <B></B>\n  </A>\n</root>\n";
        let locator = Locator::scan(xml).unwrap();
        assert_eq!(locator.spans("A/B").len(), 2);
        assert_eq!(locator.line("A/B", 0), Some(4));
        assert_eq!(locator.line("A/B", 1), Some(5));
        assert_eq!(locator.line("A", 0), Some(3));
        assert_eq!(locator.line("", 0), Some(2));
        let b = locator.spans("A/B")[1];
        assert_eq!(&xml[b.start..b.end], "<B></B>");
    }

    #[test]
    fn reports_mismatched_end_tags_with_offset() {
        let xml = "<root>\n<A>\n</B>\n</root>";
        let err = Locator::scan(xml).unwrap_err();
        let locator = Locator {
            line_starts: vec![0, 7, 11, 16],
            ..Locator::default()
        };
        assert_eq!(locator.line_of(err.offset), 3, "{err:?}");
    }

    #[test]
    fn reports_unclosed_elements() {
        let err = Locator::scan("<root>\n<A>").unwrap_err();
        assert!(
            err.message.contains("<A>") || err.message.contains("root"),
            "{err:?}"
        );
    }
}
