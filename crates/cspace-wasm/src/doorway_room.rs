//! The disc doorway: Choset's figure 3.5 with numbers. A 4 × 5 m room, a 0.6 m doorway, one crate and three discs
//! (a point, Rusty, and one whose radius the reader sets). [`DoorwayModel`] is plain Rust over `cspace::doorway`
//! (every number comes from the core); [`Doorway`] is the `#[wasm_bindgen]` handle the `<disc-doorway>` element
//! holds: it forwards pointer and key events in CSS pixels and paints the grown map through web-sys.
use cspace::doorway::{
    self, inflate_chords, is_free, Components, DoorwayReadout, Path, Room, DRAWN_CHORDS_PER_TURN,
    RUSTY_RADIUS,
};
use cspace::math::{norm, PI, TAU};
use cspace::{v2, Vec2};
use serde::Serialize;
use wasm_bindgen::prelude::*;
use web_sys::CanvasRenderingContext2d as Ctx;

use crate::canvas::Focus;
use crate::colors::*;
use crate::js_err;
use crate::view::View;

/// The largest radius the reader's disc accepts, m (the slider's range is 0…RADIUS_MAX).
pub const RADIUS_MAX: f64 = 0.5;
/// The reader's disc starts at the preset's adjustable radius.
pub const CUSTOM_DEFAULT: f64 = doorway::DEFAULT_RADIUS;

/// The three discs of the figure.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Disc {
    Point,
    Rusty,
    Custom,
}

impl Disc {
    pub const NAMES: [&'static str; 3] = ["point", "rusty", "custom"];

    /// `point`, `rusty` or `custom` (case and surrounding spaces ignored).
    ///
    /// # Errors
    /// Any other name, with a message naming the accepted ones.
    pub fn parse(s: &str) -> Result<Disc, String> {
        match s.trim().to_ascii_lowercase().as_str() {
            "point" => Ok(Disc::Point),
            "rusty" => Ok(Disc::Rusty),
            "custom" => Ok(Disc::Custom),
            _ => Err(format!(
                "disc \"{s}\" is not accepted; use point (r = 0), rusty (r = {RUSTY_RADIUS} m) or custom (the radius attribute)"
            )),
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Disc::Point => "point",
            Disc::Rusty => "rusty",
            Disc::Custom => "custom",
        }
    }
}

/// What the reader can move.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Item {
    Crate,
    Start,
    Goal,
}

impl Item {
    pub fn parse(s: &str) -> Option<Item> {
        match s {
            "crate" => Some(Item::Crate),
            "start" => Some(Item::Start),
            "goal" => Some(Item::Goal),
            _ => None,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Item::Crate => "crate",
            Item::Start => "start",
            Item::Goal => "goal",
        }
    }
}

/// The readout of the doorway (camelCase on the JS side). Every number is the core's.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct DoorwayView {
    /// `point`, `rusty` or `custom`.
    pub disc: &'static str,
    /// The selected disc's radius, m.
    pub radius: f64,
    /// The reader's disc's radius (kept while another disc is selected), m.
    pub custom_radius: f64,
    /// Exact area of C-free, m².
    pub free_area: f64,
    /// |crate| + r·perimeter + πr², m².
    pub crate_cobstacle_area: f64,
    /// The three terms of that closed form, m².
    pub crate_area: f64,
    pub crate_perimeter: f64,
    pub crate_strip_area: f64,
    pub crate_corner_area: f64,
    /// Area of the chord polygon drawn (64 chords per turn), m², and its vertex count.
    pub crate_chord_area: f64,
    pub chords_per_turn: usize,
    pub chord_vertices: usize,
    /// The doorway's width, m, what is left of it for the disc's centre (gap − 2r) and half of that (per side).
    pub doorway_gap: f64,
    pub doorway_left: f64,
    pub clearance_per_side: f64,
    /// Components of the free lattice (0.02 m), and the nodes in each.
    pub free_components: usize,
    pub component_nodes: Vec<usize>,
    pub lattice_cell: f64,
    pub path_exists: bool,
    pub path_length: Option<f64>,
    /// The purple polyline, start to goal, m.
    pub path: Vec<[f64; 2]>,
    /// The radius at which start and goal separate, m.
    pub closing_radius: f64,
    /// The crate's centroid, start and goal, m.
    #[serde(rename = "crate")]
    pub crate_centre: [f64; 2],
    pub crate_vertices: Vec<[f64; 2]>,
    pub start: [f64; 2],
    pub goal: [f64; 2],
    pub start_free: bool,
    pub goal_free: bool,
    /// The lattice component (1-based) at start and goal, if their nearest node is free.
    pub start_component: Option<u32>,
    pub goal_component: Option<u32>,
    /// The item the arrow keys move, the one being dragged and the one under the pointer.
    pub selected: &'static str,
    pub dragging: Option<&'static str>,
    pub hovered: Option<&'static str>,
}

/// The doorway's state: the room (crate, start, goal may move), the selected disc, and what the core computed.
#[derive(Debug, Clone)]
pub struct DoorwayModel {
    pub room: Room,
    /// The crate's centroid as last set: the crate is always the preset's translated there (as `cspace doorway
    /// --crate-at X,Y` builds it), so the numbers match the command's to the last bit.
    crate_at: Vec2,
    disc: Disc,
    custom_radius: f64,
    pub selected: Item,
    grab: Option<(Item, Vec2)>,
    pub hovered: Option<Item>,
    core: DoorwayReadout,
    components: Components,
    path: Option<Path>,
    chords: Vec<Vec2>,
}

