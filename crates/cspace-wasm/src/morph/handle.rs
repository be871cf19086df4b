//! The Morph's `#[wasm_bindgen]` handle: the model, the two screen maps and the look. It forwards pointer and key
//! events in CSS pixels to the model and paints through [`super::paint`]; the shared methods come from
//! [`crate::export_widget!`]. Canvas 0 is the workspace, canvas 1 the chart.
use cspace::math::{deg, deg_clean};
use cspace::v2;
use wasm_bindgen::prelude::*;

use super::model::{Grab, MorphModel};
use super::paint;
use super::readout::MorphReadout;
use crate::draw::{Chart, Pen, Surface, View};
use crate::widget::{arg, arrow, cycle, unknown, Look, Widget};
use crate::{input, js_err};

/// The C-Space Morph handle.
#[wasm_bindgen]
pub struct Morph {
    model: MorphModel,
    ws: View,
    chart: Chart,
    look: Look,
    cells: crate::draw::cells::Cells,
}

/// Canvas 0 is the workspace (canvas 1, the chart, is everything else).
const WORKSPACE: usize = 0;

impl Morph {
    fn wrap(model: MorphModel) -> Morph {
        let mut m = Morph {
            model,
            ws: View::new(300.0, 300.0, 0.0, 0.0, 1.0),
            chart: Chart::new(300.0, 300.0),
            look: Look::new(2),
            cells: Default::default(),
        };
        m.fit_view(300.0, 300.0);
        m
    }
    fn fit_view(&mut self, w: f64, h: f64) {
        let reach = self.model.scene.arm.reach();
        self.ws = View::new(w, h, 0.0, 0.0, reach * 1.12 + 0.05);
    }
    /// The model (native tests and the bench use it).
    pub fn model(&self) -> &MorphModel {
        &self.model
    }
    /// A few pixels, in metres.
    fn slack(&self) -> f64 {
        6.0 / self.ws.scale()
    }
    /// Another model in the same window and look.
    fn replace(&mut self, model: MorphModel) {
        self.model = model;
        let (w, h) = (self.ws.w, self.ws.h);
        self.fit_view(w, h);
    }
    /// Set q from a chart point (degrees), snapped to the nearest cell centre.
    fn chart_q(&mut self, a: f64, b: f64) {
        let q = self.model.snap(a.to_radians(), b.to_radians());
        self.model.set_q(q);
    }
}

