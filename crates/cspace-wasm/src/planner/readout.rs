//! The heading planner's readout: the core's verdict at the current heading and its sweep of headings (what
//! `cspace translate --sweep 1` prints), and the items around them. camelCase on the JS side.
use serde::Serialize;

use super::model::{Grab, Item, PlannerModel};

#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PlannerReadout {
    /// The heading, degrees.
    pub theta: f64,
    pub start_free: bool,
    pub goal_free: bool,
    pub free_components: usize,
    pub path_exists: bool,
    /// The drawn path's length (through portals and cell centres, not the shortest), m.
    pub path_length: Option<f64>,
    pub path: Option<Vec<[f64; 2]>>,
    /// How many of the 360 whole-degree headings have a path.
    pub headings_with_path: usize,
    /// Those headings as runs [first, last], degrees.
    pub heading_intervals: Vec<[f64; 2]>,
    /// Where the verdict changes, to 1e−6°.
    pub boundary_headings: Vec<f64>,
    /// Whether the strip (the three keys above) is still being redone for a scene changed by a drag: it shows the
    /// last complete sweep until then, and is exact again within a few frames or when the drag ends.
    pub strip_pending: bool,
    pub start: [f64; 2],
    pub goal: [f64; 2],
    pub obstacles: Vec<ObstacleReadout>,
    /// What the arrow keys move: an obstacle's name, "start" or "goal".
    pub pick: String,
    pub hovered: Option<String>,
    /// The reference point under the pointer and whether the robot there collides.
    pub ghost: Option<[f64; 2]>,
    pub ghost_free: Option<bool>,
    pub playing: bool,
    pub dragging: &'static str,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ObstacleReadout {
    pub name: String,
    pub centre: [f64; 2],
    /// Whether it can be dragged (its centre is inside the bounds; the room's walls stay).
    pub movable: bool,
}

impl PlannerModel {
    /// What an item is called in the readout and the picker.
    pub fn item_name(&self, it: Item) -> String {
        match it {
            Item::Obstacle(k) => self
                .scene
                .obstacles
                .get(k)
                .map(|o| o.name.clone())
                .unwrap_or_default(),
            Item::Start => "start".into(),
            Item::Goal => "goal".into(),
        }
    }

    pub fn readout(&self) -> PlannerReadout {
        let v = self.verdict();
        let s = self.strip();
        let xy = |p: cspace::Vec2| [p.x, p.y];
        PlannerReadout {
            theta: self.theta_deg(),
            start_free: v.start_free,
            goal_free: v.goal_free,
            free_components: v.free_components,
            path_exists: v.path_exists,
            path_length: v.path_length(),
            path: v.path.as_ref().map(|p| p.iter().map(|&q| xy(q)).collect()),
            headings_with_path: s.with_path(),
            heading_intervals: s.intervals.clone(),
            boundary_headings: s.boundaries.clone(),
            strip_pending: self.strip_pending(),
            start: xy(self.scene.start),
            goal: xy(self.scene.goal),
            obstacles: self
                .scene
                .obstacles
                .iter()
                .enumerate()
                .map(|(k, o)| ObstacleReadout {
                    name: o.name.clone(),
                    centre: xy(o.polygon.centroid()),
                    movable: self.movable(k),
                })
                .collect(),
            pick: self.item_name(self.pick),
            hovered: self.hovered.map(|it| self.item_name(it)),
            ghost: self.ghost.map(xy),
            ghost_free: self.ghost.map(|p| self.decomposition().is_free(p)),
            playing: self.playing(),
            dragging: match self.grab {
                Grab::None => "none",
                Grab::Item(..) => "item",
                Grab::Vertex(..) => "vertex",
                Grab::Strip => "heading",
            },
        }
    }
}