impl Default for DoorwayModel {
    fn default() -> Self {
        Self::new()
    }
}

impl DoorwayModel {
    /// The preset room with Rusty selected.
    pub fn new() -> Self {
        let room = Room::preset();
        let full = doorway::readout_full(&room, RUSTY_RADIUS);
        DoorwayModel {
            crate_at: room.crate_centre(),
            chords: inflate_chords(&room.crate_, RUSTY_RADIUS, DRAWN_CHORDS_PER_TURN),
            room,
            disc: Disc::Rusty,
            custom_radius: CUSTOM_DEFAULT,
            selected: Item::Crate,
            grab: None,
            hovered: None,
            core: full.readout,
            components: full.components,
            path: full.path,
        }
    }

    pub fn disc(&self) -> Disc {
        self.disc
    }
    pub fn custom_radius(&self) -> f64 {
        self.custom_radius
    }

    /// The selected disc's radius, m.
    pub fn radius(&self) -> f64 {
        match self.disc {
            Disc::Point => 0.0,
            Disc::Rusty => RUSTY_RADIUS,
            Disc::Custom => self.custom_radius,
        }
    }

    /// Everything the core computes for the current room and radius.
    fn recompute(&mut self) {
        let r = self.radius();
        let full = doorway::readout_full(&self.room, r);
        self.core = full.readout;
        self.components = full.components;
        self.path = full.path;
        self.chords = inflate_chords(&self.room.crate_, r, DRAWN_CHORDS_PER_TURN);
    }

    pub fn set_disc(&mut self, d: Disc) {
        if d != self.disc {
            self.disc = d;
            self.recompute();
        }
    }

    /// The reader's disc's radius, 0…[`RADIUS_MAX`] m; the previous state stays on error.
    ///
    /// # Errors
    /// A radius outside that range or not finite.
    pub fn set_custom_radius(&mut self, r: f64) -> Result<(), String> {
        if !(r.is_finite() && (0.0..=RADIUS_MAX).contains(&r)) {
            return Err(format!("radius {r} is not accepted; give the disc's radius in metres, from 0 to {RADIUS_MAX}"));
        }
        if r != self.custom_radius {
            self.custom_radius = r;
            if self.disc == Disc::Custom {
                self.recompute();
            }
        }
        Ok(())
    }

    pub fn components(&self) -> &Components {
        &self.components
    }
    pub fn path(&self) -> Option<&Path> {
        self.path.as_ref()
    }
    pub fn chords(&self) -> &[Vec2] {
        &self.chords
    }
    pub fn core(&self) -> &DoorwayReadout {
        &self.core
    }

    /// Where an item is (the crate by its centroid).
    pub fn position(&self, it: Item) -> Vec2 {
        match it {
            Item::Crate => self.crate_at,
            Item::Start => self.room.start,
            Item::Goal => self.room.goal,
        }
    }

    /// Move an item to p (clamped to the room; a non-finite p changes nothing). True when it moved.
    pub fn move_to(&mut self, it: Item, p: Vec2) -> bool {
        if !(p.x.is_finite() && p.y.is_finite()) {
            return false;
        }
        let [bx0, by0, bx1, by1] = self.room.bounds;
        let [mut x0, mut y0, mut x1, mut y1] = self.room.bounds;
        if it == Item::Crate {
            // The whole crate stays in the room.
            let base = Room::preset().crate_;
            let c = base.centroid();
            for q in base.vertices() {
                x0 = x0.max(bx0 + c.x - q.x);
                x1 = x1.min(bx1 + c.x - q.x);
                y0 = y0.max(by0 + c.y - q.y);
                y1 = y1.min(by1 + c.y - q.y);
            }
        }
        let p = v2(p.x.clamp(x0, x1.max(x0)), p.y.clamp(y0, y1.max(y0)));
        if p == self.position(it) {
            return false;
        }
        match it {
            Item::Crate => {
                self.crate_at = p;
                self.room.crate_ = Room::preset().with_crate_at(p).crate_;
            }
            Item::Start => self.room.set_start(p),
            Item::Goal => self.room.set_goal(p),
        }
        self.recompute();
        true
    }

    /// Move an item by (dx, dy) metres.
    pub fn nudge(&mut self, it: Item, dx: f64, dy: f64) -> bool {
        let p = self.position(it) + v2(dx, dy);
        self.move_to(it, p)
    }

    /// Back to the preset's crate, start and goal (disc and radius kept).
    pub fn reset_room(&mut self) {
        self.room = Room::preset();
        self.crate_at = self.room.crate_centre();
        self.recompute();
    }

    /// The item under a world point; `slack` is a few pixels in metres. Start and goal (small) win over the crate.
    pub fn item_at(&self, p: Vec2, slack: f64) -> Option<Item> {
        let reach = self.radius().max(2.0 * slack);
        let (ds, dg) = (norm(p - self.room.start), norm(p - self.room.goal));
        let near = |d: f64| d <= reach;
        match (near(ds), near(dg)) {
            (true, true) => Some(if ds <= dg { Item::Start } else { Item::Goal }),
            (true, false) => Some(Item::Start),
            (false, true) => Some(Item::Goal),
            _ => (self.room.crate_.dist_sq_to_point(p) <= slack * slack).then_some(Item::Crate),
        }
    }

