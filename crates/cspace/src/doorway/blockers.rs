//! Exact connectivity of the disc room: start and goal are joined at radius r iff both are free and no cycle of
//! overlapping grown obstacles separates them (the nerve of the blockers and their winding numbers). The closing
//! radius and the doorway's width follow from it, without a lattice.
use alloc::vec;
use alloc::vec::Vec;

use super::field::{clearance, Field};
use super::Room;
use crate::math::{closest_on_segment, cross, norm, orient, point_segment_dist_sq, segments_meet};
use crate::math::{v2, Vec2};

/// The convex blockers: the four room sides as half-planes (left, bottom, right, top), each wall, the crate; and for
/// every pair its distance with a closest pair of points (a common point when they meet).
pub(crate) struct Blockers {
    links: Vec<(usize, usize, f64, Vec2, Vec2)>,
    count: usize,
}

fn edges_of(v: &[Vec2]) -> impl Iterator<Item = (Vec2, Vec2)> + '_ {
    let n = v.len();
    let m = if n <= 2 { 1 } else { n };
    (0..m).map(move |i| (v[i], v[(i + 1) % n]))
}

fn poly_contains(v: &[Vec2], p: Vec2) -> bool {
    v.len() >= 3 && (0..v.len()).all(|i| orient(v[i], v[(i + 1) % v.len()], p) >= 0.0)
}

/// A point where the meeting closed segments [a, b] and [c, d] share.
fn meeting_point(a: Vec2, b: Vec2, c: Vec2, d: Vec2) -> Vec2 {
    let mut cands = vec![a, b, c, d];
    let (e, f) = (b - a, d - c);
    let den = cross(e, f);
    if den != 0.0 {
        let s = (cross(c - a, f) / den).clamp(0.0, 1.0);
        cands.push(a + e * s);
    }
    let bad = |p: Vec2| point_segment_dist_sq(p, a, b).max(point_segment_dist_sq(p, c, d));
    cands
        .into_iter()
        .min_by(|p, q| bad(*p).total_cmp(&bad(*q)))
        .unwrap_or(a)
}

/// Distance between two convex sets given as 1, 2 or ≥ 3 (counterclockwise) vertices, with a closest pair.
fn closest_pair(a: &[Vec2], b: &[Vec2]) -> (f64, Vec2, Vec2) {
    for (p0, p1) in edges_of(a) {
        for (q0, q1) in edges_of(b) {
            if segments_meet(p0, p1, q0, q1) {
                let m = meeting_point(p0, p1, q0, q1);
                return (0.0, m, m);
            }
        }
    }
    if poly_contains(a, b[0]) {
        return (0.0, b[0], b[0]);
    }
    if poly_contains(b, a[0]) {
        return (0.0, a[0], a[0]);
    }
    // Vertices of a against edges of b, then vertices of b against edges of a (the pair kept as (on a, on b)).
    let mut best = (f64::INFINITY, a[0], b[0]);
    for (from, to, flip) in [(a, b, false), (b, a, true)] {
        for &p in from {
            for (q0, q1) in edges_of(to) {
                let q = closest_on_segment(p, q0, q1);
                let d = norm(p - q);
                if d < best.0 {
                    best = if flip { (d, q, p) } else { (d, p, q) };
                }
            }
        }
    }
    best
}

