//! The block editor the arm widgets share (the Morph and the T³ widget): a Workbench scene's obstacles picked at a
//! point, moved or nudged within the workspace's window (so none is lost off screen), and placed by the `centres`
//! property; each move re-rasterizes only the moved obstacle ([`BlockEditor::obstacle_moved`]).
use cspace::{v2, Scene, Vec2};

use crate::input;

/// A widget model that edits a Workbench scene's obstacles.
pub trait BlockEditor {
    /// The scene edited.
    fn scene(&self) -> &Scene;
    /// The scene, to move an obstacle in.
    fn scene_mut(&mut self) -> &mut Scene;
    /// Half the side of the workspace's window, m: every obstacle stays wholly inside it.
    fn window(&self) -> f64;
    /// Obstacle k moved: re-rasterize it (only it).
    fn obstacle_moved(&mut self, k: usize);

    /// The topmost obstacle within `slack` metres of p (the last drawn is on top).
    fn obstacle_at(&self, p: Vec2, slack: f64) -> Option<usize> {
        let obstacles = &self.scene().obstacles;
        (0..obstacles.len())
            .rev()
            .find(|&k| obstacles[k].polygon.dist_sq_to_point(p) <= slack * slack)
    }

    /// Moves obstacle k so its centroid is at c, kept wholly inside the window; true when it moved.
    fn move_obstacle_to(&mut self, k: usize, c: Vec2) -> bool {
        let window = self.window();
        if self.scene_mut().move_obstacle_within(k, c, window) {
            self.obstacle_moved(k);
            true
        } else {
            false
        }
    }

    /// Moves obstacle k by (dx, dy) metres (the arrow keys).
    fn nudge_obstacle(&mut self, k: usize, dx: f64, dy: f64) -> bool {
        match self.scene().obstacles.get(k) {
            Some(o) => {
                let c = o.polygon.centroid() + v2(dx, dy);
                self.move_obstacle_to(k, c)
            }
            None => false,
        }
    }

    /// The `centres` property: `{"block": [x, y], …}` moves each named obstacle's centroid there (kept inside the
    /// window, as a drag is). All or nothing: one bad entry and no obstacle moves.
    ///
    /// # Errors
    /// Not such an object, or a name the scene does not have (with the names it has).
    fn set_centres_text(&mut self, text: &str) -> Result<(), String> {
        let names: Vec<&str> = self
            .scene()
            .obstacles
            .iter()
            .map(|o| o.name.as_str())
            .collect();
        for (k, [x, y]) in input::centres(text, &names)? {
            self.move_obstacle_to(k, v2(x, y));
        }
        Ok(())
    }
}
