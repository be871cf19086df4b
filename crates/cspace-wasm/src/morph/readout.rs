//! The Morph's readout: the core's raster numbers (`cspace::raster::readout`, the same function `cspace raster`
//! prints) and the arm, the pointer and the obstacles around them. camelCase on the JS side.
use cspace::math::deg_clean;
use cspace::raster::readout as raster;
use cspace::T2;
use serde::Serialize;

use super::certify::{CertifyReadout, PocketReadout};
use super::model::MorphModel;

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
    /// The θ1 bands link 1 fills on the raster, [first, last] cell centres in degrees.
    pub full_row_bands_deg: Vec<[f64; 2]>,
    /// The same bands as widths in degrees (cells × degrees per cell).
    pub full_row_band_widths_deg: Vec<f64>,
    /// The exact band of each obstacle the first link reaches, for thin links (empty when the links have a radius).
    pub link1_bands: Vec<Link1BandReadout>,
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
    /// The obstacle the arrow keys move (0-based).
    pub pick: usize,
    pub start: Option<QueryEnd>,
    pub goal: Option<QueryEnd>,
    pub same_component: Option<bool>,
    /// The shortest path over free cells between start and goal (§3.2.2), or None without a query or a path.
    pub path: Option<PathReadout>,
    pub playing: bool,
    /// The arm is walking the path.
    pub playing_path: bool,
    /// What the chart's arrow keys move: "q", "start" or "goal".
    pub chart_pick: &'static str,
    /// The glued torus panel.
    pub torus: TorusReadout,
    /// With the `buried` preset: the C-obstacle's cells that a naive edge-crossing test calls free (null otherwise).
    pub edge_test_misses: Option<usize>,
    /// The misses are for the raster before the last drag step (they are redone on the next quiet frame).
    pub edge_test_pending: bool,
    /// With the `buried` preset: at q, which block lies wholly inside which link (the naive test cannot see it).
    pub swallowed: Vec<LinkContact>,
    /// The Certify control's numbers (all zero and `on: false` while it is off).
    pub certify: CertifyReadout,
    /// Small free components beside a larger one (a pocket the raster may have sealed off).
    pub pockets: Vec<PocketReadout>,
    /// With Certify on: where the sampled path collides between its cell centres (null when it does not).
    pub sampled_path_collision: Option<PathCollision>,
    /// With Certify on: the path through certified-free cells, cell centre by cell centre, degrees.
    pub certified_path: Vec<[f64; 2]>,
    /// The planner panel at the step shown (`planner: "off"` when none runs).
    pub plan: super::plan::PlanReadout,
    /// What the widget waits for from a Worker (a raster too long for a frame), in words: the numbers above are
    /// the state before it until it comes. None when nothing waits.
    pub computing: Option<String>,
}

/// A configuration where the arm collides, with the link (1-based) and the obstacle.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PathCollision {
    pub q: [f64; 2],
    pub link: usize,
    pub obstacle: String,
}