    /// A pointer went down at world point p: grabs what is there.
    pub fn pointer_down(&mut self, p: Vec2, slack: f64) -> Option<Item> {
        let it = self.item_at(p, slack);
        self.grab = it.map(|it| (it, p - self.position(it)));
        if let Some(it) = it {
            self.selected = it;
        }
        it
    }

    /// The pointer moved (dragging or hovering). True when the picture must change.
    pub fn pointer_move(&mut self, p: Vec2, slack: f64) -> bool {
        match self.grab {
            Some((it, off)) => self.move_to(it, p - off),
            None => {
                let h = self.item_at(p, slack);
                let changed = h != self.hovered;
                self.hovered = h;
                changed
            }
        }
    }

    pub fn release(&mut self) {
        self.grab = None;
    }
    pub fn dragging(&self) -> Option<Item> {
        self.grab.map(|g| g.0)
    }

    /// The readout.
    pub fn view(&self) -> DoorwayView {
        let c = &self.core;
        let r = c.radius;
        let crate_ = &self.room.crate_;
        let (area, perim) = (crate_.area(), crate_.perimeter());
        let pt = |p: Vec2| [p.x, p.y];
        let label = |p: Vec2| Some(self.components.label_at(p)).filter(|&l| l > 0);
        let gap = doorway::doorway_gap(&self.room);
        DoorwayView {
            disc: self.disc.name(),
            radius: r,
            custom_radius: self.custom_radius,
            free_area: c.free_area,
            crate_cobstacle_area: c.crate_cobstacle_area,
            crate_area: area,
            crate_perimeter: perim,
            crate_strip_area: r * perim,
            crate_corner_area: PI * r * r,
            crate_chord_area: c.crate_chord_area,
            chords_per_turn: DRAWN_CHORDS_PER_TURN,
            chord_vertices: self.chords.len(),
            doorway_gap: gap,
            doorway_left: gap - 2.0 * r,
            clearance_per_side: c.clearance_per_side,
            free_components: c.free_components,
            component_nodes: self.components.sizes(),
            lattice_cell: self.components.cell,
            path_exists: c.path_exists,
            path_length: c.path_length,
            path: self
                .path
                .as_ref()
                .map(|p| p.points.iter().map(|&q| pt(q)).collect())
                .unwrap_or_default(),
            closing_radius: c.closing_radius,
            crate_centre: pt(self.crate_at),
            crate_vertices: crate_.vertices().iter().map(|&q| pt(q)).collect(),
            start: pt(self.room.start),
            goal: pt(self.room.goal),
            start_free: is_free(&self.room, r, self.room.start),
            goal_free: is_free(&self.room, r, self.room.goal),
            start_component: label(self.room.start),
            goal_component: label(self.room.goal),
            selected: self.selected.name(),
            dragging: self.dragging().map(Item::name),
            hovered: self.hovered.map(Item::name),
        }
    }
}

// ---------------------------------------------------------------------------------------------------------------
// The wasm handle
// ---------------------------------------------------------------------------------------------------------------

/// The component tints (start's, goal's, any other), RGBA packed for ImageData: they differ in lightness as well
/// as hue, and from amber, slate, the robot's blue and the path's purple.
const TINT_START: u32 = rgba(0x9f, 0xdc, 0xc3, 0xff);
const TINT_GOAL: u32 = rgba(0xd9, 0xc2, 0xf0, 0xff);
const TINT_OTHER: u32 = rgba(0xe7, 0xe5, 0xe4, 0xff);
pub const TINT_START_CSS: &str = "#9fdcc3";
pub const TINT_GOAL_CSS: &str = "#d9c2f0";
/// The grown map (C-obstacle) over the floor.
/// Opaque, so overlapping grown obstacles read as one region (amber at 78 % over the floor).
const GROWN_CSS: &str = "#e5a53d";
const FLOOR_CSS: &str = "#f8f6f0";
/// Amber ink for the outline of the grown crate and the closed form.
const AMBER_INK_CSS: &str = "#b45309";

/// The doorway handle.
#[wasm_bindgen]
pub struct Doorway {
    model: DoorwayModel,
    view: View,
    dpr: f64,
    focus: Focus,
    /// Whether the canvas has keyboard focus (the selected item is outlined then).
    keyboard: bool,
    pixels: Vec<u32>,
    offscreen: crate::canvas::Offscreen,
}

