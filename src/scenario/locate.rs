//! Maps between field paths such as `boxes[0].size[2]` and places in the
//! scenario's TOML text, so every input error can name file, line and column.
//!
//! The text is re-read with `toml_edit`'s span-preserving document. A path
//! that is only partly in the text (a field left to its default) is located
//! at its deepest written ancestor (usually the table header).

use std::ops::Range;

use toml_edit::{ImDocument, Item, Table, TableLike, Value};

use crate::error::{Error, Origin, Position};

/// One step of a field path.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Segment<'a> {
    Key(&'a str),
    Index(usize),
}

/// Splits `a.b[3].c` into keys and indices; `None` if it is not such a path.
fn segments(path: &str) -> Option<Vec<Segment<'_>>> {
    let mut out = Vec::new();
    for part in path.split('.') {
        let (key, mut rest) = match part.find('[') {
            Some(i) => part.split_at(i),
            None => (part, ""),
        };
        if key.is_empty() {
            return None;
        }
        out.push(Segment::Key(key));
        while let Some(r) = rest.strip_prefix('[') {
            let close = r.find(']')?;
            out.push(Segment::Index(r[..close].parse().ok()?));
            rest = &r[close + 1..];
        }
        if !rest.is_empty() {
            return None;
        }
    }
    Some(out)
}

/// A node of the document: an item of a table, a table of an array of
/// tables, or a value inside an array or inline table.
#[derive(Clone, Copy)]
enum Node<'a> {
    Item(&'a Item),
    Table(&'a Table),
    Value(&'a Value),
}

impl<'a> Node<'a> {
    fn span(self) -> Option<Range<usize>> {
        match self {
            Node::Item(i) => i.span(),
            Node::Table(t) => t.span(),
            Node::Value(v) => v.span(),
        }
    }

    fn table_like(self) -> Option<&'a dyn TableLike> {
        match self {
            Node::Item(i) => i.as_table_like(),
            Node::Table(t) => Some(t),
            Node::Value(v) => v.as_inline_table().map(|t| t as &dyn TableLike),
        }
    }

    fn array(self) -> Option<Vec<Node<'a>>> {
        match self {
            Node::Item(Item::ArrayOfTables(a)) => Some(a.iter().map(Node::Table).collect()),
            Node::Item(Item::Value(v)) | Node::Value(v) => {
                Some(v.as_array()?.iter().map(Node::Value).collect())
            }
            _ => None,
        }
    }

    /// The child under `key`, with the span of the key itself.
    fn key(self, key: &str) -> Option<(Option<Range<usize>>, Node<'a>)> {
        let (k, item) = self.table_like()?.get_key_value(key)?;
        Some((k.span(), Node::Item(item)))
    }

    fn index(self, i: usize) -> Option<Node<'a>> {
        self.array()?.get(i).copied()
    }

    /// Children with their path segment (`key` or `[i]`, without the
    /// separating dot) and the span of their key (if any).
    fn children(self) -> Vec<(String, Option<Range<usize>>, Node<'a>)> {
        if let Some(t) = self.table_like() {
            return t
                .iter()
                .filter_map(|(k, _)| {
                    let (ks, n) = self.key(k)?;
                    Some((k.to_string(), ks, n))
                })
                .collect();
        }
        self.array()
            .unwrap_or_default()
            .into_iter()
            .enumerate()
            .map(|(i, n)| (format!("[{i}]"), None, n))
            .collect()
    }
}

/// Path of the deepest node below `node` (at `prefix`) whose key or value
/// contains `offset`. Every child is searched, since a table's span ends at
/// its own last value and omits its sub-tables.
fn deepest(node: Node<'_>, offset: usize, prefix: &str) -> Option<String> {
    let inside = |r: Option<Range<usize>>| r.is_some_and(|r| r.contains(&offset));
    for (seg, key_span, child) in node.children() {
        let path = if prefix.is_empty() || seg.starts_with('[') {
            format!("{prefix}{seg}")
        } else {
            format!("{prefix}.{seg}")
        };
        if let Some(p) = deepest(child, offset, &path) {
            return Some(p);
        }
        if inside(key_span) || inside(child.span()) {
            return Some(path);
        }
    }
    None
}

/// Span-preserving view of a scenario text.
pub(crate) struct Source<'t> {
    text: &'t str,
    doc: Option<ImDocument<&'t str>>,
}

