//! Every key a widget's keyboard help lists does something (issue 18, defect 9): each is pressed on its canvas, in a
//! state where it applies, and must report a change; keys the help does not list are not used.
#![cfg(not(target_arch = "wasm32"))]

use cspace_wasm::doorway::Doorway;
use cspace_wasm::lens::Lens;
use cspace_wasm::morph::Morph;
use cspace_wasm::studio::Studio;
use cspace_wasm::widget::Widget;

/// Presses every listed key on a fresh widget prepared by `setup`, and an unlisted key on every canvas.
fn every_key_works<W: Widget>(
    make: impl Fn() -> W,
    setup: &[(&str, &str)],
    acts: &[(&str, &[f64])],
    name: &str,
) {
    let help = make().keys();
    assert!(!help.is_empty(), "{name} lists no keys");
    for line in &help {
        for key in line.keys {
            for shift in [false, true] {
                let mut w = make();
                Widget::resize(&mut w, &[(400.0, 400.0), (400.0, 400.0)]);
                for (p, v) in setup {
                    Widget::set(&mut w, p, Some(v)).unwrap();
                }
                for (a, args) in acts {
                    Widget::act(&mut w, a, args).unwrap();
                }
                let used = Widget::key(&mut w, line.canvas, key, shift);
                assert_eq!(
                    used,
                    Ok(true),
                    "{name}: {key} (shift {shift}) on canvas {} should {}",
                    line.canvas,
                    line.does
                );
            }
        }
    }
    let mut w = make();
    for canvas in 0..2 {
        assert_eq!(
            Widget::key(&mut w, canvas, "q", false),
            Ok(false),
            "{name}: an unlisted key is not used"
        );
    }
}

#[test]
fn morph_keys() {
    every_key_works(|| Morph::new("lab").unwrap(), &[], &[], "morph");
}

#[test]
fn lens_keys() {
    every_key_works(Lens::new, &[("transpose", "true")], &[], "lens");
}

#[test]
fn studio_keys_in_star_and_stack_modes() {
    every_key_works(
        || Studio::new("star").unwrap(),
        &[("mode", "stack"), ("theta", "30")],
        &[],
        "studio stack",
    );
    // In star mode the arrow keys on the circle do nothing, so check the step keys there from the middle.
    let mut w = Studio::new("star").unwrap();
    Widget::act(&mut w, "step", &[3.0]).unwrap();
    for key in ["PageDown", "PageUp", "Home", "End"] {
        assert_eq!(
            Widget::key(&mut w, 1, key, false),
            Ok(true),
            "star mode: {key}"
        );
    }
}

#[test]
fn doorway_keys() {
    every_key_works(Doorway::new, &[], &[], "doorway");
    every_key_works(
        || cspace_wasm::slices::TorusSlices::new("workbench3").unwrap(),
        &[("resolution", "3")],
        &[],
        "torus-slices",
    );
    every_key_works(
        || cspace_wasm::planner::HeadingPlanner::new("rod").unwrap(),
        &[],
        &[],
        "heading-planner",
    );
    every_key_works(
        cspace_wasm::linkage::Linkage::new,
        &[("block", "[0.5, 0.7]")],
        &[],
        "linkage",
    );
}
