//! The doorway's `#[wasm_bindgen]` handle: the model, the room's window on the canvas and the look. One canvas;
//! the shared methods come from [`crate::export_widget!`].
use cspace::{v2, Vec2};
use wasm_bindgen::prelude::*;

use super::model::{Disc, DoorwayModel, Item, CUSTOM_DEFAULT};
use super::paint;
use crate::draw::{Surface, View};
use crate::input;
use crate::property::{self, nums, prop, Num, Prop, PropInfo};
use crate::registry::{self, Entry};
use crate::widget::{arg, arrow, cycle, help, size, unknown, KeyHelp, Look, Widget, ARROWS};
use serde::Serialize;

/// The doorway handle.
#[wasm_bindgen]
pub struct Doorway {
    model: DoorwayModel,
    view: View,
    look: Look,
    pixels: Vec<u32>,
}

impl Default for Doorway {
    fn default() -> Self {
        Self::new()
    }
}

impl Doorway {
    /// The `crate`, `start` and `goal` properties: the item moved to `[x, y]` metres (a removal leaves it).
    fn place(&mut self, it: Item, v: Option<&str>) -> Result<(), String> {
        let Some(t) = v else { return Ok(()) };
        let [x, y] = input::pair(t).ok_or_else(|| {
            format!(
                "{} \"{t}\" is not accepted; give [x, y] in metres",
                it.name()
            )
        })?;
        self.model.move_to(it, v2(x, y));
        Ok(())
    }
    fn slack(&self) -> f64 {
        6.0 / self.view.scale()
    }
    /// The room letterboxed with margins for the metre labels (left and bottom) and the status line (top).
    fn fit(&mut self, w: f64, h: f64) {
        let (w, h) = (w.max(1.0), h.max(1.0));
        let [x0, y0, x1, y1] = self.model.room.bounds;
        let (rw, rh) = (x1 - x0, y1 - y0);
        let (ml, mr, mt, mb) = (30.0, 10.0, 34.0, 24.0);
        let s = ((w - ml - mr) / rw).min((h - mt - mb) / rh).max(1e-3);
        let left = ml + ((w - ml - mr) - rw * s) / 2.0;
        let top = mt + ((h - mt - mb) - rh * s) / 2.0;
        let (cx, cy) = (x0 + (w / 2.0 - left) / s, y1 - (h / 2.0 - top) / s);
        self.view = View::new(w, h, cx, cy, w.min(h) / (2.0 * s));
    }
    fn world(&self, x: f64, y: f64) -> Vec2 {
        let (a, b) = self.view.to_world(x, y);
        v2(a, b)
    }
}

