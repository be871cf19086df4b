//! The glued torus on screen: a turnable orthographic camera over [`cspace::glued`]'s surface, the picture's
//! depth order, a pick buffer (which chart point is in front at each pixel), the canvas-2D painter (a depth-sorted
//! quad mesh coloured from the raster's cells) and the matrices a WebGL2 renderer draws the same mesh with.
use cspace::glued::{chart_uv, Mesh, P3, TORUS};
use cspace::math::{cos, rad, sin};

use super::palette::Rgba;
use super::Pen;

/// Quads around θ1 and around θ2 that the canvas paints and picks with: 4° by 8° (about square on the outer
/// equator, R = 1, r = 0.42); each quad wears the colour of one cell.
pub const MESH: (usize, usize) = (90, 45);
/// The coarser mesh a WebGL2 layer draws (6° by 12°): its texture carries the cells, so the mesh only has to be
/// round (a chord of 6° is 0.2 px off the surface at 100 px per unit), and a software renderer pays per triangle.
pub const GL_MESH: (usize, usize) = (60, 30);
/// The pick buffer's pixel, in CSS pixels.
const PICK_PX: f64 = 2.0;
/// The most pick pixels along a side of the pick buffer (a 2,000 px canvas still gets 2 px pick pixels).
const PICK_MAX: f64 = 1024.0;
/// Seconds for a whole roll, square to torus.
pub const ROLL_SECONDS: f64 = 2.0;

/// The camera, the roll, and what they put on screen.
#[derive(Debug, Clone)]
pub struct GluedView {
    /// Turn about the torus's axis, degrees.
    pub yaw: f64,
    /// Tilt towards looking down the axis, degrees in [−89, 89].
    pub pitch: f64,
    /// 0 the square, 1 the cylinder, 2 the torus.
    pub roll: f64,
    /// Where an animated roll is heading, if one is under way.
    pub rolling_to: Option<f64>,
    w: f64,
    h: f64,
    mesh: Mesh,
    gl_mesh: Mesh,
    /// The rotation rows: screen right, away from the viewer, screen up.
    rot: [P3; 3],
    centre: P3,
    scale: f64,
    radius: f64,
    /// Every vertex on screen: (x, y) CSS pixels and nearness (larger is nearer).
    screen: Vec<(f64, f64, f64)>,
    /// Quads far to near (painter's order), as a m2 + b.
    order: Vec<u32>,
    /// The chart's four edges on screen where they face the viewer (see [`GluedView::seams`]).
    seams: Vec<Vec<(f64, f64)>>,
    /// The closed torus's outline on screen (see [`GluedView::outline_segments`]).
    outline: Vec<[(f64, f64); 2]>,
    /// The nearest quad at each pick pixel (u32::MAX: none), pw × ph.
    pick: Vec<u32>,
    /// The pick pixel's side in CSS pixels: PICK_PX, or more on a canvas so large that the buffer would pass
    /// PICK_MAX cells a side (a 50,000 px canvas once asked for gigabytes).
    pick_px: f64,
    pw: usize,
    ph: usize,
}

impl Default for GluedView {
    fn default() -> Self {
        GluedView::new(TORUS)
    }
}

impl GluedView {
    /// The default camera (a little above, turned a little) at `roll`.
    pub fn new(roll: f64) -> GluedView {
        let mut v = GluedView {
            yaw: -25.0,
            pitch: 30.0,
            roll,
            rolling_to: None,
            w: 300.0,
            h: 300.0,
            mesh: Mesh::new(MESH.0, MESH.1, roll),
            gl_mesh: Mesh::new(GL_MESH.0, GL_MESH.1, roll),
            rot: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            centre: [0.0; 3],
            scale: 1.0,
            radius: 1.0,
            screen: Vec::new(),
            order: Vec::new(),
            seams: Vec::new(),
            outline: Vec::new(),
            pick: Vec::new(),
            pick_px: PICK_PX,
            pw: 0,
            ph: 0,
        };
        v.update();
        v
    }

    /// The canvas's CSS size.
    pub fn resize(&mut self, w: f64, h: f64) {
        if (w, h) != (self.w, self.h) {
            (self.w, self.h) = (w.max(1.0), h.max(1.0));
            self.update();
        }
    }

