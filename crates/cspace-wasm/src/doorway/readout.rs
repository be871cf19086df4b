//! The doorway's readout: the core's numbers (`cspace::doorway::readout`, the same function `cspace doorway`
//! prints) with the discs, the lattice's tints and the positions around them. camelCase on the JS side.
use cspace::doorway::DRAWN_CHORDS_PER_TURN;
use cspace::Vec2;
use serde::Serialize;

use super::model::{DoorwayModel, Item};

/// Every number the `<disc-doorway>` element shows.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct RoomReadout {
    /// `point`, `rusty` or `custom`.
    pub disc: &'static str,
    /// The selected disc's radius, m.
    pub radius: f64,
    /// The reader's disc's radius (kept while another disc is selected), m.
    pub custom_radius: f64,
    /// Exact area of C-free, m².
    pub free_area: f64,
    /// |crate| + r·perimeter + πr², m², and its three terms.
    pub crate_cobstacle_area: f64,
    pub crate_area: f64,
    pub crate_perimeter: f64,
    pub crate_strip_area: f64,
    pub crate_corner_area: f64,
    /// Area of the chord polygon with 64 chords per turn, m², for comparison with the closed form.
    pub crate_chord_area: f64,
    pub chords_per_turn: usize,
    /// The doorway's width, m, what is left of it for the disc's centre (gap − 2r) and half of that (per side).
    pub doorway_gap: f64,
    pub doorway_left: f64,
    pub clearance_per_side: f64,
    /// Components of the free lattice (0.02 m), and the nodes in each.
    pub free_components: usize,
    pub component_nodes: Vec<usize>,
    pub lattice_cell: f64,
    pub path_exists: bool,
    pub path_length: Option<f64>,
    /// The purple polyline, start to goal, m.
    pub path: Vec<[f64; 2]>,
    /// The radius at which start and goal separate, m.
    pub closing_radius: f64,
    /// The crate's centroid, start and goal, m.
    #[serde(rename = "crate")]
    pub crate_centre: [f64; 2],
    pub crate_vertices: Vec<[f64; 2]>,
    pub start: [f64; 2],
    pub goal: [f64; 2],
    pub start_free: bool,
    pub goal_free: bool,
    /// The lattice component (1-based) at start and goal, if their nearest node is free.
    pub start_component: Option<u32>,
    pub goal_component: Option<u32>,
    /// The item the arrow keys move, the one being dragged and the one under the pointer.
    pub selected: &'static str,
    pub dragging: Option<&'static str>,
    pub hovered: Option<&'static str>,
}

fn pt(p: Vec2) -> [f64; 2] {
    [p.x, p.y]
}

impl DoorwayModel {
    /// The lattice component (1-based) at p, if its nearest node is free.
    pub fn component_at(&self, p: Vec2) -> Option<u32> {
        Some(self.components().label_at(p)).filter(|&l| l > 0)
    }

    /// The readout.
    pub fn readout(&self) -> RoomReadout {
        let c = self.core();
        let room = &self.room;
        RoomReadout {
            disc: self.disc().name(),
            radius: c.radius,
            custom_radius: self.custom_radius(),
            free_area: c.free_area,
            crate_cobstacle_area: c.crate_cobstacle_area,
            crate_area: c.crate_area,
            crate_perimeter: c.crate_perimeter,
            crate_strip_area: c.crate_strip_area,
            crate_corner_area: c.crate_corner_area,
            crate_chord_area: c.crate_chord_area,
            chords_per_turn: DRAWN_CHORDS_PER_TURN,
            doorway_gap: c.doorway_gap,
            doorway_left: c.doorway_left,
            clearance_per_side: c.clearance_per_side,
            free_components: c.free_components,
            component_nodes: self.components().sizes(),
            lattice_cell: self.components().cell,
            path_exists: c.path_exists,
            path_length: c.path_length,
            path: self
                .path()
                .map(|p| p.points.iter().map(|&q| pt(q)).collect())
                .unwrap_or_default(),
            closing_radius: c.closing_radius,
            crate_centre: pt(self.position(Item::Crate)),
            crate_vertices: room.crate_.vertices().iter().map(|&q| pt(q)).collect(),
            start: pt(room.start),
            goal: pt(room.goal),
            start_free: c.start_free,
            goal_free: c.goal_free,
            start_component: self.component_at(room.start),
            goal_component: self.component_at(room.goal),
            selected: self.selected.name(),
            dragging: self.dragging().map(Item::name),
            hovered: self.hovered.map(Item::name),
        }
    }
}
