//! The four-bar's `#[wasm_bindgen]` handle: the model, the three panels' windows (workspace, chart, glued torus)
//! and the look; the shared methods come from [`crate::export_widget!`].
use cspace::math::{deg, hypot, rad};
use cspace::{v2, Vec2};
use wasm_bindgen::prelude::*;

use super::model::{Item, LinkageModel, PRESETS};
use super::paint;
use crate::draw::glued::GluedView;
use crate::draw::view::Chart;
use crate::draw::{Surface, View};
use crate::input;
use crate::property::{self, nums, prop, Num, Prop, PropInfo};
use crate::registry::Entry;
use crate::widget::{arg, arrow, help, size, unknown, KeyHelp, Look, Widget, ARROWS};
use serde::Serialize;

const WORKSPACE: usize = 0;
const CHART: usize = 1;
const TORUS: usize = 2;
/// Degrees the torus turns per CSS pixel dragged, and per arrow key.
const TURN_PER_PX: f64 = 0.5;
const TURN_PER_KEY: f64 = 10.0;

/// The four-bar handle.
#[wasm_bindgen]
pub struct Linkage {
    model: LinkageModel,
    ws: View,
    chart: Chart,
    torus: GluedView,
    /// The last pointer position of a drag turning the torus.
    turning: Option<(f64, f64)>,
    look: Look,
}

impl Default for Linkage {
    fn default() -> Self {
        Self::new()
    }
}

impl Linkage {
    fn slack(&self) -> f64 {
        10.0 / self.ws.scale()
    }
    fn world(&self, x: f64, y: f64) -> Vec2 {
        self.ws.world(x, y)
    }
    /// The workspace window again, for the lengths now.
    fn refit(&mut self) {
        self.ws = paint::fit(&self.model, self.ws.w, self.ws.h);
    }
    /// The `config` property: `[θ2, θ4]` degrees, put on the nearest point of the C-space.
    fn set_config(&mut self, v: Option<&str>) -> Result<(), String> {
        let Some(t) = v else {
            self.model.go_home();
            return Ok(());
        };
        let [a, b] = input::pair(t).ok_or_else(|| {
            format!("config \"{t}\" is not accepted; give [θ2, θ4] in degrees (the nearest point of the C-space is taken)")
        })?;
        if a.abs() > 3600.0 || b.abs() > 3600.0 {
            return Err(format!(
                "config \"{t}\" is not accepted; give angles within ±3600°"
            ));
        }
        self.model.place(rad(a), rad(b));
        Ok(())
    }
    fn set_lengths(&mut self, v: Option<&str>) -> Result<(), String> {
        let r = match v {
            Some(t) => input::list::<4>(t).ok_or_else(|| {
                format!("lengths \"{t}\" is not accepted; give [r1, r2, r3, r4] in metres: ground, crank, coupler, rocker")
            })?,
            None => PRESETS.iter().find(|p| p.0 == self.model.preset()).map_or(PRESETS[0].1, |p| p.1),
        };
        self.model.set_lengths(r)?;
        self.refit();
        Ok(())
    }
    fn set_block(&mut self, v: Option<&str>) -> Result<(), String> {
        let at = match v.unwrap_or("none") {
            "none" => None,
            t => {
                let [x, y] = input::pair(t)
                    .filter(|p| p.iter().all(|c| c.abs() <= 100.0))
                    .ok_or_else(|| format!("block \"{t}\" is not accepted; give [x, y] in metres (within ±100), or none"))?;
                Some(v2(x, y))
            }
        };
        self.model.set_block(at);
        Ok(())
    }
}