    /// The canvas's CSS size.
    pub fn size(&self) -> (f64, f64) {
        (self.w, self.h)
    }

    /// Turns the camera by (yaw, pitch) degrees.
    pub fn turn(&mut self, dyaw: f64, dpitch: f64) -> bool {
        self.set_camera(self.yaw + dyaw, self.pitch + dpitch)
    }

    /// Puts the camera at (yaw, pitch) degrees: yaw wrapped to [−180, 180), pitch clamped to [−89, 89].
    pub fn set_camera(&mut self, yaw: f64, pitch: f64) -> bool {
        let yaw = (yaw + 180.0).rem_euclid(360.0) - 180.0;
        let pitch = pitch.clamp(-89.0, 89.0);
        if !(yaw.is_finite() && pitch.is_finite()) || (yaw, pitch) == (self.yaw, self.pitch) {
            return false;
        }
        (self.yaw, self.pitch) = (yaw, pitch);
        self.update();
        true
    }

    /// Sets the roll (clamped to [0, 2]) and stops an animation.
    pub fn set_roll(&mut self, roll: f64) -> bool {
        self.rolling_to = None;
        self.put_roll(roll)
    }

    fn put_roll(&mut self, roll: f64) -> bool {
        let roll = if roll.is_finite() {
            roll.clamp(0.0, TORUS)
        } else {
            self.roll
        };
        if roll == self.roll {
            return false;
        }
        self.roll = roll;
        self.update();
        true
    }

    /// Starts rolling to the other end (the torus from anywhere short of it, else the square).
    pub fn start_roll(&mut self) -> f64 {
        let to = if self.roll < TORUS { TORUS } else { 0.0 };
        self.rolling_to = Some(to);
        to
    }

    /// One frame of a roll under way, dt seconds long; false once there is none.
    pub fn step(&mut self, dt: f64) -> bool {
        let Some(to) = self.rolling_to else {
            return false;
        };
        let d = TORUS / ROLL_SECONDS * dt.clamp(0.0, 0.25);
        let next = if to > self.roll {
            (self.roll + d).min(to)
        } else {
            (self.roll - d).max(to)
        };
        self.put_roll(next);
        if self.roll == to {
            self.rolling_to = None;
        }
        true
    }

    /// The same camera over the coarser mesh (6° by 12° quads): for an SVG figure, where every quad is text (the
    /// four-bar's torus panel was 176 KB of paths on the fine mesh).
    pub fn coarse(&self) -> GluedView {
        let mut v = self.clone();
        v.mesh = Mesh::new(GL_MESH.0, GL_MESH.1, self.roll);
        v.update();
        v
    }

    /// The mesh the canvas paints and picks with, as it stands.
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// The mesh a WebGL2 layer draws, as it stands.
    pub fn gl_mesh(&self) -> &Mesh {
        &self.gl_mesh
    }

    /// Recomputes the mesh (when the roll moved), the camera, the screen positions, the order and the pick buffer.
    fn update(&mut self) {
        self.mesh.set_roll(self.roll);
        self.gl_mesh.set_roll(self.roll);
        let (cy, sy, cp, sp) = (
            cos(rad(self.yaw)),
            sin(rad(self.yaw)),
            cos(rad(self.pitch)),
            sin(rad(self.pitch)),
        );
        // Yaw about z, then pitch about the screen's x axis.
        let right = [cy, -sy, 0.0];
        let away = [sy * cp, cy * cp, -sp];
        let up = [sy * sp, cy * sp, cp];
        self.rot = [right, away, up];
        let (c, r) = self.mesh.bounds();
        self.centre = c;
        self.radius = r.max(1e-6);
        self.scale = 0.47 * self.w.min(self.h) / self.radius;
        self.screen = self
            .mesh
            .positions
            .iter()
            .map(|&p| self.project(p))
            .collect();
        self.sort();
        self.fill_pick();
        self.seams = self.edge_runs();
        self.outline = self.outline_segments();
    }

    /// The chart's edges (u = 0, u = 1, v = 0, v = 1) as visible runs on screen: where the square was cut open.
    /// They depend on the view alone, so they are found once per view, not per paint.
    pub fn seams(&self) -> &[Vec<(f64, f64)>] {
        &self.seams
    }

