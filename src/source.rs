//! The configuration text and its TOML document, kept together so that every
//! error can point at the line it is about.
//!
//! Keys are named by dotted paths as the user writes them, with array indices
//! in brackets: `rotor.radius_m`, `initial.flap_deg[2]`,
//! `airfoil.files[0].path`, `maneuver.shaft_angle_deg.dip.down_s`.
//! [`ConfigSource`] maps such a path to the byte span of its value (or key,
//! or enclosing table header) and a byte offset back to the innermost path.

use std::ops::Range;

use toml_edit::{ImDocument, Item, Table, Value};

/// A configuration file's name, text and (when it parses) TOML document.
pub struct ConfigSource {
    /// Name shown in messages (the path as given on the command line).
    pub name: String,
    /// The file's text.
    pub text: String,
    doc: Option<ImDocument<String>>,
}

/// One segment of a dotted key path.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Segment<'a> {
    Key(&'a str),
    Index(usize),
}

/// Split `a.b[2].c` into segments; malformed indices end the path.
fn segments(path: &str) -> Vec<Segment<'_>> {
    let mut out = Vec::new();
    for part in path.split('.') {
        let (key, mut rest) = match part.find('[') {
            Some(i) => (&part[..i], &part[i..]),
            None => (part, ""),
        };
        if !key.is_empty() {
            out.push(Segment::Key(key));
        }
        while let Some(stripped) = rest.strip_prefix('[') {
            let Some(end) = stripped.find(']') else {
                return out;
            };
            let Ok(index) = stripped[..end].parse::<usize>() else {
                return out;
            };
            out.push(Segment::Index(index));
            rest = &stripped[end + 1..];
        }
    }
    out
}

/// A node of the parsed document, whatever container holds it.
#[derive(Clone, Copy)]
enum Node<'a> {
    Item(&'a Item),
    Value(&'a Value),
    Table(&'a Table),
}

impl<'a> Node<'a> {
    fn span(self) -> Option<Range<usize>> {
        match self {
            Node::Item(i) => i.span(),
            Node::Value(v) => v.span(),
            Node::Table(t) => t.span(),
        }
    }

    fn as_value(self) -> Option<&'a Value> {
        match self {
            Node::Item(Item::Value(v)) | Node::Value(v) => Some(v),
            _ => None,
        }
    }

    /// The child under `key`, with the span of the key itself.
    fn child_key(self, key: &str) -> Option<(Option<Range<usize>>, Node<'a>)> {
        let table = match self {
            Node::Table(t) | Node::Item(Item::Table(t)) => Some(t),
            _ => None,
        };
        if let Some(t) = table {
            return t
                .get_key_value(key)
                .map(|(k, item)| (k.span(), Node::Item(item)));
        }
        match self.as_value() {
            Some(Value::InlineTable(t)) => t
                .get_key_value(key)
                .map(|(k, item)| (k.span(), Node::Item(item))),
            _ => None,
        }
    }

    fn child_index(self, index: usize) -> Option<Node<'a>> {
        match self {
            Node::Item(Item::ArrayOfTables(a)) => a.get(index).map(Node::Table),
            _ => match self.as_value() {
                Some(Value::Array(a)) => a.get(index).map(Node::Value),
                _ => None,
            },
        }
    }

    /// Children with their path segment and key span.
    fn children(self) -> Vec<(String, Option<Range<usize>>, Node<'a>)> {
        let mut out = Vec::new();
        let table = match self {
            Node::Table(t) | Node::Item(Item::Table(t)) => Some(t),
            _ => None,
        };
        if let Some(t) = table {
            for (k, _) in t.iter() {
                if let Some((key, item)) = t.get_key_value(k) {
                    out.push((k.to_string(), key.span(), Node::Item(item)));
                }
            }
            return out;
        }
        if let Node::Item(Item::ArrayOfTables(a)) = self {
            for (i, t) in a.iter().enumerate() {
                out.push((format!("[{i}]"), None, Node::Table(t)));
            }
            return out;
        }
        match self.as_value() {
            Some(Value::InlineTable(t)) => {
                for (k, _) in t.iter() {
                    if let Some((key, item)) = t.get_key_value(k) {
                        out.push((k.to_string(), key.span(), Node::Item(item)));
                    }
                }
            }
            Some(Value::Array(a)) => {
                for (i, v) in a.iter().enumerate() {
                    out.push((format!("[{i}]"), None, Node::Value(v)));
                }
            }
            _ => {}
        }
        out
    }
}