impl Doorway {
    /// The model (native tests use it).
    pub fn model(&self) -> &DoorwayModel {
        &self.model
    }
    fn slack(&self) -> f64 {
        6.0 / self.view.scale()
    }
    fn fit(&mut self, w: f64, h: f64) {
        let (w, h) = (w.max(1.0), h.max(1.0));
        let [x0, y0, x1, y1] = self.model.room.bounds;
        let (rw, rh) = (x1 - x0, y1 - y0);
        // Margins for the metre labels: left and bottom.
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

#[wasm_bindgen]
impl Doorway {
    /// The preset room (`doorway` in presets.json) with Rusty selected.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Doorway {
        let mut d = Doorway {
            model: DoorwayModel::new(),
            view: View::new(400.0, 500.0, 2.0, 2.5, 2.5),
            dpr: 1.0,
            focus: Focus::All,
            keyboard: false,
            pixels: Vec::new(),
            offscreen: Default::default(),
        };
        d.fit(400.0, 500.0);
        d
    }

    /// Select a disc: `point`, `rusty` or `custom`. On error nothing changes.
    #[wasm_bindgen(js_name = setDisc)]
    pub fn set_disc(&mut self, name: &str) -> Result<(), JsError> {
        let d = Disc::parse(name).map_err(js_err)?;
        self.model.set_disc(d);
        Ok(())
    }

    /// The reader's disc's radius, 0…0.5 m (it does not select that disc). On error nothing changes.
    #[wasm_bindgen(js_name = setRadius)]
    pub fn set_radius(&mut self, metres: f64) -> Result<(), JsError> {
        self.model.set_custom_radius(metres).map_err(js_err)
    }

    /// The selected disc's name.
    pub fn disc(&self) -> String {
        self.model.disc().name().into()
    }

    /// The selected disc's radius, m.
    pub fn radius(&self) -> f64 {
        self.model.radius()
    }

    /// The largest radius `setRadius` accepts, m.
    #[wasm_bindgen(js_name = radiusMax)]
    pub fn radius_max() -> f64 {
        RADIUS_MAX
    }

    /// The radius at which start and goal separate, by the core's bisection to `tol` metres.
    #[wasm_bindgen(js_name = closingRadius)]
    pub fn closing_radius(&self, tol: f64) -> f64 {
        doorway::closing_radius(&self.model.room, tol)
    }

    /// The readout as a plain object (camelCase keys; a missing value, such as the length of no path, is null).
    pub fn readout(&self) -> Result<JsValue, JsError> {
        let ser = serde_wasm_bindgen::Serializer::new().serialize_missing_as_null(true);
        self.model.view().serialize(&ser).map_err(js_err)
    }

    /// The canvas size in CSS pixels and the device pixel ratio.
    pub fn resize(&mut self, w: f64, h: f64, dpr: f64) {
        self.fit(w, h);
        self.dpr = crate::canvas::sane_dpr(dpr);
    }

    /// Pointer down at canvas CSS pixels: `crate`, `start`, `goal` or `none` (what it grabbed).
    #[wasm_bindgen(js_name = pointerDown)]
    pub fn pointer_down(&mut self, x: f64, y: f64) -> String {
        let (p, s) = (self.world(x, y), self.slack());
        self.model
            .pointer_down(p, s)
            .map(Item::name)
            .unwrap_or("none")
            .into()
    }

    /// Pointer moved (drag or hover). True when the widget must repaint.
    #[wasm_bindgen(js_name = pointerMove)]
    pub fn pointer_move(&mut self, x: f64, y: f64) -> bool {
        let (p, s) = (self.world(x, y), self.slack());
        self.model.pointer_move(p, s)
    }

    /// What is under canvas CSS pixels (for the cursor): `crate`, `start`, `goal` or `none`.
    #[wasm_bindgen(js_name = itemAt)]
    pub fn item_at(&self, x: f64, y: f64) -> String {
        self.model
            .item_at(self.world(x, y), self.slack())
            .map(Item::name)
            .unwrap_or("none")
            .into()
    }

    /// The pointer left the canvas.
    #[wasm_bindgen(js_name = pointerLeave)]
    pub fn pointer_leave(&mut self) -> bool {
        let changed = self.model.hovered.is_some();
        self.model.hovered = None;
        changed
    }

    /// Pointer released (anywhere).
    pub fn release(&mut self) {
        self.model.release();
    }

    /// The item the arrow keys move: `crate`, `start` or `goal`.
    pub fn select(&mut self, item: &str) -> Result<(), JsError> {
        self.model.selected = Item::parse(item).ok_or_else(|| {
            JsError::new(&format!(
                "\"{item}\" cannot be moved; use crate, start or goal"
            ))
        })?;
        Ok(())
    }

    /// Whether the canvas has keyboard focus (outlines the selected item).
    #[wasm_bindgen(js_name = setKeyboardFocus)]
    pub fn set_keyboard_focus(&mut self, on: bool) {
        self.keyboard = on;
    }

    /// Move the selected item by (dx, dy) metres. True when it moved.
    pub fn nudge(&mut self, dx: f64, dy: f64) -> bool {
        let it = self.model.selected;
        self.model.nudge(it, dx, dy)
    }

    /// Move the crate's centroid to (x, y) m. True when it moved.
    #[wasm_bindgen(js_name = moveCrate)]
    pub fn move_crate(&mut self, x: f64, y: f64) -> bool {
        self.model.move_to(Item::Crate, v2(x, y))
    }
    #[wasm_bindgen(js_name = moveStart)]
    pub fn move_start(&mut self, x: f64, y: f64) -> bool {
        self.model.move_to(Item::Start, v2(x, y))
    }
    #[wasm_bindgen(js_name = moveGoal)]
    pub fn move_goal(&mut self, x: f64, y: f64) -> bool {
        self.model.move_to(Item::Goal, v2(x, y))
    }

    /// The preset's crate, start and goal again.
    #[wasm_bindgen(js_name = resetRoom)]
    pub fn reset_room(&mut self) {
        self.model.reset_room();
    }

    /// Mute all roles but one: `cobstacle`, `robot`, `obstacle`, or "" for none.
    #[wasm_bindgen(js_name = setFocus)]
    pub fn set_focus(&mut self, role: &str) {
        self.focus = Focus::from_role(role);
    }

    /// A world point (m) in canvas CSS pixels: [x, y].
    #[wasm_bindgen(js_name = worldToScreen)]
    pub fn world_to_screen(&self, x: f64, y: f64) -> Vec<f64> {
        let (a, b) = self.view.to_screen(x, y);
        vec![a, b]
    }

    /// Paint the room and its grown map.
    pub fn paint(&mut self, ctx: &Ctx) -> Result<(), JsError> {
        self.paint_room(ctx)
            .map_err(|e| JsError::new(&format!("{e:?}")))
    }
}

impl Default for Doorway {
    fn default() -> Self {
        Self::new()
    }
}

type R = Result<(), JsValue>;

impl Doorway {
    fn trace(&self, ctx: &Ctx, vs: &[Vec2], close: bool) {
        ctx.begin_path();
        for (k, v) in vs.iter().enumerate() {
            let (x, y) = self.view.to_screen(v.x, v.y);
            if k == 0 {
                ctx.move_to(x, y);
            } else {
                ctx.line_to(x, y);
            }
        }
        if close {
            ctx.close_path();
        }
    }

