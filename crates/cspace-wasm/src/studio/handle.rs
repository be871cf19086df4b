//! The Studio's `#[wasm_bindgen]` handle: the model, the plane's window, the second canvas and the look. Canvas 0
//! is the plane, canvas 1 the mode's second view (normal circle, SE(2) stack or Z); the shared methods come from
//! [`crate::export_widget!`].
use cspace::{v2, Vec2};
use wasm_bindgen::prelude::*;

use super::model::{Body, Grab, Mode, StudioModel};
use super::readout::StudioReadout;
use super::{paint_aux, paint_plane};
use crate::draw::{Pen, Surface, View};
use crate::widget::{arrow, cycle, Look, Widget};
use crate::{input, js_err};

const PLANE: usize = 0;

/// The Minkowski Studio handle.
#[wasm_bindgen]
pub struct Studio {
    model: StudioModel,
    plane: View,
    aux: View,
    look: Look,
    /// Where a drag that turns the stack was last.
    rotating: Option<(f64, f64)>,
}

impl Studio {
    fn wrap(model: StudioModel) -> Studio {
        let mut s = Studio {
            model,
            plane: View::new(300.0, 300.0, 0.0, 0.0, 1.0),
            aux: View::new(300.0, 300.0, 0.0, 0.0, 1.0),
            look: Look::new(2),
            rotating: None,
        };
        s.refit();
        s
    }
    fn refit(&mut self) {
        let (c, half) = self.model.fit();
        self.plane = View::new(self.plane.w, self.plane.h, c.x, c.y, half);
    }
    /// Refit the plane when the bodies or the C-obstacle have grown past the visible window (after a reshape).
    fn refit_if_outside(&mut self) {
        let (c, half) = self.model.fit();
        let v = self.plane;
        let m = v.w.min(v.h);
        let (hw, hh) = (v.half * v.w / m, v.half * v.h / m);
        let outside = c.x - half < v.cx - hw
            || c.x + half > v.cx + hw
            || c.y - half < v.cy - hh
            || c.y + half > v.cy + hh;
        if outside {
            self.refit();
        }
    }
    /// The model (native tests use it).
    pub fn model(&self) -> &StudioModel {
        &self.model
    }
    fn slack(&self) -> f64 {
        9.0 / self.plane.scale()
    }
    /// A plane point in the world, kept inside the window (drags may leave the canvas).
    fn world(&self, x: f64, y: f64) -> Vec2 {
        let v = self.plane;
        let (wx, wy) = v.to_world(x, y);
        let m = v.w.min(v.h);
        let (hw, hh) = (v.half * (v.w / m), v.half * (v.h / m));
        // max/min rather than clamp: never a panic, whatever the sizes.
        v2(
            wx.max(v.cx - hw).min(v.cx + hw),
            wy.max(v.cy - hh).min(v.cy + hh),
        )
    }
}

