//! The `#[wasm_bindgen]` handle of `<torus-slices>`: the model, the three canvases' windows and the look. The shared
//! methods come from [`crate::export_widget!`].
use cspace::math::{deg_clean, rad};
use cspace::v2;
use wasm_bindgen::prelude::*;

use super::model::{Grab, SlicesModel, PRESET};
use super::paint::{self, SliceLayout};
use crate::draw::cells::Cells;
use crate::draw::{Surface, View};
use crate::editor::BlockEditor;
use crate::property::{self, nums, prop, Num, Prop, PropInfo};
use crate::registry::Entry;
use crate::widget::{
    arg, arrow, cycle, help, near_px, size, unknown, KeyHelp, Look, Widget, ARROWS,
};
use crate::{input, js_err};
use serde::Serialize;

/// Canvas 0: the workspace; 1: the slices side by side; 2: the stacked view.
pub const WORKSPACE: usize = 0;
pub const SLICES: usize = 1;
pub const STACKED: usize = 2;

/// The T³ widget's properties, in the order an element applies them. A new preset keeps the resolution, yaw and
/// layout the reader chose.
pub const PROPS: &[Prop<TorusSlices>] = &[
    prop("preset", Some(PRESET), |w, v| {
        w.model.open_preset(v.unwrap_or_default())
    }),
    prop("scene", None, |w, v| {
        v.map_or(Ok(()), |json| w.model.set_scene_json(json))
    }),
    prop("l3", Some("0.5"), |w, v| {
        property::with_number(v.unwrap_or_default(), |x| w.model.set_l3(x))
    }),
    prop("resolution", Some("2"), |w, v| {
        property::with_number(v.unwrap_or_default(), |x| w.model.set_resolution(x))
    }),
    prop("slices", Some("3"), |w, v| {
        property::with_number(v.unwrap_or_default(), |x| w.model.set_slices(x))
    }),
    prop("q", Some("[90, -60, 0]"), |w, v| {
        w.set_q_text(v.unwrap_or_default())
    }),
    prop("yaw", Some("-30"), |w, v| {
        property::with_number(v.unwrap_or_default(), |x| w.model.set_yaw_deg(x)).map(|_| ())
    }),
    prop("centres", None, |w, v| {
        v.map_or(Ok(()), |t| w.model.set_centres_text(t))
    }),
];

/// The T³ handle.
#[wasm_bindgen]
pub struct TorusSlices {
    model: SlicesModel,
    ws: View,
    layout: SliceLayout,
    stack: (f64, f64),
    look: Look,
    cells: Cells,
}