impl Blockers {
    pub fn new(room: &Room) -> Blockers {
        let [x0, y0, x1, y1] = room.bounds;
        let mut shapes: Vec<Vec<Vec2>> = room
            .walls
            .iter()
            .map(|&(a, b)| if a == b { vec![a] } else { vec![a, b] })
            .collect();
        shapes.push(room.crate_.vertices().to_vec());
        // Sides as half-planes {p : n·p ≥ c} with n the outward normal.
        let sides = [
            (v2(-1.0, 0.0), -x0),
            (v2(0.0, -1.0), -y0),
            (v2(1.0, 0.0), x1),
            (v2(0.0, 1.0), y1),
        ];
        let corners = [v2(x0, y0), v2(x1, y0), v2(x1, y1), v2(x0, y1)];
        let (xm, ym) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
        let mut links = Vec::new();
        for i in 0..4 {
            for j in i + 1..4 {
                let link = match (i, j) {
                    (0, 2) => (x1 - x0, v2(x0, ym), v2(x1, ym)),
                    (1, 3) => (y1 - y0, v2(xm, y0), v2(xm, y1)),
                    // Adjacent sides share the corner between them: left–bottom (x0,y0), bottom–right (x1,y0), ...
                    (0, 1) => (0.0, corners[0], corners[0]),
                    (1, 2) => (0.0, corners[1], corners[1]),
                    (2, 3) => (0.0, corners[2], corners[2]),
                    _ => (0.0, corners[3], corners[3]),
                };
                links.push((i, j, link.0, link.1, link.2));
            }
        }
        for (k, s) in shapes.iter().enumerate() {
            for (i, &(n, c)) in sides.iter().enumerate() {
                let v = s
                    .iter()
                    .copied()
                    .max_by(|p, q| n.dot(p).total_cmp(&n.dot(q)))
                    .unwrap_or(s[0]);
                let gap = c - n.dot(&v);
                let link = if gap <= 0.0 {
                    (0.0, v, v)
                } else {
                    (gap, v + n * gap, v)
                };
                links.push((i, 4 + k, link.0, link.1, link.2));
            }
            for (l, t) in shapes.iter().enumerate().skip(k + 1) {
                let (d, p, q) = closest_pair(s, t);
                links.push((4 + k, 4 + l, d, p, q));
            }
        }
        Blockers {
            links,
            count: 4 + shapes.len(),
        }
    }

    /// Whether the grown blockers separate p from q at radius r. Blockers i, j overlap once r ≥ d_ij / 2; by the
    /// nerve theorem every 1-cycle of their union is a sum of cycles of the overlap graph, realised as the closed
    /// polyline through the links' closest points (straight inside each convex blocker). p and q (both outside the
    /// union) are separated iff some fundamental cycle winds differently around them (Alexander duality).
    fn separate(&self, r: f64, p: Vec2, q: Vec2) -> bool {
        let n = self.count;
        let mut adj: Vec<Vec<(usize, usize)>> = vec![Vec::new(); n];
        for (e, &(i, j, d, ..)) in self.links.iter().enumerate() {
            if d <= 2.0 * r {
                adj[i].push((j, e));
                adj[j].push((i, e));
            }
        }
        let mut parent: Vec<Option<(usize, usize)>> = vec![None; n];
        let mut depth = vec![usize::MAX; n];
        let mut tree_edge = vec![false; self.links.len()];
        for root in 0..n {
            if depth[root] != usize::MAX {
                continue;
            }
            depth[root] = 0;
            let mut queue = vec![root];
            let mut head = 0;
            while head < queue.len() {
                let u = queue[head];
                head += 1;
                for &(w, e) in &adj[u] {
                    if depth[w] == usize::MAX {
                        depth[w] = depth[u] + 1;
                        parent[w] = Some((u, e));
                        tree_edge[e] = true;
                        queue.push(w);
                    }
                }
            }
        }
        let point_on = |e: usize, node: usize| {
            let (i, _, _, a, b) = self.links[e];
            if node == i {
                a
            } else {
                b
            }
        };
        for (e, &(i, j, d, ..)) in self.links.iter().enumerate() {
            if d > 2.0 * r || tree_edge[e] {
                continue;
            }
            // Cycle: i → … → lca → … → j → i.
            let (mut up_i, mut up_j) = (Vec::new(), Vec::new());
            let (mut a, mut b) = (i, j);
            while a != b {
                if depth[a] >= depth[b] {
                    let Some((pa, ea)) = parent[a] else { break };
                    up_i.push((ea, a, pa));
                    a = pa;
                } else {
                    let Some((pb, eb)) = parent[b] else { break };
                    up_j.push((eb, pb, b));
                    b = pb;
                }
            }
            let mut loop_pts = Vec::new();
            for &(ed, from, to) in up_i.iter().chain(up_j.iter().rev()) {
                loop_pts.push(point_on(ed, from));
                loop_pts.push(point_on(ed, to));
            }
            loop_pts.push(point_on(e, j));
            loop_pts.push(point_on(e, i));
            if winding(&loop_pts, p) != winding(&loop_pts, q) {
                return true;
            }
        }
        false
    }

