//! The Minkowski Studio handle under node (wasm-pack test --node): the readouts the element shows, through the same
//! handle, held to the chapter's numbers and to the core.
use cspace::gjk::{gjk, Rounded};
use cspace::math::rad;
use cspace::rng::SplitMix64;
use cspace::{v2, ConvexPolygon, Vec2};
use cspace_wasm::studio::Studio;
use serde::Deserialize;
use wasm_bindgen_test::*;

mod common;
use common::{act, set};

#[derive(Deserialize, Debug)]
#[serde(rename_all = "camelCase")]
struct Merged {
    label: String,
    angle_deg: f64,
}

#[derive(Deserialize, Debug)]
#[serde(rename_all = "camelCase")]
struct Step {
    index: usize,
    kind: String,
    label: String,
    from: [f64; 2],
    to: [f64; 2],
}

#[derive(Deserialize, Debug)]
#[serde(rename_all = "camelCase")]
struct Row {
    kind: String,
    label: String,
    value: f64,
    holds: bool,
}

#[derive(Deserialize, Debug)]
#[serde(rename_all = "camelCase")]
struct Gjk {
    distance: f64,
    iterations: u32,
    witness_a: [f64; 2],
    witness_b: [f64; 2],
    intersecting: bool,
    shown: usize,
}

#[derive(Deserialize, Debug)]
#[serde(rename_all = "camelCase")]
struct Readout {
    mode: String,
    theta: f64,
    at: Option<String>,
    robot: Vec<[f64; 2]>,
    obstacle: Vec<[f64; 2]>,
    vertex_count: usize,
    vertices: Vec<[f64; 2]>,
    area: f64,
    brute_force_agrees: bool,
    step: usize,
    steps: usize,
    merged: Vec<Merged>,
    emitted: Vec<[f64; 2]>,
    current: Option<Step>,
    contacts: Vec<Row>,
    collision: bool,
    separating: Option<String>,
    gjk: Gjk,
    slices: usize,
}

fn read(s: &Studio) -> Readout {
    serde_wasm_bindgen::from_value(s.readout().map_err(|_| "readout").unwrap()).unwrap()
}

fn near(a: [f64; 2], b: [f64; 2]) -> bool {
    (a[0] - b[0]).abs() < 1e-12 && (a[1] - b[1]).abs() < 1e-12
}

fn json(p: &ConvexPolygon) -> String {
    let v: Vec<String> = p
        .vertices()
        .iter()
        .map(|q| format!("[{:?},{:?}]", q.x, q.y))
        .collect();
    format!("[{}]", v.join(","))
}

#[wasm_bindgen_test]
fn star_preset_merge_points_and_counts() {
    let mut s = Studio::new("star").map_err(|_| "star").unwrap();
    let r = read(&s);
    assert_eq!(
        (r.mode.as_str(), r.theta, r.steps, r.step),
        ("star", 0.0, 7, 7)
    );
    let want = [0.0, 0.0, 90.0, 90.0, 180.0, 225.0, 270.0];
    assert_eq!(r.merged.len(), 7);
    for (e, w) in r.merged.iter().zip(want) {
        assert!((e.angle_deg - w).abs() < 1e-9, "{:?}", r.merged);
    }
    assert_eq!(r.merged[0].label, "−n3R");
    let emitted = [
        [2.0, 0.8],
        [2.0, 1.0],
        [2.0, 2.0],
        [1.8, 2.0],
        [0.8, 2.0],
        [0.8, 1.0],
        [1.0, 0.8],
    ];
    assert_eq!(r.emitted.len(), 7);
    for (a, b) in r.emitted.iter().zip(emitted) {
        assert!(near(*a, b), "{:?}", r.emitted);
    }
    assert_eq!(r.vertex_count, 5);
    assert!(r.vertices.iter().any(|v| near(*v, [0.8, 1.0])));
    assert!(
        !r.vertices.iter().any(|v| near(*v, [2.0, 1.0])),
        "collinear points dropped"
    );
    assert!((r.area - 1.42).abs() < 1e-12, "{}", r.area);
    assert!(r.brute_force_agrees);
    // Stepping from the start: the first two steps are Type A then Type B.
    assert!(act(&mut s, "step", &[0.0]).unwrap());
    assert!(read(&s).current.is_none());
    assert!(act(&mut s, "next", &[]).unwrap());
    let c = read(&s).current.unwrap();
    assert_eq!(
        (c.index, c.kind.as_str(), c.label.as_str()),
        (1, "A", "E3R, o1")
    );
    assert!(near(c.from, [2.0, 0.8]) && near(c.to, [2.0, 1.0]));
    assert!(act(&mut s, "next", &[]).unwrap());
    assert_eq!(read(&s).current.unwrap().label, "E1W, r1");
    // 30°: seven vertices, still the brute-force hull.
    set(&mut s, "theta", "30").unwrap();
    let r = read(&s);
    assert_eq!((r.vertex_count, r.theta), (7, 30.0));
    assert!(r.brute_force_agrees);
    set(&mut s, "mode", "stack").unwrap();
    assert_eq!(read(&s).slices, 24);
    assert!(set(&mut s, "mode", "cube").is_err());
}