impl<'t> Source<'t> {
    /// Parses `text` for locating; a text that is not valid TOML can still
    /// turn byte offsets into positions.
    pub(crate) fn new(text: &'t str) -> Source<'t> {
        Source {
            text,
            doc: ImDocument::parse(text).ok(),
        }
    }

    /// Line and column of byte `offset`.
    pub(crate) fn position(&self, offset: usize) -> Position {
        Position::of_offset(self.text, offset)
    }

    /// Where the field at `path` is written: its value, else its key, else
    /// its deepest written ancestor. `None` for a path that names nothing in
    /// the text at all.
    pub(crate) fn locate(&self, path: &str) -> Option<Position> {
        let segs = segments(path)?;
        let mut node = Node::Item(self.doc.as_ref()?.as_item());
        let mut best: Option<Range<usize>> = None;
        for seg in segs {
            let (key_span, next) = match seg {
                Segment::Key(k) => match node.key(k) {
                    Some(found) => found,
                    None => break,
                },
                Segment::Index(i) => match node.index(i) {
                    Some(n) => (None, n),
                    None => break,
                },
            };
            best = next.span().or(key_span).or(best);
            node = next;
        }
        best.map(|r| self.position(r.start))
    }

    /// The dotted path of the deepest field whose key or value contains
    /// byte `offset` (`None` if the text is not valid TOML or the offset is
    /// outside every field).
    pub(crate) fn field_at(&self, offset: usize) -> Option<String> {
        deepest(Node::Item(self.doc.as_ref()?.as_item()), offset, "")
    }

    /// Adds the line and column of the offending field to an
    /// [`Error::Invalid`] that has none; other errors pass unchanged.
    pub(crate) fn place(&self, e: Error) -> Error {
        match e {
            Error::Invalid {
                origin:
                    Origin {
                        name,
                        position: None,
                    },
                field,
            } => Error::Invalid {
                origin: Origin {
                    position: self.locate(&field.field),
                    name,
                },
                field,
            },
            e => e,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "name = \"x\"\nhorizon = 3\ndt = [0.1, -0.2]\n\n[[boxes]]\nname = \"a\"\nsize = [1, 2, 3]\n\n[boxes.goal]\nmin = [0, 0, 0]\n\n[[boxes]]\nname = \"b\"\n\n[units]\nstart_region = { min = [0, 0, 0], max = [1, 1, 1] }\n";

    #[test]
    fn paths_are_split() {
        assert_eq!(
            segments("boxes[0].size[2]"),
            Some(vec![
                Segment::Key("boxes"),
                Segment::Index(0),
                Segment::Key("size"),
                Segment::Index(2)
            ])
        );
        assert_eq!(segments("a..b"), None);
        assert_eq!(segments("a[x]"), None);
    }

    #[test]
    fn fields_are_located() {
        let s = Source::new(TEXT);
        let at = |p: &str| s.locate(p).map(|p| (p.line, p.column));
        assert_eq!(at("horizon"), Some((2, 11)));
        assert_eq!(at("dt[1]"), Some((3, 12)));
        assert_eq!(at("boxes[0].size[2]"), Some((7, 15)));
        assert_eq!(at("boxes[0].goal"), Some((9, 1)));
        assert_eq!(at("boxes[0].goal.min[1]"), Some((10, 11)));
        assert_eq!(at("boxes[1].name"), Some((13, 8)));
        // Not written: the deepest written ancestor.
        assert_eq!(at("boxes[1].mass"), Some((12, 1)));
        assert_eq!(at("units.start_region.max[2]"), Some((16, 48)));
        assert_eq!(at("SCENARIO"), None);
    }

    #[test]
    fn offsets_map_back_to_fields() {
        let s = Source::new(TEXT);
        let off = |needle: &str| TEXT.find(needle).unwrap();
        assert_eq!(s.field_at(off("-0.2")).as_deref(), Some("dt[1]"));
        assert_eq!(s.field_at(off("3]")).as_deref(), Some("boxes[0].size[2]"));
        assert_eq!(
            s.field_at(off("max")).as_deref(),
            Some("units.start_region.max")
        );
        assert_eq!(
            s.field_at(off("min = [0, 0, 0]\n")).as_deref(),
            Some("boxes[0].goal.min")
        );
    }
}
