//! The chapter's scenes (the data of the project's `presets.json`, as Rust, so nothing is read at run time).
use alloc::string::ToString;
use alloc::vec::Vec;

use crate::math::{v2, Vec2};
use crate::polygon::ConvexPolygon;
use crate::robot::{Arm, T2};
use crate::scene::{Obstacle, Query, Scene};

/// The names `Scene` presets answer to.
pub const SCENE_PRESETS: [&str; 5] = ["micro", "workbench", "lab", "buried", "needle"];
/// Every preset name, scenes and the other widgets' presets.
pub const ALL_PRESETS: [&str; 11] = [
    "micro",
    "workbench",
    "lab",
    "buried",
    "needle",
    "doorway",
    "contacts_f7",
    "star",
    "inflate",
    "jacobian",
    "rod",
];

fn rect(name: &str, r: [f64; 4]) -> Obstacle {
    Obstacle {
        name: name.to_string(),
        polygon: ConvexPolygon::try_rect(r[0], r[1], r[2], r[3]).expect("preset rects are valid"),
    }
}

fn arm(lengths: [f64; 2], radius: f64) -> Arm {
    Arm::try_new(lengths.to_vec(), radius).expect("preset arms are valid")
}

/// A scene preset: `micro`, `workbench`, `lab`, `buried` (a thick arm with a short second link, and two small
/// blocks each of which a link can swallow whole: see [`crate::naive`]) or `needle` (a thin arm and a 4 mm needle
/// whose C-obstacle is a sliver thinner than a 1° cell: the raster's shortest path slips through it between cell
/// centres, see [`crate::certify`]).
pub fn scene(name: &str) -> Option<Scene> {
    let post = || rect("post", [1.35, -0.05, 1.45, 0.05]);
    let shelf = || rect("shelf", [-1.0, -1.5, -0.2, -1.45]);
    let (arm, obstacles, query) = match name {
        "micro" => (
            arm([1.0, 1.0], 0.0),
            alloc::vec![rect("square", [1.4, -0.1, 1.6, 0.1])],
            None,
        ),
        "workbench" => (
            arm([1.0, 1.0], 0.03),
            alloc::vec![rect("block", [0.5, 1.0, 1.0, 1.5]), post(), shelf()],
            None,
        ),
        "lab" => (
            arm([1.0, 1.0], 0.03),
            alloc::vec![
                rect("block", [0.55, 0.15, 0.95, 0.55]),
                rect("clamp", [-0.7, 0.4, -0.4, 0.7]),
                post(),
                shelf()
            ],
            Some(Query {
                start: T2::from_deg(90.0, 57.0),
                goal: T2::from_deg(-90.0, 57.0),
            }),
        ),
        "buried" => (
            arm([1.0, 0.5], 0.1),
            alloc::vec![
                rect("pin", [0.51, -0.04, 0.59, 0.04]),
                rect("peg", [-0.04, -1.29, 0.04, -1.21]),
                rect("block", [-1.0, 0.5, -0.6, 0.9]),
            ],
            None,
        ),
        "needle" => (
            arm([1.0, 1.0], 0.002),
            alloc::vec![rect("needle", [0.98, 1.0, 0.984, 1.4])],
            Some(Query {
                start: T2::from_deg(30.0, 10.0),
                goal: T2::from_deg(30.0, 90.0),
            }),
        ),
        _ => return None,
    };
    Some(Scene {
        arm,
        obstacles,
        n1: 360,
        n2: 360,
        query,
    })
}

fn poly(vs: &[[f64; 2]]) -> ConvexPolygon {
    ConvexPolygon::try_new(vs.iter().map(|p| v2(p[0], p[1])).collect())
        .expect("preset polygons are valid")
}

/// `contacts_f7`: Choset's figure F.7 with numbers: (robot, obstacle, θ, qa, qb).
pub fn contacts_f7() -> (ConvexPolygon, ConvexPolygon, f64, Vec2, Vec2) {
    (
        poly(&[[0.0, 0.0], [0.6, 0.1], [0.15, 0.5]]),
        poly(&[[1.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0]]),
        0.0,
        v2(0.8, 0.3),
        v2(0.3, 0.3),
    )
}

/// `star`: the triangle robot and the unit-square obstacle listed from (2, 1); headings 0° and 30°; 24 SE(2) slices.
pub fn star() -> (ConvexPolygon, ConvexPolygon, [f64; 2], usize) {
    (
        poly(&[[0.0, 0.0], [0.2, 0.0], [0.0, 0.2]]),
        poly(&[[2.0, 1.0], [2.0, 2.0], [1.0, 2.0], [1.0, 1.0]]),
        [0.0, 30.0],
        24,
    )
}

/// `inflate`: the square [1, 2]², radius 0.5, chord counts 32 and 720.
pub fn inflate() -> (ConvexPolygon, f64, [usize; 2]) {
    (
        poly(&[[1.0, 1.0], [2.0, 1.0], [2.0, 2.0], [1.0, 2.0]]),
        0.5,
        [32, 720],
    )
}

/// `jacobian`: lengths, q in degrees, q̇, and the θ2 of the ellipse exercise (degrees).
pub fn jacobian() -> ([f64; 2], [f64; 2], [f64; 2], f64) {
    ([1.0, 1.0], [45.0, 90.0], [1.0, 0.0], 10.0)
}

/// The names of the obstacles of a scene preset (for listings).
pub fn obstacle_names(name: &str) -> Vec<alloc::string::String> {
    scene(name)
        .map(|s| s.obstacles.into_iter().map(|o| o.name).collect())
        .unwrap_or_default()
}

/// Exercise 6's translation preset `rod`: a 1.0 × 0.2 m rod translating at a fixed heading through the 0.6 m gap
/// of a 0.2 m wall, from (0, −1.5) to (0, 1.5), the room's walls just outside `bounds`.
pub fn translation(name: &str) -> Option<crate::translate::TranslationScene> {
    if name != "rod" {
        return None;
    }
    let robot = ConvexPolygon::try_rect(-0.5, -0.1, 0.5, 0.1).expect("the rod is valid");
    Some(crate::translate::TranslationScene {
        robot,
        obstacles: alloc::vec![
            rect("wall west of the gap", [-3.0, -0.1, -0.3, 0.1]),
            rect("wall east of the gap", [0.3, -0.1, 3.0, 0.1]),
            rect("room west", [-3.3, -3.3, -3.0, 3.3]),
            rect("room east", [3.0, -3.3, 3.3, 3.3]),
            rect("room south", [-3.0, -3.3, 3.0, -3.0]),
            rect("room north", [-3.0, 3.0, 3.0, 3.3]),
        ],
        bounds: [-3.0, -3.0, 3.0, 3.0],
        theta: 0.0,
        start: v2(0.0, -1.5),
        goal: v2(0.0, 1.5),
    })
}
