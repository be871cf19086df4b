//! A mounted Morph really paints (wasm-pack test --headless --chrome): amber where QO is, none where it is not.
use cspace_wasm::draw::{Chart, Palette};
use cspace_wasm::morph::Morph;
use wasm_bindgen_test::*;

mod common;
use common::{canvas, pixel};

wasm_bindgen_test_configure!(run_in_browser);

#[wasm_bindgen_test]
fn the_chart_is_amber_exactly_where_qo_is() {
    let (_ws, ws_ctx) = canvas(420);
    let (_ch, ch_ctx) = canvas(420);
    let mut m = Morph::new("micro").map_err(|_| "micro").unwrap();
    m.resize(&[420.0, 420.0, 420.0, 420.0], 1.0);
    m.paint_canvas(0, &ws_ctx).map_err(|_| "paint").unwrap();
    m.paint_canvas(1, &ch_ctx).map_err(|_| "paint").unwrap();
    let chart = Chart::new(420.0, 420.0);
    let amber = Palette::light().amber.packed().to_le_bytes();
    // (0°, 0°) is in the C-obstacle (29 cells in that row); (0°, 60°) and (120°, −100°) are free.
    let (x, y) = chart.to_screen(0.3, 0.3);
    assert_eq!(pixel(&ch_ctx, x, y), amber, "amber at (0°, 0°)");
    for (a, b) in [(0.3, 60.3), (120.3, -100.3), (-150.3, 30.3)] {
        let (x, y) = chart.to_screen(a, b);
        assert_ne!(pixel(&ch_ctx, x, y), amber, "no amber at ({a}°, {b}°)");
    }
    // Count amber pixels over the whole square: about 1.55 % of its area.
    let side = chart.size.floor() as u32;
    let img = ch_ctx
        .get_image_data(
            chart.left.ceil(),
            chart.top.ceil(),
            (side - 2) as f64,
            (side - 2) as f64,
        )
        .unwrap()
        .data();
    let n = img
        .chunks(4)
        .filter(|p| p[0] == amber[0] && p[1] == amber[1] && p[2] == amber[2])
        .count();
    let frac = n as f64 / ((side - 2) * (side - 2)) as f64;
    assert!((frac - 0.0155).abs() < 0.004, "amber fraction {frac}");
}