    fn edge_runs(&self) -> Vec<Vec<(f64, f64)>> {
        let n = 120;
        let line = |f: &dyn Fn(f64) -> (f64, f64)| -> Vec<(f64, f64)> {
            (0..=n).map(|k| f(k as f64 / n as f64)).collect()
        };
        [
            line(&|s| (0.0, s)),
            line(&|s| (1.0, s)),
            line(&|s| (s, 0.0)),
            line(&|s| (s, 1.0)),
        ]
        .iter()
        .flat_map(|edge| self.visible_runs(edge))
        .collect()
    }

    /// A point in space on screen: (x, y) CSS pixels and its nearness (larger is nearer).
    pub fn project(&self, p: P3) -> (f64, f64, f64) {
        let d = [
            p[0] - self.centre[0],
            p[1] - self.centre[1],
            p[2] - self.centre[2],
        ];
        let dot = |a: P3| a[0] * d[0] + a[1] * d[1] + a[2] * d[2];
        (
            self.w / 2.0 + self.scale * dot(self.rot[0]),
            self.h / 2.0 - self.scale * dot(self.rot[2]),
            -dot(self.rot[1]),
        )
    }

    /// A chart point (radians) on screen.
    pub fn project_angles(&self, t1: f64, t2: f64) -> (f64, f64, f64) {
        let (u, v) = chart_uv(t1, t2);
        self.project_uv(u, v)
    }

    /// Chart coordinates (u, v) ∈ [0, 1]² on screen (u = 0 and u = 1 are one place only once θ1's edges are glued).
    pub fn project_uv(&self, u: f64, v: f64) -> (f64, f64, f64) {
        self.project(cspace::glued::surface(u, v, self.roll))
    }

    /// The parts of a curve through chart points (u, v) that face the viewer, on screen: a run breaks where the
    /// curve goes behind the surface or jumps (across an edge not yet glued).
    pub fn visible_runs(&self, uv: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
        let mut runs: Vec<Vec<(f64, f64)>> = Vec::new();
        let mut last: Option<(f64, f64)> = None;
        let jump = 0.08 * self.w.min(self.h);
        for &(u, v) in uv {
            let p = self.project_uv(u, v);
            if !self.visible_uv(u, v) {
                last = None;
                continue;
            }
            let joined = last.is_some_and(|l| (l.0 - p.0).hypot(l.1 - p.1) <= jump);
            match runs.last_mut() {
                Some(run) if joined => run.push((p.0, p.1)),
                _ => runs.push(vec![(p.0, p.1)]),
            }
            last = Some((p.0, p.1));
        }
        runs.retain(|r| r.len() > 1);
        runs
    }

    fn quad_count(&self) -> usize {
        self.mesh.m1 * self.mesh.m2
    }

    fn corners(&self, q: usize) -> [(f64, f64, f64); 4] {
        let (a, b) = (q / self.mesh.m2, q % self.mesh.m2);
        self.mesh.quad(a, b).map(|i| self.screen[i])
    }

    /// The painter's order, far to near. On the closed torus a quad turned away from the viewer is always behind
    /// one facing it, so those are left out (half the work); the open square and cylinder show both sides.
    fn sort(&mut self) {
        let depth: Vec<f64> = (0..self.quad_count())
            .map(|q| self.corners(q).iter().map(|c| c.2).sum::<f64>())
            .collect();
        let closed = self.roll == TORUS;
        self.order = (0..self.quad_count() as u32)
            .filter(|&q| !closed || self.faces_viewer(q as usize))
            .collect();
        self.order
            .sort_by(|&a, &b| depth[a as usize].total_cmp(&depth[b as usize]));
    }

    /// Whether quad q faces the viewer: its corners, in the chart's counterclockwise order, run clockwise on a
    /// screen whose y points down (the flat square seen from its camera side does).
    fn faces_viewer(&self, q: usize) -> bool {
        let c = self.corners(q);
        let twice_area: f64 = (0..4)
            .map(|k| {
                let (a, b) = (c[k], c[(k + 1) % 4]);
                a.0 * b.1 - b.0 * a.1
            })
            .sum();
        twice_area <= 0.0
    }

