//! The C-Space Morph: a Workbench scene, its torus raster kept live while the reader drags, and the readout.
//! Plain Rust over the core — the handle in [`crate::paint`] only forwards events and paints.
use cspace::math::{deg, norm, rad, wrap_pi};
use cspace::raster::{Components, Engine, Rasterizer, TorusGrid};
use cspace::rng::SplitMix64;
use cspace::{presets, v2, Scene, Vec2, T2};
use serde::Serialize;

/// Degrees for display: cell centres are whole (or even) degrees, shown without rounding noise.
fn deg9(x: f64) -> f64 {
    (deg(x) * 1e9).round() / 1e9
}

/// What a pointer grabbed on the workspace.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Grab {
    None,
    /// Obstacle k, grabbed at this offset from its centroid.
    Obstacle(usize, Vec2),
    /// The arm's tip (moved by inverse kinematics).
    Tip,
    /// The torus chart (sets q).
    Chart,
}

/// The readout of the Morph (camelCase on the JS side).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct MorphReadout {
    pub n1: usize,
    pub n2: usize,
    pub resolution_deg: f64,
    pub thickness: f64,
    pub occupied: usize,
    pub cells: usize,
    pub percent: f64,
    pub qo_components: usize,
    pub free_components: usize,
    pub touches_seam: bool,
    pub row_counts: Vec<usize>,
    /// Current configuration in degrees.
    pub q: [f64; 2],
    pub tip: [f64; 2],
    pub elbow_up: bool,
    pub collides: bool,
    /// Which link (1-based) meets which obstacle at q.
    pub contacts: Vec<LinkContact>,
    /// The configuration under the cursor on the torus, if any.
    pub hover: Option<HoverReadout>,
    pub hovered_obstacle: Option<String>,
    pub obstacles: Vec<ObstacleReadout>,
    pub start: Option<QueryEnd>,
    pub goal: Option<QueryEnd>,
    pub same_component: Option<bool>,
    pub playing: bool,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct LinkContact {
    pub link: usize,
    pub obstacle: String,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct HoverReadout {
    pub q: [f64; 2],
    pub row_count: usize,
    pub collides: bool,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ObstacleReadout {
    pub name: String,
    pub centre: [f64; 2],
    /// Cells of this obstacle's own C-obstacle.
    pub occupied: usize,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct QueryEnd {
    pub q: [f64; 2],
    pub free: bool,
    pub component: Option<u32>,
}

/// The Morph's state.
#[derive(Debug, Clone)]
pub struct MorphModel {
    /// The scene; its arm's link radius is the widget's thickness.
    pub scene: Scene,
    pub thickness: f64,
    raster: Rasterizer,
    qo: Components,
    free: Components,
    pub q: T2,
    pub elbow_up: bool,
    pub hover: Option<T2>,
    pub hovered_obstacle: Option<usize>,
    pub focused_obstacle: Option<usize>,
    pub grab: Grab,
    /// The seeded "play" path: time, phases.
    play_t: f64,
    play_phase: [f64; 3],
    play_origin: Vec2,
    pub playing: bool,
}

/// Link radii the thickness control accepts (metres).
pub const THICKNESS_MAX: f64 = 0.1;

impl MorphModel {
    /// A model of a validated scene.
    pub fn new(scene: Scene) -> Self {
        let thickness = scene.arm.radius();
        let mut m = MorphModel {
            raster: Rasterizer::new(scene.n1, scene.n2),
            scene,
            thickness,
            qo: Components::new(),
            free: Components::new(),
            q: T2::from_deg(90.0, -60.0),
            elbow_up: true,
            hover: None,
            hovered_obstacle: None,
            focused_obstacle: None,
            grab: Grab::None,
            play_t: 0.0,
            play_phase: [0.0; 3],
            play_origin: Vec2::zeros(),
            playing: false,
        };
        if let Some(q) = m.scene.query {
            m.q = q.start;
        }
        m.seed_play(2026);
        m.recompute_all();
        m
    }

    /// A scene preset by name.
    ///
    /// # Errors
    /// When the name is not a scene preset.
    pub fn from_preset(name: &str) -> Result<Self, String> {
        presets::scene(name).map(Self::new).ok_or_else(|| {
            format!(
                "preset \"{name}\" is not a Workbench preset; use one of: {}",
                presets::SCENE_PRESETS.join(", ")
            )
        })
    }

    /// Replace the scene, keeping q; the previous state is untouched on error.
    ///
    /// # Errors
    /// The scene parser's message.
    pub fn set_scene_json(&mut self, json: &str) -> Result<(), String> {
        let scene = Scene::from_json(json).map_err(|e| e.to_string())?;
        let q = self.q;
        *self = MorphModel::new(scene);
        self.q = q;
        Ok(())
    }

    /// Rasterize every obstacle and relabel.
    pub fn recompute_all(&mut self) {
        self.raster.rasterize(&self.scene, 0.0, Engine::Fast);
        self.relabel();
    }

    /// Rasterize only obstacle k (QO(A ∪ B) = QO(A) ∪ QO(B)) and relabel.
    pub fn recompute_obstacle(&mut self, k: usize) {
        self.raster
            .update_obstacle(&self.scene, 0.0, Engine::Fast, k);
        self.relabel();
    }

    fn relabel(&mut self) {
        let bits = self.raster.combined();
        self.qo.compute(bits, true, true, true);
        self.free.compute(bits, false, true, true);
    }

    pub fn raster(&self) -> &Rasterizer {
        &self.raster
    }
    pub fn free_components(&self) -> &Components {
        &self.free
    }
    pub fn grid(&self) -> TorusGrid {
        self.raster.grid()
    }

    /// 1 or 2 degrees per cell.
    ///
    /// # Errors
    /// Any other value.
    pub fn set_resolution(&mut self, degrees: f64) -> Result<(), String> {
        let n = if degrees == 1.0 {
            360
        } else if degrees == 2.0 {
            180
        } else {
            return Err(format!(
                "resolution {degrees} is not accepted; use 1 or 2 (degrees per cell)"
            ));
        };
        if self.scene.n1 != n || self.scene.n2 != n {
            self.scene.n1 = n;
            self.scene.n2 = n;
            self.recompute_all();
        }
        Ok(())
    }

    /// The link radius in metres, 0…0.1.
    ///
    /// # Errors
    /// Outside that range or not finite.
    pub fn set_thickness(&mut self, r: f64) -> Result<(), String> {
        if !r.is_finite() || !(0.0..=THICKNESS_MAX).contains(&r) {
            return Err(format!(
                "thickness {r} is not accepted; give a link radius between 0 and {THICKNESS_MAX} m"
            ));
        }
        if r != self.thickness {
            self.thickness = r;
            self.scene.arm = self.scene.arm.with_radius(r).map_err(|e| e.to_string())?;
            self.recompute_all();
        }
        Ok(())
    }

    /// The arm (its link radius is the thickness).
    pub fn arm(&self) -> &cspace::Arm {
        &self.scene.arm
    }

    /// Joints (base, elbow, …, tip) at q.
    pub fn joints(&self, q: T2) -> Vec<Vec2> {
        self.scene.arm.joints(&q.angles())
    }

    /// Which (link, obstacle) meet at q, with the current thickness.
    pub fn contacts(&self, q: T2) -> Vec<(usize, usize)> {
        let arm = self.arm();
        let joints = arm.joints(&q.angles());
        let mut out = Vec::new();
        for k in 0..arm.links() {
            for (o, ob) in self.scene.obstacles.iter().enumerate() {
                if cspace::raster::capsule_hits(joints[k], joints[k + 1], arm.radius(), &ob.polygon)
                {
                    out.push((k, o));
                }
            }
        }
        out
    }

    /// Set q (radians), as a click on the torus does.
    pub fn set_q(&mut self, q: T2) {
        self.q = q;
        self.elbow_up = q.th2() >= 0.0;
    }

    /// The obstacle under a world point (topmost last), if any.
    pub fn obstacle_at(&self, p: Vec2, slack: f64) -> Option<usize> {
        (0..self.scene.obstacles.len())
            .rev()
            .find(|&k| self.scene.obstacles[k].polygon.dist_sq_to_point(p) <= slack * slack)
    }

    /// A pointer went down on the workspace at world point p; `slack` is a few pixels in metres.
    pub fn workspace_down(&mut self, p: Vec2, slack: f64) -> Grab {
        let tip = self.scene.arm.tip(&self.q.angles());
        self.grab = if norm(p - tip) <= 2.0 * slack {
            Grab::Tip
        } else if let Some(k) = self.obstacle_at(p, slack) {
            self.focused_obstacle = Some(k);
            Grab::Obstacle(k, p - self.scene.obstacles[k].polygon.centroid())
        } else {
            Grab::None
        };
        self.grab
    }

    /// The pointer moved on the workspace (dragging or hovering). Returns true when something changed.
    pub fn workspace_move(&mut self, p: Vec2, slack: f64) -> bool {
        match self.grab {
            Grab::Obstacle(k, off) => self.move_obstacle_to(k, p - off),
            Grab::Tip => self.move_tip_to(p),
            Grab::Chart => false,
            Grab::None => {
                let h = self.obstacle_at(p, slack);
                let changed = h != self.hovered_obstacle;
                self.hovered_obstacle = h;
                changed
            }
        }
    }

    pub fn release(&mut self) {
        self.grab = Grab::None;
    }

    /// Move obstacle k so its centroid is at c (clamped to a 3 m window), re-rasterizing only it.
    pub fn move_obstacle_to(&mut self, k: usize, c: Vec2) -> bool {
        if !(c.x.is_finite() && c.y.is_finite()) {
            return false;
        }
        let lim = 3.0 * self.scene.arm.reach().max(0.5);
        let c = v2(c.x.clamp(-lim, lim), c.y.clamp(-lim, lim));
        if self.scene.move_obstacle_to(k, c) {
            self.recompute_obstacle(k);
            true
        } else {
            false
        }
    }

    /// Move obstacle k by (dx, dy) metres (arrow keys).
    pub fn nudge_obstacle(&mut self, k: usize, dx: f64, dy: f64) -> bool {
        match self.scene.obstacles.get(k) {
            Some(o) => {
                let c = o.polygon.centroid() + v2(dx, dy);
                self.move_obstacle_to(k, c)
            }
            None => false,
        }
    }

    /// Move the tip to p by inverse kinematics on the current branch; points outside the annulus are pulled onto it.
    pub fn move_tip_to(&mut self, p: Vec2) -> bool {
        let ls = self.scene.arm.lengths();
        let (l1, l2) = (ls[0], ls[1]);
        let d = norm(p);
        let lo = (l1 - l2).abs() + 1e-9;
        let hi = (l1 + l2 - 1e-9).max(lo);
        let target = if d < 1e-12 {
            v2(lo.max(1e-6), 0.0)
        } else {
            p * (d.clamp(lo, hi) / d)
        };
        let two = cspace::Arm::try_new(vec![l1, l2], 0.0)
            .ok()
            .and_then(|a| a.ik2(target));
        match two {
            Some([up, down]) => {
                self.q = if self.elbow_up { up } else { down };
                true
            }
            None => false,
        }
    }

    /// Switch between the two inverse-kinematics branches, keeping the tip.
    pub fn toggle_elbow(&mut self) {
        let tip = self.scene.arm.tip(&[self.q.th1(), self.q.th2()]);
        self.elbow_up = !self.elbow_up;
        self.move_tip_to(tip);
    }

    /// Hover on the torus at (degrees), or leave it (`None`).
    pub fn hover_chart(&mut self, d: Option<(f64, f64)>) {
        self.hover = d.map(|(a, b)| self.snap(rad(a), rad(b)));
    }

    /// The cell-centre configuration nearest to (θ1, θ2).
    pub fn snap(&self, t1: f64, t2: f64) -> T2 {
        let g = self.grid();
        let (i, j) = g.nearest_cell(T2::new(t1, t2));
        g.point(i, j)
    }

    fn seed_play(&mut self, seed: u64) {
        let mut rng = SplitMix64::new(seed);
        self.play_phase = [
            rng.range(0.0, cspace::math::TAU),
            rng.range(0.0, cspace::math::TAU),
            rng.range(0.0, cspace::math::TAU),
        ];
        self.play_origin = self
            .scene
            .obstacles
            .first()
            .map(|o| o.polygon.centroid())
            .unwrap_or_default();
    }

    /// Start or stop the seeded path: the first obstacle slides on a Lissajous curve while the arm sweeps.
    pub fn set_playing(&mut self, on: bool) {
        if on && !self.playing {
            self.play_origin = self
                .scene
                .obstacles
                .first()
                .map(|o| o.polygon.centroid())
                .unwrap_or_default();
            self.play_t = 0.0;
        }
        self.playing = on;
    }

    /// Advance the path by dt seconds.
    pub fn step_play(&mut self, dt: f64) -> bool {
        if !self.playing || self.scene.obstacles.is_empty() || !dt.is_finite() {
            return false;
        }
        self.play_t += dt.clamp(0.0, 0.25);
        let t = self.play_t;
        let [a, b, _c] = self.play_phase;
        let o = self.play_origin;
        let c = v2(
            o.x + 0.35 * cspace::math::sin(0.7 * t + a) - 0.35 * cspace::math::sin(a),
            o.y + 0.3 * cspace::math::sin(0.45 * t + b) - 0.3 * cspace::math::sin(b),
        );
        self.q = T2::new(
            self.q.th1() + 0.6 * dt.clamp(0.0, 0.25),
            wrap_pi(self.q.th2() + 0.25 * dt.clamp(0.0, 0.25)),
        );
        self.move_obstacle_to(0, c)
    }

    /// The readout.
    pub fn readout(&self) -> MorphReadout {
        let bits = self.raster.combined();
        let g = self.grid();
        let names = |k: usize| self.scene.obstacles[k].name.clone();
        let contacts = self.contacts(self.q);
        let end = |t: T2| {
            let (i, j) = g.nearest_cell(t);
            let c = self.free.label_at(i, j);
            QueryEnd {
                q: [deg9(g.theta1(i)), deg9(g.theta2(j))],
                free: c.is_some(),
                component: c,
            }
        };
        let (start, goal) = match self.scene.query {
            Some(q) => (Some(end(q.start)), Some(end(q.goal))),
            None => (None, None),
        };
        let same = match (&start, &goal) {
            (Some(s), Some(g)) => Some(s.component.is_some() && s.component == g.component),
            _ => None,
        };
        let tip = self.scene.arm.tip(&self.q.angles());
        MorphReadout {
            n1: g.n1,
            n2: g.n2,
            resolution_deg: 360.0 / g.n1 as f64,
            thickness: self.thickness,
            occupied: bits.count(),
            cells: g.n1 * g.n2,
            percent: bits.percent(),
            qo_components: self.qo.count(),
            free_components: self.free.count(),
            touches_seam: bits.touches_seam(),
            row_counts: bits.row_counts(),
            q: [deg9(self.q.th1()), deg9(self.q.th2())],
            tip: [tip.x, tip.y],
            elbow_up: self.elbow_up,
            collides: !contacts.is_empty(),
            contacts: contacts
                .iter()
                .map(|&(l, o)| LinkContact {
                    link: l + 1,
                    obstacle: names(o),
                })
                .collect(),
            hover: self.hover.map(|h| {
                let (i, _) = g.nearest_cell(h);
                HoverReadout {
                    q: [deg9(h.th1()), deg9(h.th2())],
                    row_count: bits.row_count(i),
                    collides: !self.contacts(h).is_empty(),
                }
            }),
            hovered_obstacle: self.hovered_obstacle.map(names),
            obstacles: self
                .scene
                .obstacles
                .iter()
                .enumerate()
                .map(|(k, o)| {
                    let c = o.polygon.centroid();
                    ObstacleReadout {
                        name: o.name.clone(),
                        centre: [c.x, c.y],
                        occupied: self.raster.obstacle_grid(k).map(|b| b.count()).unwrap_or(0),
                    }
                })
                .collect(),
            start,
            goal,
            same_component: same,
            playing: self.playing,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cspace::raster::rasterize_per_cell;

    #[test]
    fn micro_and_lab_readouts() {
        let m = MorphModel::from_preset("micro").unwrap();
        let r = m.readout();
        assert_eq!(
            (r.occupied, r.qo_components, r.row_counts[180]),
            (2015, 1, 29)
        );
        let lab = MorphModel::from_preset("lab").unwrap().readout();
        assert_eq!(
            (lab.qo_components, lab.free_components, lab.same_component),
            (3, 2, Some(false))
        );
        assert!((lab.percent - 33.5).abs() < 0.05);
        assert!(MorphModel::from_preset("nope").is_err());
    }

    #[test]
    fn drag_and_thickness_match_the_core() {
        let mut m = MorphModel::from_preset("lab").unwrap();
        let c = m.scene.obstacles[0].polygon.centroid();
        assert!(matches!(m.workspace_down(c, 0.01), Grab::Obstacle(0, _)));
        assert!(m.workspace_move(c + v2(0.2, -0.1), 0.01));
        m.release();
        assert_eq!(*m.raster().combined(), rasterize_per_cell(&m.scene, 0.0));
        m.set_thickness(0.08).unwrap();
        assert_eq!(m.scene.arm.radius(), 0.08);
        assert_eq!(*m.raster().combined(), rasterize_per_cell(&m.scene, 0.0));
        assert!(m.set_thickness(0.5).is_err() && m.thickness == 0.08);
        assert!(m.set_resolution(3.0).is_err());
        m.set_resolution(2.0).unwrap();
        assert_eq!(m.readout().n1, 180);
    }

    #[test]
    fn tip_drag_uses_inverse_kinematics() {
        let mut m = MorphModel::from_preset("micro").unwrap();
        assert!(m.move_tip_to(v2(1.2, 0.5)));
        let t = m.scene.arm.tip(&m.q.angles());
        assert!((t - v2(1.2, 0.5)).norm() < 1e-9);
        let before = m.q;
        m.toggle_elbow();
        assert!((m.q.th2() + before.th2()).abs() < 1e-9);
        // A far point is pulled onto the reach circle.
        assert!(m.move_tip_to(v2(10.0, 0.0)));
        assert!((m.scene.arm.tip(&m.q.angles()).norm() - 2.0).abs() < 1e-6);
        // A vanishing link never makes the annulus bounds cross (f64::clamp would panic).
        let tiny = r#"{"arm": {"lengths": [1, 1e-12]}, "obstacles": []}"#;
        let mut t = MorphModel::new(cspace::Scene::from_json(tiny).unwrap());
        for p in [v2(0.0, 0.0), v2(3.0, 1.0), v2(1.0, 0.0), v2(f64::NAN, 1.0)] {
            t.move_tip_to(p);
            assert!(t.q.th1().is_finite() && t.q.th2().is_finite());
        }
    }

    #[test]
    fn bad_scene_keeps_the_old_one() {
        let mut m = MorphModel::from_preset("micro").unwrap();
        let err = m
            .set_scene_json("{\"arm\": {\"lengths\": [1]}, \"obstacles\": []}")
            .unwrap_err();
        assert!(err.contains("arm.lengths"), "{err}");
        assert_eq!(m.readout().occupied, 2015);
    }
}
