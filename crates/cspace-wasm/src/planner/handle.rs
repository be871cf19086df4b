//! The `#[wasm_bindgen]` handle of `<heading-planner>`: the model, the plane's window, the strip's layout and the
//! look. The shared methods come from [`crate::export_widget!`].
use cspace::v2;
use wasm_bindgen::prelude::*;

use super::model::{Grab, Item, PlannerModel, PRESET};
use super::paint::{self, Strip};
use crate::draw::{Surface, View};
use crate::js_err;
use crate::property::{self, prop, Num, Prop, PropInfo};
use crate::registry::Entry;
use crate::widget::{
    arg, arrow, cycle, help, near_px, size, unknown, KeyHelp, Look, Widget, ARROWS,
};
use serde::Serialize;

/// Canvas 0: the plane; 1: the heading strip.
pub const PLANE: usize = 0;
pub const STRIP: usize = 1;

/// The planner's properties, in the order an element applies them. A preset set by its attribute keeps the heading;
/// a removed one starts over at the default preset's.
pub const PROPS: &[Prop<HeadingPlanner>] = &[
    prop("preset", None, |w, v| {
        let theta = w.model.theta_deg();
        w.model = PlannerModel::from_preset(v.unwrap_or(PRESET))?;
        match v {
            Some(_) => w.model.set_theta_deg(theta),
            None => Ok(()),
        }
    }),
    prop("scene", None, |w, v| {
        v.map_or(Ok(()), |json| w.model.set_scene_json(json))
    }),
    prop("theta", Some("0"), |w, v| {
        property::with_number(v.unwrap_or_default(), |x| w.model.set_theta_deg(x))
    }),
    prop("pick", None, |w, v| v.map_or(Ok(()), |p| w.set_pick(p))),
];

/// What a planner permalink carries.
#[derive(Serialize)]
struct PlannerState {
    scene: serde_json::Value,
    theta: Num,
}

/// The heading planner handle.
#[wasm_bindgen]
pub struct HeadingPlanner {
    model: PlannerModel,
    view: View,
    strip: Strip,
    look: Look,
}

impl HeadingPlanner {
    fn wrap(model: PlannerModel) -> HeadingPlanner {
        let mut h = HeadingPlanner {
            model,
            view: View::new(400.0, 400.0, 0.0, 0.0, 1.0),
            strip: Strip::new(600.0, 70.0),
            look: Look::new(2),
        };
        h.fit(400.0, 400.0);
        h
    }
    /// The bounds letterboxed with a small margin.
    /// The `pick` property: the item the keys move, by its name.
    fn set_pick(&mut self, p: &str) -> Result<(), String> {
        let items = self.model.items();
        let names: Vec<String> = items.iter().map(|&it| self.model.item_name(it)).collect();
        let k = names.iter().position(|n| n == p).ok_or_else(|| {
            format!(
                "pick \"{p}\" is not accepted; use one of: {}",
                names.join(", ")
            )
        })?;
        self.model.pick = items[k];
        Ok(())
    }
    fn fit(&mut self, w: f64, h: f64) {
        let [x0, y0, x1, y1] = self.model.scene.bounds;
        let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
        let half = ((x1 - x0).max(y1 - y0) / 2.0) * 1.14 * (w.max(h) / w.min(h)).max(1.0);
        self.view = View::new(w, h, cx, cy, half.max(1e-3));
    }
    fn slack(&self) -> f64 {
        6.0 / self.view.scale()
    }
    fn world(&self, x: f64, y: f64) -> cspace::Vec2 {
        self.view.world(x, y)
    }
    fn plane_down(&mut self, x: f64, y: f64) -> &'static str {
        let p = self.world(x, y);
        if let Some((k, i)) = self.model.vertex_at(p, 1.5 * self.slack()) {
            self.model.set_playing(false);
            self.model.pick = Item::Obstacle(k);
            self.model.grab = Grab::Vertex(k, i);
            return "vertex";
        }
        match self.model.item_at(p, self.slack()) {
            Some(it) => {
                self.model.set_playing(false);
                self.model.pick = it;
                let off = p - self.model.position(it).unwrap_or(p);
                self.model.grab = Grab::Item(it, off);
                match it {
                    Item::Obstacle(_) => "obstacle",
                    Item::Start => "start",
                    Item::Goal => "goal",
                }
            }
            None => "none",
        }
    }
    fn plane_move(&mut self, x: f64, y: f64) -> Result<bool, String> {
        let p = self.world(x, y);
        Ok(match self.model.grab {
            Grab::Item(it, off) => self.model.move_to(it, p - off),
            Grab::Vertex(k, i) => self.model.move_vertex(k, i, p)?,
            _ => {
                let h = self.model.item_at(p, self.slack());
                let [x0, y0, x1, y1] = self.model.scene.bounds;
                let inside = (x0..=x1).contains(&p.x) && (y0..=y1).contains(&p.y);
                let ghost = (h.is_none() && inside).then_some(p);
                let changed = h != self.model.hovered || ghost != self.model.ghost;
                self.model.hovered = h;
                self.model.ghost = ghost;
                changed
            }
        })
    }
    fn pick_index(&self) -> usize {
        self.model
            .items()
            .iter()
            .position(|&it| it == self.model.pick)
            .unwrap_or(0)
    }
}

