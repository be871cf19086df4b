//! A mounted Minkowski Studio really paints (wasm-pack test --headless --chrome): amber where QO(θ) is, slate where
//! the obstacle is, white where neither is; and each mode's second canvas is painted.
use cspace_wasm::studio::Studio;
use wasm_bindgen_test::*;
use web_sys::CanvasRenderingContext2d;

mod common;
use common::{canvas, inked, pixel, screen, set};

wasm_bindgen_test_configure!(run_in_browser);

fn paint(s: &mut Studio, plane: &CanvasRenderingContext2d, aux: &CanvasRenderingContext2d) {
    s.paint_canvas(0, plane).map_err(|_| "paint").unwrap();
    s.paint_canvas(1, aux).map_err(|_| "paint").unwrap();
}

#[wasm_bindgen_test]
fn the_plane_is_amber_exactly_where_qo_is() {
    let (_p, plane) = canvas(400);
    let (_a, aux) = canvas(400);
    let mut s = Studio::new("star").map_err(|_| "star").unwrap();
    s.resize(&[400.0, 400.0, 400.0, 400.0], 1.0);
    paint(&mut s, &plane, &aux);
    let at = |x: f64, y: f64| {
        let v = screen(&s, 0, x, y);
        pixel(&plane, v[0], v[1])
    };
    // (0.9, 1.3) lies in QO(0°) but not in the obstacle: amber over white.
    let q = at(0.9, 1.3);
    assert!(
        q[0] > 230 && q[2] < 200 && q[0] > q[2] + 40,
        "amber in QO: {q:?}"
    );
    // (1.3, 1.3) is inside the obstacle: slate.
    let o = at(1.3, 1.3);
    assert!(o[0] < 110 && o[2] < 140, "slate obstacle: {o:?}");
    // (0.4, 0.6) is outside both: white.
    assert_eq!(at(0.4, 0.6), [255, 255, 255, 255], "free space is white");
    assert!(inked(&aux, 400) > 0.01, "the normal circle is painted");
    for mode in ["stack", "gjk"] {
        set(&mut s, "mode", mode).unwrap();
        paint(&mut s, &plane, &aux);
        assert!(
            inked(&aux, 400) > 0.02,
            "{mode}: the second canvas is painted"
        );
    }
}

#[wasm_bindgen_test]
fn tiny_and_odd_canvas_sizes_paint_without_a_panic() {
    let (_p, plane) = canvas(8);
    let (_a, aux) = canvas(8);
    for preset in ["star", "contacts_f7"] {
        let mut s = Studio::new(preset).map_err(|_| "preset").unwrap();
        for (w, h) in [
            (1.0, 1.0),
            (7.0, 3.0),
            (15.0, 40.0),
            (0.0, 0.0),
            (f64::NAN, 5.0),
            (900.0, 6.0),
        ] {
            s.resize(&[w, h, h, w], 2.0);
            for mode in ["star", "stack", "gjk"] {
                set(&mut s, "mode", mode).unwrap();
                paint(&mut s, &plane, &aux);
            }
        }
    }
}