    fn rect(&self, ctx: &Ctx, x0: f64, y0: f64, x1: f64, y1: f64) {
        let (ax, ay) = self.view.to_screen(x0, y1);
        let (bx, by) = self.view.to_screen(x1, y0);
        ctx.rect(ax, ay, bx - ax, by - ay);
    }

    /// The free lattice's components as tinted cells (start's, goal's, others), under the grown map.
    fn paint_components(&mut self, ctx: &Ctx) -> R {
        let comp = self.model.components();
        let (nx, ny, cell) = (comp.nx, comp.ny, comp.cell);
        if nx == 0 || ny == 0 {
            return Ok(());
        }
        let v = self.model.view();
        let (ls, lg) = (
            v.start_component.unwrap_or(0),
            v.goal_component.unwrap_or(0),
        );
        self.pixels.clear();
        self.pixels.resize(nx * ny, 0);
        for j in 0..ny {
            let row = ny - 1 - j;
            for i in 0..nx {
                let l = comp.labels[j * nx + i];
                self.pixels[row * nx + i] = match l {
                    0 => 0,
                    l if l == ls => TINT_START,
                    l if l == lg => TINT_GOAL,
                    _ => TINT_OTHER,
                };
            }
        }
        let origin = comp.origin;
        let off = self.offscreen.upload(&self.pixels, nx, ny)?;
        // Node (i, j) stands for the cell of side `cell` centred on it; clip to the room.
        let [x0, y0, x1, y1] = self.model.room.bounds;
        ctx.save();
        ctx.begin_path();
        self.rect(ctx, x0, y0, x1, y1);
        ctx.clip();
        let (ax, ay) = self
            .view
            .to_screen(origin.x - 0.5 * cell, origin.y + (ny as f64 - 0.5) * cell);
        let (bx, by) = self
            .view
            .to_screen(origin.x + (nx as f64 - 0.5) * cell, origin.y - 0.5 * cell);
        ctx.set_image_smoothing_enabled(false);
        ctx.draw_image_with_html_canvas_element_and_dw_and_dh(&off, ax, ay, bx - ax, by - ay)?;
        ctx.restore();
        Ok(())
    }

    fn label_box(&self, ctx: &Ctx, text: &str, x: f64, y: f64, ink: &str) -> R {
        self.label_lines(ctx, &[text], x, y, ink)
    }

    /// Lines of text centred on x on a white box, the last baseline at y (kept inside the canvas).
    fn label_lines(&self, ctx: &Ctx, lines: &[&str], x: f64, y: f64, ink: &str) -> R {
        let mut w: f64 = 0.0;
        for t in lines {
            w = w.max(ctx.measure_text(t)?.width());
        }
        let lh = 15.0;
        let n = lines.len() as f64;
        let x = x.clamp(
            w / 2.0 + 4.0,
            (self.view.w - w / 2.0 - 4.0).max(w / 2.0 + 4.0),
        );
        ctx.set_fill_style_str("rgba(255, 255, 255, 0.9)");
        ctx.fill_rect(
            x - w / 2.0 - 4.0,
            y - 12.0 - (n - 1.0) * lh,
            w + 8.0,
            17.0 + (n - 1.0) * lh,
        );
        ctx.set_fill_style_str(ink);
        ctx.set_text_align("center");
        for (k, t) in lines.iter().enumerate() {
            ctx.fill_text(t, x, y - (n - 1.0 - k as f64) * lh)?;
        }
        Ok(())
    }

