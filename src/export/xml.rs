//! A small XML writer for the URDF and MJCF exports: elements with
//! attributes, children and comments, escaped and indented.

use std::fmt::Write as _;

/// One node of an XML tree.
#[derive(Debug, Clone, PartialEq)]
pub enum Node {
    /// An element.
    Element(Element),
    /// A comment (`--` in its text is written as `- -`, which XML requires).
    Comment(String),
}

/// An XML element: a name, attributes in the order given, and children.
#[derive(Debug, Clone, PartialEq)]
pub struct Element {
    name: String,
    attrs: Vec<(String, String)>,
    children: Vec<Node>,
}

impl Element {
    /// An element without attributes or children.
    pub fn new(name: &str) -> Element {
        Element {
            name: name.to_string(),
            attrs: Vec::new(),
            children: Vec::new(),
        }
    }

    /// Adds the attribute `key="value"` (escaped when written).
    pub fn attr(mut self, key: &str, value: impl std::fmt::Display) -> Element {
        self.attrs.push((key.to_string(), value.to_string()));
        self
    }

    /// Adds a child element.
    pub fn child(mut self, child: Element) -> Element {
        self.push(child);
        self
    }

    /// Adds child elements.
    pub fn children(mut self, children: impl IntoIterator<Item = Element>) -> Element {
        self.children
            .extend(children.into_iter().map(Node::Element));
        self
    }

    /// Adds a comment child.
    pub fn comment(mut self, text: &str) -> Element {
        self.children.push(Node::Comment(text.to_string()));
        self
    }

    /// Appends a child element.
    pub fn push(&mut self, child: Element) {
        self.children.push(Node::Element(child));
    }

    /// The document: an XML declaration, then this element, indented by two
    /// spaces per level.
    pub fn to_document(&self) -> String {
        let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        self.write(&mut out, 0);
        out
    }

    fn write(&self, out: &mut String, depth: usize) {
        let pad = "  ".repeat(depth);
        let _ = write!(out, "{pad}<{}", self.name);
        for (k, v) in &self.attrs {
            let _ = write!(out, " {k}=\"{}\"", escape(v));
        }
        if self.children.is_empty() {
            out.push_str("/>\n");
            return;
        }
        out.push_str(">\n");
        for c in &self.children {
            match c {
                Node::Element(e) => e.write(out, depth + 1),
                Node::Comment(text) => {
                    let _ = writeln!(out, "{pad}  <!-- {} -->", text.replace("--", "- -"));
                }
            }
        }
        let _ = writeln!(out, "{pad}</{}>", self.name);
    }
}

/// `s` with `&`, `<`, `>`, `"` and `'` replaced by their entities, and
/// other control characters than tab and newline dropped (XML 1.0 cannot
/// carry them).
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\t' => out.push_str("&#9;"),
            '\n' => out.push_str("&#10;"),
            c if c.is_control() => {}
            c => out.push(c),
        }
    }
    out
}

/// Numbers separated by single spaces, each in Rust's shortest round-trip
/// form, in exponent notation below 1e-4 and from 1e15 in magnitude (`-0`
/// is written as `0`).
pub fn numbers(xs: &[f64]) -> String {
    let mut out = String::new();
    for (i, &x) in xs.iter().enumerate() {
        if i > 0 {
            out.push(' ');
        }
        let _ = if x == 0.0 {
            write!(out, "0")
        } else if x.is_finite() && (x.abs() < 1e-4 || x.abs() >= 1e15) {
            write!(out, "{x:e}")
        } else {
            write!(out, "{x}")
        };
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_markup_and_quotes() {
        assert_eq!(
            escape("a<b & \"c\" 'd'>\u{1}"),
            "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;"
        );
    }

    #[test]
    fn writes_nested_elements_and_comments() {
        let doc = Element::new("robot")
            .attr("name", "x\"y")
            .comment("a -- b")
            .child(Element::new("link").attr("name", "l0"))
            .to_document();
        assert_eq!(
            doc,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<robot name=\"x&quot;y\">\n  <!-- a - - b -->\n  <link name=\"l0\"/>\n</robot>\n"
        );
    }

    #[test]
    fn numbers_round_trip_and_drop_negative_zero() {
        assert_eq!(
            numbers(&[0.1, -0.0, 1e-3, 2.0, -9.999e-11, 2e15]),
            "0.1 0 0.001 2 -9.999e-11 2e15"
        );
        for x in [0.1 + 0.2, -1.0 / 3.0 * 1e-7] {
            assert_eq!(numbers(&[x]).parse::<f64>().unwrap(), x);
        }
    }
}