#[wasm_bindgen_test]
fn f7_values_at_qa_and_qb() {
    let mut s = Studio::new("contacts_f7").map_err(|_| "f7").unwrap();
    let want: [(&str, f64, f64); 7] = [
        ("E1R, o4", -0.658, -0.575),
        ("E2R, o1", -0.565, -0.233),
        ("E3R, o2", -1.236, -1.715),
        ("E1W, r3", -0.800, -0.800),
        ("E2W, r1", -1.200, -1.700),
        ("E3W, r1", -0.700, -0.700),
        ("E4W, r2", -0.400, 0.100),
    ];
    let r = read(&s);
    assert_eq!(r.at.as_deref(), Some("qa"));
    assert_eq!(r.contacts.len(), 7);
    assert_eq!(r.contacts.iter().filter(|c| c.kind == "A").count(), 3);
    for (c, w) in r.contacts.iter().zip(want) {
        assert_eq!(c.label, w.0);
        assert!((c.value - w.1).abs() < 5e-4, "{} {}", c.label, c.value);
        assert!(c.holds);
    }
    assert!(r.collision && r.gjk.intersecting && r.separating.is_none());
    set(&mut s, "at", "qb").unwrap();
    let r = read(&s);
    for (c, w) in r.contacts.iter().zip(want) {
        assert!((c.value - w.2).abs() < 5e-4, "{} {}", c.label, c.value);
        assert_eq!(c.holds, w.2 < 0.0);
    }
    assert!(!r.collision);
    assert_eq!(r.separating.as_deref(), Some("E4W, r2"));
    assert!(!r.gjk.intersecting && (r.gjk.distance - 0.1).abs() < 1e-12);
    assert!(set(&mut s, "at", "qz").is_err());
}

fn random_convex(rng: &mut SplitMix64, centre: Vec2, size: f64) -> ConvexPolygon {
    rng.convex_polygon(centre, size)
}

#[wasm_bindgen_test]
fn gjk_equals_the_core_on_50_seeded_pairs() {
    let mut rng = SplitMix64::new(2026_0005);
    let mut s = Studio::new("star").map_err(|_| "star").unwrap();
    let (mut overlaps, mut max_iter) = (0, 0);
    for _ in 0..50 {
        let size = rng.range(0.1, 0.6);
        let robot = random_convex(&mut rng, v2(0.0, 0.0), size);
        let centre = v2(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
        let obstacle = random_convex(&mut rng, centre, 0.7);
        let (x, y, th) = (
            rng.range(-1.5, 1.5),
            rng.range(-1.5, 1.5),
            rng.range(-180.0, 180.0),
        );
        set(&mut s, "robot", &json(&robot)).unwrap();
        set(&mut s, "obstacle", &json(&obstacle)).unwrap();
        set(&mut s, "theta", &th.to_string()).unwrap();
        set(&mut s, "pose", &format!("[{x}, {y}]")).unwrap();
        let placed = robot.transformed(x, y, rad(th));
        let core = gjk(&Rounded::polygon(&placed), &Rounded::polygon(&obstacle));
        let g = read(&s).gjk;
        assert_eq!(g.distance, core.distance);
        assert_eq!(g.iterations, core.iterations);
        assert_eq!(g.intersecting, core.intersecting);
        assert_eq!(g.witness_a, [core.witness_a.x, core.witness_a.y]);
        assert_eq!(g.witness_b, [core.witness_b.x, core.witness_b.y]);
        assert_eq!(g.shown as u32, g.iterations, "the answer is on display");
        assert!(g.iterations as usize <= robot.len() + obstacle.len());
        overlaps += g.intersecting as usize;
        max_iter = max_iter.max(g.iterations);
        let r = read(&s);
        assert_eq!(
            r.collision, g.intersecting,
            "the contact table agrees with GJK"
        );
        assert!(r.brute_force_agrees);
    }
    assert!(overlaps > 0 && overlaps < 50, "{overlaps} overlaps");
    assert!(max_iter >= 2, "{max_iter}");
}

#[wasm_bindgen_test]
fn refused_edits_keep_the_previous_polygon() {
    let mut s = Studio::new("star").map_err(|_| "star").unwrap();
    let before = read(&s);
    // o1 = (2, 1) pulled across the diagonal: a right turn.
    let err = act(&mut s, "move-vertex", &[1.0, 0.0, 1.3, 1.6]);
    assert!(err.is_err());
    let r = read(&s);
    assert_eq!(r.obstacle, before.obstacle);
    assert_eq!((r.vertex_count, r.area), (before.vertex_count, before.area));
    // Attributes too: a clockwise robot, broken JSON, a non-convex obstacle.
    assert!(set(&mut s, "robot", "[[0,0],[0,0.2],[0.2,0]]").is_err());
    assert!(set(&mut s, "obstacle", "[[0,0],[1,0]").is_err());
    assert!(set(&mut s, "obstacle", "[[0,0],[2,0],[1,0.2],[2,2],[0,2]]").is_err());
    assert!(set(&mut s, "obstacle", "{\"x\": 1}").is_err());
    let r = read(&s);
    assert_eq!((r.robot, r.obstacle), (before.robot, before.obstacle));
    // A valid edit goes through.
    assert!(act(&mut s, "move-vertex", &[1.0, 0.0, 2.3, 0.9]).unwrap());
    assert!(near(read(&s).obstacle[0], [2.3, 0.9]));
}
