//! A mounted `<heading-planner>` handle really paints its strip (wasm-pack test --headless --chrome / --firefox):
//! the path tint exactly at the headings the core says have a path, sampled every 5°.
use cspace_wasm::draw::Palette;
use cspace_wasm::planner::paint::Strip;
use cspace_wasm::planner::HeadingPlanner;
use wasm_bindgen_test::*;

mod common;
use common::{canvas, pixel};

wasm_bindgen_test_configure!(run_in_browser);

#[wasm_bindgen_test]
fn the_strip_is_tinted_where_a_path_exists() {
    let (_c, ctx) = canvas(720);
    let mut p = HeadingPlanner::new("rod").map_err(|_| "new").unwrap();
    p.resize(&[400.0, 400.0, 720.0, 80.0], 1.0);
    p.paint_canvas(1, &ctx).map_err(|_| "paint").unwrap();
    let st = Strip::new(720.0, 80.0);
    let tint = Palette::light().tint_start.packed().to_le_bytes();
    let a = 0.75f64.atan().to_degrees();
    let (mut on, mut off) = (0, 0);
    for k in 0..72 {
        let d = -177.5 + 5.0 * k as f64;
        // Away from the exact boundaries (dashed there) and the current heading's marker at 0°.
        if (d.abs() - a).abs() < 2.0 || (d.abs() - (180.0 - a)).abs() < 2.0 || d.abs() < 3.0 {
            continue;
        }
        let want = d.abs() > a && d.abs() < 180.0 - a;
        let got = pixel(&ctx, st.x(d), (st.top + st.bottom) / 2.0) == tint;
        assert_eq!(got, want, "the strip at {d}°");
        if got {
            on += 1
        } else {
            off += 1
        }
    }
    assert!(on > 20 && off > 20, "{on} tinted, {off} not");
}