impl TorusSlices {
    fn wrap(model: SlicesModel) -> TorusSlices {
        let mut t = TorusSlices {
            ws: View::new(300.0, 300.0, 0.0, 0.0, model.window()),
            layout: SliceLayout::new(660.0, 240.0, model.slices),
            stack: (300.0, 300.0),
            model,
            look: Look::new(3),
            cells: Cells::default(),
        };
        t.model.columns = t.layout.columns;
        t
    }
    fn slack(&self) -> f64 {
        6.0 / self.ws.scale()
    }
    fn refit(&mut self) {
        self.ws = View::new(self.ws.w, self.ws.h, 0.0, 0.0, self.model.window());
        self.layout = SliceLayout::new(self.layout_w(), self.layout_h(), self.model.slices);
        self.model.columns = self.layout.columns;
    }
    fn layout_w(&self) -> f64 {
        self.layout.charts.first().map_or(660.0, |c| c.w)
    }
    fn layout_h(&self) -> f64 {
        self.layout.charts.first().map_or(240.0, |c| c.h)
    }
    /// q from a slice chart: (θ1, θ2) there, θ3 that slice's.
    fn chart_q(&mut self, s: usize, (a, b): (f64, f64)) {
        let t3 = self.model.slice_theta3(s);
        self.model.set_q([rad(a), rad(b), t3]);
    }
    fn workspace_down(&mut self, x: f64, y: f64) -> &'static str {
        let (p, slack) = (self.ws.world(x, y), self.slack());
        match self.model.obstacle_at(p, slack) {
            Some(k) => {
                self.model.pick = k;
                let off = p - self.model.scene.obstacles[k].polygon.centroid();
                self.model.grab = Grab::Obstacle(k, off);
                "obstacle"
            }
            None => "none",
        }
    }
    fn workspace_move(&mut self, x: f64, y: f64) -> bool {
        let (p, slack) = (self.ws.world(x, y), self.slack());
        match self.model.grab {
            Grab::Obstacle(k, off) => self.model.move_obstacle_to(k, p - off),
            _ => {
                let h = self.model.obstacle_at(p, slack);
                let changed = h != self.model.hovered_obstacle;
                self.model.hovered_obstacle = h;
                changed
            }
        }
    }
    /// `q` from attribute text: [θ1, θ2, θ3] in degrees.
    fn set_q_text(&mut self, v: &str) -> Result<(), String> {
        let nums: Option<Vec<f64>> = v
            .trim()
            .strip_prefix('[')
            .and_then(|s| s.strip_suffix(']'))
            .map(|s| {
                s.split(',')
                    .map(|t| input::number(t).unwrap_or(f64::NAN))
                    .collect()
            });
        match nums.as_deref() {
            Some(&[a, b, c]) if [a, b, c].iter().all(|x| x.abs() <= 1e6) => {
                self.model.set_q([rad(a), rad(b), rad(c)]);
                Ok(())
            }
            _ => Err(format!(
                "q \"{v}\" is not accepted; give [θ1, θ2, θ3] in degrees (each within ±1e6), e.g. [90, -60, 0]"
            )),
        }
    }
    fn slice_keys(&mut self, key: &str, shift: bool) -> bool {
        let cells = if shift { 10 } else { 1 };
        let d = match (arrow(key), key) {
            (Some((dx, dy)), _) => [dx as i64 * cells, dy as i64 * cells, 0],
            (None, "PageUp") => [0, 0, cells],
            (None, "PageDown") => [0, 0, -cells],
            (None, "n" | "N") => {
                let s = self.model.on_slice().unwrap_or(0);
                let next = cycle(key, s, self.model.slices).unwrap_or(0);
                let q = self.model.q;
                self.model
                    .set_q([q[0], q[1], self.model.slice_theta3(next)]);
                return true;
            }
            _ => return false,
        };
        self.model.step_q(d)
    }
    fn stack_keys(&mut self, key: &str, shift: bool) -> bool {
        let step = if shift { 15.0 } else { 5.0 };
        let cells = if shift { 10 } else { 1 };
        match key {
            "ArrowLeft" | "ArrowRight" => {
                let s = if key == "ArrowLeft" { -step } else { step };
                let yaw = self.model.yaw_deg + s;
                self.model.set_yaw_deg(yaw).unwrap_or(false)
            }
            "ArrowUp" | "PageUp" => self.model.step_q([0, 0, cells]),
            "ArrowDown" | "PageDown" => self.model.step_q([0, 0, -cells]),
            _ => false,
        }
    }
}

