//! The Lens's `#[wasm_bindgen]` handle: the model, the workspace window, the chart and the look. Canvas 0 is the
//! workspace, canvas 1 the chart; the shared methods come from [`crate::export_widget!`].
use cspace::math::rad;
use cspace::v2;
use wasm_bindgen::prelude::*;

use super::model::{chart_q, LensGrab, LensModel};
use super::paint;
use super::readout::LensReadout;
use crate::draw::{Chart, Pen, Surface, View};
use crate::input;
use crate::widget::{arg, arrow, unknown, Look, Widget};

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
    fn set(&mut self, name: &str, value: Option<&str>) -> Result<(), String> {
        let m = &mut self.model;
        match (name, value) {
            ("lengths", v) => {
                m.set_lengths_text(v.unwrap_or("[1, 1]"))?;
                let (w, h) = (self.ws.w, self.ws.h);
                self.fit_view(w, h);
            }
            ("theta1", Some(v)) => m.set_theta_text(0, v)?,
            ("theta2", Some(v)) => m.set_theta_text(1, v)?,
            ("theta1" | "theta2", None) => {}
            ("transpose", v) => m.set_transpose_text(v)?,
            ("qdot", v) => m.set_qdot_text(v.unwrap_or("[1, 0]"))?,
            ("q", v) => {
                let t = v.unwrap_or("[45, 90]");
                let [a, b] = input::pair(t).ok_or_else(|| {
                    format!("q \"{t}\" is not accepted; give [θ1, θ2] in degrees, such as [45, 90]")
                })?;
                m.set_q_deg(a, b)?;
            }
            ("force-angle", v) => {
                let t = v.unwrap_or("0");
                let a = input::number(t).ok_or_else(|| format!("force-angle \"{t}\" is not accepted; give the force's direction in degrees"))?;
                m.set_force_angle(rad(a));
            }
            _ => return Err(unknown("property", name, PROPERTIES)),
        }
        Ok(())
    }
    fn act(&mut self, name: &str, args: &[f64]) -> Result<bool, String> {
        match name {
            "toggle-elbow" => self.model.toggle_elbow(),
            "qdot" => self
                .model
                .set_qdot(arg(name, args, 0)?, arg(name, args, 1)?)?,
            _ => return Err(unknown("action", name, &["toggle-elbow", "qdot"])),
        }
        Ok(true)
    }
    fn to_screen(&self, k: usize, x: f64, y: f64) -> (f64, f64) {
        if k == WORKSPACE {
            self.ws.to_screen(x, y)
        } else {
            self.chart.to_screen(x, y)
        }
    }
    fn state(&self) -> String {
        let r = self.model.readout();
        format!(
            "{{\"lengths\":[{},{}],\"q\":[{},{}],\"transpose\":{},\"force-angle\":{},\"qdot\":[{},{}]}}",
            r.lengths[0], r.lengths[1], r.q[0], r.q[1], r.transpose, r.force_angle_deg, r.qdot[0], r.qdot[1]
        )
    }
    fn look(&mut self) -> &mut Look {
        &mut self.look
    }
}

crate::export_widget!(Lens);

/// The properties `set` takes, in the order an element applies them.
pub const PROPERTIES: &[&str] = &[
    "lengths",
    "theta1",
    "theta2",
    "transpose",
    "qdot",
    "q",
    "force-angle",
];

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
}
