//! Small helpers over quick-xml's streaming reader for SUMO's (large) output files.

use std::io::BufRead;

use quick_xml::Reader;
use quick_xml::events::{BytesStart, Event};

use super::SimError;

/// One step of a walk through an XML document.
pub enum Node<'a, 'b> {
    /// A start tag or an empty element.
    Open(&'a BytesStart<'b>),
    /// An end tag, or the end of an empty element (right after its `Open`).
    Close(&'a str),
}

/// Calls `visit` for every element opened and closed, in document order.
pub fn walk<R: BufRead>(
    source: &str,
    input: R,
    mut visit: impl FnMut(Node<'_, '_>) -> Result<(), SimError>,
) -> Result<(), SimError> {
    let mut reader = Reader::from_reader(input);
    let mut buf = Vec::new();
    loop {
        let ev = reader
            .read_event_into(&mut buf)
            .map_err(|e| SimError::Parse {
                file: source.to_owned(),
                detail: format!("at byte {}: {e}", reader.buffer_position()),
            })?;
        match ev {
            Event::Start(e) => visit(Node::Open(&e))?,
            Event::Empty(e) => {
                visit(Node::Open(&e))?;
                visit(Node::Close(e.name().as_ref()))?;
            }
            Event::End(e) => visit(Node::Close(e.name().as_ref()))?,
            Event::Eof => break,
            _ => {}
        }
        buf.clear();
    }
    Ok(())
}

/// The attributes of one element, looked up by name.
pub struct Attrs<'a> {
    source: &'a str,
    element: String,
    pairs: Vec<(String, String)>,
}

impl<'a> Attrs<'a> {
    pub fn new(source: &'a str, e: &BytesStart<'_>) -> Result<Self, SimError> {
        let element = e.name().as_ref().to_owned();
        let mut pairs = Vec::new();
        for a in e.attributes() {
            let a = a.map_err(|err| SimError::Parse {
                file: source.to_owned(),
                detail: format!("<{element}>: {err}"),
            })?;
            let value = a
                .normalized_value(quick_xml::XmlVersion::Explicit1_0)
                .map_err(|err| SimError::Parse {
                    file: source.to_owned(),
                    detail: format!("<{element}>: {err}"),
                })?
                .into_owned();
            pairs.push((a.key.as_ref().to_owned(), value));
        }
        Ok(Self {
            source,
            element,
            pairs,
        })
    }

    pub fn opt(&self, key: &str) -> Option<&str> {
        self.pairs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    pub fn str(&self, key: &str) -> Result<&str, SimError> {
        self.opt(key).ok_or_else(|| SimError::Parse {
            file: self.source.to_owned(),
            detail: format!("<{}> has no attribute {key:?}", self.element),
        })
    }

    pub fn f64(&self, key: &str) -> Result<f64, SimError> {
        let s = self.str(key)?;
        s.parse().map_err(|_| SimError::Parse {
            file: self.source.to_owned(),
            detail: format!("<{}> {key}={s:?} is not a number", self.element),
        })
    }

    pub fn opt_f64(&self, key: &str) -> Result<Option<f64>, SimError> {
        self.opt(key).map(|_| self.f64(key)).transpose()
    }
}