impl Widget for Studio {
    type Readout = StudioReadout;
    fn readout(&self) -> StudioReadout {
        self.model.readout()
    }
    fn resize(&mut self, sizes: &[(f64, f64)]) {
        let p = sizes.first().copied().unwrap_or((300.0, 300.0));
        let a = sizes.get(1).copied().unwrap_or(p);
        let v = self.plane;
        self.plane = View::new(p.0.max(1.0), p.1.max(1.0), v.cx, v.cy, v.half);
        self.aux = View::new(a.0.max(1.0), a.1.max(1.0), 0.0, 0.0, 1.0);
    }
    fn paint(&mut self, k: usize, s: &mut dyn Surface, look: &Look) {
        if k == PLANE {
            let mut pen = Pen::begin(s, self.plane, &look.palette, look.focus);
            paint_plane::plane(&self.model, &mut pen);
        } else {
            let mut pen = Pen::begin(s, self.aux, &look.palette, look.focus);
            match self.model.mode {
                Mode::Star => paint_aux::normal_circle(&self.model, &mut pen),
                Mode::Stack => paint_aux::stack(&self.model, &mut pen),
                Mode::Gjk => paint_aux::difference(&self.model, &mut pen),
            }
        }
    }
    fn pointer_down(&mut self, k: usize, x: f64, y: f64) -> &'static str {
        if k != PLANE {
            if self.model.mode != Mode::Stack {
                return "none";
            }
            self.rotating = Some((x, y));
            return "view";
        }
        let (p, slack) = (self.world(x, y), self.slack());
        match self.model.plane_down(p, slack) {
            Grab::Vertex(..) => "vertex",
            Grab::Pose(_) => "robot",
            Grab::None => "none",
        }
    }
    fn pointer_move(&mut self, k: usize, x: f64, y: f64) -> Result<bool, String> {
        if k == PLANE {
            let (p, slack) = (self.world(x, y), self.slack());
            return self.model.plane_move(p, slack);
        }
        let Some((x0, y0)) = self.rotating else {
            return Ok(false);
        };
        self.rotating = Some((x, y));
        let a = self
            .model
            .set_yaw_deg(self.model.yaw_deg() + 0.5 * (x - x0));
        let b = self
            .model
            .set_elevation_deg(self.model.elevation_deg() + 0.4 * (y - y0));
        Ok(a || b)
    }
    fn pointer_leave(&mut self, k: usize) -> bool {
        k == PLANE && self.model.hover.take().is_some()
    }
    fn release(&mut self) -> bool {
        let reshaped = matches!(self.model.grab, Grab::Vertex(..));
        self.model.release();
        self.rotating = None;
        if reshaped {
            self.refit_if_outside();
        }
        true
    }
    fn key(&mut self, k: usize, key: &str, shift: bool) -> Result<bool, String> {
        if k != PLANE {
            let (Some((dx, dy)), Mode::Stack) = (arrow(key), self.model.mode) else {
                return Ok(false);
            };
            let s = if shift { 15.0 } else { 5.0 };
            return Ok(if dx != 0.0 {
                self.model.set_yaw_deg(self.model.yaw_deg() + dx * s)
            } else {
                self.model
                    .set_elevation_deg(self.model.elevation_deg() + dy * s)
            });
        }
        if let Some((dx, dy)) = arrow(key) {
            let s = if shift { 0.1 } else { 0.02 };
            let moved = self.model.nudge(dx * s, dy * s)?;
            if moved {
                self.refit_if_outside();
            }
            return Ok(moved);
        }
        Ok(
            match cycle(key, self.model.pick_index(), self.model.picks().len()) {
                Some(n) => {
                    self.model.set_pick_index(n);
                    true
                }
                None => false,
            },
        )
    }
    fn set_keyboard_focus(&mut self, k: usize, on: bool) -> bool {
        if k == PLANE {
            self.model.keyboard = on;
        }
        true
    }
    fn look(&mut self) -> &mut Look {
        &mut self.look
    }
}

crate::export_widget!(Studio);

fn body(name: &str) -> Result<Body, JsError> {
    match name {
        "robot" => Ok(Body::Robot),
        "obstacle" => Ok(Body::Obstacle),
        other => Err(JsError::new(&format!(
            "body \"{other}\": use robot or obstacle"
        ))),
    }
}

#[wasm_bindgen]
impl Studio {
    /// A studio on a preset: `star` (the default) or `contacts_f7`.
    #[wasm_bindgen(constructor)]
    pub fn new(preset: &str) -> Result<Studio, JsError> {
        StudioModel::from_preset(preset)
            .map(Studio::wrap)
            .map_err(js_err)
    }

    /// The robot's vertices as JSON `[[x, y], …]` in its own frame, convex and counterclockwise.
    /// On error the previous robot stays.
    #[wasm_bindgen(js_name = setRobot)]
    pub fn set_robot(&mut self, json: &str) -> Result<(), JsError> {
        let v = input::vertices("robot", json).map_err(js_err)?;
        self.model.set_robot(&v).map_err(js_err)?;
        self.refit();
        Ok(())
    }

    /// The obstacle's vertices as JSON `[[x, y], …]`, convex and counterclockwise. On error the previous stays.
    #[wasm_bindgen(js_name = setObstacle)]
    pub fn set_obstacle(&mut self, json: &str) -> Result<(), JsError> {
        let v = input::vertices("obstacle", json).map_err(js_err)?;
        self.model.set_obstacle(&v).map_err(js_err)?;
        self.refit();
        Ok(())
    }

