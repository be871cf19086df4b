//! The Lens's `#[wasm_bindgen]` handle: the model, the workspace window, the chart and the look. Canvas 0 is the
//! workspace, canvas 1 the chart; the shared methods come from [`crate::export_widget!`].
use cspace::math::rad;
use cspace::v2;
use wasm_bindgen::prelude::*;

use super::model::{chart_q, LensGrab, LensModel};
use super::paint;
use super::readout::LensReadout;
use crate::draw::{Chart, Pen, Surface, View};
use crate::js_err;
use crate::widget::{arrow, Look, Widget};

/// The Jacobian Lens handle.
#[wasm_bindgen]
pub struct Lens {
    model: LensModel,
    ws: View,
    chart: Chart,
    look: Look,
}

const WORKSPACE: usize = 0;

impl Default for Lens {
    fn default() -> Self {
        Self::new()
    }
}

impl Lens {
    /// The model (native tests use it).
    pub fn model(&self) -> &LensModel {
        &self.model
    }
    fn fit_view(&mut self, w: f64, h: f64) {
        let reach = self.model.arm().reach();
        self.ws = View::new(w, h, 0.0, 0.0, reach * 1.25);
    }
    /// A few pixels, in metres.
    fn slack(&self) -> f64 {
        8.0 / self.ws.scale()
    }
    fn world(&self, x: f64, y: f64) -> cspace::Vec2 {
        let (wx, wy) = self.ws.to_world(x, y);
        v2(wx, wy)
    }
}

impl Widget for Lens {
    type Readout = LensReadout;
    fn readout(&self) -> LensReadout {
        self.model.readout()
    }
    fn resize(&mut self, sizes: &[(f64, f64)]) {
        let ws = sizes.first().copied().unwrap_or((300.0, 300.0));
        let ch = sizes.get(1).copied().unwrap_or((200.0, 200.0));
        self.fit_view(ws.0.max(1.0), ws.1.max(1.0));
        self.chart = Chart::new(ch.0.max(1.0), ch.1.max(1.0));
    }
    fn paint(&mut self, k: usize, s: &mut dyn Surface, look: &Look) {
        if k == WORKSPACE {
            let mut pen = Pen::begin(s, self.ws, &look.palette, look.focus);
            paint::workspace(&self.model, &mut pen);
        } else {
            let view = View::new(self.chart.w, self.chart.h, 0.0, 0.0, 1.0);
            let mut pen = Pen::begin(s, view, &look.palette, look.focus);
            paint::chart(&self.model, &self.chart, &mut pen);
        }
    }
    fn pointer_down(&mut self, k: usize, x: f64, y: f64) -> &'static str {
        if k == WORKSPACE {
            let (p, slack) = (self.world(x, y), self.slack());
            return self.model.down(p, slack).name();
        }
        match self.chart.to_deg(x, y) {
            Some((a, b)) => {
                self.model.grab = LensGrab::Chart;
                self.model.set_q(chart_q(a, b));
                "configuration"
            }
            None => "none",
        }
    }
    fn pointer_move(&mut self, k: usize, x: f64, y: f64) -> Result<bool, String> {
        match self.model.grab {
            LensGrab::None => {
                let over = if k == WORKSPACE {
                    self.model.hit(self.world(x, y), self.slack())
                } else {
                    LensGrab::None
                };
                let changed = over != self.model.hover;
                self.model.hover = over;
                Ok(changed)
            }
            LensGrab::Chart => {
                let c = self.chart;
                let px = x.max(c.left).min(c.left + c.size);
                let py = y.max(c.top).min(c.top + c.size);
                Ok(match c.to_deg(px, py) {
                    Some((a, b)) => {
                        self.model.set_q(chart_q(a, b));
                        true
                    }
                    None => false,
                })
            }
            _ => Ok(self.model.drag(self.world(x, y))),
        }
    }
    fn pointer_leave(&mut self, _k: usize) -> bool {
        let changed = self.model.hover != LensGrab::None;
        self.model.hover = LensGrab::None;
        changed
    }
    fn release(&mut self) -> bool {
        self.model.release();
        true
    }
    fn key(&mut self, _k: usize, key: &str, shift: bool) -> Result<bool, String> {
        let Some((dx, dy)) = arrow(key) else {
            return Ok(false);
        };
        let s = if shift { 10.0 } else { 1.0 };
        self.model.nudge_deg(dx * s, dy * s);
        Ok(true)
    }
    fn set_keyboard_focus(&mut self, _k: usize, _on: bool) -> bool {
        false
    }
    fn look(&mut self) -> &mut Look {
        &mut self.look
    }
}

