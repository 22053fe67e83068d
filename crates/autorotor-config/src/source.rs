//! The configuration text and its TOML document, kept together so that every
//! error can point at the line it is about.
//!
//! Keys are named by dotted paths as the user writes them, with array indices
//! in brackets: `rotor.radius_m`, `initial.flap_deg[2]`,
//! `airfoil.files[0].path`, `maneuver.shaft_angle_deg.dip.down_s`.
//! [`ConfigSource`] maps such a path to the byte span of its value (or key,
//! or enclosing table header) and a byte offset back to the innermost path.
//!
//! A source may carry overrides ([`ConfigSource::with_overrides`]): values
//! set on top of the file (a sweep's grid point, the Python package's
//! `overrides=`), each shown as `key = value`. A key an override sets is
//! given ([`ConfigSource::has`]) and is located at its override
//! ([`ConfigSource::spot`]), never at the file's value it replaces.

use std::ops::Range;
use std::sync::Arc;

use toml_edit::{ImDocument, Item, Table, Value};

/// A configuration file's name, text and (when it parses) TOML document,
/// with the overrides set on top of it.
#[derive(Clone)]
pub struct ConfigSource {
    /// Name shown in messages (the path as given on the command line).
    pub name: String,
    /// The file's text and document, shared by every copy with overrides.
    file: Arc<File>,
    /// What the overrides set, in order (empty without overrides).
    overrides: Arc<Overrides>,
}

/// The text of a configuration and its parsed document.
struct File {
    text: String,
    doc: Option<ImDocument<String>>,
}

/// The overrides of a source, as messages show them.
#[derive(Default)]
struct Overrides {
    /// Who set them, naming the snippet (`--param/--values`, `overrides`).
    by: String,
    /// Each override's key path.
    paths: Vec<String>,
    /// One `key = value` line per override.
    text: String,
    /// The span of each override's value in `text`.
    values: Vec<Range<usize>>,
}

/// Where a message points: a span of the file's text (zero length for
/// "here"), or an override.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Spot {
    /// Bytes of the file's text.
    File(Range<usize>),
    /// The override with this index.
    Override(usize),
}

impl Spot {
    /// The start of the file.
    pub const START: Spot = Spot::File(0..0);
}

