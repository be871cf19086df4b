//! A deliberately naive collision test, kept to show what it misses (§3.2.2: the C-obstacle is every
//! configuration at which the robot *meets* an obstacle, overlap included). It calls a configuration a collision
//! only when the outline of a link crosses the outline of an obstacle: edge against edge, never "one inside the
//! other". Interactive C-space applets often test exactly this. It is not the collision test of this crate
//! ([`crate::contact`] and the rasterizers are); the Morph uses it only to mark where the two disagree.
//!
//! A link's outline is its capsule's boundary with each round end drawn as [`ARC_CHORDS`] chords around the arc
//! (a polygon just outside the capsule, so every edge that enters the capsule crosses it). For a chain whose base is
//! free, a link can never lie inside an obstacle without an edge crossing (the first link would cross the obstacle's
//! boundary on its way in); what the naive test misses is the other way round: an obstacle lying wholly inside a
//! thick link.
use alloc::vec::Vec;

use crate::math::{cos, sin, TAU};
use crate::math::{v2, Vec2};
use crate::raster::{BitGrid, TorusGrid};
use crate::robot::T2;
use crate::scene::Scene;

/// Chords a round end of a link's outline is drawn with.
pub const ARC_CHORDS: usize = 8;

/// The outline of the capsule of radius r about the segment [a, b], counterclockwise: the segment itself when
/// r = 0 (or a point).
pub fn outline(a: Vec2, b: Vec2, r: f64) -> Vec<Vec2> {
    if r <= 0.0 {
        return alloc::vec![a, b];
    }
    Arcs::new(r).outline(a, b).to_vec()
}

/// Points of an outline: each round end is its two tangent points and [`ARC_CHORDS`] vertices between.
const OUTLINE_POINTS: usize = 2 * ARC_CHORDS + 4;

/// The round ends' vertices as offsets in the frame of a link heading along +x (cos and sin computed once per
/// radius, not once per configuration: the naive test's pass over a raster was mostly trigonometry).
struct Arcs {
    /// The far end's points, from the right tangent point (−90° from the heading) to the left one (+90°); the near
    /// end's are these turned by 180°.
    far: [Vec2; ARC_CHORDS + 2],
}

impl Arcs {
    fn new(r: f64) -> Arcs {
        // Vertices on a circle of radius r / cos(half a chord's angle) lie outside the arc: the chords touch it.
        let step = TAU / 2.0 / ARC_CHORDS as f64;
        let out = r / cos(step / 2.0);
        let from = -TAU / 4.0;
        let mut far = [v2(0.0, 0.0); ARC_CHORDS + 2];
        far[0] = v2(cos(from), sin(from)) * r;
        for k in 0..ARC_CHORDS {
            let t = from + step * (k as f64 + 0.5);
            far[k + 1] = v2(cos(t), sin(t)) * out;
        }
        far[ARC_CHORDS + 1] = v2(cos(from + TAU / 2.0), sin(from + TAU / 2.0)) * r;
        Arcs { far }
    }

    /// The outline about [a, b] (a ≠ b; a point is taken as heading along +x), counterclockwise.
    fn outline(&self, a: Vec2, b: Vec2) -> [Vec2; OUTLINE_POINTS] {
        let d = b - a;
        let len = d.norm();
        let u = if len > 0.0 {
            d * (1.0 / len)
        } else {
            v2(1.0, 0.0)
        };
        let turn = |o: Vec2| v2(u.x * o.x - u.y * o.y, u.y * o.x + u.x * o.y);
        let mut pts = [v2(0.0, 0.0); OUTLINE_POINTS];
        let half = ARC_CHORDS + 2;
        for (k, &o) in self.far.iter().enumerate() {
            pts[k] = b + turn(o);
            pts[half + k] = a - turn(o);
        }
        pts
    }
}

/// Whether two closed polylines (each closed back to its first point) have edges that meet.
fn edges_meet(p: &[Vec2], q: &[Vec2]) -> bool {
    edges(p).any(|(a, b)| edges(q).any(|(c, d)| crate::math::segments_meet(a, b, c, d)))
}

fn edges(s: &[Vec2]) -> impl Iterator<Item = (Vec2, Vec2)> + '_ {
    let n = s.len();
    (0..n).map(move |i| (s[i], s[(i + 1) % n]))
}

fn bbox(p: &[Vec2]) -> (Vec2, Vec2) {
    p.iter().fold(
        (
            v2(f64::INFINITY, f64::INFINITY),
            v2(f64::NEG_INFINITY, f64::NEG_INFINITY),
        ),
        |(lo, hi), v| {
            (
                v2(lo.x.min(v.x), lo.y.min(v.y)),
                v2(hi.x.max(v.x), hi.y.max(v.y)),
            )
        },
    )
}

/// The naive verdict at q: some link's outline crosses some obstacle's edge.
pub fn edges_cross(scene: &Scene, q: T2) -> bool {
    edges_cross_with(scene, &Arcs::new(scene.arm.radius()), q)
}

/// [`edges_cross`] with the round ends' offsets made once for the scene's radius.
fn edges_cross_with(scene: &Scene, arcs: &Arcs, q: T2) -> bool {
    let arm = &scene.arm;
    let angles = q.angles();
    let r = arm.radius();
    (0..arm.links()).any(|k| {
        let (a, b) = arm.link_segment(&angles, k);
        let round;
        let link: &[Vec2] = if r > 0.0 {
            round = arcs.outline(a, b);
            &round
        } else {
            &[a, b]
        };
        let (lo, hi) = bbox(link);
        scene.obstacles.iter().any(|o| {
            let (olo, ohi) = o.polygon.aabb();
            let apart = olo.x > hi.x || ohi.x < lo.x || olo.y > hi.y || ohi.y < lo.y;
            !apart && edges_meet(link, o.polygon.vertices())
        })
    })
}

/// The cells of an occupied raster (the capsule test at cell centres) that the naive test calls free.
pub fn misses(scene: &Scene, occupied: &BitGrid) -> BitGrid {
    let mut out = BitGrid::new(occupied.n1(), occupied.n2());
    misses_rows(scene, occupied, 0..occupied.n1(), &mut out);
    out
}

/// [`misses`] for the θ1 rows in `rows` only, written into `out` (a widget spreads the pass over frames).
pub fn misses_rows(
    scene: &Scene,
    occupied: &BitGrid,
    rows: core::ops::Range<usize>,
    out: &mut BitGrid,
) {
    let (n1, n2) = (occupied.n1(), occupied.n2());
    let g = TorusGrid::new(n1, n2);
    let arcs = Arcs::new(scene.arm.radius());
    for i in rows.start..rows.end.min(n1) {
        occupied.for_each_run(i, true, |j0, j1| {
            for j in j0..=j1 {
                if !edges_cross_with(scene, &arcs, g.point(i, j)) {
                    out.set(i, j, true);
                }
            }
        });
    }
}

/// The obstacles lying wholly inside link k's outline at q (what the naive test cannot see).
pub fn swallowed(scene: &Scene, q: T2, k: usize) -> Vec<usize> {
    let (a, b) = scene.arm.link_segment(&q.angles(), k);
    let link = outline(a, b, scene.arm.radius());
    let inside = |p: Vec2| {
        let n = link.len();
        n > 2 && (0..n).all(|i| crate::math::orient(link[i], link[(i + 1) % n], p) >= 0.0)
    };
    (0..scene.obstacles.len())
        .filter(|&o| {
            scene.obstacles[o]
                .polygon
                .vertices()
                .iter()
                .all(|&p| inside(p))
        })
        .collect()
}