impl Widget for HeadingPlanner {
    fn resize(&mut self, sizes: &[(f64, f64)]) {
        let (w, h) = size(sizes, PLANE, (400.0, 400.0));
        self.fit(w, h);
        let (w, h) = size(sizes, STRIP, (600.0, 70.0));
        self.strip = Strip::new(w, h);
    }
    fn paint(&mut self, k: usize, s: &mut dyn Surface, look: &Look) {
        if k == PLANE {
            paint::plane(&self.model, &mut look.pen(s, self.view));
        } else {
            let (w, h) = (self.strip.right + 24.0, self.strip.bottom + 26.0);
            let v = View::new(w, h, 0.0, 0.0, 1.0);
            paint::strip(&self.model, &self.strip, &mut look.pen(s, v));
        }
    }
    fn hit(&self, k: usize, x: f64, y: f64) -> bool {
        if k == PLANE {
            let p = self.world(x, y);
            return self.model.vertex_at(p, 1.5 * self.slack()).is_some()
                || self.model.item_at(p, self.slack()).is_some();
        }
        near_px(
            (x, y),
            (
                self.strip.x(self.model.theta_deg()),
                (self.strip.top + self.strip.bottom) / 2.0,
            ),
            14.0,
        )
    }
    fn pointer_down(&mut self, k: usize, x: f64, y: f64) -> &'static str {
        if k == PLANE {
            return self.plane_down(x, y);
        }
        if y < self.strip.top - 12.0 || y > self.strip.bottom + 6.0 {
            return "none";
        }
        self.model.grab = Grab::Strip;
        let _ = self.model.set_theta_deg(self.strip.deg(x));
        "heading"
    }
    fn pointer_move(&mut self, k: usize, x: f64, y: f64) -> Result<bool, String> {
        Ok(match (k, self.model.grab) {
            (PLANE, _) => self.plane_move(x, y)?,
            (_, Grab::Strip) => {
                self.model.set_theta_deg(self.strip.deg(x))?;
                true
            }
            _ => false,
        })
    }
    fn pointer_leave(&mut self, k: usize) -> bool {
        if k != PLANE {
            return false;
        }
        let changed = self.model.hovered.is_some() || self.model.ghost.is_some();
        self.model.hovered = None;
        self.model.ghost = None;
        changed
    }
    fn release(&mut self) -> bool {
        self.model.release();
        true
    }
    fn key(&mut self, k: usize, key: &str, shift: bool) -> Result<bool, String> {
        if k == PLANE {
            if let Some((dx, dy)) = arrow(key) {
                let s = if shift { 0.1 } else { 0.02 };
                let it = self.model.pick;
                let c = self.model.position(it).unwrap_or_default() + v2(dx * s, dy * s);
                return Ok(self.model.move_to(it, c));
            }
            let items = self.model.items();
            return Ok(match cycle(key, self.pick_index(), items.len()) {
                Some(n) => {
                    self.model.pick = items[n];
                    true
                }
                None => false,
            });
        }
        let step = if shift { 10.0 } else { 1.0 };
        let d = match key {
            "ArrowLeft" | "ArrowDown" => -step,
            "ArrowRight" | "ArrowUp" => step,
            _ => return Ok(false),
        };
        let t = self.model.theta_deg() + d;
        self.model.set_theta_deg(t)?;
        Ok(true)
    }
    fn set_keyboard_focus(&mut self, k: usize, on: bool) -> bool {
        self.model.keyboard = if on { Some(k) } else { None };
        true
    }
    fn set(&mut self, name: &str, value: Option<&str>) -> Result<(), String> {
        property::set(self, PROPS, name, value)?;
        let (w, h) = (self.view.w, self.view.h);
        self.fit(w, h);
        Ok(())
    }
    fn properties(&self) -> Vec<PropInfo> {
        property::info(PROPS)
    }
    fn act(&mut self, name: &str, args: &[f64]) -> Result<bool, String> {
        match name {
            "play" => Ok(self.model.set_playing(arg(name, args, 0)? != 0.0)),
            "step" => Ok(self.model.step(arg(name, args, 0)?)),
            // An animation frame after an edit: the next step of the strip; true when the strip is complete again
            // (only then does its picture change).
            "refine" => Ok(self.model.refine_strip() && !self.model.strip_pending()),
            // A predict box on the page asks for the boundary headings: hide the strip's verdicts (1) or show them (0).
            "conceal-strip" => {
                self.model.strip_concealed = arg(name, args, 0)? != 0.0;
                Ok(true)
            }
            "pick" => {
                let items = self.model.items();
                let k = arg(name, args, 0)?.max(0.0) as usize;
                self.model.pick = *items.get(k).unwrap_or(&self.model.pick);
                Ok(true)
            }
            "move" => {
                let items = self.model.items();
                let k = arg(name, args, 0)?.max(0.0) as usize;
                let it = *items.get(k).ok_or_else(|| format!("move: no item {k}"))?;
                Ok(self
                    .model
                    .move_to(it, v2(arg(name, args, 1)?, arg(name, args, 2)?)))
            }
            _ => Err(unknown(
                "action",
                name,
                &["play", "step", "refine", "conceal-strip", "pick", "move"],
            )),
        }
    }
    fn to_screen(&self, k: usize, x: f64, y: f64) -> (f64, f64) {
        if k == PLANE {
            self.view.to_screen(x, y)
        } else {
            (
                self.strip.x(x),
                (self.strip.top + self.strip.bottom) / 2.0 + y,
            )
        }
    }
    fn legend(&self) -> Vec<crate::draw::Key> {
        paint::legend(&self.model)
    }
    fn keys(&self) -> Vec<KeyHelp> {
        vec![
            help(
                PLANE,
                ARROWS,
                "move the selected obstacle, start or goal 2 cm (Shift: 10 cm)",
            ),
            help(
                PLANE,
                &["n", "N"],
                "select the next (previous) obstacle, the start or the goal",
            ),
            help(STRIP, ARROWS, "turn the heading 1° (Shift: 10°)"),
        ]
    }
    fn state(&self) -> String {
        property::json(&PlannerState {
            scene: property::raw(&self.model.scene.to_json()),
            theta: Num(self.model.theta_deg()),
        })
    }
}

crate::export_widget!(HeadingPlanner);

/// The HeadingPlanner in the registry of widgets.
pub const ENTRY: Entry = Entry {
    tag: "heading-planner",
    name: "planner",
    preset: super::model::PRESET,
    presets: &[super::model::PRESET],
    figure_canvases: 2,
    open: |p| {
        Ok(Box::new(HeadingPlanner::wrap(PlannerModel::from_preset(
            p,
        )?)))
    },
};

#[wasm_bindgen]
impl HeadingPlanner {
    /// The planner on a preset (`rod`).
    #[wasm_bindgen(constructor)]
    pub fn new(preset: &str) -> Result<HeadingPlanner, JsError> {
        PlannerModel::from_preset(preset)
            .map(HeadingPlanner::wrap)
            .map_err(js_err)
    }
}

#[cfg(test)]
impl HeadingPlanner {
    pub(crate) fn model(&self) -> &PlannerModel {
        &self.model
    }
}
