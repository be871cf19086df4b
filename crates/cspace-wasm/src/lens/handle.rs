//! The Lens's `#[wasm_bindgen]` handle: the model, the workspace window, the chart and the look. Canvas 0 is the
//! workspace, canvas 1 the chart; the shared methods come from [`crate::export_widget!`].
use cspace::math::rad;
use wasm_bindgen::prelude::*;

use super::model::{chart_q, LensGrab, LensModel};
use super::paint;
use crate::draw::{ArmViews, Surface};
use crate::input;
use crate::property::{self, nums, prop, Num, Prop, PropInfo};
use crate::registry::{self, Entry};
use crate::widget::{arg, arrow, help, near_px, size, unknown, KeyHelp, Look, Widget, ARROWS};
use serde::Serialize;

/// The Jacobian Lens handle.
#[wasm_bindgen]
pub struct Lens {
    pub(crate) model: LensModel,
    v: ArmViews,
    look: Look,
}

const WORKSPACE: usize = 0;
const CHART: usize = 1;

impl Default for Lens {
    fn default() -> Self {
        Self::new()
    }
}

impl Lens {
    /// The workspace shows a quarter more than the reach about the base.
    fn half(&self) -> f64 {
        self.model.arm().reach() * 1.25
    }
    /// A few pixels, in metres.
    fn slack(&self) -> f64 {
        8.0 / self.v.ws.scale()
    }
    fn world(&self, x: f64, y: f64) -> cspace::Vec2 {
        self.v.ws.world(x, y)
    }
    /// q from a chart point, clamped to the chart square (drags may leave it).
    fn chart_drag(&mut self, x: f64, y: f64) -> bool {
        let c = self.v.chart;
        let (px, py) = (
            x.max(c.left).min(c.left + c.size),
            y.max(c.top).min(c.top + c.size),
        );
        c.to_deg(px, py)
            .map(|(a, b)| self.model.set_q(chart_q(a, b)))
            .is_some()
    }
}

impl Widget for Lens {
    fn resize(&mut self, sizes: &[(f64, f64)]) {
        let half = self.half();
        self.v.resize(
            size(sizes, 0, (300.0, 300.0)),
            size(sizes, 1, (200.0, 200.0)),
            half,
        );
    }
    fn paint(&mut self, k: usize, s: &mut dyn Surface, look: &Look) {
        match k {
            WORKSPACE => paint::workspace(&self.model, &mut look.pen(s, self.v.ws)),
            _ => paint::chart(
                &self.model,
                &self.v.chart,
                &mut look.pen(s, self.v.chart.canvas()),
            ),
        }
    }
    fn hit(&self, k: usize, x: f64, y: f64) -> bool {
        if k == WORKSPACE {
            return self.model.hit(self.world(x, y), self.slack()) != LensGrab::None;
        }
        let q = self.model.q();
        let d = cspace::math::deg_clean;
        let at = self.v.chart.to_screen(d(q.th1()), d(q.th2()));
        near_px((x, y), at, 14.0)
    }
    fn pointer_down(&mut self, k: usize, x: f64, y: f64) -> &'static str {
        if k == WORKSPACE {
            let (p, slack) = (self.world(x, y), self.slack());
            return self.model.down(p, slack).name();
        }
        let Some((a, b)) = self.v.chart.to_deg(x, y) else {
            return "none";
        };
        self.model.grab = LensGrab::Chart;
        self.model.set_q(chart_q(a, b));
        "configuration"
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
            LensGrab::Chart => Ok(self.chart_drag(x, y)),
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
    /// Arrow keys move q by 1° (10° with Shift); with Jᵀ on, PageUp and PageDown turn the tip force by 5° (15°).
    fn key(&mut self, _k: usize, key: &str, shift: bool) -> Result<bool, String> {
        let s = if shift { 10.0 } else { 1.0 };
        if let Some((dx, dy)) = arrow(key) {
            self.model.nudge_deg(dx * s, dy * s);
            return Ok(true);
        }
        let turn = match key {
            "PageUp" => 1.0,
            "PageDown" => -1.0,
            _ => return Ok(false),
        };
        if !self.model.transpose {
            return Ok(false);
        }
        let step: f64 = if shift { 15.0 } else { 5.0 };
        let a = self.model.force_angle() + cspace::math::rad(turn * step);
        Ok(self.model.set_force_angle(a))
    }
    fn set_keyboard_focus(&mut self, _k: usize, _on: bool) -> bool {
        false
    }
    fn set(&mut self, name: &str, value: Option<&str>) -> Result<(), String> {
        property::set(self, PROPS, name, value)
    }
    fn properties(&self) -> Vec<PropInfo> {
        property::info(PROPS)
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
        self.v.to_screen(k, x, y)
    }
    fn legend(&self) -> Vec<crate::draw::Key> {
        paint::legend(&self.model)
    }
    fn keys(&self) -> Vec<KeyHelp> {
        vec![
            help(
                WORKSPACE,
                ARROWS,
                "θ1 (left, right) and θ2 (up, down) by 1° (Shift: 10°)",
            ),
            help(
                WORKSPACE,
                &["PageUp", "PageDown"],
                "with Jᵀ on, turn the tip force by 5° (Shift: 15°)",
            ),
            help(CHART, ARROWS, "θ1 and θ2 by 1° (Shift: 10°)"),
        ]
    }
    fn state(&self) -> String {
        let r = self.model.readout();
        property::json(&LensState {
            lengths: nums(r.lengths),
            q: nums(r.q),
            transpose: r.transpose,
            force_angle: Num(r.force_angle_deg),
            qdot: nums(r.qdot),
        })
    }
}

