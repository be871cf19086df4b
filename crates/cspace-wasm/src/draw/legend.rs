//! What each colour in a figure means: a widget lists the keys of what it draws at this moment, the element shows
//! them as swatches under the figures, and a test checks that every colour painted has its key and that the keys a
//! reader must tell apart stay apart under simulated colour-vision deficiencies.
use serde::Serialize;

/// How a key's swatch is drawn: a filled area, a solid, dashed or dotted line, a dot, or a ring.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Mark {
    Fill,
    Line,
    Dash,
    /// A dotted line (the Studio's brute-force hull, beside the dashed separating line).
    Dots,
    Dot,
    Ring,
}

/// One legend entry: the palette role (its custom property, `--cs-amber`), the swatch, and what it means.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Key {
    pub colour: &'static str,
    pub mark: Mark,
    pub text: String,
}

/// A key.
pub fn key(colour: &'static str, mark: Mark, text: impl Into<String>) -> Key {
    Key {
        colour,
        mark,
        text: text.into(),
    }
}
