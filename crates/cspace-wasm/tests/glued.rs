//! The Morph's glued torus panel (canvas 2) as a reader uses it: hover or tap a point of the surface and the arm is
//! ghosted at that cell; drag to turn; roll to the square and back; the `torus` property; the canvas paints the
//! surface unless a WebGL2 layer draws it.
#![cfg(not(target_arch = "wasm32"))]

use cspace_wasm::draw::surface::Recorder;
use cspace_wasm::morph::Morph;
use cspace_wasm::widget::{Look, Widget};

const TORUS: usize = 2;

fn lab() -> Morph {
    let mut m = Morph::new("lab").unwrap();
    Widget::resize(&mut m, &[(400.0, 400.0), (400.0, 400.0), (400.0, 400.0)]);
    m
}

#[test]
fn hovering_a_point_of_the_surface_ghosts_the_arm_at_that_cell() {
    let mut m = lab();
    let mut checked = 0;
    for a in (-170..=170).step_by(20) {
        for b in (-160..=160).step_by(40) {
            // A cell centre at 1° per cell (centres on whole degrees).
            let (d1, d2) = (a as f64, b as f64);
            let view = m.torus_view();
            let (t1, t2) = (d1.to_radians(), d2.to_radians());
            // Where the surface faces the viewer (edge-on, one pixel spans several degrees).
            if !view.visible(t1, t2) || view.facing(t1, t2) < 0.3 {
                continue;
            }
            let (x, y) = Widget::to_screen(&m, TORUS, d1, d2);
            Widget::pointer_move(&mut m, TORUS, x, y).unwrap();
            let hover = m.numbers().hover.expect("the surface is under the pointer");
            assert_eq!(hover.q, [d1, d2], "hovered at ({x:.1}, {y:.1})");
            checked += 1;
        }
    }
    assert!(checked > 40, "{checked} visible cells checked");
    assert!(Widget::pointer_leave(&mut m, TORUS));
    assert!(m.numbers().hover.is_none());
}

#[test]
fn a_drag_turns_the_torus_and_a_tap_ghosts_the_arm() {
    let mut m = lab();
    let (x, y) = Widget::to_screen(&m, TORUS, 0.0, 0.0);
    assert!(Widget::hit(&m, TORUS, x, y), "the surface is draggable");
    assert!(
        !Widget::hit(&m, TORUS, 2.0, 2.0),
        "the corner is empty: a touch there scrolls the page"
    );
    assert_eq!(Widget::pointer_down(&mut m, TORUS, x, y), "turn");
    assert_eq!(
        m.numbers().hover.map(|h| h.q),
        Some([0.0, 0.0]),
        "a tap ghosts the arm there"
    );
    let before = m.numbers().torus;
    Widget::pointer_move(&mut m, TORUS, x + 40.0, y - 20.0).unwrap();
    let after = m.numbers().torus;
    assert_eq!(after.yaw_deg, before.yaw_deg + 20.0);
    assert_eq!(after.pitch_deg, before.pitch_deg - 10.0);
    assert!(m.numbers().hover.is_none(), "no ghost while turning");
    Widget::release(&mut m);
    // The keyboard turns it too.
    assert_eq!(Widget::key(&mut m, TORUS, "ArrowLeft", false), Ok(true));
    assert_eq!(m.numbers().torus.yaw_deg, after.yaw_deg - 10.0);
}

#[test]
fn roll_goes_to_the_square_and_back_and_stops_at_each_end() {
    let mut m = lab();
    assert_eq!(m.numbers().torus.stage, "torus");
    let run = |m: &mut Morph| {
        Widget::act(m, "roll", &[]).unwrap();
        let mut seen = Vec::new();
        for _ in 0..400 {
            if !m.numbers().torus.rolling {
                break;
            }
            Widget::act(m, "step", &[1.0 / 60.0]).unwrap();
            seen.push(m.numbers().torus.stage);
        }
        seen
    };
    let down = run(&mut m);
    assert_eq!(m.numbers().torus.stage, "square");
    assert!(down.contains(&"cylinder") || down.contains(&"rolling"));
    assert!((100..=130).contains(&down.len()), "{} frames", down.len());
    run(&mut m);
    assert_eq!(m.numbers().torus.stage, "torus");
    // Roll pressed again while rolling stops where it is.
    Widget::act(&mut m, "roll", &[]).unwrap();
    Widget::act(&mut m, "step", &[0.3]).unwrap();
    Widget::act(&mut m, "roll", &[]).unwrap();
    let r = m.numbers().torus;
    assert!(!r.rolling && r.stage == "rolling", "{r:?}");
    assert_eq!(Widget::act(&mut m, "set-roll", &[1.0]), Ok(true));
    assert_eq!(m.numbers().torus.stage, "cylinder");
    assert!(
        Widget::act(&mut m, "set-roll", &[f64::NAN]).is_err(),
        "a roll must be a finite number"
    );
}

