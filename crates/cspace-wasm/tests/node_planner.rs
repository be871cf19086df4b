//! The `<heading-planner>` handle under node (wasm-pack test --node --test node_planner): its readout, through the
//! same handle the element holds, against the core's translation verdict and sweep compiled to wasm (issue 14).
use cspace::math::rad;
use cspace::presets::translation;
use cspace::translate::sweep;
use cspace_wasm::planner::HeadingPlanner;
use serde::Deserialize;
use wasm_bindgen_test::*;

mod common;
use common::{act, set};

#[derive(Deserialize, Debug)]
#[serde(rename_all = "camelCase")]
struct Readout {
    theta: f64,
    free_components: usize,
    path_exists: bool,
    headings_with_path: usize,
    boundary_headings: Vec<f64>,
    obstacles: Vec<Obstacle>,
}

#[derive(Deserialize, Debug)]
struct Obstacle {
    centre: [f64; 2],
}

fn read(p: &HeadingPlanner) -> Readout {
    serde_wasm_bindgen::from_value(p.readout().map_err(|_| "readout").unwrap()).unwrap()
}

#[wasm_bindgen_test]
fn the_rod_in_wasm_is_the_pinned_one() {
    let mut p = HeadingPlanner::new("rod").map_err(|_| "new").unwrap();
    let r = read(&p);
    assert_eq!(
        (r.free_components, r.path_exists, r.headings_with_path),
        (2, false, 214)
    );
    assert_eq!(
        r.boundary_headings,
        vec![-143.130102, -36.869898, 36.869898, 143.130102]
    );
    set(&mut p, "theta", "90").unwrap();
    let r = read(&p);
    assert_eq!((r.theta, r.free_components, r.path_exists), (90.0, 1, true));
}

#[wasm_bindgen_test]
fn a_moved_wall_agrees_with_the_core_in_wasm() {
    let mut p = HeadingPlanner::new("rod").map_err(|_| "new").unwrap();
    set(&mut p, "theta", "30").unwrap();
    assert!(act(&mut p, "move", &[1.0, 1.9, 0.0]).unwrap());
    let r = read(&p);
    let mut s = translation("rod").unwrap();
    let c = s.obstacles[1].polygon.centroid();
    let to = cspace::v2(r.obstacles[1].centre[0], r.obstacles[1].centre[1]);
    s.obstacles[1].polygon = s.obstacles[1].polygon.translated(to - c);
    let sw = sweep(&s, 1.0).unwrap();
    let v = s.verdict(rad(30.0));
    assert_eq!(r.headings_with_path, sw.with_path());
    assert_eq!(r.boundary_headings, sw.boundaries);
    assert_eq!(
        (r.free_components, r.path_exists),
        (v.free_components, v.path_exists)
    );
}