    /// Paints each quad's screen box into the pick buffer in painter's order, so each pixel keeps the nearest.
    fn fill_pick(&mut self) {
        self.pick_px = PICK_PX.max(self.w / PICK_MAX).max(self.h / PICK_MAX);
        self.pw = (self.w / self.pick_px).ceil() as usize;
        self.ph = (self.h / self.pick_px).ceil() as usize;
        self.pick.clear();
        self.pick.resize(self.pw * self.ph, u32::MAX);
        for k in 0..self.order.len() {
            let q = self.order[k] as usize;
            let c = self.corners(q);
            for tri in [[0, 1, 2], [0, 2, 3]] {
                self.fill_triangle(tri.map(|i| (c[i].0, c[i].1)), q as u32);
            }
        }
    }

    /// Marks the pick pixels whose centres lie in a screen triangle (edge functions, either winding).
    fn fill_triangle(&mut self, t: [(f64, f64); 3], q: u32) {
        let area = (t[1].0 - t[0].0) * (t[2].1 - t[0].1) - (t[1].1 - t[0].1) * (t[2].0 - t[0].0);
        if area.abs() < 1e-12 {
            return;
        }
        let s = area.signum();
        // Edge k's function is ≥ 0 inside: a x + b y + c, scaled by the winding's sign.
        let edge = |p: (f64, f64), r: (f64, f64)| {
            let (a, b) = (s * (p.1 - r.1), s * (r.0 - p.0));
            (a, b, -(a * p.0 + b * p.1))
        };
        let e = [edge(t[0], t[1]), edge(t[1], t[2]), edge(t[2], t[0])];
        let (x0, x1) = (
            t[0].0.min(t[1].0).min(t[2].0),
            t[0].0.max(t[1].0).max(t[2].0),
        );
        let (y0, y1) = (
            t[0].1.min(t[1].1).min(t[2].1),
            t[0].1.max(t[1].1).max(t[2].1),
        );
        let (i0, i1) = (self.cell(x0, self.pw), self.cell(x1, self.pw));
        let (j0, j1) = (self.cell(y0, self.ph), self.cell(y1, self.ph));
        for j in j0..=j1 {
            let y = (j as f64 + 0.5) * self.pick_px;
            let row = j * self.pw;
            for i in i0..=i1 {
                let x = (i as f64 + 0.5) * self.pick_px;
                if e.iter().all(|&(a, b, c)| a * x + b * y + c >= -1e-9) {
                    self.pick[row + i] = q;
                }
            }
        }
    }

    fn cell(&self, x: f64, n: usize) -> usize {
        ((x / self.pick_px).floor().max(0.0) as usize).min(n.saturating_sub(1))
    }

    /// The chart point (u, v) in front at CSS pixel (x, y), if the surface is there.
    pub fn pick(&self, x: f64, y: f64) -> Option<(f64, f64)> {
        self.pick_flat(x, y).map(|(u, v)| self.refine(u, v, x, y))
    }

    /// The chart point in front at (x, y) on the flat mesh (within a fraction of a quad of the surface's).
    fn pick_flat(&self, x: f64, y: f64) -> Option<(f64, f64)> {
        let (q, s, t) = self.front_quad(x, y)?;
        let (a, b) = (q / self.mesh.m2, q % self.mesh.m2);
        let (m1, m2) = (self.mesh.m1 as f64, self.mesh.m2 as f64);
        Some(((a as f64 + s) / m1, (b as f64 + t) / m2))
    }

    /// The nearest quad covering (x, y), and where in it, from the pick buffer.
    fn front_quad(&self, x: f64, y: f64) -> Option<(usize, f64, f64)> {
        if !(x >= 0.0 && y >= 0.0 && x < self.w && y < self.h) {
            return None;
        }
        let (i, j) = (self.cell(x, self.pw), self.cell(y, self.ph));
        // The pixel's own quad first, then its neighbours' (a point near a quad's edge may fall in the next one).
        let mut best: Option<(f64, (usize, f64, f64))> = None;
        for dj in -1i64..=1 {
            for di in -1i64..=1 {
                let (ii, jj) = (i as i64 + di, j as i64 + dj);
                if ii < 0 || jj < 0 || ii >= self.pw as i64 || jj >= self.ph as i64 {
                    continue;
                }
                let q = self.pick[jj as usize * self.pw + ii as usize];
                if q == u32::MAX {
                    continue;
                }
                let c = self.corners(q as usize);
                if let Some((s, t)) = in_quad(&c, x, y) {
                    let near = c.iter().map(|p| p.2).sum::<f64>();
                    if best.is_none_or(|b| near > b.0) {
                        best = Some((near, (q as usize, s, t)));
                    }
                }
            }
        }
        best.map(|b| b.1)
    }