fn contains(span: &Option<Range<usize>>, offset: usize) -> bool {
    span.as_ref()
        .is_some_and(|s| s.start <= offset && (offset < s.end || s.start == s.end))
}

fn join(prefix: &str, segment: &str) -> String {
    if prefix.is_empty() || segment.starts_with('[') {
        format!("{prefix}{segment}")
    } else {
        format!("{prefix}.{segment}")
    }
}

impl ConfigSource {
    /// Wrap a file's text; the TOML document is parsed here (a syntax error
    /// is returned with its span).
    pub fn new(name: impl Into<String>, text: String) -> (ConfigSource, Option<SyntaxError>) {
        let name = name.into();
        match ImDocument::parse(text.clone()) {
            Ok(doc) => (
                ConfigSource {
                    name,
                    text,
                    doc: Some(doc),
                },
                None,
            ),
            Err(e) => {
                let err = SyntaxError {
                    message: e.message().trim().to_string(),
                    span: e.span().unwrap_or(0..0),
                };
                (
                    ConfigSource {
                        name,
                        text,
                        doc: None,
                    },
                    Some(err),
                )
            }
        }
    }

    fn root(&self) -> Option<Node<'_>> {
        self.doc.as_ref().map(|d| Node::Table(d.as_table()))
    }

    fn node(&self, path: &str) -> Option<(Option<Range<usize>>, Node<'_>)> {
        let mut node = self.root()?;
        let mut key_span = None;
        for seg in segments(path) {
            match seg {
                Segment::Key(k) => {
                    let (ks, child) = node.child_key(k)?;
                    key_span = ks;
                    node = child;
                }
                Segment::Index(i) => {
                    node = node.child_index(i)?;
                }
            }
        }
        Some((key_span, node))
    }

    /// Whether the file itself sets `path`.
    pub fn has(&self, path: &str) -> bool {
        self.node(path).is_some()
    }

    /// Span of the value at `path` (for a `[table]`, its header line).
    pub fn value_span(&self, path: &str) -> Option<Range<usize>> {
        let (key_span, node) = self.node(path)?;
        match node {
            Node::Item(Item::Table(_)) | Node::Table(_) => {
                self.header_span(path).or(key_span).or_else(|| node.span())
            }
            _ => node.span().or(key_span),
        }
    }

    /// Span of the `[table]` header (first line of the table's span), or
    /// `None` for a table that is implicit or written inline.
    pub fn header_span(&self, path: &str) -> Option<Range<usize>> {
        let (_, node) = self.node(path)?;
        let span = match node {
            Node::Item(Item::Table(t)) | Node::Table(t) => t.span()?,
            _ => return node.span(),
        };
        let rest = self.text.get(span.start..)?;
        let line_end = rest.find('\n').map_or(self.text.len(), |i| span.start + i);
        Some(span.start..line_end)
    }

    /// Every array value of the document (not arrays of tables), by path,
    /// with its span, in document order.
    pub fn arrays(&self) -> Vec<(String, Option<Range<usize>>)> {
        fn walk(node: Node<'_>, prefix: &str, out: &mut Vec<(String, Option<Range<usize>>)>) {
            if let Some(Value::Array(a)) = node.as_value() {
                out.push((prefix.to_string(), a.span()));
            }
            for (segment, _, child) in node.children() {
                walk(child, &join(prefix, &segment), out);
            }
        }
        let mut out = Vec::new();
        if let Some(root) = self.root() {
            walk(root, "", &mut out);
        }
        out
    }

    /// The innermost key path whose key or value covers `offset`.
    pub fn path_at(&self, offset: usize) -> Option<String> {
        fn walk(node: Node<'_>, prefix: &str, offset: usize) -> Option<String> {
            for (seg, key_span, child) in node.children() {
                let path = join(prefix, &seg);
                if contains(&key_span, offset) {
                    return Some(path);
                }
                let span = child.span();
                if span.is_none() || contains(&span, offset) {
                    if let Some(inner) = walk(child, &path, offset) {
                        return Some(inner);
                    }
                    if span.is_some() {
                        return Some(path);
                    }
                }
            }
            None
        }
        walk(self.root()?, "", offset)
    }

    /// 1-based line and column of a byte offset.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        let offset = offset.min(self.text.len());
        let before = self.text.get(..offset).unwrap_or("");
        let line = before.matches('\n').count() + 1;
        let col = before
            .rsplit('\n')
            .next()
            .map_or(1, |l| l.chars().count() + 1);
        (line, col)
    }
}

