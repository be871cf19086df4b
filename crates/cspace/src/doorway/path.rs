//! A near-shortest path for the disc: the shortest polyline of a tangent graph around the grown corners.
use alloc::collections::BinaryHeap;
use alloc::vec;
use alloc::vec::Vec;
use core::cmp::Ordering;

use super::blockers::{connected_exact, Blockers};
use super::field::Field;
use super::Room;
use crate::inflate::sane_radius;
use crate::math::{atan2, ceil, cos, norm, sin, unit, FRAC_PI_2, PI, TAU};
use crate::math::{v2, Vec2};
use crate::polygon::angle_between;

/// A collision-free polyline from start to goal and its Euclidean length, m.
#[derive(Debug, Clone, PartialEq)]
pub struct Path {
    pub points: Vec<Vec2>,
    pub length: f64,
}

struct Node {
    p: Vec2,
    /// (ring, index on the ring), or None for start and goal.
    ring: Option<(usize, usize)>,
    /// Outward radial direction and the allowed |cos| between an edge and it (near-tangent edges only).
    u: Vec2,
    tol: f64,
}

#[derive(PartialEq)]
struct Item(f64, usize);
impl Eq for Item {}
impl PartialOrd for Item {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Item {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
    }
}

/// Shortest path in a tangent graph: nodes circumscribe every grown corner (crate vertices, wall ends) with
/// `per_turn` chords per turn at radius r / cos(Δ/2) + η, so each chord keeps distance > r; edges are ring chords and
/// near-tangent segments, all checked by exact distances.
pub(crate) fn tangent_graph_path(room: &Room, r: f64, per_turn: usize) -> Option<Path> {
    let field = Field::new(room, r);
    let rings = corner_rings(room);
    let (nodes, ring_nodes) = ring_nodes(room, &field, &rings, r, per_turn);
    let adj = tangent_edges(&field, &nodes, &rings, &ring_nodes);
    let order = dijkstra(&adj, 0, 1)?;
    let points: Vec<Vec2> = order.iter().map(|&u| nodes[u].p).collect();
    let length = points.windows(2).map(|w| norm(w[1] - w[0])).sum();
    Some(Path { points, length })
}

/// A grown corner the path may wrap: (centre, first angle, angular span, closed all the way round).
type Ring = (Vec2, f64, f64, bool);

/// The crate's convex corners and both ends of every wall (a point wall is a full circle).
fn corner_rings(room: &Room) -> Vec<Ring> {
    let mut rings: Vec<Ring> = Vec::new();
    let poly = room.crate_.without_collinear();
    let n = poly.len();
    for i in 0..n {
        let (n0, n1) = (poly.normal(i + n - 1), poly.normal(i));
        let span = angle_between(n0, n1);
        if span > 1e-15 {
            rings.push((poly.vertex(i), atan2(n0.y, n0.x), span, false));
        }
    }
    for &(a, b) in &room.walls {
        let d = b - a;
        let l = norm(d);
        if l == 0.0 {
            rings.push((a, 0.0, TAU, true));
        } else {
            let nr = v2(d.y / l, -d.x / l);
            rings.push((b, atan2(nr.y, nr.x), PI, false));
            rings.push((a, atan2(-nr.y, -nr.x), PI, false));
        }
    }
    rings
}

/// Start (node 0), goal (node 1) and the free nodes of every ring; per ring, the node index of each ring position.
fn ring_nodes(
    room: &Room,
    field: &Field,
    rings: &[Ring],
    r: f64,
    per_turn: usize,
) -> (Vec<Node>, Vec<Vec<Option<usize>>>) {
    let eta = 1e-7 * room.scale();
    let end = |p: Vec2| Node {
        p,
        ring: None,
        u: v2(0.0, 0.0),
        tol: 1.0,
    };
    let mut nodes = vec![end(room.start), end(room.goal)];
    let step = TAU / per_turn.max(4) as f64;
    let mut per_ring = Vec::with_capacity(rings.len());
    for (ri, &(c, t0, span, closed)) in rings.iter().enumerate() {
        let k = (ceil(span / step - 1e-9) as usize).max(if closed { 3 } else { 1 });
        let dt = span / k as f64;
        let rho = r / cos(0.5 * dt) + eta;
        let tol = sin((2.0 * dt).min(FRAC_PI_2));
        let count = if closed { k } else { k + 1 };
        let mut idx = Vec::with_capacity(count);
        for j in 0..count {
            let u = unit(t0 + j as f64 * dt);
            let p = c + u * rho;
            idx.push(field.free(p).then(|| {
                nodes.push(Node {
                    p,
                    ring: Some((ri, j)),
                    u,
                    tol,
                });
                nodes.len() - 1
            }));
        }
        per_ring.push(idx);
    }
    (nodes, per_ring)
}

