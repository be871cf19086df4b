//! The chart glued back into the torus T² = S¹ × S¹ (§3.2.2, figure 3.9): where a point of the square chart lands
//! on a surface in space, for every stage of the roll from the flat square, through the cylinder (θ2's edges
//! glued), to the torus (θ1's edges glued too).
//!
//! Chart coordinates are u = (θ1 + π) / 2π and v = (θ2 + π) / 2π, both in [0, 1]. On the torus θ1 goes around the
//! axis of revolution (z) and θ2 around the tube:
//! p = ((R + r cos θ2) sin θ1, −(R + r cos θ2) cos θ1, r sin θ2). The flat square is the rectangle 2πR × 2πr in
//! the plane y = −(R + r), θ1 along x and θ2 along z, so a camera looking along +y sees it as the chart. The first
//! stage only bends (θ2's lines keep their length 2πr); the second bends the cylinder's axis into a circle of
//! length 2πR, so a circle of latitude ends with length 2π(R + r cos θ2): no square lies on a torus unstretched.
use alloc::vec::Vec;

use crate::math::{atan2, cos, hypot, sin, sqrt, TAU};

/// The torus's major radius R (centre of the tube to the axis).
pub const MAJOR: f64 = 1.0;
/// The tube's radius r.
pub const MINOR: f64 = 0.42;
/// The roll of the flat square.
pub const SQUARE: f64 = 0.0;
/// The roll of the cylinder: θ2's edges glued, θ1's still open.
pub const CYLINDER: f64 = 1.0;
/// The roll of the torus: both pairs of edges glued.
pub const TORUS: f64 = 2.0;

/// A point or direction in space.
pub type P3 = [f64; 3];

/// Chart coordinates (u, v) ∈ [0, 1]² of the angles (θ1, θ2) in radians, wrapped to [−π, π).
pub fn chart_uv(t1: f64, t2: f64) -> (f64, f64) {
    let w = |t: f64| {
        let u = (t + TAU / 2.0) / TAU;
        u - crate::math::floor(u)
    };
    (w(t1), w(t2))
}

/// A strip of length L bent by `k` ∈ [0, 1] of a full turn: a point at arc length s along it moves to
/// (sin(kθ)/k, 2 sin²(kθ/2)/k) · L/2π with θ = 2π s/L, i.e. (along, towards the centre) in units of L/2π. At k = 0 it
/// is the straight strip (θ, 0); at k = 1 a full circle of radius L/2π.
fn bend(theta: f64, k: f64) -> (f64, f64) {
    if k < 1e-9 {
        return (theta, 0.0);
    }
    let a = k * theta;
    let s = sin(a / 2.0);
    (sin(a) / k, 2.0 * s * s / k)
}

/// The roll's stage by name: "square", "cylinder", "torus", or "rolling" between them.
pub fn stage(roll: f64) -> &'static str {
    if roll == SQUARE {
        "square"
    } else if roll == CYLINDER {
        "cylinder"
    } else if roll == TORUS {
        "torus"
    } else {
        "rolling"
    }
}

/// How far the roll has glued each pair of edges: (θ2's, θ1's), each in [0, 1].
pub fn stages(roll: f64) -> (f64, f64) {
    let r = if roll.is_finite() {
        roll.clamp(SQUARE, TORUS)
    } else {
        TORUS
    };
    (r.min(1.0), (r - 1.0).max(0.0))
}

/// Where chart point (u, v) lands at `roll` ∈ [0, 2] (0 the square, 1 the cylinder, 2 the torus).
pub fn surface(u: f64, v: f64, roll: f64) -> P3 {
    let (s, t) = stages(roll);
    // The tube's cross-section: θ2's strip (length 2πr) bent by s about the cylinder's axis.
    let (along2, inward2) = bend(TAU * (v - 0.5), s);
    let w = MINOR * (1.0 - inward2); // distance outwards from the axis line
    let z = MINOR * along2;
    // The axis line (length 2πR) bent by t about the torus's axis of revolution.
    let big = TAU * (u - 0.5);
    let (along1, inward1) = bend(big, t);
    let a = t * big; // the angle the point has turned through about the axis of revolution
    [
        MAJOR * along1 + w * sin(a),
        MAJOR * inward1 - MAJOR - w * cos(a),
        z,
    ]
}