    /// The heading in degrees.
    #[wasm_bindgen(js_name = setTheta)]
    pub fn set_theta(&mut self, degrees: f64) -> Result<(), JsError> {
        self.model.set_theta_deg(degrees).map_err(js_err)
    }

    /// `star`, `stack` or `gjk`.
    #[wasm_bindgen(js_name = setMode)]
    pub fn set_mode(&mut self, mode: &str) -> Result<(), JsError> {
        self.model.set_mode(mode).map_err(js_err)
    }

    /// The robot's reference point (metres). False when unchanged or not finite.
    #[wasm_bindgen(js_name = setPose)]
    pub fn set_pose(&mut self, x: f64, y: f64) -> bool {
        self.model.set_pose(x, y)
    }

    /// `qa` or `qb` (the contacts_f7 preset).
    #[wasm_bindgen(js_name = setAt)]
    pub fn set_at(&mut self, at: &str) -> Result<(), JsError> {
        self.model.set_at(at).map_err(js_err)
    }

    /// One step forward in the current mode's stepper.
    #[wasm_bindgen(js_name = next)]
    pub fn step_forward(&mut self) -> bool {
        self.model.step_forward()
    }
    /// One step back.
    #[wasm_bindgen(js_name = prev)]
    pub fn step_back(&mut self) -> bool {
        self.model.step_back()
    }
    /// Set the current mode's stepper.
    #[wasm_bindgen(js_name = setStep)]
    pub fn set_step(&mut self, k: f64) -> bool {
        k.is_finite() && k >= 0.0 && self.model.set_step(k as usize)
    }
    /// [value, min, max] of the current mode's stepper.
    pub fn stepper(&self) -> Vec<f64> {
        let (a, b, c) = self.model.stepper();
        vec![a as f64, b as f64, c as f64]
    }
    /// Whether the stepper is at its end (play restarts from the start).
    #[wasm_bindgen(js_name = atEnd)]
    pub fn at_end(&self) -> bool {
        self.model.at_end()
    }

    /// Overlay the brute-force hull of all o_j − r_i.
    #[wasm_bindgen(js_name = setShowBruteForce)]
    pub fn set_show_brute_force(&mut self, on: bool) {
        self.model.show_brute = on;
    }

    /// The stack view's rotation about the θ axis (degrees).
    #[wasm_bindgen(js_name = setYaw)]
    pub fn set_yaw(&mut self, degrees: f64) -> bool {
        self.model.set_yaw_deg(degrees)
    }
    /// The stack view's elevation (degrees, 5…85).
    #[wasm_bindgen(js_name = setElevation)]
    pub fn set_elevation(&mut self, degrees: f64) -> bool {
        self.model.set_elevation_deg(degrees)
    }

    /// Select picker entry k (0 = the robot's pose, then r1…, then o1…).
    #[wasm_bindgen(js_name = setPick)]
    pub fn set_pick(&mut self, k: usize) {
        self.model.set_pick_index(k);
    }

    /// Move vertex k of "robot" or "obstacle" to the world point (x, y). A refused edit is an error.
    #[wasm_bindgen(js_name = moveVertex)]
    pub fn move_vertex(&mut self, which: &str, k: usize, x: f64, y: f64) -> Result<bool, JsError> {
        self.model
            .move_vertex(body(which)?, k, v2(x, y))
            .map_err(js_err)
    }

    /// A world point (metres) in plane-canvas CSS pixels: [x, y].
    #[wasm_bindgen(js_name = worldToScreen)]
    pub fn world_to_screen(&self, x: f64, y: f64) -> Vec<f64> {
        let (a, b) = self.plane.to_screen(x, y);
        vec![a, b]
    }

    /// The world position of vertex k of "robot" (at its pose) or "obstacle": [x, y].
    #[wasm_bindgen(js_name = vertexWorld)]
    pub fn vertex_world(&self, which: &str, k: usize) -> Vec<f64> {
        let p = self.model.vertex_world(
            if which == "robot" {
                Body::Robot
            } else {
                Body::Obstacle
            },
            k,
        );
        vec![p.x, p.y]
    }
}