    /// The critical radii d_ij / 2 at which two blockers start to overlap.
    fn critical_radii(&self) -> impl Iterator<Item = f64> + '_ {
        self.links.iter().map(|l| 0.5 * l.2)
    }
}

/// Winding number of the closed polyline around p.
fn winding(poly: &[Vec2], p: Vec2) -> i32 {
    let n = poly.len();
    let mut w = 0;
    for k in 0..n {
        let (a, b) = (poly[k], poly[(k + 1) % n]);
        if a.y <= p.y {
            if b.y > p.y && orient(a, b, p) > 0.0 {
                w += 1;
            }
        } else if b.y <= p.y && orient(a, b, p) < 0.0 {
            w -= 1;
        }
    }
    w
}

/// Exact: start and goal are free and no chain of grown obstacles separates them.
pub(crate) fn connected_exact(room: &Room, blockers: &Blockers, r: f64) -> bool {
    let f = Field::new(room, r);
    f.free(room.start) && f.free(room.goal) && !blockers.separate(r, room.start, room.goal)
}

/// Half the narrowest blocker gap between start and goal: the smallest r at which grown obstacles separate them,
/// bracketed by bisection to tol and then snapped to the critical radius d_ij / 2 inside the bracket.
pub(crate) fn bottleneck(room: &Room, blockers: &Blockers, tol: f64) -> f64 {
    let [x0, y0, x1, y1] = room.bounds;
    let rmax = 0.5 * (x1 - x0).min(y1 - y0);
    let sep = |r: f64| blockers.separate(r, room.start, room.goal);
    if sep(0.0) {
        return 0.0;
    }
    if !sep(rmax) {
        return rmax;
    }
    let (mut lo, mut hi) = (0.0, rmax);
    let mut iter = 0;
    while hi - lo > tol && iter < 200 {
        let mid = 0.5 * (lo + hi);
        if sep(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
        iter += 1;
    }
    let slack = 1e-12 * (1.0 + hi);
    blockers
        .critical_radii()
        .filter(|&c| c >= lo - slack && c <= hi + slack && sep(c))
        .fold(hi, f64::min)
}

fn sane_tol(tol: f64) -> f64 {
    if tol.is_nan() || tol <= 0.0 {
        1e-9
    } else {
        tol.max(1e-15)
    }
}

/// The width of the doorway: twice the smallest radius at which the grown obstacles (walls, crate, room sides) close
/// a chain between start and goal; 0.6 m for the preset. An invalid room gives 0.
pub fn doorway_gap(room: &Room) -> f64 {
    if room.validate().is_err() {
        return 0.0;
    }
    2.0 * bottleneck(room, &Blockers::new(room), 1e-12)
}

/// The radius at which start and goal fall into different components of C-free (0.30 m for the preset).
///
/// Criterion (exact, not on a grid): start and goal are connected at r iff both are free and no cycle of grown
/// obstacles separates them. Grown convex obstacles i, j overlap iff r ≥ d_ij / 2; each fundamental cycle of the
/// overlap graph is realised as a closed polyline inside the union (straight through each convex obstacle, along the
/// closest-point segment between overlapping ones) and separates start from goal iff its winding numbers around them
/// differ. The predicate is monotone in r; it is bisected to `tol` and snapped to the critical radius (d_ij / 2 or the
/// clearance of start or goal) it brackets. Connected exactly for r below the returned value.
pub fn closing_radius(room: &Room, tol: f64) -> f64 {
    if room.validate().is_err() {
        return 0.0;
    }
    let b = bottleneck(room, &Blockers::new(room), sane_tol(tol));
    b.min(clearance(room, room.start))
        .min(clearance(room, room.goal))
        .max(0.0)
}
