//! Every widget, listed once (box2d's self-registering samples, egui's one list of demos that its tests iterate):
//! each widget's handle module states its [`Entry`], and [`WIDGETS`] gathers them. The CLI's `figure`, the
//! notebook package's attribute check and the native registry test iterate this list; `docs/new-widget.md` lists
//! the few other places a new widget is registered.
use crate::widget::Widget;

/// What the shared exports ([`crate::export_widget!`]) add to a [`Widget`], callable natively too.
pub trait Figure {
    /// CSS sizes `[w0, h0, w1, h1, …]` of the canvases, at a device pixel ratio of 1.
    fn set_sizes(&mut self, css: &[f64]);
    /// The first `canvases` canvases side by side as one SVG document (Save SVG, `cspace figure`).
    fn figure_svg(&mut self, canvases: usize) -> String;
}

/// A widget's handle behind the registry: the contract and its figure.
pub trait Handle: Widget + Figure {}
impl<T: Widget + Figure> Handle for T {}

/// One widget: its element, its presets and how a handle opens.
pub struct Entry {
    /// The custom element's tag (`web/interface.js` describes its attributes).
    pub tag: &'static str,
    /// Its short name (`cspace figure --widget NAME`).
    pub name: &'static str,
    /// The preset a bare element opens.
    pub preset: &'static str,
    /// Every preset it opens.
    pub presets: &'static [&'static str],
    /// The canvases its print figure shows, from the first.
    pub figure_canvases: usize,
    /// A handle on a preset, as the element creates it before its attributes.
    pub open: fn(&str) -> Result<Box<dyn Handle>, String>,
}

/// Every widget, in the order the chapter meets them.
pub const WIDGETS: [&Entry; 7] = [
    &crate::morph::ENTRY,
    &crate::studio::ENTRY,
    &crate::doorway::ENTRY,
    &crate::lens::ENTRY,
    &crate::slices::ENTRY,
    &crate::planner::ENTRY,
    &crate::linkage::ENTRY,
];

/// The widget of an element's tag.
pub fn by_tag(tag: &str) -> Option<&'static Entry> {
    WIDGETS.into_iter().find(|e| e.tag == tag)
}

/// The widget of a short name.
pub fn by_name(name: &str) -> Option<&'static Entry> {
    WIDGETS.into_iter().find(|e| e.name == name)
}

/// The first widget (in chapter order) that opens a preset.
pub fn for_preset(preset: &str) -> Option<&'static Entry> {
    WIDGETS.into_iter().find(|e| e.presets.contains(&preset))
}

/// Every widget's tag, for messages.
pub fn tags() -> Vec<&'static str> {
    WIDGETS.iter().map(|e| e.tag).collect()
}

/// Ok when `preset` is one of `presets`; otherwise what is accepted.
///
/// # Errors
/// A preset the widget does not open.
pub fn only(preset: &str, presets: &[&str]) -> Result<(), String> {
    if presets.contains(&preset) {
        Ok(())
    } else {
        Err(format!(
            "preset \"{preset}\" is not accepted; use: {}",
            presets.join(", ")
        ))
    }
}