impl Widget for TorusSlices {
    fn resize(&mut self, sizes: &[(f64, f64)]) {
        let (w, h) = size(sizes, WORKSPACE, (300.0, 300.0));
        self.ws = View::new(w, h, 0.0, 0.0, self.model.window());
        let (w, h) = size(sizes, SLICES, (660.0, 240.0));
        self.layout = SliceLayout::new(w, h, self.model.slices);
        self.model.columns = self.layout.columns;
        self.stack = size(sizes, STACKED, (300.0, 300.0));
    }
    fn paint(&mut self, k: usize, s: &mut dyn Surface, look: &Look) {
        match k {
            WORKSPACE => paint::workspace(&self.model, &mut look.pen(s, self.ws)),
            SLICES => {
                let v = View::new(self.layout_w(), self.layout_h(), 0.0, 0.0, 1.0);
                let mut pen = look.pen(s, v);
                paint::slices(&self.model, &self.layout, &mut pen, &mut self.cells);
            }
            _ => {
                let v = View::new(self.stack.0, self.stack.1, 0.0, 0.0, 1.0);
                paint::stack(&self.model, &mut look.pen(s, v), &mut self.cells);
            }
        }
    }
    fn hit(&self, k: usize, x: f64, y: f64) -> bool {
        let m = &self.model;
        match k {
            WORKSPACE => m.obstacle_at(self.ws.world(x, y), self.slack()).is_some(),
            SLICES => self.layout.charts.iter().any(|c| {
                near_px(
                    (x, y),
                    c.to_screen(deg_clean(m.q[0]), deg_clean(m.q[1])),
                    14.0,
                )
            }),
            _ => {
                let ob = paint::oblique(m, self.stack.0, self.stack.1);
                near_px((x, y), ob.project(v2(m.q[0], m.q[1]), m.q[2]), 14.0)
            }
        }
    }
    fn pointer_down(&mut self, k: usize, x: f64, y: f64) -> &'static str {
        match k {
            WORKSPACE => self.workspace_down(x, y),
            SLICES => match self.layout.at(x, y) {
                Some((s, d)) => {
                    self.chart_q(s, d);
                    self.model.grab = Grab::Marker(s);
                    "configuration"
                }
                None => "none",
            },
            _ => {
                self.model.grab = Grab::Turn(x, self.model.yaw_deg);
                "stack"
            }
        }
    }
    fn pointer_move(&mut self, k: usize, x: f64, y: f64) -> Result<bool, String> {
        Ok(match (k, self.model.grab) {
            (WORKSPACE, _) => self.workspace_move(x, y),
            (SLICES, g) => {
                let at = self.layout.at(x, y);
                if let (Grab::Marker(s), Some((_, d))) = (g, at) {
                    self.chart_q(s, d);
                }
                let before = self.model.hover;
                self.model.hover =
                    at.map(|(s, (a, b))| [rad(a), rad(b), self.model.slice_theta3(s)]);
                self.model.hover != before || matches!(g, Grab::Marker(_))
            }
            (_, Grab::Turn(x0, yaw0)) => self.model.set_yaw_deg(yaw0 + 0.5 * (x - x0))?,
            _ => false,
        })
    }
    fn pointer_leave(&mut self, k: usize) -> bool {
        match k {
            WORKSPACE => self.model.hovered_obstacle.take().is_some(),
            SLICES => self.model.hover.take().is_some(),
            _ => false,
        }
    }
    fn release(&mut self) -> bool {
        self.model.release();
        true
    }
    fn key(&mut self, k: usize, key: &str, shift: bool) -> Result<bool, String> {
        let picks = self.model.scene.obstacles.len();
        Ok(match (k, arrow(key)) {
            (WORKSPACE, Some((dx, dy))) => {
                let s = if shift { 0.1 } else { 0.02 };
                self.model.nudge_obstacle(self.model.pick, dx * s, dy * s)
            }
            (WORKSPACE, None) => cycle(key, self.model.pick, picks)
                .map(|p| self.model.pick = p)
                .is_some(),
            (SLICES, _) => self.slice_keys(key, shift),
            _ => self.stack_keys(key, shift),
        })
    }
    fn set_keyboard_focus(&mut self, k: usize, on: bool) -> bool {
        self.model.keyboard = if on {
            Some(k)
        } else if self.model.keyboard == Some(k) {
            None
        } else {
            self.model.keyboard
        };
        true
    }
    fn set(&mut self, name: &str, value: Option<&str>) -> Result<(), String> {
        property::set(self, PROPS, name, value)?;
        self.refit();
        Ok(())
    }
    fn properties(&self) -> Vec<PropInfo> {
        property::info(PROPS)
    }
    fn act(&mut self, name: &str, args: &[f64]) -> Result<bool, String> {
        let m = &mut self.model;
        match name {
            "pick" => {
                let k = arg(name, args, 0)?.max(0.0) as usize;
                if k < m.scene.obstacles.len() {
                    m.pick = k;
                }
                Ok(true)
            }
            "move-obstacle" => {
                let k = arg(name, args, 0)?.max(0.0) as usize;
                Ok(m.move_obstacle_to(k, v2(arg(name, args, 1)?, arg(name, args, 2)?)))
            }
            "theta3" => {
                let t3 = rad(arg(name, args, 0)?);
                let q = m.q;
                m.set_q([q[0], q[1], t3]);
                Ok(m.q != q)
            }
            // An animation frame after a drag step: the T³ component counts it left for later. They are in the
            // readout only, so the picture never changes (false).
            "refine" => {
                m.refine_components();
                Ok(false)
            }
            _ => Err(unknown(
                "action",
                name,
                &["pick", "move-obstacle", "theta3", "refine"],
            )),
        }
    }
    fn to_screen(&self, k: usize, x: f64, y: f64) -> (f64, f64) {
        match k {
            WORKSPACE => self.ws.to_screen(x, y),
            SLICES => {
                let s = self.model.on_slice().unwrap_or(0);
                self.layout
                    .charts
                    .get(s)
                    .map_or((0.0, 0.0), |c| c.to_screen(x, y))
            }
            _ => {
                let ob = paint::oblique(&self.model, self.stack.0, self.stack.1);
                ob.project(v2(rad(x), rad(y)), self.model.q[2])
            }
        }
    }
    fn legend(&self) -> Vec<crate::draw::Key> {
        paint::legend(&self.model)
    }
    fn set_offload(&mut self, on: bool) {
        self.model.offload = on;
    }
    fn job(&self) -> Option<crate::jobs::Job> {
        self.model.job()
    }
    fn finish_job(&mut self, seq: u32, bytes: &[u8]) -> Result<bool, String> {
        let taken = self.model.finish_job(seq, bytes)?;
        if taken {
            self.refit();
        }
        Ok(taken)
    }
    fn cancel_job(&mut self) -> bool {
        self.model.cancel_job()
    }
    fn keys(&self) -> Vec<KeyHelp> {
        vec![
            help(
                WORKSPACE,
                ARROWS,
                "move the selected block 2 cm (Shift: 10 cm)",
            ),
            help(WORKSPACE, &["n", "N"], "select the next (previous) block"),
            help(
                SLICES,
                ARROWS,
                "move q one cell in θ1 or θ2 (Shift: ten cells)",
            ),
            help(SLICES, &["PageUp", "PageDown"], "move q one cell in θ3"),
            help(
                SLICES,
                &["n", "N"],
                "put q on the next (previous) slice drawn",
            ),
            help(
                STACKED,
                &["ArrowLeft", "ArrowRight"],
                "turn the stack 5° (Shift: 15°)",
            ),
            help(
                STACKED,
                &["ArrowUp", "ArrowDown", "PageUp", "PageDown"],
                "move q one cell in θ3, up or down the stack",
            ),
        ]
    }
    fn state(&self) -> String {
        let m = &self.model;
        property::json(&SlicesState {
            scene: property::raw(&m.scene_json()),
            l3: Num(m.l3),
            resolution: Num(m.resolution_deg()),
            slices: m.slices,
            q: nums(m.q.map(deg_clean)),
            yaw: Num(m.yaw_deg),
        })
    }
}