/// The unit normal at (u, v) on the surface at `roll`, pointing towards the camera of the flat square (−y) there
/// and outwards on the torus.
pub fn normal(u: f64, v: f64, roll: f64) -> P3 {
    let e = 1e-5;
    let d = |a: P3, b: P3| [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let pu = d(surface(u - e, v, roll), surface(u + e, v, roll));
    let pv = d(surface(u, v - e, roll), surface(u, v + e, roll));
    unit(cross3(pu, pv))
}

/// The cross product a × b.
pub fn cross3(a: P3, b: P3) -> P3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// a / |a| (the zero vector stays zero).
pub fn unit(a: P3) -> P3 {
    let n = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if n > 0.0 {
        [a[0] / n, a[1] / n, a[2] / n]
    } else {
        a
    }
}

/// The angles (θ1, θ2) in radians of a point on the torus (roll 2): the inverse of [`surface`] there.
pub fn torus_angles(p: P3) -> (f64, f64) {
    let t1 = atan2(p[0], -p[1]);
    let t2 = atan2(p[2], hypot(p[0], p[1]) - MAJOR);
    (t1, t2)
}

/// A grid of m1 × m2 quads over the chart, each split into two triangles: vertex (a, b) at chart point
/// (a / m1, b / m2), a = 0..=m1 and b = 0..=m2 (the seams carry two vertices each, so every vertex has one (u, v)).
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    pub m1: usize,
    pub m2: usize,
    pub roll: f64,
    /// Vertex positions, (m1 + 1)(m2 + 1) of them, vertex (a, b) at index a (m2 + 1) + b.
    pub positions: Vec<P3>,
    /// Unit normals, one per vertex.
    pub normals: Vec<P3>,
}

impl Mesh {
    /// The mesh at `roll`; m1 and m2 at least 1.
    pub fn new(m1: usize, m2: usize, roll: f64) -> Mesh {
        let mut mesh = Mesh {
            m1: m1.max(1),
            m2: m2.max(1),
            roll: f64::NAN,
            positions: Vec::new(),
            normals: Vec::new(),
        };
        mesh.set_roll(roll);
        mesh
    }

    /// Moves every vertex to `roll` (a no-op when it is already there).
    pub fn set_roll(&mut self, roll: f64) {
        if roll == self.roll {
            return;
        }
        self.roll = roll;
        self.positions.clear();
        self.normals.clear();
        for a in 0..=self.m1 {
            for b in 0..=self.m2 {
                let (u, v) = self.uv(a, b);
                self.positions.push(surface(u, v, roll));
                self.normals.push(normal(u, v, roll));
            }
        }
    }

    /// Chart coordinates of vertex (a, b).
    pub fn uv(&self, a: usize, b: usize) -> (f64, f64) {
        (a as f64 / self.m1 as f64, b as f64 / self.m2 as f64)
    }

    /// The index of vertex (a, b).
    pub fn index(&self, a: usize, b: usize) -> usize {
        a * (self.m2 + 1) + b
    }

    /// The four corners of quad (a, b), a < m1, b < m2, counterclockwise in the chart.
    pub fn quad(&self, a: usize, b: usize) -> [usize; 4] {
        [
            self.index(a, b),
            self.index(a + 1, b),
            self.index(a + 1, b + 1),
            self.index(a, b + 1),
        ]
    }

    /// Triangle indices, two per quad (what a GPU draws).
    pub fn triangles(&self) -> Vec<u32> {
        let mut out = Vec::with_capacity(6 * self.m1 * self.m2);
        for a in 0..self.m1 {
            for b in 0..self.m2 {
                let [p, q, r, s] = self.quad(a, b).map(|i| i as u32);
                out.extend_from_slice(&[p, q, r, p, r, s]);
            }
        }
        out
    }