/// Free ring chords, and free near-tangent segments between nodes of different rings (and start and goal).
fn tangent_edges(
    field: &Field,
    nodes: &[Node],
    rings: &[Ring],
    ring_nodes: &[Vec<Option<usize>>],
) -> Vec<Vec<(usize, f64)>> {
    let nn = nodes.len();
    let mut adj: Vec<Vec<(usize, f64)>> = vec![Vec::new(); nn];
    let mut add = |a: usize, b: usize| {
        let w = norm(nodes[b].p - nodes[a].p);
        adj[a].push((b, w));
        adj[b].push((a, w));
    };
    for (ri, idx) in ring_nodes.iter().enumerate() {
        let m = idx.len();
        let pairs = if rings[ri].3 { m } else { m.saturating_sub(1) };
        for j in 0..pairs {
            if let (Some(a), Some(b)) = (idx[j], idx[(j + 1) % m]) {
                if field.segment_free(nodes[a].p, nodes[b].p) {
                    add(a, b);
                }
            }
        }
    }
    for a in 0..nn {
        for b in a + 1..nn {
            if tangent_pair(&nodes[a], &nodes[b]) && field.segment_free(nodes[a].p, nodes[b].p) {
                add(a, b);
            }
        }
    }
    adj
}

/// Whether the segment between two nodes of different rings leaves each ring node nearly tangentially.
fn tangent_pair(na: &Node, nb: &Node) -> bool {
    if let (Some((ra, _)), Some((rb, _))) = (na.ring, nb.ring) {
        if ra == rb {
            return false;
        }
    }
    let d = nb.p - na.p;
    let l = norm(d);
    if l.is_nan() || l <= 0.0 {
        return false;
    }
    let dir = d / l;
    let steep = |n: &Node| n.ring.is_some() && dir.dot(&n.u).abs() > n.tol + 1e-12;
    !steep(na) && !steep(nb)
}

/// Dijkstra from `from` to `to`: the node sequence of a shortest path, or `None` when `to` is unreachable.
fn dijkstra(adj: &[Vec<(usize, f64)>], from: usize, to: usize) -> Option<Vec<usize>> {
    let nn = adj.len();
    let mut dist = vec![f64::INFINITY; nn];
    let mut prev = vec![usize::MAX; nn];
    let mut heap = BinaryHeap::new();
    dist[from] = 0.0;
    heap.push(Item(0.0, from));
    while let Some(Item(d, u)) = heap.pop() {
        if d > dist[u] {
            continue;
        }
        if u == to {
            break;
        }
        for &(v, w) in &adj[u] {
            let nd = d + w;
            if nd < dist[v] {
                dist[v] = nd;
                prev[v] = u;
                heap.push(Item(nd, v));
            }
        }
    }
    if !dist[to].is_finite() {
        return None;
    }
    let mut order = vec![to];
    let mut u = to;
    while u != from {
        u = prev[u];
        order.push(u);
    }
    order.reverse();
    Some(order)
}

/// A near-shortest collision-free path from start to goal for a disc of radius r, or None when start or goal is not
/// free or they lie in different components (the exact criterion of [`closing_radius`]).
///
/// The path is the shortest polyline of a tangent graph: 128 chords per turn circumscribe each grown corner, so
/// every point keeps distance > r (exact segment distances) and the length is an upper bound on the true geodesic
/// (tangent segments and arcs of radius r), exceeding it by about r·(1/cos(π/128) − 1) per radian wrapped plus
/// sub-micrometre offsets. Within ~3e-4·r of the closing radius the graph may find nothing (then a 1024-chord graph
/// is tried before giving up with None).
pub fn shortest_path(room: &Room, r: f64) -> Option<Path> {
    let r = sane_radius(r);
    if room.validate().is_err() || !connected_exact(room, &Blockers::new(room), r) {
        return None;
    }
    if room.start == room.goal {
        return Some(Path {
            points: vec![room.start, room.goal],
            length: 0.0,
        });
    }
    tangent_graph_path(room, r, 128).or_else(|| tangent_graph_path(room, r, 1024))
}