    /// The closed torus's outline on screen: the mesh edges between a quad that faces the viewer and one that does
    /// not, where no nearer part of the surface covers them (issue 33: in the dark set the surface alone stood at
    /// 1.1 : 1 against its panel). Empty while the surface is open (rolling).
    fn outline_segments(&self) -> Vec<[(f64, f64); 2]> {
        if self.roll != TORUS {
            return Vec::new();
        }
        let (m1, m2) = (self.mesh.m1, self.mesh.m2);
        let faces: Vec<bool> = (0..m1 * m2).map(|q| self.faces_viewer(q)).collect();
        let mut out = Vec::new();
        for a in 0..m1 {
            for b in 0..m2 {
                let q = a * m2 + b;
                // The edge to the next quad round θ1, then round θ2 (vertex indices per Mesh::quad).
                for (r, e) in [
                    (
                        ((a + 1) % m1) * m2 + b,
                        [self.mesh.index(a + 1, b), self.mesh.index(a + 1, b + 1)],
                    ),
                    (
                        a * m2 + (b + 1) % m2,
                        [self.mesh.index(a, b + 1), self.mesh.index(a + 1, b + 1)],
                    ),
                ] {
                    if faces[q] == faces[r] {
                        continue;
                    }
                    let front = if faces[q] { q } else { r };
                    let [p0, p1] = e.map(|i| (self.screen[i].0, self.screen[i].1));
                    if self.edge_in_front(front, p0, p1) {
                        out.push([p0, p1]);
                    }
                }
            }
        }
        out
    }

    /// Whether the point just inside quad `front` from the middle of its edge (p0, p1) is not covered by a far part
    /// of the surface: the pick buffer shows that quad there, one a few quads from it, or nothing.
    fn edge_in_front(&self, front: usize, p0: (f64, f64), p1: (f64, f64)) -> bool {
        let c = self.corners(front);
        let (cx, cy) = (
            c.iter().map(|p| p.0).sum::<f64>() / 4.0,
            c.iter().map(|p| p.1).sum::<f64>() / 4.0,
        );
        let (mx, my) = (0.5 * (p0.0 + p1.0), 0.5 * (p0.1 + p1.1));
        let (x, y) = (mx + 0.25 * (cx - mx), my + 0.25 * (cy - my));
        let m2 = self.mesh.m2 as i64;
        let m1 = self.mesh.m1 as i64;
        // No quad found there (an edge-on quad at the rim is thinner than the pick buffer sees): nothing covers it.
        self.front_quad(x, y).is_none_or(|(q, _, _)| {
            let (da, db) = (
                (q as i64 / m2 - front as i64 / m2).rem_euclid(m1),
                (q as i64 % m2 - front as i64 % m2).rem_euclid(m2),
            );
            // Near the rim the quads are edge-on and a few of them share a pick pixel.
            (da <= 2 || da >= m1 - 2) && (db <= 4 || db >= m2 - 4)
        })
    }

    /// The closed torus's outline segments on screen.
    pub fn outline(&self) -> &[[(f64, f64); 2]] {
        &self.outline
    }

    /// The outline, stroked thin in the muted ink: the torus's shape against any panel.
    pub fn paint_outline(&self, pen: &mut Pen) {
        pen.s.begin_path();
        for [a, b] in &self.outline {
            pen.s.move_to(a.0, a.1);
            pen.s.line_to(b.0, b.1);
        }
        pen.s
            .stroke(&super::surface::Stroke::new(pen.pal.muted, 1.2));
    }

