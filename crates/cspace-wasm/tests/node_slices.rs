//! The `<torus-slices>` handle under node (wasm-pack test --node --test node_slices): the readout the element
//! shows, through the same handle, against the core's T³ rasterizer compiled to wasm (issue 13.3).
use cspace::presets;
use cspace::raster::{Engine, Rasterizer};
use cspace::raster3::readout;
use cspace_wasm::slices::TorusSlices;
use serde::Deserialize;
use wasm_bindgen_test::*;

mod common;
use common::{act, set};

#[derive(Deserialize, Debug)]
#[serde(rename_all = "camelCase")]
struct Slice {
    theta3_deg: f64,
    occupied: usize,
    free_components: usize,
}

#[derive(Deserialize, Debug)]
#[serde(rename_all = "camelCase")]
struct Readout {
    n: usize,
    cells: usize,
    occupied: usize,
    qo_components: usize,
    free_components: usize,
    slices: Vec<Slice>,
    arm_slice: Slice,
    arm_slice_row_counts: Vec<usize>,
    collides: bool,
    occupied_at_q: bool,
    obstacles: Vec<Obstacle>,
}

#[derive(Deserialize, Debug)]
struct Obstacle {
    centre: [f64; 2],
}

fn read(t: &TorusSlices) -> Readout {
    serde_wasm_bindgen::from_value(t.readout().map_err(|_| "readout").unwrap()).unwrap()
}

/// Compares the widget's numbers with the core's `readout` (what `cspace raster3` prints).
fn same_as_core(r: &Readout, core: &cspace::raster3::Readout3, what: &str) {
    assert_eq!(
        (r.n, r.cells, r.occupied, r.qo_components, r.free_components),
        (
            core.n,
            core.cells,
            core.occupied,
            core.qo_components,
            core.free_components
        ),
        "{what}"
    );
    for (s, c) in r.slices.iter().zip(&core.slices) {
        assert!(
            (s.theta3_deg - c.theta3_deg).abs() < 1e-9,
            "{what}: slice θ3"
        );
        assert_eq!(
            (s.occupied, s.free_components),
            (c.occupied, c.free_components),
            "{what}: slice at {}°",
            c.theta3_deg
        );
    }
}

#[wasm_bindgen_test]
fn the_pinned_exercise_in_wasm() {
    let t = TorusSlices::new("workbench3").map_err(|_| "new").unwrap();
    let r = read(&t);
    assert_eq!(
        (r.occupied, r.qo_components, r.free_components),
        (749_268, 4, 1)
    );
    let occ: Vec<usize> = r.slices.iter().map(|s| s.occupied).collect();
    assert_eq!(occ, [3_327, 4_187, 4_347]);
    assert_eq!(r.collides, r.occupied_at_q);
}

#[wasm_bindgen_test]
fn a_dragged_block_agrees_with_the_core_at_3_degrees() {
    let mut t = TorusSlices::new("workbench3").map_err(|_| "new").unwrap();
    set(&mut t, "resolution", "3").unwrap();
    assert!(act(&mut t, "move-obstacle", &[0.0, 0.3, 1.0]).unwrap());
    let r = read(&t);
    let mut scene = presets::scene("workbench").unwrap();
    scene.move_obstacle_to(
        0,
        cspace::v2(r.obstacles[0].centre[0], r.obstacles[0].centre[1]),
    );
    same_as_core(
        &r,
        &readout(&scene, 0.5, 120, 3).unwrap(),
        "block at (0.3, 1.0)",
    );
}

#[wasm_bindgen_test]
fn with_no_third_link_the_arm_slice_is_the_two_link_raster() {
    let mut t = TorusSlices::new("workbench3").map_err(|_| "new").unwrap();
    set(&mut t, "l3", "0").unwrap();
    set(&mut t, "q", "[90, -60, 0]").unwrap();
    let r = read(&t);
    let s2 = cspace::Scene {
        n1: 180,
        n2: 180,
        ..presets::scene("workbench").unwrap()
    };
    let g = Rasterizer::new(180, 180)
        .rasterize(&s2, 0.0, Engine::Fast)
        .clone();
    assert_eq!(r.arm_slice.occupied, g.count());
    assert_eq!(r.arm_slice_row_counts, g.row_counts());
}
