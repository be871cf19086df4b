//! Editing the Studio's bodies: the vertex picker, what lies under the pointer, and vertex edits that are refused
//! (with the reason) when they would leave a body non-convex, clockwise or degenerate.
use cspace::math::rotate;
use cspace::{v2, ConvexPolygon, PolygonError, Vec2};

use super::model::{Body, Grab, Pick, StudioModel, LIMIT};

impl StudioModel {
    /// Picker entries: the robot's pose, then r1…, then o1….
    pub fn picks(&self) -> Vec<String> {
        let mut v = vec!["robot pose (drag the body)".to_string()];
        v.extend((0..self.robot.len()).map(|i| format!("robot vertex r{}", i + 1)));
        v.extend((0..self.obstacle.len()).map(|j| format!("obstacle vertex o{}", j + 1)));
        v
    }

    pub fn pick_index(&self) -> usize {
        match self.pick {
            Pick::Pose => 0,
            Pick::Vertex(Body::Robot, i) => 1 + i,
            Pick::Vertex(Body::Obstacle, j) => 1 + self.robot.len() + j,
        }
    }

    /// Select a picker entry (out of range: the pose).
    pub fn set_pick_index(&mut self, k: usize) {
        let nr = self.robot.len();
        self.pick = if k == 0 {
            Pick::Pose
        } else if k <= nr {
            Pick::Vertex(Body::Robot, k - 1)
        } else if k <= nr + self.obstacle.len() {
            Pick::Vertex(Body::Obstacle, k - 1 - nr)
        } else {
            Pick::Pose
        };
    }

    /// The world position of a vertex (robot vertices at the robot's pose).
    pub fn vertex_world(&self, body: Body, k: usize) -> Vec2 {
        match body {
            Body::Robot => self.placed.vertex(k),
            Body::Obstacle => self.obstacle.vertex(k),
        }
    }

    /// Move vertex k of a body to the world point p. An edit that would leave the body non-convex, clockwise, or
    /// with a vertex merged into a neighbour is refused, and the previous body stays.
    ///
    /// # Errors
    /// The refusal, in words.
    pub fn move_vertex(&mut self, body: Body, k: usize, p: Vec2) -> Result<bool, String> {
        if !(p.x.is_finite() && p.y.is_finite()) {
            return Ok(false);
        }
        let p = v2(p.x.clamp(-LIMIT, LIMIT), p.y.clamp(-LIMIT, LIMIT));
        let poly = match body {
            Body::Robot => &self.robot,
            Body::Obstacle => &self.obstacle,
        };
        if k >= poly.len() {
            return Ok(false);
        }
        let local = match body {
            Body::Robot => rotate(p - self.pose, -self.theta()),
            Body::Obstacle => p,
        };
        if local == poly.vertex(k) {
            return Ok(false);
        }
        let mut vs = poly.vertices().to_vec();
        vs[k] = local;
        let n = vs.len();
        let name = format!("{}{}", body.letter(), k + 1);
        let refuse = |why: String| {
            Err(format!(
                "Edit refused: with {name} there, the {} {why}. The previous {} is kept.",
                body.word(),
                body.word()
            ))
        };
        match ConvexPolygon::try_new(vs) {
            Ok(q) if q.len() == n => {
                match body {
                    Body::Robot => self.robot = q,
                    Body::Obstacle => self.obstacle = q,
                }
                self.recompute(true);
                Ok(true)
            }
            Ok(_) | Err(PolygonError::TooFewVertices { .. }) => {
                refuse("would merge two vertices into one".into())
            }
            Err(PolygonError::NotConvex { vertex }) => refuse(format!(
                "would turn right at {}{} and so would not be convex",
                body.letter(),
                vertex + 1
            )),
            Err(PolygonError::Clockwise) => {
                refuse("would run clockwise (turned inside out)".into())
            }
            Err(PolygonError::ZeroArea) => {
                refuse("would have no area (every vertex on one line)".into())
            }
            Err(PolygonError::SelfIntersecting) => {
                refuse("would cross itself and so would not be convex".into())
            }
            Err(e) => refuse(format!("would be invalid: it {e}")),
        }
    }

    /// Move the picked vertex, or the pose, by (dx, dy) metres (the arrow keys).
    ///
    /// # Errors
    /// A refused vertex edit.
    pub fn nudge(&mut self, dx: f64, dy: f64) -> Result<bool, String> {
        match self.pick {
            Pick::Pose => Ok(self.set_pose(self.pose.x + dx, self.pose.y + dy)),
            Pick::Vertex(b, k) => {
                let p = self.vertex_world(b, k) + v2(dx, dy);
                self.move_vertex(b, k, p)
            }
        }
    }

    /// What lies under the world point p (within `slack` metres): a robot vertex, an obstacle vertex, the robot.
    pub fn hit(&self, p: Vec2, slack: f64) -> Option<Pick> {
        let s2 = slack * slack;
        let near = |q: Vec2| (q - p).norm_squared() <= s2;
        let best = |poly: &ConvexPolygon| {
            (0..poly.len())
                .filter(|&k| near(poly.vertex(k)))
                .min_by(|&a, &b| {
                    (poly.vertex(a) - p)
                        .norm_squared()
                        .total_cmp(&(poly.vertex(b) - p).norm_squared())
                })
        };
        if let Some(i) = best(&self.placed) {
            return Some(Pick::Vertex(Body::Robot, i));
        }
        if let Some(j) = best(&self.obstacle) {
            return Some(Pick::Vertex(Body::Obstacle, j));
        }
        if self.placed.dist_sq_to_point(p) <= s2 {
            return Some(Pick::Pose);
        }
        None
    }

    /// A pointer went down on the plane at p.
    pub fn plane_down(&mut self, p: Vec2, slack: f64) -> Grab {
        self.grab = match self.hit(p, slack) {
            Some(Pick::Vertex(b, k)) => {
                self.pick = Pick::Vertex(b, k);
                Grab::Vertex(b, k)
            }
            Some(Pick::Pose) => {
                self.pick = Pick::Pose;
                Grab::Pose(p - self.pose)
            }
            None => Grab::None,
        };
        self.grab
    }

    /// The pointer moved on the plane: drags what was grabbed, or updates the hover. True when something changed.
    ///
    /// # Errors
    /// A refused vertex edit (the body keeps its last valid shape).
    pub fn plane_move(&mut self, p: Vec2, slack: f64) -> Result<bool, String> {
        match self.grab {
            Grab::Vertex(b, k) => self.move_vertex(b, k, p),
            Grab::Pose(off) => Ok(self.set_pose(p.x - off.x, p.y - off.y)),
            Grab::None => {
                let h = self.hit(p, slack);
                let changed = h != self.hover;
                self.hover = h;
                Ok(changed)
            }
        }
    }

    pub fn release(&mut self) {
        self.grab = Grab::None;
    }
}