impl Widget for Morph {
    type Readout = MorphReadout;
    fn readout(&self) -> MorphReadout {
        self.model.readout()
    }
    fn resize(&mut self, sizes: &[(f64, f64)]) {
        let ws = sizes.first().copied().unwrap_or((300.0, 300.0));
        let ch = sizes.get(1).copied().unwrap_or(ws);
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
            paint::chart(&self.model, &self.chart, &mut pen, &mut self.cells);
        }
    }
    fn pointer_down(&mut self, k: usize, x: f64, y: f64) -> &'static str {
        if k == WORKSPACE {
            let (wx, wy) = self.ws.to_world(x, y);
            let slack = self.slack();
            return match self.model.workspace_down(v2(wx, wy), slack) {
                Grab::Tip => "tip",
                Grab::Obstacle(..) => "obstacle",
                _ => "none",
            };
        }
        match self.chart.to_deg(x, y) {
            Some((a, b)) => {
                self.chart_q(a, b);
                self.model.grab = Grab::Chart;
                self.model.hover_chart(Some((a, b)));
                "configuration"
            }
            None => "none",
        }
    }
    fn pointer_move(&mut self, k: usize, x: f64, y: f64) -> Result<bool, String> {
        if k == WORKSPACE {
            let (wx, wy) = self.ws.to_world(x, y);
            let slack = self.slack();
            return Ok(self.model.workspace_move(v2(wx, wy), slack));
        }
        let d = self.chart.to_deg(x, y);
        if let (Grab::Chart, Some((a, b))) = (self.model.grab, d) {
            self.chart_q(a, b);
        }
        self.model.hover_chart(d);
        Ok(true)
    }
    fn pointer_leave(&mut self, k: usize) -> bool {
        if k == WORKSPACE {
            self.model.hovered_obstacle.take().is_some()
        } else {
            self.model.hover.take().is_some()
        }
    }
    fn release(&mut self) -> bool {
        self.model.release();
        true
    }
    fn key(&mut self, k: usize, key: &str, shift: bool) -> Result<bool, String> {
        if k == WORKSPACE {
            if let Some((dx, dy)) = arrow(key) {
                let s = if shift { 0.1 } else { 0.02 };
                let pick = self.model.pick;
                return Ok(self.model.nudge_obstacle(pick, dx * s, dy * s));
            }
            return Ok(
                match cycle(key, self.model.pick, self.model.scene.obstacles.len()) {
                    Some(p) => {
                        self.model.pick = p;
                        true
                    }
                    None => false,
                },
            );
        }
        let Some((dx, dy)) = arrow(key) else {
            return Ok(false);
        };
        let step = if shift { 10.0 } else { 1.0 } * 360.0 / self.model.grid().n1 as f64;
        let q = self.model.q;
        self.chart_q(deg(q.th1()) + dx * step, deg(q.th2()) + dy * step);
        Ok(true)
    }
    fn set_keyboard_focus(&mut self, k: usize, on: bool) -> bool {
        if k == WORKSPACE {
            self.model.keyboard = on;
        }
        true
    }
    fn set(&mut self, name: &str, value: Option<&str>) -> Result<(), String> {
        let text = value.map(str::trim);
        match name {
            "preset" => {
                let model = MorphModel::from_preset(text.unwrap_or("lab"))?;
                self.replace(model);
            }
            "scene" => match value {
                Some(json) => {
                    self.model.set_scene_json(json)?;
                    let (w, h) = (self.ws.w, self.ws.h);
                    self.fit_view(w, h);
                }
                None => return Ok(()),
            },
            "resolution" | "thickness" => {
                let Some(t) = text else { return Ok(()) };
                let x = input::number(t).unwrap_or(f64::NAN);
                if name == "resolution" {
                    self.model.set_resolution(x)?
                } else {
                    self.model.set_thickness(x)?
                }
            }
            "q" => {
                let [a, b] = input::pair(text.unwrap_or("[90, -60]")).ok_or_else(|| {
                    format!(
                        "q \"{}\" is not accepted; give [θ1, θ2] in degrees, such as [90, 57]",
                        text.unwrap_or("")
                    )
                })?;
                self.chart_q(a, b);
            }
            _ => return Err(unknown("property", name, PROPERTIES)),
        }
        Ok(())
    }
    fn act(&mut self, name: &str, args: &[f64]) -> Result<bool, String> {
        match name {
            "toggle-elbow" => self.model.toggle_elbow(),
            "play" => self.model.set_playing(arg(name, args, 0)? != 0.0),
            "step" => return Ok(self.model.step_play(arg(name, args, 0)?)),
            "pick" => {
                let k = arg(name, args, 0)?;
                if k >= 0.0 && (k as usize) < self.model.scene.obstacles.len() {
                    self.model.pick = k as usize;
                }
            }
            "move-obstacle" => {
                let (k, x, y) = (
                    arg(name, args, 0)?,
                    arg(name, args, 1)?,
                    arg(name, args, 2)?,
                );
                return Ok(k >= 0.0 && self.model.move_obstacle_to(k as usize, v2(x, y)));
            }
            _ => return Err(unknown("action", name, ACTIONS)),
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
        let (a, b) = (deg_clean(self.model.q.th1()), deg_clean(self.model.q.th2()));
        format!(
            "{{\"scene\":{},\"q\":[{a},{b}]}}",
            self.model.scene.to_json()
        )
    }
    fn look(&mut self) -> &mut Look {
        &mut self.look
    }
}

crate::export_widget!(Morph);

/// The properties `set` takes, in the order an element applies them.
pub const PROPERTIES: &[&str] = &["preset", "scene", "resolution", "thickness", "q"];
/// The actions `act` runs.
pub const ACTIONS: &[&str] = &["toggle-elbow", "play", "step", "pick", "move-obstacle"];

#[wasm_bindgen]
impl Morph {
    /// A Morph on a scene preset (`micro`, `workbench`, `lab`).
    #[wasm_bindgen(constructor)]
    pub fn new(preset: &str) -> Result<Morph, JsError> {
        MorphModel::from_preset(preset)
            .map(Morph::wrap)
            .map_err(js_err)
    }
}