    /// The centre of the smallest axis-aligned box around the mesh and the largest distance of a vertex from it.
    pub fn bounds(&self) -> (P3, f64) {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for p in &self.positions {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let c = [0, 1, 2].map(|k| (lo[k] + hi[k]) / 2.0);
        let r = self
            .positions
            .iter()
            .map(|p| sqrt((0..3).map(|k| (p[k] - c[k]) * (p[k] - c[k])).sum()))
            .fold(0.0, f64::max);
        (c, r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: P3, b: P3, eps: f64) -> bool {
        (0..3).all(|k| (a[k] - b[k]).abs() <= eps)
    }

    #[test]
    fn the_ends_of_the_roll_are_the_square_and_the_torus() {
        for (u, v) in [(0.0, 0.0), (0.3, 0.8), (0.5, 0.5), (1.0, 1.0)] {
            let sq = surface(u, v, SQUARE);
            let flat = [
                TAU * MAJOR * (u - 0.5),
                -MAJOR - MINOR,
                TAU * MINOR * (v - 0.5),
            ];
            assert!(close(sq, flat, 1e-12), "{sq:?} {flat:?}");
            let (t1, t2) = (TAU * (u - 0.5), TAU * (v - 0.5));
            let ring = MAJOR + MINOR * cos(t2);
            let torus = [ring * sin(t1), -ring * cos(t1), MINOR * sin(t2)];
            assert!(close(surface(u, v, TORUS), torus, 1e-12));
        }
    }

    #[test]
    fn the_cylinder_glues_theta2_only() {
        let lo = surface(0.2, 0.0, CYLINDER);
        let hi = surface(0.2, 1.0, CYLINDER);
        assert!(close(lo, hi, 1e-12), "θ2's edges meet");
        let left = surface(0.0, 0.3, CYLINDER);
        let right = surface(1.0, 0.3, CYLINDER);
        assert!((left[0] - right[0]).abs() > 6.0, "θ1's edges stay apart");
    }

    fn length(roll: f64, path: impl Fn(f64) -> (f64, f64)) -> f64 {
        let n = 4000;
        (0..n)
            .map(|k| {
                let (a, b) = (path(k as f64 / n as f64), path((k + 1) as f64 / n as f64));
                let (p, q) = (surface(a.0, a.1, roll), surface(b.0, b.1, roll));
                sqrt((0..3).map(|i| (q[i] - p[i]) * (q[i] - p[i])).sum())
            })
            .sum()
    }

    #[test]
    fn the_tube_keeps_its_length_and_the_equator_ends_as_the_torus_has_it() {
        for roll in [0.0, 0.5, 1.0, 1.5, 2.0] {
            let tube = length(roll, |x| (0.3, x));
            assert!(
                (tube - TAU * MINOR).abs() < 1e-4,
                "roll {roll}: tube {tube}"
            );
        }
        for roll in [0.0, 0.5, 1.0] {
            let equator = length(roll, |x| (x, 0.5));
            assert!(
                (equator - TAU * MAJOR).abs() < 1e-4,
                "roll {roll}: equator {equator}"
            );
        }
        let outer = length(TORUS, |x| (x, 0.5));
        assert!((outer - TAU * (MAJOR + MINOR)).abs() < 1e-4, "{outer}");
    }

    #[test]
    fn normals_face_the_camera_on_the_square_and_outwards_on_the_torus() {
        assert!(close(normal(0.3, 0.6, SQUARE), [0.0, -1.0, 0.0], 1e-6));
        let n = normal(0.5, 0.5, TORUS); // θ = (0, 0): the outer equator's nearest point
        assert!(close(n, [0.0, -1.0, 0.0], 1e-6));
        let top = normal(0.5, 0.75, TORUS); // θ2 = 90°: the top of the tube
        assert!(close(top, [0.0, 0.0, 1.0], 1e-6));
    }

    #[test]
    fn every_cell_goes_to_the_torus_and_back() {
        for n in [180, 360] {
            let g = crate::raster::TorusGrid::new(n, n);
            for i in 0..n {
                for j in (0..n).step_by(7) {
                    let q = g.point(i, j);
                    let (u, v) = chart_uv(q.th1(), q.th2());
                    let (t1, t2) = torus_angles(surface(u, v, TORUS));
                    assert_eq!(
                        g.nearest_cell(crate::robot::T2::new(t1, t2)),
                        (i, j),
                        "n {n}"
                    );
                }
            }
        }
    }

    #[test]
    fn the_mesh_has_two_triangles_a_quad() {
        let m = Mesh::new(90, 45, TORUS);
        assert_eq!(m.positions.len(), 91 * 46);
        assert_eq!(m.triangles().len(), 3 * 2 * 90 * 45);
        assert!(m
            .triangles()
            .iter()
            .all(|&i| (i as usize) < m.positions.len()));
    }
}