    /// Newton steps on the true surface from the flat quad's answer (the mesh is flat between vertices, the
    /// surface is not), kept when they land closer to (x, y).
    fn refine(&self, mut u: f64, mut v: f64, x: f64, y: f64) -> (f64, f64) {
        let miss = |u: f64, v: f64| {
            let p = self.project_uv(u, v);
            (p.0 - x, p.1 - y)
        };
        let e = 1e-6;
        for _ in 0..3 {
            let (fx, fy) = miss(u, v);
            let (ax, ay) = miss(u + e, v);
            let (bx, by) = miss(u, v + e);
            let (j11, j21, j12, j22) = ((ax - fx) / e, (ay - fy) / e, (bx - fx) / e, (by - fy) / e);
            let det = j11 * j22 - j12 * j21;
            if det.abs() < 1e-12 {
                break;
            }
            let (du, dv) = ((j22 * fx - j12 * fy) / det, (j11 * fy - j21 * fx) / det);
            let (nu, nv) = (u - du, v - dv);
            let better = {
                let (a, b) = miss(nu, nv);
                a.hypot(b) < fx.hypot(fy)
            };
            if !better || du.abs() > 0.05 || dv.abs() > 0.05 {
                break;
            }
            (u, v) = (nu.clamp(0.0, 1.0), nv.clamp(0.0, 1.0));
        }
        (u, v)
    }

    /// Whether the surface's point at (θ1, θ2) (radians) is in front, not hidden behind another part of it.
    pub fn visible(&self, t1: f64, t2: f64) -> bool {
        let (u, v) = chart_uv(t1, t2);
        self.visible_uv(u, v)
    }

    /// Whether the surface's point at chart coordinates (u, v) is in front.
    pub fn visible_uv(&self, u: f64, v: f64) -> bool {
        let p = self.project_uv(u, v);
        let Some((a, b)) = self.pick_flat(p.0, p.1) else {
            return true;
        };
        // In front when the surface seen at its pixel is the point itself (or within a few pixels of it).
        let (q, r) = (self.project_uv(a, b), p);
        (q.0 - r.0).hypot(q.1 - r.1) < 3.0 && (q.2 - r.2).abs() < 0.06 * self.radius
    }

    /// How squarely the surface at (θ1, θ2) (radians) faces the viewer: 1 head-on, 0 edge-on (on the outline,
    /// where one pixel spans many degrees).
    pub fn facing(&self, t1: f64, t2: f64) -> f64 {
        let (u, v) = chart_uv(t1, t2);
        let (n, a) = (cspace::glued::normal(u, v, self.roll), self.rot[1]);
        (a[0] * n[0] + a[1] * n[1] + a[2] * n[2]).abs()
    }

    /// How much light a surface normal catches: 1 facing the viewer, 0.55 edge-on (both sides lit alike).
    fn shade(&self, n: P3) -> f64 {
        let a = self.rot[1];
        0.55 + 0.45 * (a[0] * n[0] + a[1] * n[1] + a[2] * n[2]).abs()
    }

    /// The canvas-2D picture: each quad far to near, filled with the colour of the raster cell at its centre
    /// (`pixels`: n1 rows of θ1, n2 columns of θ2, as [`super::cells::Cells`] paints them), shaded by its normal in
    /// 16 steps. Consecutive quads of one colour share a path and a fill; each quad is grown by half a pixel about
    /// its centre so no background shows between neighbours.
    pub fn paint_surface(&self, pen: &mut Pen, pixels: &[u32], n1: usize, n2: usize) {
        if pixels.len() < n1 * n2 || n1 == 0 || n2 == 0 {
            return;
        }
        let mut open: Option<Rgba> = None;
        for &q in &self.order {
            let c = self.quad_colour(q as usize, pixels, n1, n2);
            if open != Some(c) {
                if let Some(prev) = open {
                    pen.s.fill(prev, false);
                }
                pen.s.begin_path();
                open = Some(c);
            }
            self.trace_grown(pen, q as usize);
        }
        if let Some(c) = open {
            pen.s.fill(c, false);
        }
    }

    /// Quad q's colour: the raster cell at its centre, shaded by its mean normal in 16 steps.
    fn quad_colour(&self, q: usize, pixels: &[u32], n1: usize, n2: usize) -> Rgba {
        let (m1, m2) = (self.mesh.m1, self.mesh.m2);
        let (a, b) = (q / m2, q % m2);
        let cell = |k: usize, m: usize, n: usize| {
            (((k as f64 + 0.5) / m as f64 * n as f64) as usize).min(n - 1)
        };
        let (i, j) = (cell(a, m1, n1), cell(b, m2, n2));
        let n = self.mesh.quad(a, b).iter().fold([0.0; 3], |s, &k| {
            let m = self.mesh.normals[k];
            [s[0] + m[0], s[1] + m[1], s[2] + m[2]]
        });
        let shade = (self.shade(cspace::glued::unit(n)) * 16.0).round() / 16.0;
        shaded(unpack(pixels[i * n2 + j]), shade)
    }