impl Widget for Doorway {
    fn resize(&mut self, sizes: &[(f64, f64)]) {
        let (w, h) = size(sizes, 0, (400.0, 500.0));
        self.fit(w, h);
    }
    fn paint(&mut self, _k: usize, s: &mut dyn Surface, look: &Look) {
        paint::room(&self.model, &mut look.pen(s, self.view), &mut self.pixels);
    }
    fn hit(&self, _k: usize, x: f64, y: f64) -> bool {
        self.model.item_at(self.world(x, y), self.slack()).is_some()
    }
    fn pointer_down(&mut self, _k: usize, x: f64, y: f64) -> &'static str {
        let (p, s) = (self.world(x, y), self.slack());
        self.model
            .pointer_down(p, s)
            .map(Item::name)
            .unwrap_or("none")
    }
    fn pointer_move(&mut self, _k: usize, x: f64, y: f64) -> Result<bool, String> {
        let (p, s) = (self.world(x, y), self.slack());
        Ok(self.model.pointer_move(p, s))
    }
    fn pointer_leave(&mut self, _k: usize) -> bool {
        self.model.hovered.take().is_some()
    }
    fn release(&mut self) -> bool {
        self.model.release();
        true
    }
    fn key(&mut self, _k: usize, key: &str, shift: bool) -> Result<bool, String> {
        if let Some((dx, dy)) = arrow(key) {
            let s = if shift { 0.1 } else { 0.02 };
            let it = self.model.selected;
            return Ok(self.model.nudge(it, dx * s, dy * s));
        }
        let k = Item::ALL
            .iter()
            .position(|&it| it == self.model.selected)
            .unwrap_or(0);
        Ok(match cycle(key, k, Item::ALL.len()) {
            Some(n) => {
                self.model.selected = Item::ALL[n];
                true
            }
            None => false,
        })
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
            "reset-room" => self.model.reset_room(),
            "pick" => {
                let k = arg(name, args, 0)?;
                self.model.selected = *Item::ALL.get(k.max(0.0) as usize).unwrap_or(&Item::Crate);
            }
            _ => return Err(unknown("action", name, &["reset-room", "pick"])),
        }
        Ok(true)
    }
    fn to_screen(&self, _k: usize, x: f64, y: f64) -> (f64, f64) {
        self.view.to_screen(x, y)
    }
    fn legend(&self) -> Vec<crate::draw::Key> {
        paint::legend(&self.model)
    }
    fn keys(&self) -> Vec<KeyHelp> {
        vec![
            help(
                0,
                ARROWS,
                "move the selected crate, start or goal 2 cm (Shift: 10 cm)",
            ),
            help(
                0,
                &["n", "N"],
                "select the next (previous) of crate, start and goal",
            ),
        ]
    }
    fn state(&self) -> String {
        let m = &self.model;
        let p = |it: Item| {
            let q = m.position(it);
            nums([q.x, q.y])
        };
        property::json(&DoorwayState {
            radius: Num(m.custom_radius()),
            disc: m.disc().name(),
            crate_: p(Item::Crate),
            start: p(Item::Start),
            goal: p(Item::Goal),
        })
    }
}

crate::export_widget!(Doorway);

/// The Doorway in the registry of widgets.
pub const ENTRY: Entry = Entry {
    tag: "disc-doorway",
    name: "doorway",
    preset: "doorway",
    presets: &["doorway"],
    figure_canvases: 1,
    open: |p| {
        registry::only(p, &["doorway"])?;
        Ok(Box::new(Doorway::new()))
    },
};

/// The doorway's properties, in the order an element applies them (`radius` selects your disc; a `disc` after it
/// wins). A removed `radius` is a bare doorway's: the custom disc's default radius, and Rusty moving.
pub const PROPS: &[Prop<Doorway>] = &[
    prop("radius", None, |w, v| {
        let m = &mut w.model;
        match v {
            Some(t) => {
                property::with_number(t, |x| m.set_custom_radius(x))?;
                m.set_disc(Disc::Custom);
            }
            None => {
                m.set_custom_radius(CUSTOM_DEFAULT)?;
                m.set_disc(Disc::Rusty);
            }
        }
        Ok(())
    }),
    prop("disc", Some("rusty"), |w, v| {
        w.model.set_disc(Disc::parse(v.unwrap_or_default())?);
        Ok(())
    }),
    prop("crate", None, |w, v| w.place(Item::Crate, v)),
    prop("start", None, |w, v| w.place(Item::Start, v)),
    prop("goal", None, |w, v| w.place(Item::Goal, v)),
];

/// What a doorway permalink carries.
#[derive(Serialize)]
struct DoorwayState {
    radius: Num,
    disc: &'static str,
    #[serde(rename = "crate")]
    crate_: [Num; 2],
    start: [Num; 2],
    goal: [Num; 2],
}

#[wasm_bindgen]
impl Doorway {
    /// The preset room (`doorway` in presets.json) with Rusty selected.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Doorway {
        let mut d = Doorway {
            model: DoorwayModel::new(),
            view: View::new(400.0, 500.0, 2.0, 2.5, 2.5),
            look: Look::new(1),
            pixels: Vec::new(),
        };
        d.fit(400.0, 500.0);
        d
    }
}
