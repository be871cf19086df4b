//! The disc doorway handle under node (wasm-pack test --node --test node_doorway): the readouts the
//! `<disc-doorway>` element shows, through the same handle, against the core compiled to wasm.
use cspace::doorway::{
    closing_radius, free_area, inflated_area, is_segment_free, readout, Room, RUSTY_RADIUS,
};
use cspace::{v2, Vec2};
use cspace_wasm::doorway::Doorway;
use serde::Deserialize;
use wasm_bindgen_test::*;

mod common;
use common::{act, screen, set};

#[derive(Deserialize, Debug)]
#[serde(rename_all = "camelCase")]
struct Readout {
    disc: String,
    radius: f64,
    custom_radius: f64,
    free_area: f64,
    crate_cobstacle_area: f64,
    crate_chord_area: f64,
    clearance_per_side: f64,
    free_components: usize,
    path_exists: bool,
    path_length: Option<f64>,
    path: Vec<[f64; 2]>,
    closing_radius: f64,
    #[serde(rename = "crate")]
    crate_centre: [f64; 2],
    start: [f64; 2],
    goal: [f64; 2],
    start_component: Option<u32>,
    goal_component: Option<u32>,
}

fn read(d: &Doorway) -> Readout {
    serde_wasm_bindgen::from_value(d.readout().map_err(|_| "readout").unwrap()).unwrap()
}

fn yours(r: f64) -> Doorway {
    let mut d = Doorway::new();
    set(&mut d, "radius", &r.to_string()).unwrap();
    set(&mut d, "disc", "custom").unwrap();
    d
}

#[wasm_bindgen_test]
fn the_chapter_numbers() {
    let mut d = Doorway::new();
    let r = read(&d);
    assert_eq!((r.disc.as_str(), r.radius), ("rusty", 0.11));
    assert!(
        (r.crate_cobstacle_area - 0.7240).abs() < 5e-5,
        "{}",
        r.crate_cobstacle_area
    );
    assert!(r.crate_chord_area < r.crate_cobstacle_area);
    assert!((r.clearance_per_side - 0.19).abs() < 1e-9);
    assert_eq!((r.free_components, r.path_exists), (1, true));
    set(&mut d, "disc", "point").unwrap();
    let p = read(&d);
    assert!((p.free_area - 19.60).abs() < 1e-9, "{}", p.free_area);
    assert_eq!((p.radius, p.free_components), (0.0, 1));
    let y = read(&yours(0.35));
    assert_eq!(
        (y.free_components, y.path_exists, y.path_length),
        (2, false, None)
    );
    assert!(
        y.start_component.is_some()
            && y.goal_component.is_some()
            && y.start_component != y.goal_component
    );
}

#[wasm_bindgen_test]
fn the_doorway_closes_at_030() {
    let d = Doorway::new();
    assert!((closing_radius(&Room::preset(), 1e-7) - 0.30).abs() < 1e-6);
    assert!((read(&d).closing_radius - 0.30).abs() < 1e-6);
}

#[wasm_bindgen_test]
fn a_path_up_to_029_and_none_from_031() {
    let room = Room::preset();
    for r in [0.0, 0.11, 0.2, 0.29] {
        let v = read(&yours(r));
        assert!(v.path_exists && v.path.len() >= 2, "a path at r = {r}");
        let pts: Vec<Vec2> = v.path.iter().map(|p| v2(p[0], p[1])).collect();
        assert_eq!((pts[0], *pts.last().unwrap()), (room.start, room.goal));
        for w in pts.windows(2) {
            assert!(
                is_segment_free(&room, r, w[0], w[1]),
                "r = {r}: the path keeps more than r from everything"
            );
        }
        assert_eq!(v.path_length, readout(&room, r).path_length);
    }
    for r in [0.31, 0.35, 0.5] {
        let v = read(&yours(r));
        assert!(!v.path_exists && v.path.is_empty(), "no path at r = {r}");
    }
}

#[wasm_bindgen_test]
fn components_one_one_two() {
    let mut counts = Vec::new();
    for disc in ["point", "rusty"] {
        let mut d = Doorway::new();
        set(&mut d, "disc", disc).unwrap();
        counts.push(read(&d).free_components);
    }
    counts.push(read(&yours(0.35)).free_components);
    assert_eq!(counts, [1, 1, 2]);
}

#[wasm_bindgen_test]
fn a_crate_drag_changes_the_free_area_as_the_core_computes() {
    let mut d = Doorway::new();
    d.resize(&[440.0, 558.0], 1.0);
    let before = read(&d);
    let c = before.crate_centre;
    let s = screen(&d, 0, c[0], c[1]);
    assert_eq!(d.pointer_down(0, s[0], s[1]), "crate");
    let t = screen(&d, 0, 0.5, 2.7);
    assert!(d
        .pointer_move(0, (s[0] + t[0]) / 2.0, (s[1] + t[1]) / 2.0)
        .map_err(|_| "move")
        .unwrap());
    assert!(d.pointer_move(0, t[0], t[1]).map_err(|_| "move").unwrap());
    d.release();
    let after = read(&d);
    let at = v2(after.crate_centre[0], after.crate_centre[1]);
    assert!((at - v2(0.5, 2.7)).norm() < 1e-9, "{at:?}");
    let moved = Room::preset().with_crate_at(at);
    assert_eq!(after.free_area, free_area(&moved, RUSTY_RADIUS));
    assert!(
        after.free_area > before.free_area + 0.1,
        "{} vs {}",
        after.free_area,
        before.free_area
    );
    let core = readout(&moved, RUSTY_RADIUS);
    assert_eq!(
        (
            after.free_components,
            after.path_exists,
            after.path_length,
            after.clearance_per_side
        ),
        (
            core.free_components,
            core.path_exists,
            core.path_length,
            core.clearance_per_side
        )
    );
    assert!(
        (after.crate_cobstacle_area - inflated_area(&moved.crate_, RUSTY_RADIUS)).abs() < 1e-12
    );
    // Keyboard: the start one step right.
    act(&mut d, "pick", &[1.0]).unwrap();
    assert!(d.key(0, "ArrowRight", true).map_err(|_| "key").unwrap());
    assert_eq!(read(&d).start, [1.1, 1.0]);
    assert_eq!(read(&d).goal, [3.0, 4.0]);
}

#[wasm_bindgen_test]
fn bad_values_keep_the_previous_state() {
    let mut d = yours(0.2);
    for r in [f64::NAN, -0.1, 0.6, f64::INFINITY] {
        assert!(
            set(&mut d, "radius", &r.to_string()).is_err(),
            "radius {r} refused"
        );
    }
    assert!(set(&mut d, "disc", "huge").is_err());
    assert!(act(&mut d, "door", &[]).is_err());
    let r = read(&d);
    assert_eq!(
        (r.disc.as_str(), r.radius, r.custom_radius),
        ("custom", 0.2, 0.2)
    );
}
