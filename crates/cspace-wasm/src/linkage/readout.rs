//! The four-bar's readout: the core's numbers (`cspace::linkage`, the same functions `cspace linkage` prints) for
//! the lengths and the configuration on screen. Angles in degrees; camelCase on the JS side.
use cspace::linkage::{arc_counts, gruebler, Class, Walk};
use cspace::math::{deg, wrap_pi};
use serde::Serialize;

use super::model::{LinkageModel, Piece};

/// One circuit of the C-space curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct CircuitReadout {
    /// Its crank range [from, to] in degrees (counterclockwise; `to` may pass 180), or null: all the way round.
    pub theta2: Option<[f64; 2]>,
    /// Its rocker range [least, greatest] in degrees, or null: all the way round.
    pub theta4: Option<[f64; 2]>,
    /// Whether it winds round θ2 and round θ4 on the torus.
    pub wraps: [bool; 2],
    /// The arcs the block cuts out of it, the free arcs left, and the blocked share of its length in p.
    pub blocked_arcs: usize,
    pub free_arcs: usize,
    pub blocked_share: f64,
}

/// One mechanism of the Grübler panel.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mechanism {
    pub name: &'static str,
    pub links: usize,
    pub joints: usize,
    /// M = 3(links − 1 − joints) + Σ freedoms (every joint revolute here).
    pub m: i64,
}

/// Every number the `<four-bar-linkage>` element shows.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct LinkageReadout {
    /// A preset's name, or `custom`.
    pub preset: &'static str,
    /// r1 (ground), r2 (crank), r3 (coupler), r4 (rocker), m.
    pub lengths: [f64; 4],
    /// Grashof's class, its excess s + l − (p + q), whether Grashof (excess < 0), and the shortest link's name.
    pub class: &'static str,
    pub excess: f64,
    pub grashof: bool,
    pub shortest: &'static str,
    /// The pieces of the C-space: how many, and each.
    pub components: usize,
    pub circuits: Vec<CircuitReadout>,
    /// The crank's limit angles, degrees (empty when the crank turns fully).
    pub limits: Vec<f64>,
    /// The configuration: angles in degrees, its circuit (1-based), its assembly (1 or 2), its closure error (m).
    pub theta2: f64,
    pub theta3: f64,
    pub theta4: f64,
    pub circuit: usize,
    pub assembly: usize,
    pub closure_error: f64,
    /// The transmission angle between coupler and rocker, degrees in [0, 180].
    pub transmission: f64,
    pub at_toggle: bool,
    /// Joints A and B, the coupler's midpoint and O4, m.
    pub a: [f64; 2],
    pub b: [f64; 2],
    pub coupler_point: [f64; 2],
    pub o4: [f64; 2],
    /// The other assembly at this crank angle, [θ2, θ4] degrees, if there is one.
    pub mirror: Option<[f64; 2]>,
    /// The block's centre (m) and whether a link meets it now.
    pub block: Option<[f64; 2]>,
    pub collision: bool,
    /// Free and blocked arcs over all circuits (with no block: one free arc per circuit).
    pub free_arcs: usize,
    pub blocked_arcs: usize,
    /// Grübler's count for the mechanism on screen, figure 3.9's six-bar and a five-bar.
    pub gruebler: Vec<Mechanism>,
    /// What was refused or where a motion stopped, in words.
    pub notice: Option<String>,
    pub playing: bool,
    pub dragging: Option<&'static str>,
    pub hovered: Option<&'static str>,
    /// What the arrow keys move on the workspace: `linkage` or `block`.
    pub keys_move: &'static str,
}

const LINK_NAMES: [&str; 4] = ["ground", "crank", "coupler", "rocker"];

/// A circuit's numbers.
fn circuit_readout(piece: &Piece) -> CircuitReadout {
    let c = &piece.circuit;
    let (blocked_arcs, free_arcs, blocked_share) = arc_counts(&piece.blocked, c.walk.period());
    CircuitReadout {
        theta2: c.theta2.map(|r| r.map(deg)),
        theta4: c.theta4.map(|r| r.map(deg)),
        wraps: c.wraps,
        blocked_arcs,
        free_arcs,
        blocked_share,
    }
}

impl LinkageModel {
    /// The readout.
    pub fn readout(&self) -> LinkageReadout {
        let bar = self.bar();
        let q = self.config();
        let j = bar.joints(q);
        let t3 = bar.coupler(q.theta2, q.theta4);
        let circuits: Vec<CircuitReadout> = self.pieces().iter().map(circuit_readout).collect();
        let shortest = (0..4)
            .min_by(|&a, &b| bar.r[a].total_cmp(&bar.r[b]))
            .unwrap_or(0);
        let pt = |v: cspace::Vec2| [v.x, v.y];
        LinkageReadout {
            preset: self.preset(),
            lengths: bar.r,
            class: bar.class().name(),
            excess: bar.excess(),
            grashof: bar.excess() < 0.0 && bar.class() != Class::ChangePoint,
            shortest: LINK_NAMES[shortest],
            components: circuits.len(),
            limits: self.limits().iter().map(|l| deg(wrap_pi(l.0))).collect(),
            theta2: deg(q.theta2),
            theta3: deg(t3),
            theta4: deg(q.theta4),
            circuit: self.circuit + 1,
            assembly: q.branch + 1,
            closure_error: bar.closure_error(q.theta2, q.theta4),
            transmission: deg(wrap_pi(q.theta4 - t3).abs()),
            at_toggle: self.at_toggle(),
            a: pt(j.a),
            b: pt(j.b),
            coupler_point: pt(Self::coupler_point(&j)),
            o4: pt(j.o4),
            mirror: self.mirror().map(|m| [deg(m.theta2), deg(m.theta4)]),
            block: self.block().map(pt),
            collision: self.in_collision(),
            free_arcs: circuits.iter().map(|c| c.free_arcs).sum(),
            blocked_arcs: circuits.iter().map(|c| c.blocked_arcs).sum(),
            circuits,
            gruebler: vec![
                mechanism("this four-bar", 4, 4),
                mechanism("figure 3.9's six-bar", 6, 7),
                mechanism("a five-bar", 5, 5),
            ],
            notice: self.notice.clone(),
            playing: self.playing,
            dragging: self
                .dragging
                .map(|d| d.name())
                .or(self.dragging_chart.then_some("chart")),
            hovered: self.hovered.map(|h| h.name()),
            keys_move: if self.keys_move_block {
                "block"
            } else {
                "linkage"
            },
        }
    }

    /// Whether the walk is a swing (the crank has limits).
    pub fn swings(&self) -> bool {
        matches!(self.walk(), Walk::Swing { .. })
    }
}

fn mechanism(name: &'static str, links: usize, joints: usize) -> Mechanism {
    Mechanism {
        name,
        links,
        joints,
        m: gruebler(links, &vec![1; joints]),
    }
}