/// Whether `path` is `prefix` or lies below it (`prefix.key`, `prefix[i]`).
pub fn within(path: &str, prefix: &str) -> bool {
    path.strip_prefix(prefix)
        .is_some_and(|rest| rest.is_empty() || rest.starts_with(['.', '[']))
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
        let (doc, err) = match ImDocument::parse(text.clone()) {
            Ok(doc) => (Some(doc), None),
            Err(e) => (
                None,
                Some(SyntaxError {
                    message: e.message().trim().to_string(),
                    span: e.span().unwrap_or(0..0),
                }),
            ),
        };
        let src = ConfigSource {
            name: name.into(),
            file: Arc::new(File { text, doc }),
            overrides: Arc::default(),
        };
        (src, err)
    }

    /// The same file with `overrides` (key path and value, as TOML text)
    /// set on top of it, in order; `by` names them in snippets (the flag or
    /// keyword that gave them). The file's text is shared, not copied.
    pub fn with_overrides<'a>(
        &self,
        by: &str,
        overrides: impl IntoIterator<Item = (&'a str, String)>,
    ) -> ConfigSource {
        let mut shown = Overrides {
            by: by.to_string(),
            ..Overrides::default()
        };
        for (path, value) in overrides {
            let start = shown.text.len() + path.len() + 3;
            shown.text.push_str(&format!("{path} = {value}\n"));
            shown.paths.push(path.to_string());
            shown.values.push(start..start + value.len());
        }
        ConfigSource {
            name: self.name.clone(),
            file: Arc::clone(&self.file),
            overrides: Arc::new(shown),
        }
    }

    /// The file's text.
    pub fn text(&self) -> &str {
        &self.file.text
    }

    /// The override that sets `path`, itself or a table or array above it
    /// (the last one, if several do).
    pub fn override_of(&self, path: &str) -> Option<usize> {
        self.overrides.paths.iter().rposition(|o| within(path, o))
    }

    /// The first override that sets a key below `path`.
    fn override_under(&self, path: &str) -> Option<usize> {
        self.overrides
            .paths
            .iter()
            .position(|o| o.len() > path.len() && within(o, path))
    }

    /// Where the value of `path` is given: its override, else its span in
    /// the file (see [`ConfigSource::value_span`]).
    pub fn spot(&self, path: &str) -> Option<Spot> {
        match self.override_of(path) {
            Some(i) => Some(Spot::Override(i)),
            None => self.value_span(path).map(Spot::File),
        }
    }

    /// Where the table `path` is given: its `[header]` in the file, else the
    /// first override of a key in it.
    pub fn table_spot(&self, path: &str) -> Option<Spot> {
        match self.header_span(path) {
            Some(s) => Some(Spot::File(s)),
            None => self.override_under(path).map(Spot::Override),
        }
    }

    /// Who set the overrides (`--param/--values`), their `key = value`
    /// lines, and override `i`'s path and the span of its value there.
    pub fn shown_override(&self, i: usize) -> Option<(&str, &str, &str, Range<usize>)> {
        let o = &self.overrides;
        Some((&o.by, &o.text, o.paths.get(i)?, o.values.get(i)?.clone()))
    }

    fn root(&self) -> Option<Node<'_>> {
        self.file.doc.as_ref().map(|d| Node::Table(d.as_table()))
    }

    /// The file's node at `path`; none where an override replaces it.
    fn node(&self, path: &str) -> Option<(Option<Range<usize>>, Node<'_>)> {
        if self.override_of(path).is_some() {
            return None;
        }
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

    /// Whether the file or an override sets `path` (a table counts as set
    /// when an override sets a key in it).
    pub fn has(&self, path: &str) -> bool {
        self.override_of(path).is_some()
            || self.override_under(path).is_some()
            || self.node(path).is_some()
    }

    /// Span of the value at `path` in the file (for a `[table]`, its header
    /// line); none where an override replaces it.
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
        let text = self.text();
        let rest = text.get(span.start..)?;
        let line_end = rest.find('\n').map_or(text.len(), |i| span.start + i);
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
        let text = self.text();
        let offset = offset.min(text.len());
        let before = text.get(..offset).unwrap_or("");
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

/// The longest source line an error snippet shows, in characters; a longer
/// line is cut to this many around the error, with "…" where text is left out.
pub const SNIPPET_LINE_CHARS: usize = 200;

/// Characters shown before the span when its line is cut.
const SNIPPET_LEAD_CHARS: usize = 60;

/// `text` for an error snippet: every line longer than
/// [`SNIPPET_LINE_CHARS`] cut (around `span` on the line that holds its
/// start, else from its beginning) with "…" for what is left out, and `span`
/// moved onto the shortened text (its end kept within the shown part of its
/// first line). Line numbers are unchanged.
pub fn shorten(text: &str, span: Range<usize>) -> (String, Range<usize>) {
    const CUT: &str = "…";
    let mut out = String::with_capacity(text.len().min(1 << 20));
    let (mut start, mut end) = (None, None);
    let mut offset = 0;
    for piece in text.split_inclusive('\n') {
        let body = piece.trim_end_matches(['\n', '\r']);
        let line_end = &piece[body.len()..];
        let holds = span.start >= offset && span.start <= offset + body.len();
        if body.chars().nth(SNIPPET_LINE_CHARS).is_none() {
            if holds {
                start = Some(out.len() + span.start - offset);
                end = Some(out.len() + span.end.min(offset + body.len()) - offset);
            }
            out.push_str(piece);
        } else {
            // Byte offsets of the characters of the line.
            let bounds: Vec<usize> = body.char_indices().map(|(i, _)| i).collect();
            let first = if holds {
                let at = bounds.partition_point(|&b| b < span.start - offset);
                at.saturating_sub(SNIPPET_LEAD_CHARS)
            } else {
                0
            };
            let last = (first + SNIPPET_LINE_CHARS).min(bounds.len());
            let (from, to) = (
                bounds[first],
                bounds.get(last).copied().unwrap_or(body.len()),
            );
            if first > 0 {
                out.push_str(CUT);
            }
            if holds {
                let rel = (span.start - offset).clamp(from, to);
                start = Some(out.len() + rel - from);
                let rel_end = span.end.saturating_sub(offset).clamp(rel, to);
                end = Some(out.len() + rel_end - from);
            }
            out.push_str(&body[from..to]);
            if to < body.len() {
                out.push_str(CUT);
            }
            out.push_str(line_end);
        }
        offset += piece.len();
    }
    let start = start.unwrap_or(out.len());
    let end = end.unwrap_or(start).max(start);
    (out, start..end)
}

/// The longest run of non-blank characters a message shows (a value quoted
/// from the file, such as a huge string); longer runs are cut with "…".
pub const MESSAGE_WORD_CHARS: usize = 200;

/// `message` with every run of non-blank characters longer than
/// [`MESSAGE_WORD_CHARS`] cut to that many, followed by "…".
pub fn cut_long_words(message: &str) -> String {
    let mut out = String::with_capacity(message.len().min(4096));
    let mut run = 0usize;
    let mut cut = false;
    for c in message.chars() {
        if c.is_whitespace() {
            run = 0;
            cut = false;
            out.push(c);
        } else if run < MESSAGE_WORD_CHARS {
            run += 1;
            out.push(c);
        } else if !cut {
            cut = true;
            out.push('…');
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_lines_are_cut_in_snippets() {
        let long = "x".repeat(5_000_000);
        let text = format!("a = 1\nname = \"{long}\"\nb = {}\n", "2".repeat(300));
        let span = 14..14 + long.len();
        let (short, s) = shorten(&text, span);
        assert!(short.len() < 1200, "{}", short.len());
        assert_eq!(short.lines().count(), 3);
        assert!(short
            .lines()
            .all(|l| l.chars().count() <= SNIPPET_LINE_CHARS + 2));
        assert!(short.lines().nth(1).unwrap().ends_with('…'));
        assert!(short.lines().nth(2).unwrap().ends_with('…'));
        assert!(short[s.clone()].starts_with('x') && !s.is_empty());
        // The span past a cut start: the window opens shortly before it.
        let text = format!("k = \"{}é\" # here\n", "y".repeat(1000));
        let at = text.find('é').unwrap();
        let (short, s) = shorten(&text, at..at + 'é'.len_utf8());
        assert_eq!(&short[s], "é");
        assert!(short.starts_with('…'));
        // Short texts are unchanged.
        let (same, s) = shorten("a = 1\nb = 2\n", 6..11);
        assert_eq!((same.as_str(), s), ("a = 1\nb = 2\n", 6..11));
        // Quoted values in messages.
        let m = cut_long_words(&format!("found string \"{}\" here", "z".repeat(10_000)));
        assert_eq!(m, format!("found string \"{}… here", "z".repeat(199)));
    }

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