    /// Quad q's outline on screen, grown by half a pixel about its centre, added to the current path.
    fn trace_grown(&self, pen: &mut Pen, q: usize) {
        let (a, b) = (q / self.mesh.m2, q % self.mesh.m2);
        let pts = self
            .mesh
            .quad(a, b)
            .map(|k| (self.screen[k].0, self.screen[k].1));
        let (cx, cy) = (
            pts.iter().map(|p| p.0).sum::<f64>() / 4.0,
            pts.iter().map(|p| p.1).sum::<f64>() / 4.0,
        );
        for (k, &(x, y)) in pts.iter().enumerate() {
            let (dx, dy) = (x - cx, y - cy);
            let grow = 1.0 + 0.5 / dx.hypot(dy).max(0.5);
            let (gx, gy) = (cx + dx * grow, cy + dy * grow);
            if k == 0 {
                pen.s.move_to(gx, gy);
            } else {
                pen.s.line_to(gx, gy);
            }
        }
        pen.s.close_path();
    }

    /// What a WebGL2 renderer needs to draw the same picture: the world-to-clip matrix (column-major 4 × 4, depth
    /// −1 nearest) followed by the 3 × 3 rotation (column-major) its shading uses.
    pub fn gl_matrices(&self) -> [f32; 25] {
        let [r0, r1, r2] = self.rot;
        let (sx, sy, sz) = (
            2.0 * self.scale / self.w,
            2.0 * self.scale / self.h,
            1.0 / (1.1 * self.radius),
        );
        let rows = [r0.map(|x| x * sx), r2.map(|x| x * sy), r1.map(|x| x * sz)];
        let c = self.centre;
        let t = rows.map(|r| -(r[0] * c[0] + r[1] * c[1] + r[2] * c[2]));
        let mut m = [0f32; 25];
        for col in 0..3 {
            for row in 0..3 {
                m[col * 4 + row] = rows[row][col] as f32;
            }
        }
        m[12..15].copy_from_slice(&t.map(|x| x as f32));
        m[15] = 1.0;
        for col in 0..3 {
            for (row, r) in [r0, r1, r2].iter().enumerate() {
                m[16 + col * 3 + row] = r[col] as f32;
            }
        }
        m
    }
}

/// Where (x, y) lies in a screen quad, as (s, t) ∈ [0, 1]² along its first and last edges, if inside: the quad
/// is split into two triangles along its diagonal 0–2 and each is solved by barycentric coordinates.
fn in_quad(c: &[(f64, f64, f64); 4], x: f64, y: f64) -> Option<(f64, f64)> {
    // Corner k of the quad sits at (s, t) = (0,0), (1,0), (1,1), (0,1).
    let st = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)];
    for tri in [[0, 1, 2], [0, 2, 3]] {
        let [a, b, d] = tri.map(|k| (c[k].0, c[k].1));
        let den = (b.1 - d.1) * (a.0 - d.0) + (d.0 - b.0) * (a.1 - d.1);
        if den.abs() < 1e-12 {
            continue;
        }
        let l0 = ((b.1 - d.1) * (x - d.0) + (d.0 - b.0) * (y - d.1)) / den;
        let l1 = ((d.1 - a.1) * (x - d.0) + (a.0 - d.0) * (y - d.1)) / den;
        let l2 = 1.0 - l0 - l1;
        let e = -1e-9;
        if l0 >= e && l1 >= e && l2 >= e {
            let [p, q, r] = tri.map(|k| st[k]);
            return Some((
                l0 * p.0 + l1 * q.0 + l2 * r.0,
                l0 * p.1 + l1 * q.1 + l2 * r.1,
            ));
        }
    }
    None
}

fn unpack(p: u32) -> Rgba {
    Rgba(p as u8, (p >> 8) as u8, (p >> 16) as u8, (p >> 24) as u8)
}