impl Widget for Linkage {
    fn resize(&mut self, sizes: &[(f64, f64)]) {
        let (w, h) = size(sizes, WORKSPACE, (400.0, 320.0));
        self.ws = paint::fit(&self.model, w, h);
        let (w, h) = size(sizes, CHART, (320.0, 320.0));
        self.chart = Chart::new(w, h);
        let (w, h) = size(sizes, TORUS, (320.0, 320.0));
        self.torus.resize(w, h);
    }
    fn paint(&mut self, k: usize, s: &mut dyn Surface, look: &Look) {
        match k {
            WORKSPACE => paint::workspace(&self.model, &mut look.pen(s, self.ws)),
            CHART => paint::chart(
                &self.model,
                &self.chart,
                &mut look.pen(s, self.chart.canvas()),
            ),
            _ => {
                let (w, h) = self.torus.size();
                let pen = &mut look.pen(s, View::new(w, h, 0.0, 0.0, 1.0));
                // In an SVG figure every quad is text: the coarser mesh keeps the torus panel small.
                if look.svg {
                    paint::torus(&self.model, &self.torus.coarse(), pen);
                } else {
                    paint::torus(&self.model, &self.torus, pen);
                }
            }
        }
    }
    fn hit(&self, k: usize, x: f64, y: f64) -> bool {
        match k {
            WORKSPACE => self.model.item_at(self.world(x, y), self.slack()).is_some(),
            CHART => {
                let q = self.model.config();
                let (px, py) = self.chart.to_screen(deg(q.theta2), deg(q.theta4));
                hypot(px - x, py - y) <= 14.0
            }
            _ => self.torus.pick(x, y).is_some(),
        }
    }
    fn pointer_down(&mut self, k: usize, x: f64, y: f64) -> &'static str {
        match k {
            WORKSPACE => {
                let (p, s) = (self.world(x, y), self.slack());
                self.model.pointer_down(p, s).map_or("none", Item::name)
            }
            CHART => match self.chart.to_deg(x, y) {
                Some((a, b)) if self.model.chart_click(a, b, 8.0) && self.model.dragging_chart => {
                    "chart"
                }
                _ => "none",
            },
            _ => {
                self.turning = Some((x, y));
                "turn"
            }
        }
    }
    fn pointer_move(&mut self, k: usize, x: f64, y: f64) -> Result<bool, String> {
        match k {
            WORKSPACE => {
                let (p, s) = (self.world(x, y), self.slack());
                Ok(self.model.pointer_move(p, s))
            }
            CHART => {
                let Some((a, b)) = self.chart.to_deg(x, y) else {
                    return Ok(false);
                };
                if self.model.dragging_chart {
                    self.model.chart_to(a, b);
                    return Ok(true);
                }
                Ok(false)
            }
            _ => Ok(match self.turning.replace((x, y)) {
                Some((x0, y0)) => self
                    .torus
                    .turn((x - x0) * TURN_PER_PX, (y - y0) * TURN_PER_PX),
                None => {
                    self.turning = None;
                    false
                }
            }),
        }
    }
    fn pointer_leave(&mut self, _k: usize) -> bool {
        self.model.hovered.take().is_some()
    }
    fn release(&mut self) -> bool {
        let pivot = self.model.dragging == Some(Item::Pivot);
        self.model.release();
        self.turning = None;
        if pivot {
            self.refit();
        }
        true
    }
    fn key(&mut self, k: usize, key: &str, shift: bool) -> Result<bool, String> {
        let m = &mut self.model;
        if k == TORUS {
            return Ok(match arrow(key) {
                Some((dx, dy)) => self.torus.turn(dx * TURN_PER_KEY, -dy * TURN_PER_KEY),
                None => false,
            });
        }
        if k == WORKSPACE && (key == "n" || key == "N") {
            if m.block().is_none() {
                return Ok(false);
            }
            m.keys_move_block = !m.keys_move_block;
            return Ok(true);
        }
        if key == "PageUp" || key == "PageDown" {
            m.step_along_by(if key == "PageUp" { 1.0 } else { -1.0 } / 12.0);
            return Ok(true);
        }
        let Some((dx, dy)) = arrow(key) else {
            return Ok(false);
        };
        if k == WORKSPACE && m.keys_move_block {
            let s = if shift { 0.1 } else { 0.02 };
            return Ok(m.nudge_block(dx * s, dy * s));
        }
        m.step_along(dx + dy > 0.0, shift);
        Ok(true)
    }
    fn set_keyboard_focus(&mut self, _k: usize, on: bool) -> bool {
        self.model.keyboard = on;
        true
    }
    fn set(&mut self, name: &str, value: Option<&str>) -> Result<(), String> {
        property::set(self, PROPS, name, value)
    }
    fn properties(&self) -> Vec<PropInfo> {
        property::info(PROPS)
    }
    fn act(&mut self, name: &str, args: &[f64]) -> Result<bool, String> {
        match name {
            "play" => self.model.set_playing(arg(name, args, 0)? != 0.0),
            "step" => return Ok(self.model.play_step(arg(name, args, 0)?)),
            "along" => {
                let d = arg(name, args, 0)?;
                self.model.step_along(d > 0.0, d.abs() >= 10.0);
            }
            "conceal" => self.model.concealed = arg(name, args, 0)? != 0.0,
            "turn" => {
                self.torus.turn(arg(name, args, 0)?, arg(name, args, 1)?);
            }
            _ => {
                return Err(unknown(
                    "action",
                    name,
                    &["play", "step", "along", "conceal", "turn"],
                ))
            }
        }
        Ok(true)
    }
    fn to_screen(&self, k: usize, x: f64, y: f64) -> (f64, f64) {
        match k {
            WORKSPACE => self.ws.to_screen(x, y),
            CHART => self.chart.to_screen(x, y),
            _ => {
                let (a, b, _) = self.torus.project_angles(rad(x), rad(y));
                (a, b)
            }
        }
    }
    fn legend(&self) -> Vec<crate::draw::Key> {
        paint::legend(&self.model)
    }
    fn keys(&self) -> Vec<KeyHelp> {
        vec![
            help(WORKSPACE, ARROWS, "move the linkage along its circuit (→ ↑ forward, ← ↓ back; Shift: ten times as far), or the block 2 cm (Shift: 10 cm)"),
            help(WORKSPACE, &["n", "N"], "switch what the arrow keys move: the linkage or the block"),
            help(WORKSPACE, &["PageUp", "PageDown"], "move the linkage a twelfth of the way round its circuit"),
            help(CHART, ARROWS, "move q along its circuit (Shift: ten times as far)"),
            help(CHART, &["PageUp", "PageDown"], "move q a twelfth of the way round its circuit"),
            help(TORUS, ARROWS, "turn the torus 10°"),
        ]
    }
    fn state(&self) -> String {
        let m = &self.model;
        let q = m.config();
        property::json(&LinkageState {
            preset: m.preset(),
            lengths: nums(m.bar().r),
            config: nums([round6(deg(q.theta2)), round6(deg(q.theta4))]),
            block: m.block().map_or(serde_json::Value::from("none"), |b| {
                serde_json::json!([Num(b.x), Num(b.y)])
            }),
        })
    }
}