/// What a T³ permalink carries.
#[derive(Serialize)]
struct SlicesState {
    scene: serde_json::Value,
    l3: Num,
    resolution: Num,
    slices: usize,
    q: [Num; 3],
    yaw: Num,
}

crate::export_widget!(TorusSlices);

/// The TorusSlices in the registry of widgets.
pub const ENTRY: Entry = Entry {
    tag: "torus-slices",
    name: "slices",
    preset: super::model::PRESET,
    presets: &super::model::PRESETS,
    figure_canvases: 3,
    open: |p| Ok(Box::new(TorusSlices::wrap(SlicesModel::from_preset(p)?))),
};

#[wasm_bindgen]
impl TorusSlices {
    /// The widget on a preset (`workbench3`, or a Workbench scene preset with the same 0.5 m third link).
    #[wasm_bindgen(constructor)]
    pub fn new(preset: &str) -> Result<TorusSlices, JsError> {
        SlicesModel::from_preset(preset)
            .map(TorusSlices::wrap)
            .map_err(js_err)
    }
    /// Bytes of wasm memory now (the 1° raster's peak is read from this after a recompute).
    #[wasm_bindgen(js_name = memoryBytes)]
    pub fn memory_bytes() -> usize {
        #[cfg(target_arch = "wasm32")]
        {
            core::arch::wasm32::memory_size(0) * 65536
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            0
        }
    }
}

#[cfg(test)]
impl TorusSlices {
    pub(crate) fn into_model(self) -> SlicesModel {
        self.model
    }
    pub(crate) fn model_readout(&self) -> super::readout::SlicesReadout {
        self.model.readout()
    }
}