/// A TOML syntax error with its span.
#[derive(Debug)]
pub struct SyntaxError {
    pub message: String,
    pub span: Range<usize>,
}

/// Byte span of 1-based line `line` of `text` (without its line end).
pub fn line_span(text: &str, line: usize) -> std::ops::Range<usize> {
    let mut start = 0;
    for (i, l) in text.split_inclusive('\n').enumerate() {
        if i + 1 == line {
            let trimmed = l.trim_end_matches(['\n', '\r']);
            return start..start + trimmed.len();
        }
        start += l.len();
    }
    text.len()..text.len()
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "preset = \"x\"\n[rotor]\nradius_m = 3.0 # c\n\
                        [initial]\nflap_deg = [1, 2, 3]\n\
                        [maneuver]\nshaft_angle_deg = { dip = { base = 4, depth = 4 } }\n\
                        [airfoil]\nfiles = [{ path = \"a.csv\", re = 1e5 }]\n";

    fn src() -> ConfigSource {
        let (s, e) = ConfigSource::new("t.toml", TEXT.to_string());
        assert!(e.is_none());
        s
    }

    fn text_at(r: Range<usize>) -> &'static str {
        &TEXT[r]
    }

    #[test]
    fn value_spans_by_path() {
        let s = src();
        let at = |p: &str| text_at(s.value_span(p).unwrap()).to_string();
        assert_eq!(at("preset"), "\"x\"");
        assert_eq!(at("rotor.radius_m"), "3.0");
        assert_eq!(at("rotor"), "[rotor]");
        assert_eq!(at("initial.flap_deg[2]"), "3");
        assert_eq!(at("maneuver.shaft_angle_deg.dip.depth"), "4");
        assert_eq!(at("airfoil.files[0].path"), "\"a.csv\"");
        assert!(s.value_span("rotor.chord_m").is_none());
        assert!(s.value_span("initial.flap_deg[3]").is_none());
        assert!(s.has("rotor.radius_m") && !s.has("numerics"));
    }

    #[test]
    fn path_at_offsets() {
        let s = src();
        for p in [
            "rotor.radius_m",
            "initial.flap_deg[1]",
            "maneuver.shaft_angle_deg.dip.base",
            "airfoil.files[0].re",
            "preset",
        ] {
            let span = s.value_span(p).unwrap();
            assert_eq!(s.path_at(span.start).as_deref(), Some(p));
        }
        assert_eq!(s.line_col(TEXT.find("radius_m").unwrap()), (3, 1));
    }

    #[test]
    fn syntax_error_has_span() {
        let (_, e) = ConfigSource::new("t.toml", "[rotor\n".to_string());
        let e = e.unwrap();
        assert!(e.span.start <= 7);
    }
}
