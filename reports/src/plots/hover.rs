//! Hover text for the points of an SVG chart. plotters' SVG backend writes no `<title>`, so a
//! chart drawn for SVG brackets each point's marker with two placeholder texts ([`open`] and
//! [`close`]); [`finish`] then turns the pair into `<g><title>…</title> marker </g>`, which
//! browsers show as a tooltip. The PNG drawing skips the placeholders.

use plotters::coord::CoordTranslate;
use plotters::element::{EmptyElement, Text};
use plotters::prelude::*;

use super::render::{DrawResult, text};

/// Starts a placeholder's text; the title follows it.
const OPEN: &str = "@@pathbench-hover-open@@";
/// The whole text of a closing placeholder.
const CLOSE: &str = "@@pathbench-hover-close@@";

/// Draws on `area` the placeholder that opens the hover group of the point `at`, with tooltip
/// `title`.
pub fn open<DB, CT>(area: &DrawingArea<DB, CT>, at: CT::From, title: &str) -> DrawResult
where
    DB: DrawingBackend,
    DB::ErrorType: 'static,
    CT: CoordTranslate,
    CT::From: Clone,
{
    placeholder(area, at, format!("{OPEN}{title}"))
}

/// Draws on `area` the placeholder that closes the hover group of the point `at`.
pub fn close<DB, CT>(area: &DrawingArea<DB, CT>, at: CT::From) -> DrawResult
where
    DB: DrawingBackend,
    DB::ErrorType: 'static,
    CT: CoordTranslate,
    CT::From: Clone,
{
    placeholder(area, at, CLOSE.to_string())
}

fn placeholder<DB, CT>(area: &DrawingArea<DB, CT>, at: CT::From, body: String) -> DrawResult
where
    DB: DrawingBackend,
    DB::ErrorType: 'static,
    CT: CoordTranslate,
    CT::From: Clone,
{
    area.draw(&(EmptyElement::at(at) + Text::new(body, (0, 0), text(10))))?;
    Ok(())
}

/// `svg` with every placeholder pair turned into a `<g>` holding a `<title>`. The title text is
/// already XML-escaped by the backend.
pub fn finish(svg: &str) -> String {
    let mut out = String::with_capacity(svg.len());
    let mut rest = svg;
    while let Some(start) = rest.find("<text") {
        out.push_str(&rest[..start]);
        let element = &rest[start..];
        let Some(end) = element.find("</text>") else {
            out.push_str(element);
            return out;
        };
        let body_at = element[..end].find('>').map_or(end, |k| k + 1);
        let body = element[body_at..end].trim();
        if let Some(title) = body.strip_prefix(OPEN) {
            out.push_str("<g class=\"point\"><title>");
            out.push_str(title);
            out.push_str("</title>");
        } else if body == CLOSE {
            out.push_str("</g>");
        } else {
            out.push_str(&element[..end + "</text>".len()]);
        }
        rest = &element[end + "</text>".len()..];
    }
    out.push_str(rest);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn placeholders_become_a_titled_group() {
        let svg = format!(
            "<svg><text x=\"1\">\n{OPEN}a &amp; b, n = 3\n</text>\n<circle r=\"3\"/>\
             <text x=\"1\">\n{CLOSE}\n</text><text x=\"5\">10</text></svg>"
        );
        assert_eq!(
            finish(&svg),
            "<svg><g class=\"point\"><title>a &amp; b, n = 3</title>\n<circle r=\"3\"/>\
             </g><text x=\"5\">10</text></svg>"
        );
    }
}
