//! The star algorithm QO(θ) = WO ⊖ R(0,0,θ) as a merge of two sorted normal lists (Choset App. F.3–F.4),
//! its brute-force twin and SE(2) slices.
use alloc::vec::Vec;

use crate::contact::ContactKind;
use crate::math::Vec2;
use crate::math::{angle_0_tau, PI};
use crate::polygon::{convex_hull, remove_collinear, ConvexPolygon, PolygonError};

/// Whose edge an entry of the merged normal list is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    Robot,
    Obstacle,
}

/// One entry of the merged list: edge `edge` of `source`, whose (negated, for the robot) normal has angle `angle`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NormalEntry {
    pub source: Source,
    pub edge: usize,
    /// In [0, 2π).
    pub angle: f64,
}

/// One step of the scan: the merged entry consumed, the edge slid from `from` to `to`, and the contact that did it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StarStep {
    pub entry: NormalEntry,
    pub from: Vec2,
    pub to: Vec2,
    /// Type A: robot edge i slides along obstacle vertex j. Type B: obstacle edge j slides along robot vertex i.
    pub contact: ContactKind,
}

/// The whole construction, for the Minkowski Studio to step through.
#[derive(Debug, Clone, PartialEq)]
pub struct StarResult {
    /// The merged normal list, in scan order (n_R + n_W entries).
    pub merged: Vec<NormalEntry>,
    /// The start point o_j − r_i (the pair extreme in +x), then one point per step but the last (which closes).
    pub emitted: Vec<Vec2>,
    /// One step per merged entry.
    pub steps: Vec<StarStep>,
    /// QO(θ): the emitted points with collinear ones dropped, counterclockwise.
    pub polygon: ConvexPolygon,
}

/// Negated robot normals and obstacle normals, each rotated to start at its smallest angle.
fn sorted_normals(
    robot: &ConvexPolygon,
    obstacle: &ConvexPolygon,
) -> (Vec<NormalEntry>, Vec<NormalEntry>) {
    let list = |p: &ConvexPolygon, source: Source, sign: f64| {
        let mut l: Vec<NormalEntry> = (0..p.len())
            .map(|e| NormalEntry {
                source,
                edge: e,
                angle: angle_0_tau(p.normal(e) * sign),
            })
            .collect();
        let k = (0..l.len())
            .min_by(|&a, &b| l[a].angle.total_cmp(&l[b].angle))
            .unwrap_or(0);
        l.rotate_left(k);
        l
    };
    (
        list(robot, Source::Robot, -1.0),
        list(obstacle, Source::Obstacle, 1.0),
    )
}

/// QO(θ) = WO ⊖ R(0,0,θ) by the star algorithm (App. F.3, Derivation 4): merge the negated robot normals with the
/// obstacle normals by angle (robot first on ties) and walk the merged list once, O(n_R + n_W).
pub fn star(robot: &ConvexPolygon, theta: f64, obstacle: &ConvexPolygon) -> StarResult {
    let r = robot.transformed(0.0, 0.0, theta);
    let (rs, os) = sorted_normals(&r, obstacle);
    let mut merged = Vec::with_capacity(rs.len() + os.len());
    let (mut a, mut b) = (0, 0);
    while a < rs.len() || b < os.len() {
        if b >= os.len() || (a < rs.len() && rs[a].angle <= os[b].angle) {
            merged.push(rs[a]);
            a += 1;
        } else {
            merged.push(os[b]);
            b += 1;
        }
    }
    let (mut i, mut j) = (rs[0].edge, os[0].edge);
    let diff = |j: usize, i: usize| obstacle.vertex(j) - r.vertex(i);
    let mut emitted = alloc::vec![diff(j, i)];
    let mut steps = Vec::with_capacity(merged.len());
    for e in &merged {
        let from = diff(j, i);
        let contact = match e.source {
            Source::Robot => {
                let c = ContactKind::A {
                    robot_edge: e.edge,
                    obstacle_vertex: j,
                };
                i = (e.edge + 1) % r.len();
                c
            }
            Source::Obstacle => {
                let c = ContactKind::B {
                    obstacle_edge: e.edge,
                    robot_vertex: i,
                };
                j = (e.edge + 1) % obstacle.len();
                c
            }
        };
        let to = diff(j, i);
        steps.push(StarStep {
            entry: *e,
            from,
            to,
            contact,
        });
        emitted.push(to);
    }
    emitted.pop(); // the scan closes on its start
    let polygon = ConvexPolygon::try_new(remove_collinear(&emitted))
        // Floating-point ties can leave a sliver turn; the hull of the same points is then the answer.
        .or_else(|_| convex_hull(&emitted))
        .unwrap_or_else(|_| obstacle.clone());
    StarResult {
        merged,
        emitted,
        steps,
        polygon,
    }
}

/// All n_R · n_W differences o_j − r_i(θ) (eq. F.7's points), obstacle vertex by obstacle vertex.
pub fn differences(robot: &ConvexPolygon, theta: f64, obstacle: &ConvexPolygon) -> Vec<Vec2> {
    let r = robot.transformed(0.0, 0.0, theta);
    let mut pts = Vec::with_capacity(r.len() * obstacle.len());
    for &o in obstacle.vertices() {
        for &v in r.vertices() {
            pts.push(o - v);
        }
    }
    pts
}

/// Eq. F.7 read literally: the convex hull of all n_R · n_W differences o_j − r_i. The oracle `star` must equal.
///
/// # Errors
/// Only for degenerate input (never for valid polygons).
pub fn minkowski_bruteforce(
    robot: &ConvexPolygon,
    theta: f64,
    obstacle: &ConvexPolygon,
) -> Result<ConvexPolygon, PolygonError> {
    convex_hull(&differences(robot, theta, obstacle))
}

/// Whether two polygons have the same vertices in the same cyclic order, to `tol` per coordinate.
pub fn same_polygon(a: &ConvexPolygon, b: &ConvexPolygon, tol: f64) -> bool {
    if a.len() != b.len() {
        return false;
    }
    let n = a.len();
    (0..n).any(|shift| (0..n).all(|k| (a.vertex(k) - b.vertex(k + shift)).amax() <= tol))
}

/// App. F.4: QO ⊂ SE(2) as n exact slices QO(θ_k), θ_k = −π + 2πk/n. Each slice is exact; the gaps are untested.
pub fn se2_slices(
    robot: &ConvexPolygon,
    obstacle: &ConvexPolygon,
    n: usize,
) -> Vec<(f64, ConvexPolygon)> {
    (0..n)
        .map(|k| {
            let theta = PI * (2.0 * k as f64 - n as f64) / n as f64;
            (theta, star(robot, theta, obstacle).polygon)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::v2;

    #[test]
    fn parallel_edges_emit_collinear_points() {
        let robot =
            ConvexPolygon::try_new(alloc::vec![v2(0., 0.), v2(0.2, 0.), v2(0., 0.2)]).unwrap();
        let obs = ConvexPolygon::try_rect(1.0, 1.0, 2.0, 2.0).unwrap();
        let s = star(&robot, 0.0, &obs);
        assert_eq!(s.emitted.len(), 7);
        assert_eq!(s.polygon.len(), 5);
    }
}
