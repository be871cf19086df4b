//! A mounted `<torus-slices>` handle really paints its slices (wasm-pack test --headless --chrome / --firefox):
//! amber on each slice chart exactly where that θ3-slice of the raster is occupied, at sampled cells.
use cspace::math::deg_clean;
use cspace::raster::cell_angle;
use cspace::raster3::{arm3, rasterize3_fast, slice_index};
use cspace_wasm::draw::Palette;
use cspace_wasm::slices::paint::SliceLayout;
use cspace_wasm::slices::TorusSlices;
use wasm_bindgen_test::*;

mod common;
use common::{canvas, pixel};

wasm_bindgen_test_configure!(run_in_browser);

#[wasm_bindgen_test]
fn each_slice_chart_is_amber_where_its_slice_is_occupied() {
    let (w, h) = (900.0, 300.0);
    let (_c, ctx) = canvas(900);
    let mut t = TorusSlices::new("workbench3").map_err(|_| "new").unwrap();
    t.resize(&[300.0, 300.0, w, h, 300.0, 300.0], 1.0);
    t.paint_canvas(1, &ctx).map_err(|_| "paint").unwrap();
    let scene = cspace::presets::scene("workbench").unwrap();
    let arm = arm3(&scene, 0.5).unwrap();
    let n = 180;
    let raster = rasterize3_fast(&arm, arm.radius(), &scene, [n; 3]).unwrap();
    let layout = SliceLayout::new(w, h, 3);
    let amber = Palette::light().amber.packed().to_le_bytes();
    let (mut on, mut off) = (0, 0);
    for (s, ch) in layout.charts.iter().enumerate() {
        let k = slice_index(n, s, 3);
        for i in (3..n).step_by(9) {
            for j in (5..n).step_by(7) {
                // The middle of cell (i, j) on the chart (the chart draws cell i over [−180 + 2i, −178 + 2i]).
                let (x, y) = ch.to_screen(
                    deg_clean(cell_angle(n, i)) + 1.0,
                    deg_clean(cell_angle(n, j)) + 1.0,
                );
                let (qx, qy) = ch.to_screen(90.0, -60.0);
                if (x - qx).hypot(y - qy) < 10.0 {
                    continue; // q's ring is drawn over the cells there
                }
                let is_amber = pixel(&ctx, x, y) == amber;
                assert_eq!(is_amber, raster.get(i, j, k), "slice {s}, cell ({i}, {j})");
                if is_amber {
                    on += 1
                } else {
                    off += 1
                }
            }
        }
    }
    assert!(
        on > 20 && off > 200,
        "the samples meet both: {on} amber, {off} not"
    );
}
