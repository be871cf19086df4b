//! The registry of widgets (issue 27): one list, and every widget in it keeps the contract its entry states.
#![cfg(not(target_arch = "wasm32"))]

use cspace_wasm::registry::{self, WIDGETS};

#[test]
fn tags_and_names_are_unique_and_every_tag_is_an_element_of_the_page() {
    let interface = std::fs::read_to_string("../../web/interface.js").unwrap();
    for (i, e) in WIDGETS.iter().enumerate() {
        for other in &WIDGETS[..i] {
            assert!(
                e.tag != other.tag && e.name != other.name,
                "{} twice",
                e.tag
            );
        }
        assert!(
            interface.contains(&format!("'{}': {{", e.tag)),
            "{}: not in web/interface.js",
            e.tag
        );
        assert_eq!(registry::by_tag(e.tag).map(|f| f.name), Some(e.name));
        assert_eq!(registry::by_name(e.name).map(|f| f.tag), Some(e.tag));
        assert!(
            e.presets.contains(&e.preset),
            "{}: its own preset is listed",
            e.tag
        );
    }
}

#[test]
fn every_widget_opens_each_of_its_presets_and_refuses_another_by_name() {
    for e in WIDGETS {
        for p in e.presets {
            assert!((e.open)(p).is_ok(), "{} on {p}", e.tag);
        }
        let err = (e.open)("nowhere")
            .err()
            .unwrap_or_else(|| panic!("{}: opened nowhere", e.tag));
        assert!(
            err.contains("nowhere") && err.contains(e.preset),
            "{}: {err}",
            e.tag
        );
    }
}

#[test]
fn every_property_with_a_default_text_is_that_text_when_removed() {
    for e in WIDGETS {
        let props = (e.open)(e.preset).unwrap().properties();
        assert!(!props.is_empty(), "{}", e.tag);
        for p in props.iter().filter(|p| p.default.is_some()) {
            let mut removed = (e.open)(e.preset).unwrap();
            let mut written = (e.open)(e.preset).unwrap();
            removed
                .set(p.name, None)
                .unwrap_or_else(|m| panic!("{} {}: {m}", e.tag, p.name));
            written.set(p.name, p.default).unwrap();
            assert_eq!(removed.state(), written.state(), "{} {}", e.tag, p.name);
        }
        let mut h = (e.open)(e.preset).unwrap();
        let err = h.set("no-such-property", Some("1")).unwrap_err();
        for p in &props {
            assert!(
                err.contains(p.name),
                "{}: the refusal lists {}: {err}",
                e.tag,
                p.name
            );
        }
    }
}

#[test]
fn every_widget_has_a_figure_of_its_stated_panels() {
    for e in WIDGETS {
        let mut h = (e.open)(e.preset).unwrap();
        h.set_sizes(&[320.0; 6]);
        let svg = h.figure_svg(e.figure_canvases);
        assert!(svg.starts_with("<svg"), "{}", e.tag);
        // Issue 32: the figure says what its colours mean.
        for key in h.legend() {
            assert!(
                svg.contains(
                    &key.text
                        .replace('&', "&amp;")
                        .replace('<', "&lt;")
                        .replace('>', "&gt;")
                ),
                "{}: the legend's \"{}\"",
                e.tag,
                key.text
            );
        }
        // Issue 32: the Morph's was 702 KB, 519 KB of it a PNG stored without compression.
        assert!(
            svg.len() < 150_000,
            "{}: the figure is {} bytes",
            e.tag,
            svg.len()
        );
        assert_eq!(
            svg.matches("<g transform=\"translate(").count(),
            e.figure_canvases,
            "{}: one group per panel",
            e.tag
        );
    }
}

/// Issue 32: the lab Morph's Save SVG with its glued torus shown stays under 150 KB.
#[test]
fn the_lab_morph_with_its_torus_saves_a_small_svg() {
    let mut h = registry::by_name("morph").unwrap();
    let mut m = (h.open)("lab").unwrap();
    m.set_sizes(&[320.0; 6]);
    let svg = m.figure_svg(3);
    assert!(
        svg.len() < 150_000,
        "the lab Morph's three panels are {} bytes",
        svg.len()
    );
    h = registry::by_name("linkage").unwrap();
    let mut l = (h.open)("crank-rocker").unwrap();
    l.set_sizes(&[320.0; 6]);
    eprintln!(
        "lab Morph, three panels: {} bytes; the four-bar's: {} bytes",
        svg.len(),
        l.figure_svg(3).len()
    );
}
