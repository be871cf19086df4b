//! The Studio's readout: the star construction step by step, the contact table with its verdict, GJK at the
//! iteration on display, the stack's slice. camelCase on the JS side; every number is the core's.
use cspace::contact::{collides, most_violated, ContactKind};
use cspace::math::deg;
use cspace::star::Source;
use cspace::Vec2;
use serde::Serialize;

use super::model::{Pick, StudioModel};

/// One entry of the merged normal list.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct MergedEntry {
    /// "robot" or "obstacle".
    pub source: &'static str,
    /// 0-based edge index.
    pub edge: usize,
    /// "−n3R" (a negated robot normal) or "n1W".
    pub label: String,
    pub angle_deg: f64,
}

/// The star step on display.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct StepReadout {
    /// 1-based.
    pub index: usize,
    pub entry: String,
    pub angle_deg: f64,
    /// "A" or "B".
    pub kind: &'static str,
    /// The chapter's label, "E3R, o1".
    pub label: String,
    /// In words: which edge slid along which vertex.
    pub slid: String,
    pub from: [f64; 2],
    pub to: [f64; 2],
    /// Which emitted point the step ends on: `emitted[point]` (step k ends on point k; the last step closes the
    /// polygon on point 0, where the scan began).
    pub point: usize,
}

/// One row of the contact table.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ContactRow {
    /// "A" or "B".
    pub kind: &'static str,
    /// 0-based robot index (edge for A, vertex for B) and obstacle index (vertex for A, edge for B).
    pub robot: usize,
    pub obstacle: usize,
    pub label: String,
    /// The half-plane value f(q): ≤ 0 holds.
    pub value: f64,
    pub holds: bool,
}

/// GJK at the robot's pose, and the iteration on display.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct GjkReadout {
    pub distance: f64,
    pub iterations: u32,
    pub witness_a: [f64; 2],
    pub witness_b: [f64; 2],
    pub intersecting: bool,
    /// The iteration on display, 1-based.
    pub shown: usize,
    /// Whether the iteration on display is the last one (the answer, and its certificate).
    pub last: bool,
    pub simplex: Vec<[f64; 2]>,
    pub nearest: [f64; 2],
    pub support: [f64; 2],
    pub support_a: [f64; 2],
    pub support_b: [f64; 2],
    pub gap: f64,
    /// Vertex count of Z = A ⊖ B.
    pub z_vertex_count: usize,
}

/// Everything the element shows, camelCase on the JS side.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct StudioReadout {
    pub preset: &'static str,
    pub mode: &'static str,
    /// Heading in degrees.
    pub theta: f64,
    pub pose: [f64; 2],
    /// "qa" or "qb" when the F.7 robot sits exactly there.
    pub at: Option<&'static str>,
    pub robot: Vec<[f64; 2]>,
    pub obstacle: Vec<[f64; 2]>,
    /// The robot's vertices at its pose (x, y, θ), in the world.
    pub placed: Vec<[f64; 2]>,
    /// The current mode's stepper: [value, min, max], and whether it stands at its end (play restarts then).
    pub stepper: [usize; 3],
    pub at_end: bool,
    /// QO(θ) after dropping collinear points.
    pub vertex_count: usize,
    pub vertices: Vec<[f64; 2]>,
    pub area: f64,
    pub brute_force_agrees: bool,
    pub brute_force_vertex_count: usize,
    pub brute_force_area: f64,
    pub show_brute_force: bool,
    /// Star steps done (0 = only the start point).
    pub step: usize,
    pub steps: usize,
    pub merged: Vec<MergedEntry>,
    pub emitted: Vec<[f64; 2]>,
    /// Every step of the scan, in merged order.
    pub scan: Vec<StepReadout>,
    /// The step on display (the last one done), if any.
    pub current: Option<StepReadout>,
    pub contacts: Vec<ContactRow>,
    /// Every applicable half-plane holds.
    pub collision: bool,
    /// The most violated row: the separating line drawn.
    pub separating: Option<String>,
    pub gjk: GjkReadout,
    pub slices: usize,
    /// The stack slice nearest the heading, and whether the heading is exactly on it.
    pub slice_index: usize,
    pub on_slice: bool,
    pub yaw: f64,
    pub elevation: f64,
    /// The vertex picker: "robot pose", "r1", …, "o1", …
    pub picks: Vec<String>,
    pub pick: usize,
    /// "vertex", "robot" or "" under the pointer (for the cursor).
    pub hover: &'static str,
}

fn pt(p: Vec2) -> [f64; 2] {
    [p.x, p.y]
}

pub fn label_entry(source: Source, edge: usize) -> String {
    match source {
        Source::Robot => format!("−n{}R", edge + 1),
        Source::Obstacle => format!("n{}W", edge + 1),
    }
}

