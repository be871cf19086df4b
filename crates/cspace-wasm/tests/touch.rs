//! The touch hit test (issue 12): a draggable thing under the finger says so, empty canvas does not, and asking
//! changes nothing.
#![cfg(not(target_arch = "wasm32"))]

use cspace_wasm::doorway::Doorway;
use cspace_wasm::lens::Lens;
use cspace_wasm::morph::Morph;
use cspace_wasm::studio::Studio;
use cspace_wasm::widget::Widget;

/// `hit` at each (canvas, world or chart point) is `want`, and the widget's state is the same afterwards.
fn check<W: Widget>(mut w: W, name: &str, points: &[(usize, f64, f64, bool)]) {
    Widget::resize(&mut w, &[(360.0, 360.0), (360.0, 360.0)]);
    let before = w.state();
    for &(k, x, y, want) in points {
        let (px, py) = w.to_screen(k, x, y);
        assert_eq!(w.hit(k, px, py), want, "{name}: canvas {k} at ({x}, {y})");
    }
    let (cx, cy) = (2.0, 2.0);
    assert!(!w.hit(0, cx, cy), "{name}: the canvas corner holds nothing");
    assert_eq!(w.state(), before, "{name}: hit changes nothing");
}

#[test]
fn every_widget_says_what_a_finger_would_grab() {
    // The lab: the block at (0.75, 0.35), the tip at q = (90°, 57°); on the chart q itself, and empty chart.
    let lab = Morph::new("lab").unwrap();
    let q = (90.0f64.to_radians(), 57.0f64.to_radians());
    let tip = (q.0.cos() + (q.0 + q.1).cos(), q.0.sin() + (q.0 + q.1).sin());
    check(
        lab,
        "morph",
        &[
            (0, 0.75, 0.35, true),
            (0, tip.0, tip.1, true),
            (0, -1.6, -0.3, false),
            (1, 90.0, 57.0, true),
            (1, -90.0, -90.0, false),
        ],
    );
    // The Lens at (45°, 90°): tip at (0, √2), elbow at (√½, √½).
    let s = std::f64::consts::FRAC_1_SQRT_2;
    check(
        Lens::new(),
        "lens",
        &[
            (0, 0.0, 2.0 * s, true),
            (0, s, s, true),
            (0, -1.5, -1.5, false),
            (1, 45.0, 90.0, true),
            (1, -120.0, -45.0, false),
        ],
    );
    // The star studio: obstacle vertex (2, 1), the robot near its pose (0.5, 1.3); the normal circle never.
    check(
        Studio::new("star").unwrap(),
        "studio",
        &[
            (0, 2.0, 1.0, true),
            (0, 0.55, 1.35, true),
            (1, 0.0, 0.0, false),
        ],
    );
    // The doorway: the crate at (2, 3.75), the start (1, 1); the far corner of the room is empty.
    check(
        Doorway::new(),
        "doorway",
        &[
            (0, 2.0, 3.75, true),
            (0, 1.0, 1.0, true),
            (0, 3.7, 0.3, false),
        ],
    );
    // <torus-slices>: the block at (0.75, 1.25); q's (θ1, θ2) = (90°, −60°) on the slice charts; empty chart and
    // empty workspace hold nothing.
    let mut t3 = cspace_wasm::slices::TorusSlices::new("workbench3").unwrap();
    Widget::set(&mut t3, "resolution", Some("3")).unwrap();
    check(
        t3,
        "torus-slices",
        &[
            (0, 0.75, 1.25, true),
            (0, -1.8, 1.8, false),
            (1, 90.0, -60.0, true),
            (1, -90.0, 90.0, false),
        ],
    );
    // <heading-planner>: the east wall, the start and the goal hold something; empty plane and the strip far from
    // the heading do not.
    check(
        cspace_wasm::planner::HeadingPlanner::new("rod").unwrap(),
        "heading-planner",
        &[
            (0, 1.65, 0.0, true),
            (0, 0.0, -1.5, true),
            (0, 0.0, 1.5, true),
            (0, -2.0, 2.0, false),
            (1, 0.0, 0.0, true),
            (1, 120.0, 0.0, false),
        ],
    );
    // <four-bar-linkage>: the crank's tip A at θ2 = 60°, the pivot O4 (1, 0); on the chart q at (60°, θ4); the far
    // corner of the workspace and an empty part of the chart hold nothing.
    let bar = cspace::linkage::FourBar::new([1.0, 0.5, 1.2, 0.8]).unwrap();
    let t4 = bar.rocker_on(60f64.to_radians(), 0).to_degrees();
    check(
        cspace_wasm::linkage::Linkage::new(),
        "linkage",
        &[
            (0, 0.25, 0.5 * 60f64.to_radians().sin(), true),
            (0, 1.0, 0.0, true),
            (0, -0.6, -0.6, false),
            (1, 60.0, t4, true),
            (1, -120.0, -150.0, false),
        ],
    );
}
