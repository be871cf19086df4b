//! The Morph handle under node (wasm-pack test --node): the readouts the element shows, through the same handle.
use cspace::raster::{rasterize_per_cell, Components};
use cspace_wasm::morph::Morph;
use serde::Deserialize;
use wasm_bindgen_test::*;

mod common;
use common::{act, set};

#[derive(Deserialize, Debug)]
#[serde(rename_all = "camelCase")]
struct End {
    free: bool,
    component: Option<u32>,
}

#[derive(Deserialize, Debug)]
#[serde(rename_all = "camelCase")]
struct Readout {
    occupied: usize,
    percent: f64,
    qo_components: usize,
    free_components: usize,
    touches_seam: bool,
    row_counts: Vec<usize>,
    thickness: f64,
    start: Option<End>,
    goal: Option<End>,
    same_component: Option<bool>,
    collides: bool,
}

fn read(m: &Morph) -> Readout {
    serde_wasm_bindgen::from_value(m.readout().map_err(|_| "readout").unwrap()).unwrap()
}

#[wasm_bindgen_test]
fn micro_readout() {
    let m = Morph::new("micro").map_err(|_| "micro").unwrap();
    let r = read(&m);
    assert_eq!(r.occupied, 2015);
    assert!((r.percent - 1.55).abs() < 0.005);
    assert_eq!(r.qo_components, 1);
    assert_eq!(r.row_counts[180], 29);
    assert!(!r.touches_seam);
}

#[wasm_bindgen_test]
fn lab_readout() {
    let m = Morph::new("lab").map_err(|_| "lab").unwrap();
    let r = read(&m);
    assert_eq!((r.qo_components, r.free_components), (3, 2));
    assert!((r.percent - 33.5).abs() < 0.05, "{}", r.percent);
    let (s, g) = (r.start.unwrap(), r.goal.unwrap());
    assert!(s.free && g.free && s.component != g.component);
    assert_eq!(r.same_component, Some(false));
    assert!(
        !r.collides,
        "the arm starts at the free start configuration"
    );
}

fn expected(scene: &cspace::Scene, thicken: f64) -> (usize, usize, usize) {
    let bits = rasterize_per_cell(scene, thicken);
    let mut c = Components::new();
    let qo = c.compute(&bits, true, true, true).count();
    let free = c.compute(&bits, false, true, true).count();
    (bits.count(), qo, free)
}

#[wasm_bindgen_test]
fn thickness_and_moves_follow_the_core() {
    let mut m = Morph::new("lab").map_err(|_| "lab").unwrap();
    set(&mut m, "thickness", "0.07").unwrap();
    let r = read(&m);
    assert_eq!(r.thickness, 0.07);
    assert_eq!(
        (r.occupied, r.qo_components, r.free_components),
        expected(&m.model().scene, 0.0)
    );
    assert!(act(&mut m, "move-obstacle", &[1.0, -0.9, 0.9]).unwrap());
    let r2 = read(&m);
    assert_ne!(r2.occupied, r.occupied);
    assert_eq!(
        (r2.occupied, r2.qo_components, r2.free_components),
        expected(&m.model().scene, 0.0)
    );
    // Bad input leaves the state as it was.
    assert!(set(&mut m, "thickness", "NaN").is_err());
    assert!(set(&mut m, "scene", "{").is_err());
    assert_eq!(read(&m).occupied, r2.occupied);
}