crate::export_widget!(Lens);

#[wasm_bindgen]
impl Lens {
    /// A Lens on the `jacobian` preset: L1 = L2 = 1 at q = (45°, 90°).
    #[wasm_bindgen(constructor)]
    pub fn new() -> Lens {
        let mut l = Lens {
            model: LensModel::new(),
            ws: View::new(300.0, 300.0, 0.0, 0.0, 2.0),
            chart: Chart::new(200.0, 200.0),
            look: Look::new(2),
        };
        l.fit_view(300.0, 300.0);
        l
    }

    /// The `lengths` attribute (a JSON pair); on error the previous arm stays.
    #[wasm_bindgen(js_name = setLengths)]
    pub fn set_lengths(&mut self, text: &str) -> Result<(), JsError> {
        self.model.set_lengths_text(text).map_err(js_err)?;
        let (w, h) = (self.ws.w, self.ws.h);
        self.fit_view(w, h);
        Ok(())
    }

    /// The `theta1` attribute (degrees, as text).
    #[wasm_bindgen(js_name = setTheta1)]
    pub fn set_theta1(&mut self, text: &str) -> Result<(), JsError> {
        self.model.set_theta_text(0, text).map_err(js_err)
    }

    /// The `theta2` attribute (degrees, as text).
    #[wasm_bindgen(js_name = setTheta2)]
    pub fn set_theta2(&mut self, text: &str) -> Result<(), JsError> {
        self.model.set_theta_text(1, text).map_err(js_err)
    }

    /// Set q in degrees.
    #[wasm_bindgen(js_name = setQDeg)]
    pub fn set_q_deg(&mut self, a: f64, b: f64) -> Result<(), JsError> {
        self.model.set_q_deg(a, b).map_err(js_err)
    }

    /// The `transpose` attribute's value (`undefined`/`null` when absent).
    #[wasm_bindgen(js_name = setTranspose)]
    pub fn set_transpose(&mut self, value: Option<String>) -> Result<(), JsError> {
        self.model
            .set_transpose_text(value.as_deref())
            .map_err(js_err)
    }

    /// The `qdot` attribute (a JSON pair, rad/s).
    #[wasm_bindgen(js_name = setQdotText)]
    pub fn set_qdot_text(&mut self, text: &str) -> Result<(), JsError> {
        self.model.set_qdot_text(text).map_err(js_err)
    }

    /// q̇ from the two number inputs (rad/s).
    #[wasm_bindgen(js_name = setQdot)]
    pub fn set_qdot(&mut self, a: f64, b: f64) -> Result<(), JsError> {
        self.model.set_qdot(a, b).map_err(js_err)
    }

    /// The direction of the unit tip force, degrees.
    #[wasm_bindgen(js_name = setForceAngleDeg)]
    pub fn set_force_angle_deg(&mut self, d: f64) -> bool {
        self.model.set_force_angle(rad(d))
    }

    #[wasm_bindgen(js_name = toggleElbow)]
    pub fn toggle_elbow(&mut self) {
        self.model.toggle_elbow();
    }

    /// A world point (metres) in workspace CSS pixels: [x, y].
    #[wasm_bindgen(js_name = worldToScreen)]
    pub fn world_to_screen(&self, x: f64, y: f64) -> Vec<f64> {
        let (a, b) = self.ws.to_screen(x, y);
        vec![a, b]
    }

    /// A configuration (degrees) in chart CSS pixels: [x, y].
    #[wasm_bindgen(js_name = chartToScreen)]
    pub fn chart_to_screen(&self, d1: f64, d2: f64) -> Vec<f64> {
        let (a, b) = self.chart.to_screen(d1, d2);
        vec![a, b]
    }

    /// Where the head of the force arrow is, in workspace CSS pixels.
    #[wasm_bindgen(js_name = forceHeadScreen)]
    pub fn force_head_screen(&self) -> Vec<f64> {
        let p = self.model.force_head();
        self.world_to_screen(p.x, p.y)
    }
}