/// The glued torus panel: what it shows and from where.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct TorusReadout {
    pub shown: bool,
    /// "webgl2" when a WebGL2 layer draws the surface, "canvas2d" when the canvas paints its quads.
    pub renderer: &'static str,
    /// 0 the flat square, 1 the cylinder (θ2's edges glued), 2 the torus.
    pub roll: f64,
    /// "square", "cylinder", "torus", or "rolling" in between.
    pub stage: &'static str,
    /// An animated roll is under way.
    pub rolling: bool,
    pub yaw_deg: f64,
    pub pitch_deg: f64,
    /// Triangles of the mesh the surface is drawn with (by WebGL2, or as the canvas's quads).
    pub triangles: usize,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PathReadout {
    /// Breadth-first distance in cells (4-neighbour moves, both seams wrapping): the same as `cspace raster`'s
    /// `path_moves`.
    pub moves: usize,
    /// Moves that cross the θ1 seam and the θ2 seam.
    pub wraps: [usize; 2],
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Link1BandReadout {
    pub obstacle: String,
    /// [from, to] in degrees.
    pub deg: [f64; 2],
    pub width_deg: f64,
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

fn degrees(q: T2) -> [f64; 2] {
    [deg_clean(q.th1()), deg_clean(q.th2())]
}

impl MorphModel {
    /// The readout without the glued torus panel (the model's numbers; unit tests read them).
    #[cfg(test)]
    pub fn readout(&self) -> MorphReadout {
        self.readout_with(TorusReadout::default())
    }

    /// The readout, with the glued torus panel's part (which the handle keeps: [`crate::morph::Morph::numbers`]).
    pub fn readout_with(&self, torus: TorusReadout) -> MorphReadout {
        let bits = self.raster().combined();
        let core = raster::readout_with_path(
            bits,
            self.qo_components(),
            self.free_components(),
            self.scene.query,
            self.path(),
        );
        let g = self.grid();
        let names = |k: usize| self.scene.obstacles[k].name.clone();
        let contacts = self.contacts(self.q);
        let end = |e: raster::QueryEnd| QueryEnd {
            q: [
                deg_clean(g.theta1(e.cell[0])),
                deg_clean(g.theta2(e.cell[1])),
            ],
            free: e.free,
            component: e.component,
        };
        let tip = self.scene.arm.tip(&self.q.angles());
        MorphReadout {
            n1: core.n1,
            n2: core.n2,
            resolution_deg: 360.0 / g.n1 as f64,
            thickness: self.thickness,
            occupied: core.occupied,
            cells: g.n1 * g.n2,
            percent: core.percent,
            qo_components: core.qo_components,
            free_components: core.free_components,
            touches_seam: core.touches_seam,
            row_counts: core.row_counts,
            full_row_band_widths_deg: core
                .full_row_bands_deg
                .iter()
                .map(|b| b[1] - b[0] + 360.0 / g.n1 as f64)
                .collect(),
            full_row_bands_deg: core.full_row_bands_deg,
            link1_bands: self.link1_band_readouts(),
            q: degrees(self.q),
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
            hover: self.hover.map(|h| HoverReadout {
                q: degrees(h),
                row_count: bits.row_count(g.nearest_cell(h).0),
                collides: !self.contacts(h).is_empty(),
            }),
            hovered_obstacle: self.hovered_obstacle.map(names),
            obstacles: self.obstacle_readouts(),
            pick: self.pick,
            start: core.start.map(end),
            goal: core.goal.map(end),
            same_component: core.same_component,
            path: core
                .path_moves
                .zip(core.path_wraps)
                .map(|(moves, wraps)| PathReadout { moves, wraps }),
            playing: self.playing(),
            playing_path: self.playing_path(),
            chart_pick: self.chart_pick.name(),
            torus,
            edge_test_misses: self.misses().map(|m| m.count()),
            edge_test_pending: self.misses_pending(),
            swallowed: self.swallowed(),
            certify: self.certify_readout(),
            pockets: self.pocket_readouts(),
            sampled_path_collision: self.sampled_collision(),
            certified_path: self.certify.proof().map_or_else(Vec::new, |p| p.path_deg()),
            plan: self.plan.readout(
                core.start
                    .and_then(|e| e.component)
                    .map(|c| self.free_components().sizes()[c as usize]),
            ),
            computing: self.job().map(|j| j.what),
        }
    }

    /// The exact band of each obstacle the first link reaches (thin links).
    fn link1_band_readouts(&self) -> Vec<Link1BandReadout> {
        cspace::raster::link1_bands(&self.scene)
            .into_iter()
            .map(|b| Link1BandReadout {
                obstacle: b.obstacle,
                deg: b.deg,
                width_deg: b.width_deg,
            })
            .collect()
    }

    /// With the edge-test comparison: which block lies wholly inside which link at q.
    fn swallowed(&self) -> Vec<LinkContact> {
        if self.misses().is_none() {
            return Vec::new();
        }
        (0..self.scene.arm.links())
            .flat_map(|k| {
                cspace::naive::swallowed(&self.scene, self.q, k)
                    .into_iter()
                    .map(move |o| LinkContact {
                        link: k + 1,
                        obstacle: self.scene.obstacles[o].name.clone(),
                    })
            })
            .collect()
    }

    /// The Certify control: its proof's numbers, or (on, under way, nothing yet) only that.
    fn certify_readout(&self) -> CertifyReadout {
        let c = &self.certify;
        match c.proof() {
            Some(p) => p.readout(self.scene.query, c.stale()),
            None => CertifyReadout {
                on: c.on,
                pending: c.pending(),
                depth: c.depth,
                refused: c.refused().map(String::from),
                ..CertifyReadout::default()
            },
        }
    }

    /// The sampled raster's pockets, and with a certificate how each stands.
    fn pocket_readouts(&self) -> Vec<PocketReadout> {
        let g = self.grid();
        self.pockets()
            .iter()
            .map(|cells| {
                let [i, j] = cells[0];
                let (verdict, joined_cells) = match self.certify.proof() {
                    Some(p) if !self.certify.stale() => {
                        let (v, n) = p.pocket(cells);
                        (Some(v), n)
                    }
                    _ => (None, 0),
                };
                PocketReadout {
                    cells: cells.len(),
                    at: [deg_clean(g.theta1(i)), deg_clean(g.theta2(j))],
                    verdict,
                    joined_cells,
                }
            })
            .collect()
    }

    /// With Certify on, where the sampled path passes through an obstacle between its cell centres.
    fn sampled_collision(&self) -> Option<PathCollision> {
        let (q, (link, o)) = self.sampled_hit()?;
        Some(PathCollision {
            q: degrees(q),
            link: link + 1,
            obstacle: self.scene.obstacles[o].name.clone(),
        })
    }

    fn obstacle_readouts(&self) -> Vec<ObstacleReadout> {
        let r = self.raster();
        self.scene
            .obstacles
            .iter()
            .enumerate()
            .map(|(k, o)| {
                let c = o.polygon.centroid();
                ObstacleReadout {
                    name: o.name.clone(),
                    centre: [c.x, c.y],
                    occupied: r.obstacle_grid(k).map(|b| b.count()).unwrap_or(0),
                }
            })
            .collect()
    }
}
