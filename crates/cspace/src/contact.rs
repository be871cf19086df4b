//! Type A and Type B contacts and their half-planes (Choset App. F.2, eqs. F.3–F.6).
use alloc::vec::Vec;

use crate::polygon::ConvexPolygon;

/// The two ways two convex polygons touch without overlapping (App. F.2, figure F.4). Indices are 0-based.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ContactKind {
    /// Type A: robot edge E^R_i on obstacle vertex o_j.
    A {
        robot_edge: usize,
        obstacle_vertex: usize,
    },
    /// Type B: obstacle edge E^W_j on robot vertex r_i.
    B {
        obstacle_edge: usize,
        robot_vertex: usize,
    },
}

impl ContactKind {
    /// "A" or "B".
    pub fn letter(&self) -> &'static str {
        match self {
            ContactKind::A { .. } => "A",
            ContactKind::B { .. } => "B",
        }
    }
    /// (robot index, obstacle index): the edge and vertex the contact names.
    pub fn indices(&self) -> (usize, usize) {
        match *self {
            ContactKind::A {
                robot_edge,
                obstacle_vertex,
            } => (robot_edge, obstacle_vertex),
            ContactKind::B {
                obstacle_edge,
                robot_vertex,
            } => (robot_vertex, obstacle_edge),
        }
    }
    /// The chapter's 1-based label: "E1R, o4" or "E4W, r2".
    pub fn label(&self) -> alloc::string::String {
        match *self {
            ContactKind::A {
                robot_edge,
                obstacle_vertex,
            } => alloc::format!("E{}R, o{}", robot_edge + 1, obstacle_vertex + 1),
            ContactKind::B {
                obstacle_edge,
                robot_vertex,
            } => alloc::format!("E{}W, r{}", obstacle_edge + 1, robot_vertex + 1),
        }
    }
}

/// One applicable contact with its half-plane value f(q) (F.4 or F.6): ≤ 0 holds, > 0 separates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    pub kind: ContactKind,
    pub value: f64,
}

/// Applicable contacts at heading θ (F.3, F.5): only θ enters, because normals turn with the robot but do not move.
/// Type A pairs come first (robot edge order), then Type B (obstacle edge order).
pub fn applicable_contacts(
    robot: &ConvexPolygon,
    theta: f64,
    obstacle: &ConvexPolygon,
) -> Vec<ContactKind> {
    let r = robot.transformed(0.0, 0.0, theta);
    let mut out = Vec::new();
    for i in 0..r.len() {
        out.extend(
            (0..obstacle.len())
                .filter(|&j| faces(obstacle, j, r.normal(i)))
                .map(|j| ContactKind::A {
                    robot_edge: i,
                    obstacle_vertex: j,
                }),
        );
    }
    for j in 0..obstacle.len() {
        out.extend(
            (0..r.len())
                .filter(|&i| faces(&r, i, obstacle.normal(j)))
                .map(|i| ContactKind::B {
                    obstacle_edge: j,
                    robot_vertex: i,
                }),
        );
    }
    out
}

/// Whether vertex k of a polygon can touch an edge of normal n: both its edges turn away from n, so the vertex is
/// extreme along −n (App. F.2, the applicability condition).
fn faces(poly: &ConvexPolygon, k: usize, n: crate::math::Vec2) -> bool {
    let v = poly.vertex(k);
    let (prev, next) = (poly.vertex(k + poly.len() - 1), poly.vertex(k + 1));
    (prev - v).dot(&n) >= 0.0 && (next - v).dot(&n) >= 0.0
}

/// f^R_ij(q) = n^R_i(θ)·(o_j − r_i(q)) (F.4) or f^W_ij(q) = n^W_j·(r_i(q) − o_j) (F.6), robot at pose (x, y, θ).
pub fn contact_value(
    kind: ContactKind,
    robot: &ConvexPolygon,
    pose: (f64, f64, f64),
    obstacle: &ConvexPolygon,
) -> f64 {
    let r = robot.transformed(pose.0, pose.1, pose.2);
    match kind {
        ContactKind::A {
            robot_edge: i,
            obstacle_vertex: j,
        } => r.normal(i).dot(&(obstacle.vertex(j) - r.vertex(i))),
        ContactKind::B {
            obstacle_edge: j,
            robot_vertex: i,
        } => obstacle.normal(j).dot(&(r.vertex(i) - obstacle.vertex(j))),
    }
}

/// The contact table at a pose: every applicable contact with its value (the F.7 table).
pub fn contact_table(
    robot: &ConvexPolygon,
    pose: (f64, f64, f64),
    obstacle: &ConvexPolygon,
) -> Vec<Contact> {
    applicable_contacts(robot, pose.2, obstacle)
        .into_iter()
        .map(|kind| Contact {
            kind,
            value: contact_value(kind, robot, pose, obstacle),
        })
        .collect()
}

/// App. F.2: the bodies meet iff every applicable half-plane holds (f ≤ 0).
pub fn collides(table: &[Contact]) -> bool {
    table.iter().all(|c| c.value <= 0.0)
}

/// The most violated row, if any: its supporting line is a certificate that the bodies are apart.
pub fn most_violated(table: &[Contact]) -> Option<Contact> {
    table
        .iter()
        .filter(|c| c.value > 0.0)
        .max_by(|a, b| a.value.total_cmp(&b.value))
        .copied()
}

/// App. F.2: the robot at the pose meets the obstacle iff every applicable half-plane holds (f ≤ 0).
/// One violated row is a certificate of separation: the supporting line that keeps the bodies apart.
pub fn polygon_intersects(
    robot: &ConvexPolygon,
    pose: (f64, f64, f64),
    obstacle: &ConvexPolygon,
) -> bool {
    collides(&contact_table(robot, pose, obstacle))
}