    fn paint_room(&mut self, ctx: &Ctx) -> R {
        let (w, h, dpr) = (self.view.w, self.view.h, self.dpr);
        ctx.set_transform(dpr, 0.0, 0.0, dpr, 0.0, 0.0)?;
        ctx.set_global_alpha(1.0);
        ctx.set_fill_style_str("#ffffff");
        ctx.fill_rect(0.0, 0.0, w, h);
        let v = self.model.view();
        let r = v.radius;
        let s = self.view.scale();
        let [x0, y0, x1, y1] = self.model.room.bounds;
        // The floor, then the components in tints when free space is in pieces.
        ctx.begin_path();
        self.rect(ctx, x0, y0, x1, y1);
        ctx.set_fill_style_str(FLOOR_CSS);
        ctx.fill();
        if v.free_components >= 2 {
            ctx.set_global_alpha(self.focus.alpha(Focus::CObstacle));
            self.paint_components(ctx)?;
            ctx.set_global_alpha(1.0);
        }
        // The metre grid and its labels.
        ctx.set_stroke_style_str(GRID_CSS);
        ctx.set_line_width(1.0);
        ctx.set_font("11px system-ui, sans-serif");
        ctx.set_fill_style_str("#6b7280");
        let mut gx = x0.ceil();
        while gx <= x1 + 1e-9 {
            let (a, b) = self.view.to_screen(gx, y0);
            let (_, c) = self.view.to_screen(gx, y1);
            ctx.begin_path();
            ctx.move_to(a, b);
            ctx.line_to(a, c);
            ctx.stroke();
            if gx + 1.0 > x1 + 1e-9 {
                ctx.set_text_align("right");
                ctx.fill_text(&format!("{gx} m"), a + 4.0, b + 15.0)?;
            } else {
                ctx.set_text_align("center");
                ctx.fill_text(&format!("{gx}"), a, b + 15.0)?;
            }
            gx += 1.0;
        }
        let mut gy = y0.ceil();
        while gy <= y1 + 1e-9 {
            let (a, b) = self.view.to_screen(x0, gy);
            let (c, _) = self.view.to_screen(x1, gy);
            ctx.begin_path();
            ctx.move_to(a, b);
            ctx.line_to(c, b);
            ctx.stroke();
            ctx.set_text_align("right");
            ctx.fill_text(&format!("{gy}"), a - 6.0, b + 4.0)?;
            gy += 1.0;
        }
        // The grown map: the room's boundary pushed in by r, each wall a capsule 2r wide, the crate's chord polygon.
        ctx.set_global_alpha(self.focus.alpha(Focus::CObstacle));
        if r > 0.0 {
            ctx.save();
            ctx.begin_path();
            self.rect(ctx, x0, y0, x1, y1);
            ctx.clip();
            ctx.set_fill_style_str(GROWN_CSS);
            ctx.begin_path();
            self.rect(ctx, x0, y0, x1, y1);
            self.rect(
                ctx,
                x0 + r,
                y0 + r,
                (x1 - r).max(x0 + r),
                (y1 - r).max(y0 + r),
            );
            ctx.fill_with_canvas_winding_rule(web_sys::CanvasWindingRule::Evenodd);
            ctx.set_stroke_style_str(GROWN_CSS);
            ctx.set_line_cap("round");
            ctx.set_line_width(2.0 * r * s);
            for &(a, b) in &self.model.room.walls {
                self.trace(ctx, &[a, b], false);
                ctx.stroke();
            }
            ctx.set_line_cap("butt");
            self.trace(ctx, self.model.chords(), true);
            ctx.set_fill_style_str(GROWN_CSS);
            ctx.fill();
            ctx.set_stroke_style_str(AMBER_INK_CSS);
            ctx.set_line_width(1.0);
            ctx.stroke();
        }
        if r > 0.0 {
            ctx.restore();
        }
        // The workspace: the room's sides, the walls and the crate, in slate.
        ctx.set_global_alpha(self.focus.alpha(Focus::Obstacle));
        ctx.set_stroke_style_str(SLATE_CSS);
        ctx.set_line_width(3.0);
        ctx.set_line_cap("butt");
        ctx.begin_path();
        self.rect(ctx, x0, y0, x1, y1);
        ctx.stroke();
        ctx.set_line_width(3.0);
        for &(a, b) in &self.model.room.walls {
            self.trace(ctx, &[a, b], false);
            ctx.stroke();
        }
        let crate_hot =
            self.model.hovered == Some(Item::Crate) || self.model.dragging() == Some(Item::Crate);
        self.trace(ctx, self.model.room.crate_.vertices(), true);
        ctx.set_fill_style_str(if crate_hot { SLATE_HOT_CSS } else { SLATE_CSS });
        ctx.fill();
        if self.keyboard && self.model.selected == Item::Crate {
            ctx.set_stroke_style_str(ROBOT_CSS);
            ctx.set_line_width(2.5);
            ctx.stroke();
        }
        // The closed form beside the crate.
        ctx.set_global_alpha(1.0);
        ctx.set_font("12px system-ui, sans-serif");
        let top = v
            .crate_vertices
            .iter()
            .fold(f64::NEG_INFINITY, |m, q| m.max(q[1]));
        let (cx, ty) = self.view.to_screen(v.crate_centre[0], top + r);
        let terms = format!(
            "{:.2} + {}·{:.2} + π·{}²",
            v.crate_area,
            trim(r),
            v.crate_perimeter,
            trim(r)
        );
        let total = format!("= {:.4} m²", v.crate_cobstacle_area);
        // Above the grown crate, or below it when there is no room above.
        let ty = if ty - 8.0 < 30.0 {
            self.view
                .to_screen(
                    0.0,
                    v.crate_vertices
                        .iter()
                        .fold(f64::INFINITY, |m, q| m.min(q[1]))
                        - r,
                )
                .1
                + 33.0
        } else {
            ty - 8.0
        };
        self.label_lines(ctx, &[&terms, &total], cx, ty, AMBER_INK_CSS)?;
        // The path.
        ctx.set_global_alpha(self.focus.alpha(Focus::Robot));
        if v.path.len() >= 2 {
            let pts: Vec<Vec2> = v.path.iter().map(|p| v2(p[0], p[1])).collect();
            ctx.set_stroke_style_str("#ffffff");
            ctx.set_line_width(6.0);
            ctx.set_line_join("round");
            ctx.set_line_cap("round");
            self.trace(ctx, &pts, false);
            ctx.stroke();
            ctx.set_stroke_style_str(PATH_CSS);
            ctx.set_line_width(3.0);
            self.trace(ctx, &pts, false);
            ctx.stroke();
        }
        // The disc at start and goal.
        for (it, p, free) in [
            (Item::Start, v.start, v.start_free),
            (Item::Goal, v.goal, v.goal_free),
        ] {
            let (x, y) = self.view.to_screen(p[0], p[1]);
            let hot = self.model.hovered == Some(it) || self.model.dragging() == Some(it);
            if r > 0.0 {
                ctx.begin_path();
                ctx.arc(x, y, r * s, 0.0, TAU)?;
                ctx.set_fill_style_str(if free {
                    "rgba(37, 99, 235, 0.30)"
                } else {
                    "rgba(185, 28, 28, 0.30)"
                });
                ctx.fill();
                ctx.set_stroke_style_str(if free { ROBOT_CSS } else { "#b91c1c" });
                ctx.set_line_width(if hot { 3.0 } else { 2.0 });
                ctx.stroke();
            }
            ctx.begin_path();
            ctx.arc(x, y, 3.5, 0.0, TAU)?;
            ctx.set_fill_style_str(if free { ROBOT_CSS } else { "#b91c1c" });
            ctx.fill();
            if self.keyboard && self.model.selected == it {
                ctx.begin_path();
                ctx.arc(x, y, r * s + 5.0, 0.0, TAU)?;
                ctx.set_stroke_style_str(INK_CSS);
                ctx.set_line_width(1.5);
                ctx.set_line_dash(&js_sys::Array::of2(&4.0.into(), &3.0.into()))?;
                ctx.stroke();
                ctx.set_line_dash(&js_sys::Array::new())?;
            }
            ctx.set_font(if hot {
                "bold 12px system-ui, sans-serif"
            } else {
                "12px system-ui, sans-serif"
            });
            // The name above the disc, or below it when the path leaves upward (so it does not cover the path).
            let next = match (it, v.path.len()) {
                (_, n) if n < 2 => None,
                (Item::Start, _) => Some(v.path[1]),
                _ => Some(v.path[v.path.len() - 2]),
            };
            let below = next.is_some_and(|q| q[1] > p[1]);
            let ly = if below {
                y + r * s + 16.0
            } else {
                y - r * s - 8.0
            };
            self.label_box(ctx, it.name(), x, ly, INK_CSS)?;
        }
        // The status line above the room: the path's length, or why there is none.
        ctx.set_global_alpha(1.0);
        let (status, ink) = if v.path_exists {
            (
                format!(
                    "Path: {:.3} m, drawn in purple",
                    v.path_length.unwrap_or(0.0)
                ),
                "#5b21b6",
            )
        } else if !v.start_free && !v.goal_free {
            (
                "No path: start and goal are both in collision".to_string(),
                "#7f1d1d",
            )
        } else if !v.start_free {
            ("No path: the start is in collision".to_string(), "#7f1d1d")
        } else if !v.goal_free {
            ("No path: the goal is in collision".to_string(), "#7f1d1d")
        } else {
            (
                format!(
                    "No path: start and goal lie in different components ({})",
                    v.free_components
                ),
                "#7f1d1d",
            )
        };
        ctx.set_font("bold 13px system-ui, sans-serif");
        if ctx.measure_text(&status)?.width() > w - 12.0 {
            ctx.set_font("bold 11px system-ui, sans-serif");
        }
        let (_, gy) = self.view.to_screen(0.0, y1);
        self.label_box(ctx, &status, w / 2.0, gy - 10.0, ink)?;
        Ok(())
    }
}

/// A radius for display: at most three decimals, no trailing zeros.
fn trim(x: f64) -> String {
    let s = format!("{x:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s.is_empty() {
        "0".into()
    } else {
        s.into()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cspace::doorway::{closing_radius, free_area, inflated_area, is_segment_free};

    fn custom(r: f64) -> DoorwayModel {
        let mut m = DoorwayModel::new();
        m.set_custom_radius(r).unwrap();
        m.set_disc(Disc::Custom);
        m
    }

    #[test]
    fn doorway_the_chapter_numbers() {
        let mut m = DoorwayModel::new();
        m.set_disc(Disc::Point);
        let p = m.view();
        assert!((p.free_area - 19.60).abs() < 1e-9, "{}", p.free_area);
        assert_eq!((p.radius, p.free_components, p.path_exists), (0.0, 1, true));
        m.set_disc(Disc::Rusty);
        let r = m.view();
        assert_eq!(r.radius, 0.11);
        assert!(
            (r.crate_cobstacle_area - 0.7240).abs() < 5e-5,
            "{}",
            r.crate_cobstacle_area
        );
        assert!(
            r.crate_chord_area < r.crate_cobstacle_area
                && r.crate_cobstacle_area - r.crate_chord_area < 1e-4
        );
        assert!(
            (r.crate_area + r.crate_strip_area + r.crate_corner_area - r.crate_cobstacle_area)
                .abs()
                < 1e-12
        );
        assert!((r.clearance_per_side - 0.19).abs() < 1e-9 && (r.doorway_left - 0.38).abs() < 1e-9);
        assert_eq!((r.free_components, r.path_exists), (1, true));
        let y = custom(0.35).view();
        assert_eq!(
            (y.free_components, y.path_exists, y.path_length),
            (2, false, None)
        );
        assert!(y.path.is_empty());
        assert_ne!(y.start_component, y.goal_component);
        assert!((y.closing_radius - 0.30).abs() < 1e-6);
        assert!((closing_radius(&m.room, 1e-7) - 0.30).abs() < 1e-6);
    }

    #[test]
    fn doorway_path_below_the_closing_radius_only() {
        for r in [0.0, 0.05, 0.11, 0.2, 0.25, 0.29] {
            let m = custom(r);
            let v = m.view();
            assert!(v.path_exists && v.path.len() >= 2, "a path at r = {r}");
            let pts = &m.path().unwrap().points;
            assert_eq!((pts[0], *pts.last().unwrap()), (m.room.start, m.room.goal));
            for w in pts.windows(2) {
                assert!(
                    is_segment_free(&m.room, r, w[0], w[1]),
                    "the path keeps > {r} from everything"
                );
            }
            assert!(v.path_length.unwrap() >= norm(m.room.goal - m.room.start) - 1e-12);
        }
        for r in [0.31, 0.35, 0.5] {
            let v = custom(r).view();
            assert!(
                !v.path_exists && v.path.is_empty() && v.path_length.is_none(),
                "no path at r = {r}"
            );
            assert!(
                v.free_components >= 2,
                "r = {r}: {} components",
                v.free_components
            );
        }
    }

    #[test]
    fn doorway_crate_drag_matches_the_core() {
        let mut m = DoorwayModel::new();
        let before = m.view();
        let c = m.room.crate_centre();
        let grip = c + v2(0.1, 0.05);
        assert_eq!(m.pointer_down(grip, 0.05), Some(Item::Crate));
        // Across the room and onto the dividing wall: the grown crate and the wall's capsule overlap.
        assert!(m.pointer_move(v2(3.1, 1.25), 0.05));
        assert!(m.pointer_move(v2(1.1, 2.65), 0.05));
        m.release();
        let v = m.view();
        assert!((v.crate_centre[0] - 1.0).abs() < 1e-9 && (v.crate_centre[1] - 2.6).abs() < 1e-9);
        let moved = Room::preset().with_crate_at(v2(v.crate_centre[0], v.crate_centre[1]));
        assert_eq!(m.room, moved);
        assert_eq!(v.free_area, free_area(&moved, RUSTY_RADIUS));
        assert_eq!(*m.core(), doorway::readout(&moved, RUSTY_RADIUS));
        assert!(
            v.free_area > before.free_area + 0.05,
            "{} vs {}",
            v.free_area,
            before.free_area
        );
        // The crate's own C-obstacle does not depend on where it is.
        assert!(
            (v.crate_cobstacle_area - inflated_area(&moved.crate_, RUSTY_RADIUS)).abs() < 1e-12
        );
        assert!(v.path_exists);
        // Dragging the start onto the crate leaves no path.
        assert_eq!(m.pointer_down(v2(1.0, 1.0), 0.05), Some(Item::Start));
        assert!(m.pointer_move(v2(1.0, 2.7), 0.05));
        m.release();
        let v = m.view();
        assert!(!v.start_free && !v.path_exists && v.path.is_empty());
        assert!(
            !m.pointer_move(v2(0.5, 0.5), 0.05),
            "released: hovering over nothing changes nothing"
        );
    }

    #[test]
    fn doorway_bad_values_keep_the_state() {
        let mut m = custom(0.2);
        let before = m.view();
        for r in [f64::NAN, -0.01, 0.51, f64::INFINITY] {
            let e = m.set_custom_radius(r).unwrap_err();
            assert!(e.contains("from 0 to 0.5"), "{e}");
        }
        let e = Disc::parse("huge").unwrap_err();
        assert!(
            e.contains("point") && e.contains("rusty") && e.contains("custom"),
            "{e}"
        );
        assert_eq!(Disc::parse(" Rusty "), Ok(Disc::Rusty));
        assert!(!m.move_to(Item::Crate, v2(f64::NAN, 1.0)));
        assert_eq!(m.view(), before);
        // Positions are clamped to the room.
        assert!(m.move_to(Item::Goal, v2(9.0, -3.0)));
        assert_eq!(m.view().goal, [4.0, 0.0]);
        assert!(!m.view().goal_free);
    }

    #[test]
    fn doorway_keys_and_hit_tests() {
        let mut m = DoorwayModel::new();
        assert_eq!(m.item_at(v2(1.05, 1.0), 0.05), Some(Item::Start));
        assert_eq!(m.item_at(v2(3.0, 3.95), 0.05), Some(Item::Goal));
        assert_eq!(m.item_at(v2(2.0, 3.7), 0.05), Some(Item::Crate));
        assert_eq!(m.item_at(v2(0.5, 4.5), 0.05), None);
        assert!(m.nudge(Item::Goal, -0.1, 0.0));
        assert_eq!(m.view().goal, [2.9, 4.0]);
        // The crate stays inside the room.
        assert!(m.move_to(Item::Crate, v2(-1.0, 9.0)));
        let c = m.view().crate_centre;
        assert!(
            (c[0] - 0.4).abs() < 1e-12 && (c[1] - 4.75).abs() < 1e-12,
            "{c:?}"
        );
        assert_eq!(
            m.room.crate_,
            Room::preset().with_crate_at(v2(c[0], c[1])).crate_
        );
        m.reset_room();
        assert_eq!(m.room, Room::preset());
        assert_eq!(trim(0.11), "0.11");
        assert_eq!(trim(0.0), "0");
        assert_eq!(trim(0.305), "0.305");
    }
}