impl StudioModel {
    fn step_readout(&self, k: usize) -> Option<StepReadout> {
        let s = self.star.steps.get(k.checked_sub(1)?)?;
        let slid = match s.contact {
            ContactKind::A {
                robot_edge,
                obstacle_vertex,
            } => format!(
                "robot edge E{}R slides along obstacle vertex o{}",
                robot_edge + 1,
                obstacle_vertex + 1
            ),
            ContactKind::B {
                obstacle_edge,
                robot_vertex,
            } => format!(
                "obstacle edge E{}W slides along robot vertex r{}",
                obstacle_edge + 1,
                robot_vertex + 1
            ),
        };
        Some(StepReadout {
            index: k,
            entry: label_entry(s.entry.source, s.entry.edge),
            angle_deg: deg(s.entry.angle),
            kind: s.contact.letter(),
            label: s.contact.label(),
            slid,
            from: pt(s.from),
            to: pt(s.to),
            point: k % self.star.emitted.len().max(1),
        })
    }

    fn gjk_readout(&self) -> GjkReadout {
        let o = self.gjk;
        let st = self
            .gjk_shown
            .checked_sub(1)
            .and_then(|k| self.trace.get(k));
        GjkReadout {
            distance: o.distance,
            iterations: o.iterations,
            witness_a: pt(o.witness_a),
            witness_b: pt(o.witness_b),
            intersecting: o.intersecting,
            shown: self.gjk_shown,
            last: self.gjk_shown == self.trace.len(),
            simplex: st
                .map(|s| s.simplex.iter().map(|&p| pt(p)).collect())
                .unwrap_or_default(),
            nearest: st.map(|s| pt(s.nearest)).unwrap_or_default(),
            support: st.map(|s| pt(s.support)).unwrap_or_default(),
            support_a: st.map(|s| pt(s.support_a)).unwrap_or_default(),
            support_b: st.map(|s| pt(s.support_b)).unwrap_or_default(),
            gap: st.map(|s| s.gap).unwrap_or_default(),
            z_vertex_count: self.z.as_ref().map(|z| z.len()).unwrap_or(0),
        }
    }

    /// The readout.
    pub fn readout(&self) -> StudioReadout {
        let poly = &self.star.polygon;
        let sep = most_violated(&self.contacts);
        StudioReadout {
            preset: self.preset.name(),
            mode: self.mode.name(),
            theta: self.theta_deg,
            pose: pt(self.pose),
            at: self.at(),
            robot: self.robot.vertices().iter().map(|&p| pt(p)).collect(),
            placed: self.placed.vertices().iter().map(|&p| pt(p)).collect(),
            stepper: {
                let (a, b, c) = self.stepper();
                [a, b, c]
            },
            at_end: self.at_end(),
            obstacle: self.obstacle.vertices().iter().map(|&p| pt(p)).collect(),
            vertex_count: poly.len(),
            vertices: poly.vertices().iter().map(|&p| pt(p)).collect(),
            area: poly.area(),
            brute_force_agrees: self.agrees,
            brute_force_vertex_count: self.brute.as_ref().map(|b| b.len()).unwrap_or(0),
            brute_force_area: self.brute.as_ref().map(|b| b.area()).unwrap_or(0.0),
            show_brute_force: self.show_brute,
            step: self.step,
            steps: self.steps(),
            merged: self
                .star
                .merged
                .iter()
                .map(|e| MergedEntry {
                    source: match e.source {
                        Source::Robot => "robot",
                        Source::Obstacle => "obstacle",
                    },
                    edge: e.edge,
                    label: label_entry(e.source, e.edge),
                    angle_deg: deg(e.angle),
                })
                .collect(),
            emitted: self.star.emitted.iter().map(|&p| pt(p)).collect(),
            scan: (1..=self.steps())
                .filter_map(|k| self.step_readout(k))
                .collect(),
            current: self.step_readout(self.step),
            contacts: self
                .contacts
                .iter()
                .map(|c| {
                    let (i, j) = c.kind.indices();
                    ContactRow {
                        kind: c.kind.letter(),
                        robot: i,
                        obstacle: j,
                        label: c.kind.label(),
                        value: c.value,
                        holds: c.value <= 0.0,
                    }
                })
                .collect(),
            collision: collides(&self.contacts),
            separating: sep.map(|c| c.kind.label()),
            gjk: self.gjk_readout(),
            slices: self.slices.len(),
            slice_index: self.slice_index(),
            on_slice: self.on_slice(),
            yaw: self.yaw_deg,
            elevation: self.elevation_deg,
            picks: self.picks(),
            pick: self.pick_index(),
            hover: match self.hover {
                Some(Pick::Vertex(..)) => "vertex",
                Some(Pick::Pose) => "robot",
                None => "",
            },
        }
    }
}
