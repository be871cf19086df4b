//! The T³ widget's readout: the core's numbers ([`cspace::raster3::Readout3`], what `cspace raster3` prints) and
//! the arm, the pointer and the obstacles around them. camelCase on the JS side.
use cspace::math::deg_clean;
use serde::Serialize;

use super::model::{Grab, SlicesModel};

#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct SlicesReadout {
    /// Cells per axis.
    pub n: usize,
    pub resolution_deg: f64,
    pub l3: f64,
    pub cells: usize,
    pub occupied: usize,
    pub percent: f64,
    /// Components of the C-obstacle and of free space on T³ (face-adjacent, all three axes wrapping).
    pub qo_components: usize,
    pub free_components: usize,
    /// Whether the two counts above are still being redone for a block being dragged (they hold the last ones
    /// counted; exact again on the next animation frame, or when the drag ends).
    pub components_pending: bool,
    /// What the widget waits for from a Worker (a raster too long for a frame), in words: the numbers above are
    /// the state before it until it comes. None when nothing waits.
    pub computing: Option<String>,
    /// The K θ3-slices drawn side by side (slice s at θ3 index s·n/K).
    pub slices: Vec<SliceReadout>,
    /// The arm's configuration in degrees (cell centres).
    pub q: [f64; 3],
    /// The cell of q, (i, j, k).
    pub cell: [usize; 3],
    /// The θ3-slice through q (the stack's strong slice), with its occupied cells per θ1 row.
    pub arm_slice: SliceReadout,
    pub arm_slice_row_counts: Vec<usize>,
    /// Which of the K slices holds the arm's θ3, if one does (0-based).
    pub on_slice: Option<usize>,
    /// Whether the arm at q collides, by the exact test (the raster says the same at every cell centre).
    pub collides: bool,
    /// Whether the raster marks q's cell occupied.
    pub occupied_at_q: bool,
    /// Which link (1-based) meets which obstacle at q.
    pub contacts: Vec<Contact>,
    /// The configuration under the pointer on a slice chart, in degrees.
    pub hover: Option<[f64; 3]>,
    pub hover_collides: Option<bool>,
    pub hovered_obstacle: Option<String>,
    pub obstacles: Vec<Obstacle>,
    /// The obstacle the arrow keys move (0-based).
    pub pick: usize,
    /// The stacked view's turn, degrees.
    pub yaw_deg: f64,
    /// What a pointer holds: "none", "obstacle", "configuration" or "stack".
    pub dragging: &'static str,
    /// How many slice charts sit side by side at the canvas's current width (the element sizes the canvas by it).
    pub slice_columns: usize,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct SliceReadout {
    pub theta3_deg: f64,
    /// Its θ3 cell index.
    pub index: usize,
    pub occupied: usize,
    /// Free components of the slice on T² (both seams wrapping).
    pub free_components: usize,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Contact {
    pub link: usize,
    pub obstacle: String,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Obstacle {
    pub name: String,
    pub centre: [f64; 2],
}

impl SlicesModel {
    /// The readout (the element's `readout`).
    pub fn readout(&self) -> SlicesReadout {
        let r = self.numbers();
        let name = |k: usize| self.scene.obstacles[k].name.clone();
        let contacts = self
            .contacts(self.q)
            .into_iter()
            .map(|(link, k)| Contact {
                link: link + 1,
                obstacle: name(k),
            })
            .collect::<Vec<_>>();
        let arm = self.arm_slice();
        SlicesReadout {
            n: r.n,
            resolution_deg: self.resolution_deg(),
            l3: r.l3,
            cells: r.cells,
            occupied: r.occupied,
            percent: r.percent,
            qo_components: r.qo_components,
            free_components: r.free_components,
            components_pending: self.components_pending(),
            computing: self.job().map(|j| j.what),
            slices: r
                .slices
                .iter()
                .enumerate()
                .map(|(s, c)| SliceReadout {
                    theta3_deg: deg_clean(cspace::math::rad(c.theta3_deg)),
                    index: self.slice_k(s),
                    occupied: c.occupied,
                    free_components: c.free_components,
                })
                .collect(),
            arm_slice: SliceReadout {
                theta3_deg: deg_clean(cspace::raster::cell_angle(r.n, arm.k)),
                index: arm.k,
                occupied: arm.occupied,
                free_components: arm.free_components,
            },
            arm_slice_row_counts: arm.row_counts.clone(),
            q: self.q.map(deg_clean),
            cell: self.cells_of(self.q),
            on_slice: self.on_slice(),
            collides: !contacts.is_empty(),
            occupied_at_q: self.occupied_at(self.q),
            contacts,
            hover: self.hover.map(|h| h.map(deg_clean)),
            hover_collides: self.hover.map(|h| !self.contacts(h).is_empty()),
            hovered_obstacle: self.hovered_obstacle.map(name),
            obstacles: self
                .scene
                .obstacles
                .iter()
                .map(|o| {
                    let c = o.polygon.centroid();
                    Obstacle {
                        name: o.name.clone(),
                        centre: [c.x, c.y],
                    }
                })
                .collect(),
            pick: self.pick,
            yaw_deg: self.yaw_deg,
            dragging: match self.grab {
                Grab::None => "none",
                Grab::Obstacle(..) => "obstacle",
                Grab::Marker(_) => "configuration",
                Grab::Turn(..) => "stack",
            },
            slice_columns: self.columns,
        }
    }
}