fn shaded(c: Rgba, s: f64) -> Rgba {
    let f = |x: u8| (x as f64 * s).round().clamp(0.0, 255.0) as u8;
    Rgba(f(c.0), f(c.1), f(c.2), c.3)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pick_buffer_finds_the_point_it_projected() {
        let v = GluedView::new(TORUS);
        let (mut found, mut missed) = (0, 0);
        for k in 0..200 {
            let (t1, t2) = (
                rad(-179.0 + 1.79 * k as f64),
                rad(-170.0 + 3.3 * (k % 100) as f64),
            );
            let (u0, w0) = chart_uv(t1, t2);
            // Near the outline the surface is seen edge-on and a pixel spans many degrees: test where it faces us.
            if !v.visible(t1, t2) || v.facing(t1, t2) < 0.3 {
                continue;
            }
            let p = v.project_angles(t1, t2);
            // Right on the outline the curved surface bulges past the flat mesh: such a point may pick nothing.
            let Some((u, w)) = v.pick(p.0, p.1) else {
                missed += 1;
                continue;
            };
            let d = |a: f64, b: f64| ((a - b + 0.5).rem_euclid(1.0) - 0.5).abs();
            let tol = 1e-6;
            assert!(
                d(u, u0) < tol && d(w, w0) < tol,
                "{:?} {:?}",
                (u, w),
                (u0, w0)
            );
            found += 1;
        }
        assert!(
            found > 60 && missed * 20 < found,
            "{found} found, {missed} missed"
        );
    }

    #[test]
    fn the_far_side_is_hidden_and_the_near_side_shown() {
        let v = GluedView::new(TORUS);
        // Seen from a little above at yaw −25°, θ1 = 0 faces the viewer; θ1 = 180° is behind the hole.
        assert!(v.visible(0.0, 0.0));
        assert!(!v.visible(rad(180.0), 0.0) || !v.visible(rad(180.0), rad(-90.0)));
    }

    #[test]
    fn the_roll_animates_to_its_end_and_stops() {
        let mut v = GluedView::new(0.0);
        assert_eq!(v.start_roll(), TORUS);
        let mut frames = 0;
        while v.step(1.0 / 60.0) {
            frames += 1;
            assert!(frames < 1000);
        }
        assert_eq!(v.roll, TORUS);
        assert!(
            (100..=130).contains(&frames),
            "{frames} frames for {ROLL_SECONDS} s"
        );
        assert_eq!(v.start_roll(), 0.0);
    }

    #[test]
    fn the_gl_matrix_puts_points_where_the_painter_does() {
        let mut v = GluedView::new(1.3);
        v.resize(320.0, 280.0);
        let m = v.gl_matrices();
        for (u, w) in [(0.1, 0.2), (0.5, 0.5), (0.9, 0.7)] {
            let p = cspace::glued::surface(u, w, v.roll);
            let clip = |r: usize| {
                (0..3).map(|c| m[c * 4 + r] as f64 * p[c]).sum::<f64>() + m[12 + r] as f64
            };
            let (x, y, near) = v.project(p);
            assert!((x - (clip(0) + 1.0) / 2.0 * 320.0).abs() < 1e-3);
            assert!((y - (1.0 - clip(1)) / 2.0 * 280.0).abs() < 1e-3);
            assert!(clip(2).abs() <= 1.0 && (clip(2) + near / (1.1 * v.radius)).abs() < 1e-5);
        }
    }

    /// A canvas of 50,000 px or more keeps a bounded pick buffer (it overflowed, and the panic showed the crash
    /// card on every widget) and still picks the point in front.
    #[test]
    fn a_huge_canvas_keeps_a_bounded_pick_buffer() {
        let mut v = GluedView::new(1.3);
        v.resize(50_000.0, 60_000.0);
        assert!(v.pw <= 1024 && v.ph <= 1024, "{} × {}", v.pw, v.ph);
        let hits = (1..20)
            .flat_map(|i| (1..20).map(move |j| (i as f64 * 2_500.0, j as f64 * 3_000.0)))
            .filter(|&(x, y)| v.pick(x, y).is_some())
            .count();
        assert!(hits > 20, "{hits} of 361 points pick the surface");
    }
}