/// What a Lens permalink carries.
#[derive(Serialize)]
struct LensState {
    lengths: [Num; 2],
    q: [Num; 2],
    transpose: bool,
    #[serde(rename = "force-angle")]
    force_angle: Num,
    qdot: [Num; 2],
}

crate::export_widget!(Lens);

/// The Lens in the registry of widgets.
pub const ENTRY: Entry = Entry {
    tag: "jacobian-lens",
    name: "lens",
    preset: "jacobian",
    presets: &["jacobian"],
    figure_canvases: 2,
    open: |p| {
        registry::only(p, &["jacobian"])?;
        Ok(Box::new(Lens::new()))
    },
};

/// The Lens's properties, in the order an element applies them.
pub const PROPS: &[Prop<Lens>] = &[
    prop("lengths", Some("[1, 1]"), |w, v| {
        w.model.set_lengths_text(v.unwrap_or_default())?;
        let half = w.half();
        w.v.refit(half);
        Ok(())
    }),
    prop("theta1", Some("45"), |w, v| {
        w.model.set_theta_text(0, v.unwrap_or_default())
    }),
    prop("theta2", Some("90"), |w, v| {
        w.model.set_theta_text(1, v.unwrap_or_default())
    }),
    prop("transpose", None, |w, v| w.model.set_transpose_text(v)),
    prop("qdot", Some("[1, 0]"), |w, v| {
        w.model.set_qdot_text(v.unwrap_or_default())
    }),
    prop("q", Some("[45, 90]"), |w, v| {
        let t = v.unwrap_or_default();
        let [a, b] = input::pair(t).ok_or_else(|| {
            format!("q \"{t}\" is not accepted; give [θ1, θ2] in degrees, such as [45, 90]")
        })?;
        w.model.set_q_deg(a, b)
    }),
    prop("force-angle", Some("0"), |w, v| {
        let t = v.unwrap_or_default();
        let a = input::number(t).ok_or_else(|| {
            format!("force-angle \"{t}\" is not accepted; give the force's direction in degrees")
        })?;
        w.model.set_force_angle(rad(a));
        Ok(())
    }),
];

#[wasm_bindgen]
impl Lens {
    /// A Lens on the `jacobian` preset: L1 = L2 = 1 at q = (45°, 90°).
    #[wasm_bindgen(constructor)]
    pub fn new() -> Lens {
        let model = LensModel::new();
        let half = model.arm().reach() * 1.25;
        Lens {
            model,
            v: ArmViews::new(half),
            look: Look::new(2),
        }
    }
}