#[test]
fn the_torus_property_shows_hides_and_explains_a_bad_value() {
    let mut m = lab();
    assert!(m.numbers().torus.shown, "on by default on the lab");
    Widget::set(&mut m, "torus", Some("off")).unwrap();
    assert!(!m.numbers().torus.shown);
    let e = Widget::set(&mut m, "torus", Some("maybe")).unwrap_err();
    assert!(
        e.contains("torus \"maybe\" is not accepted") && e.contains("off"),
        "{e}"
    );
    assert!(!m.numbers().torus.shown, "a refused value changes nothing");
    Widget::set(&mut m, "torus", None).unwrap();
    assert!(m.numbers().torus.shown);
    Widget::set(&mut m, "preset", Some("workbench")).unwrap();
    assert!(!m.numbers().torus.shown, "off by default elsewhere");
    Widget::set(&mut m, "torus", Some("on")).unwrap();
    assert!(m.numbers().torus.shown);
}

#[test]
fn the_canvas_paints_the_surface_unless_a_webgl_layer_draws_it() {
    let mut m = lab();
    let look = Look::new(3);
    let paint = |m: &mut Morph| {
        let mut rec = Recorder::default();
        Widget::paint(m, 1, &mut rec, &look); // the chart first: the texture comes from it
        Widget::paint(m, TORUS, &mut rec, &look);
        rec.fills.len()
    };
    let with_surface = paint(&mut m);
    Widget::act(&mut m, "torus-renderer", &[1.0]).unwrap();
    assert_eq!(m.numbers().torus.renderer, "webgl2");
    let overlay_only = paint(&mut m);
    assert!(
        with_surface > overlay_only + 100,
        "{with_surface} fills with the surface, {overlay_only} without"
    );
    assert_eq!(
        m.torus_texture(false).len(),
        360 * 360 * 4,
        "the texture: one texel a 1° cell"
    );
    assert_eq!(
        m.torus_texture(false).len(),
        0,
        "unchanged texels are not sent again"
    );
    assert_eq!(m.torus_texture(true).len(), 360 * 360 * 4, "unless asked");
    assert_eq!(m.torus_indices().len(), 3 * m.numbers().torus.triangles);
    assert_eq!(m.torus_vertices().len(), 8 * 61 * 31);
}

/// Issue 33.13: in the dark set the surface stood at 1.1 : 1 against its panel. The closed torus now has an outline
/// in the muted ink, at least 3 : 1 against the canvas in both sets: a closed loop round the outside and, seen from
/// above, one round the hole; hidden parts of the silhouette are left out; an open (rolling) surface has none.
#[test]
fn the_closed_torus_has_a_visible_outline() {
    use cspace_wasm::draw::glued::GluedView;
    use cspace_wasm::draw::Palette;
    for p in [Palette::light(), Palette::dark()] {
        assert!(p.muted.contrast(p.bg) >= 3.0, "{:?} on {:?}", p.muted, p.bg);
    }
    let mut v = GluedView::new(2.0);
    v.resize(320.0, 320.0);
    let outline = v.outline();
    assert!(outline.len() > 150, "{} outline segments", outline.len());
    assert!(outline
        .iter()
        .flatten()
        .all(|&(x, y)| (0.0..=320.0).contains(&x) && (0.0..=320.0).contains(&y)));
    // Left to right across the middle row the outline is crossed at the outer rim on both sides.
    let crossings = outline
        .iter()
        .filter(|[a, b]| (a.1 - 160.0) * (b.1 - 160.0) <= 0.0)
        .count();
    assert!(crossings >= 2, "{crossings} crossings of the middle row");
    let mut rolling = GluedView::new(1.5);
    rolling.resize(320.0, 320.0);
    assert!(
        rolling.outline().is_empty(),
        "an open surface shows both sides: no outline"
    );
}