/// Degrees to 1e−6 (a permalink; `config` snaps back onto the curve).
fn round6(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
}

crate::export_widget!(Linkage);

/// The four-bar in the registry of widgets.
pub const ENTRY: Entry = Entry {
    tag: "four-bar-linkage",
    name: "linkage",
    preset: "crank-rocker",
    presets: &[
        "crank-rocker",
        "non-grashof",
        "double-crank",
        "double-rocker",
        "change-point",
    ],
    figure_canvases: 3,
    open: |p| {
        let mut l = Linkage::new();
        l.model.set_preset(p)?;
        l.refit();
        Ok(Box::new(l))
    },
};

/// The four-bar's properties, in the order an element applies them: a preset's lengths, then the lengths, then
/// the configuration on their curve, then the block.
pub const PROPS: &[Prop<Linkage>] = &[
    prop("preset", Some("crank-rocker"), |w, v| {
        w.model.set_preset(v.unwrap_or_default())?;
        w.refit();
        Ok(())
    }),
    prop("lengths", None, Linkage::set_lengths),
    prop("config", None, Linkage::set_config),
    prop("block", Some("none"), Linkage::set_block),
];

/// What a four-bar permalink carries.
#[derive(Serialize)]
struct LinkageState {
    preset: &'static str,
    lengths: [Num; 4],
    config: [Num; 2],
    block: serde_json::Value,
}

#[wasm_bindgen]
impl Linkage {
    /// The crank-rocker preset at θ2 = 60° on its first assembly.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Linkage {
        let model = LinkageModel::new();
        let ws = paint::fit(&model, 400.0, 320.0);
        Linkage {
            model,
            ws,
            chart: Chart::new(320.0, 320.0),
            torus: GluedView::default(),
            turning: None,
            look: Look::new(3),
        }
    }
}
