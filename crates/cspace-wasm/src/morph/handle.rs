//! The Morph's `#[wasm_bindgen]` handle: the model, the two screen maps and the look. It forwards pointer and key
//! events in CSS pixels to the model and paints through [`super::paint`]; the shared methods come from
//! [`crate::export_widget!`]. Canvas 0 is the workspace, canvas 1 the chart, canvas 2 the glued torus.
use cspace::math::{deg, deg_clean};
use cspace::v2;
use wasm_bindgen::prelude::*;

use super::certify::{POCKET_DEPTH, STEP_BUDGET};
use super::model::{ChartItem, End, Grab, MorphModel};
use super::paint;
use super::readout::{MorphReadout, TorusReadout};
use crate::draw::cells::Cells;
use crate::draw::glued::GluedView;
use crate::draw::{ArmViews, Key, Surface};
use crate::editor::BlockEditor;
use crate::property::{self, nums, prop, Num, Prop, PropInfo};
use crate::registry::Entry;
use crate::widget::{
    arg, arrow, cycle, help, near_px, size, unknown, KeyHelp, Look, Widget, ARROWS,
};
use crate::{input, js_err};
use serde::Serialize;

/// The third panel: the raster glued into the torus (§3.2.2), its camera and roll, and whether a WebGL2 layer
/// under the canvas draws the surface (the canvas then paints only what lies on it).
#[derive(Debug, Clone, Default)]
pub struct TorusPanel {
    pub shown: bool,
    pub gl: bool,
    pub view: GluedView,
}

impl TorusPanel {
    /// What the readout says of the panel.
    fn readout(&self) -> TorusReadout {
        let v = &self.view;
        let mesh = if self.gl { v.gl_mesh() } else { v.mesh() };
        TorusReadout {
            shown: self.shown,
            renderer: if self.gl { "webgl2" } else { "canvas2d" },
            roll: v.roll,
            stage: cspace::glued::stage(v.roll),
            rolling: v.rolling_to.is_some(),
            yaw_deg: v.yaw,
            pitch_deg: v.pitch,
            triangles: 2 * mesh.m1 * mesh.m2,
        }
    }
}

/// The C-Space Morph handle: the model, and what lives in pixels (the screen maps, the glued torus's camera and
/// projection, a turn under way).
#[wasm_bindgen]
pub struct Morph {
    model: MorphModel,
    v: ArmViews,
    torus: TorusPanel,
    /// A drag turning the torus: the last pointer position, CSS pixels.
    turning: Option<(f64, f64)>,
    look: Look,
    cells: Cells,
    /// The texels last sent to a WebGL2 layer (so an unchanged raster is not sent again).
    sent: Vec<u32>,
}

/// Canvas 0 is the workspace, 1 the chart, 2 the glued torus.
const WORKSPACE: usize = 0;
const CHART: usize = 1;
const TORUS: usize = 2;

/// Degrees the torus turns per CSS pixel of a drag.
const TURN_PER_PX: f64 = 0.5;

/// The Morph's properties, in the order an element applies them. A removed `resolution` or `thickness` goes back
/// to what the preset or scene wrote.
pub const PROPS: &[Prop<Morph>] = &[
    prop("preset", Some("lab"), |w, v| {
        let jobs = w.model.jobs.carried();
        w.model = MorphModel::from_preset(v.unwrap_or_default())?;
        w.model.jobs = jobs;
        w.torus.shown = w.model.torus_by_default();
        Ok(())
    }),
    prop("scene", None, |w, v| {
        v.map_or(Ok(()), |json| w.model.set_scene_json(json))
    }),
    prop("resolution", None, |w, v| match v {
        Some(t) => property::with_number(t, |x| w.model.set_resolution(x)),
        None => w.model.set_resolution(w.model.written.0),
    }),
    prop("thickness", None, |w, v| match v {
        Some(t) => property::with_number(t, |x| w.model.set_thickness(x)),
        None => w.model.set_thickness(w.model.written.1),
    }),
    prop("q", Some("[90, -60]"), |w, v| {
        w.set_q_text(v.unwrap_or_default())
    }),
    prop("centres", None, |w, v| {
        v.map_or(Ok(()), |t| w.model.set_centres(t))
    }),
    prop("torus", None, Morph::set_torus_text),
    prop("view", None, |w, v| {
        v.map_or(Ok(()), |t| w.set_view_text(t))
    }),
    prop("certify", Some("off"), |w, v| {
        let on = match v.unwrap_or("off") {
            "off" | "false" => false,
            "" | "on" | "true" => true,
            t => {
                return Err(format!(
                    "certify \"{t}\" is not accepted; use on to decide whole cells (certified free, mixed, certified occupied), off for the sampled raster"
                ))
            }
        };
        w.model.set_certify(on);
        Ok(())
    }),
    prop("refine", Some("0"), |w, v| {
        property::with_number(v.unwrap_or("0"), |d| w.model.certify.set_depth(d))
    }),
    prop("planner", Some("off"), |w, v| {
        w.model.set_planner(v.unwrap_or("off"))
    }),
    prop("plan-step", Some("end"), |w, v| match v.unwrap_or("end") {
        "end" => {
            w.model.plan.step = usize::MAX;
            Ok(())
        }
        t => {
            property::with_number(t, |x| {
                if x.is_finite() && x >= 0.0 && x.fract() == 0.0 && x <= 1e7 {
                    w.model.plan.step = x as usize;
                    Ok(())
                } else {
                    Err(format!("plan-step {x} is not accepted; give a whole number of steps from 0, or end"))
                }
            })
        }
    }),
];
/// The actions `act` runs.
pub const ACTIONS: &[&str] = &[
    "toggle-elbow",
    "play",
    "play-path",
    "step",
    "pick",
    "move-obstacle",
    "roll",
    "set-roll",
    "turn",
    "torus-renderer",
    "refine",
    "refine-pocket",
    "plan-step",
    "plan-end",
    "plan-play",
];

impl Morph {
    fn wrap(model: MorphModel) -> Morph {
        let half = Self::half(&model);
        let torus = TorusPanel {
            shown: model.torus_by_default(),
            ..TorusPanel::default()
        };
        Morph {
            model,
            v: ArmViews::new(half),
            torus,
            turning: None,
            look: Look::new(3),
            cells: Cells::default(),
            sent: Vec::new(),
        }
    }
    /// The workspace shows the model's window about the base.
    fn half(m: &MorphModel) -> f64 {
        m.window()
    }
    /// The readout: the model's numbers and the torus panel's.
    pub fn numbers(&self) -> MorphReadout {
        self.model.readout_with(self.torus.readout())
    }
    /// The glued torus's camera and projection (native tests use it).
    pub fn torus_view(&self) -> &GluedView {
        &self.torus.view
    }
    /// The model (native tests and the bench use it).
    pub fn model(&self) -> &MorphModel {
        &self.model
    }
    /// A few pixels, in metres.
    fn slack(&self) -> f64 {
        6.0 / self.v.ws.scale()
    }
    /// Another model (or scene) in the same canvases and look.
    fn refit(&mut self) {
        self.v.refit(Self::half(&self.model));
    }
    /// Set q from a chart point (degrees), snapped to the nearest cell centre.
    fn chart_q(&mut self, a: f64, b: f64) {
        let q = self.model.snap(a.to_radians(), b.to_radians());
        self.model.set_q(q);
    }
    /// The end of the query drawn within a few pixels of the chart point (x, y), if any.
    fn end_at(&self, x: f64, y: f64) -> Option<End> {
        [End::Start, End::Goal].into_iter().find(|&e| {
            self.model.end(e).is_some_and(|q| {
                let q = self.model.snap(q.th1(), q.th2());
                near_px(
                    (x, y),
                    self.v
                        .chart
                        .to_screen(deg_clean(q.th1()), deg_clean(q.th2())),
                    10.0,
                )
            })
        })
    }
    /// Move what the chart's arrow keys move by (d1, d2) degrees.
    fn nudge_chart(&mut self, d1: f64, d2: f64) -> bool {
        let m = &mut self.model;
        match m.chart_pick {
            ChartItem::Q => {
                let q = m.q;
                self.chart_q(deg(q.th1()) + d1, deg(q.th2()) + d2);
                true
            }
            ChartItem::End(e) => match m.end(e) {
                Some(q) => m.set_end(
                    e,
                    cspace::T2::new(q.th1() + d1.to_radians(), q.th2() + d2.to_radians()),
                ),
                None => false,
            },
        }
    }
    /// `n` / `N` on the chart: q, the start, the goal (the ends only when the scene has a query).
    fn cycle_chart_pick(&mut self, key: &str) -> bool {
        let items: &[ChartItem] = if self.model.scene.query.is_some() {
            &[
                ChartItem::Q,
                ChartItem::End(End::Start),
                ChartItem::End(End::Goal),
            ]
        } else {
            &[ChartItem::Q]
        };
        let k = items
            .iter()
            .position(|&i| i == self.model.chart_pick)
            .unwrap_or(0);
        cycle(key, k, items.len())
            .map(|n| self.model.chart_pick = items[n])
            .is_some()
    }
    /// The `q` property: [θ1, θ2] in degrees.
    fn set_q_text(&mut self, text: &str) -> Result<(), String> {
        let [a, b] = input::pair(text).ok_or_else(|| {
            format!("q \"{text}\" is not accepted; give [θ1, θ2] in degrees, such as [90, 57]")
        })?;
        self.chart_q(a, b);
        Ok(())
    }
    /// The `torus` property: "on" (or empty) shows the panel, "off" hides it; no value, the preset's default.
    fn set_torus_text(&mut self, v: Option<&str>) -> Result<(), String> {
        self.torus.shown = match v {
            None => self.model.torus_by_default(),
            Some("" | "on" | "true") => true,
            Some("off" | "false") => false,
            Some(t) => {
                return Err(format!(
                    "torus \"{t}\" is not accepted; use on (or no value) to show the glued torus, off to hide it"
                ))
            }
        };
        Ok(())
    }
    /// The `view` property: the glued torus's camera and roll, `{"yaw": degrees, "pitch": −89…89, "roll": 0…2}`
    /// (any of the three; roll 0 is the square, 1 the cylinder, 2 the torus). All or nothing.
    fn set_view_text(&mut self, text: &str) -> Result<(), String> {
        let bad = || {
            format!(
                "view \"{text}\" is not accepted; give {{\"yaw\": degrees, \"pitch\": −89 to 89 degrees, \"roll\": 0 (the square) to 2 (the torus)}}"
            )
        };
        let v: serde_json::Value = serde_json::from_str(text).map_err(|_| bad())?;
        let obj = v.as_object().filter(|o| !o.is_empty()).ok_or_else(bad)?;
        let view = &self.torus.view;
        let (mut yaw, mut pitch, mut roll) =
            (view.yaw, view.pitch, view.rolling_to.unwrap_or(view.roll));
        for (key, x) in obj {
            let x = x.as_f64().filter(|x| x.is_finite()).ok_or_else(bad)?;
            match key.as_str() {
                "yaw" if x.abs() <= 1e6 => yaw = x,
                "pitch" if (-89.0..=89.0).contains(&x) => pitch = x,
                "roll" if (0.0..=2.0).contains(&x) => roll = x,
                _ => return Err(bad()),
            }
        }
        let view = &mut self.torus.view;
        view.set_camera(yaw, pitch);
        view.set_roll(roll);
        Ok(())
    }
    /// The chart point in front at (x, y) on the torus canvas, in degrees.
    fn torus_deg(&self, x: f64, y: f64) -> Option<(f64, f64)> {
        let (u, v) = self.torus.view.pick(x, y)?;
        Some((u * 360.0 - 180.0, v * 360.0 - 180.0))
    }
}

impl Widget for Morph {
    fn resize(&mut self, sizes: &[(f64, f64)]) {
        let ws = size(sizes, 0, (300.0, 300.0));
        self.v
            .resize(ws, size(sizes, 1, ws), Self::half(&self.model));
        let (w, h) = size(sizes, TORUS, ws);
        self.torus.view.resize(w, h);
    }
    fn paint(&mut self, k: usize, s: &mut dyn Surface, look: &Look) {
        match k {
            WORKSPACE => paint::workspace(&self.model, &mut look.pen(s, self.v.ws)),
            TORUS if !self.torus.shown => {
                look.pen_clear(s, crate::draw::View::new(1.0, 1.0, 0.0, 0.0, 1.0));
            }
            TORUS => {
                let (w, h) = self.torus.view.size();
                let view = crate::draw::View::new(w, h, 0.0, 0.0, 1.0);
                let surface = !self.torus.gl || look.svg;
                let mut pen = if surface {
                    look.pen(s, view)
                } else {
                    look.pen_clear(s, view)
                };
                // In an SVG figure every quad is text: the coarser mesh keeps the panel under 100 KB.
                let coarse = look.svg.then(|| self.torus.view.coarse());
                let view = coarse.as_ref().unwrap_or(&self.torus.view);
                paint::torus(&self.model, view, &mut pen, &mut self.cells, surface)
            }
            _ => {
                let mut pen = look.pen(s, self.v.chart.canvas());
                paint::chart(&self.model, &self.v.chart, &mut pen, &mut self.cells)
            }
        }
    }
    fn hit(&self, k: usize, x: f64, y: f64) -> bool {
        let m = &self.model;
        if k == WORKSPACE {
            let (p, slack) = (self.v.ws.world(x, y), self.slack());
            let tip = m.scene.arm.tip(&m.q.angles());
            return (p - tip).norm() <= 2.0 * slack || m.obstacle_at(p, slack).is_some();
        }
        if k == TORUS {
            return self.torus_deg(x, y).is_some();
        }
        let q = (deg_clean(m.q.th1()), deg_clean(m.q.th2()));
        near_px((x, y), self.v.chart.to_screen(q.0, q.1), 14.0) || self.end_at(x, y).is_some()
    }
    fn pointer_down(&mut self, k: usize, x: f64, y: f64) -> &'static str {
        if k == WORKSPACE {
            let (p, slack) = (self.v.ws.world(x, y), self.slack());
            return match self.model.workspace_down(p, slack) {
                Grab::Tip => "tip",
                Grab::Obstacle(..) => "obstacle",
                _ => "none",
            };
        }
        if k == TORUS {
            // A drag turns the torus; a tap (or a click) ghosts the arm at the point, as hovering does.
            self.model.hover_chart(self.torus_deg(x, y));
            self.turning = Some((x, y));
            return "turn";
        }
        if let Some(e) = self.end_at(x, y) {
            self.model.interrupt_play();
            self.model.grab = Grab::End(e);
            self.model.chart_pick = ChartItem::End(e);
            return if e == End::Start { "start" } else { "goal" };
        }
        let Some((a, b)) = self.v.chart.to_deg(x, y) else {
            return "none";
        };
        self.model.interrupt_play();
        self.chart_q(a, b);
        self.model.grab = Grab::Chart;
        self.model.hover_chart(Some((a, b)));
        "configuration"
    }
    fn pointer_move(&mut self, k: usize, x: f64, y: f64) -> Result<bool, String> {
        if k == WORKSPACE {
            let (p, slack) = (self.v.ws.world(x, y), self.slack());
            return Ok(self.model.workspace_move(p, slack));
        }
        if k == TORUS {
            if let Some((x0, y0)) = self.turning.replace((x, y)) {
                self.model.hover = None;
                return Ok(self
                    .torus
                    .view
                    .turn((x - x0) * TURN_PER_PX, (y - y0) * TURN_PER_PX));
            }
            self.turning = None;
            self.model.hover_chart(self.torus_deg(x, y));
            return Ok(true);
        }
        let d = self.v.chart.to_deg(x, y);
        match (self.model.grab, d) {
            (Grab::Chart, Some((a, b))) => self.chart_q(a, b),
            (Grab::End(e), Some((a, b))) => {
                self.model.set_end(e, cspace::T2::from_deg(a, b));
            }
            _ => {}
        }
        self.model.hover_chart(d);
        Ok(true)
    }
    fn pointer_leave(&mut self, k: usize) -> bool {
        if k == WORKSPACE {
            self.model.hovered_obstacle.take().is_some()
        } else if k == TORUS && self.turning.is_some() {
            false
        } else {
            self.model.hover.take().is_some()
        }
    }
    fn release(&mut self) -> bool {
        self.turning = None;
        self.model.release();
        true
    }
    fn key(&mut self, k: usize, key: &str, shift: bool) -> Result<bool, String> {
        let picks = self.model.scene.obstacles.len();
        match (k, arrow(key)) {
            (WORKSPACE, Some((dx, dy))) => {
                let s = if shift { 0.1 } else { 0.02 };
                Ok(self.model.nudge_obstacle(self.model.pick, dx * s, dy * s))
            }
            (WORKSPACE, None) => Ok(cycle(key, self.model.pick, picks)
                .map(|p| self.model.pick = p)
                .is_some()),
            (TORUS, Some((dx, dy))) => {
                let s = if shift { 45.0 } else { 10.0 };
                Ok(self.torus.view.turn(dx * s, dy * s))
            }
            (TORUS, None) => Ok(false),
            (_, Some((dx, dy))) => {
                let step = if shift { 10.0 } else { 1.0 } * 360.0 / self.model.grid().n1 as f64;
                self.model.interrupt_play();
                Ok(self.nudge_chart(dx * step, dy * step))
            }
            _ => Ok(self.cycle_chart_pick(key)),
        }
    }
    fn set_keyboard_focus(&mut self, k: usize, on: bool) -> bool {
        self.model.keyboard = on && k == WORKSPACE;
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
            "toggle-elbow" => m.toggle_elbow(),
            "play" => m.set_playing(arg(name, args, 0)? != 0.0),
            "play-path" => return Ok(m.set_playing_path(arg(name, args, 0)? != 0.0)),
            "step" => {
                let dt = arg(name, args, 0)?;
                let played = m.step_play(dt) | step_plan(m, dt);
                return Ok(self.torus.view.step(dt) || played);
            }
            "roll" => {
                // Roll to the other end, or stop a roll under way where it is.
                if self.torus.view.rolling_to.take().is_none() {
                    self.torus.view.start_roll();
                }
            }
            "set-roll" => return Ok(self.torus.view.set_roll(arg(name, args, 0)?)),
            "turn" => {
                return Ok(self
                    .torus
                    .view
                    .turn(arg(name, args, 0)?, arg(name, args, 1)?))
            }
            "torus-renderer" => self.torus.gl = arg(name, args, 0)? != 0.0,
            // One budget of the Certify control's deferred work; true when a new certificate holds.
            "plan-step" => return Ok(m.plan.step_by(Some(arg(name, args, 0)? as i64))),
            "plan-end" => return Ok(m.plan.step_by(None)),
            "plan-play" => {
                let on = arg(name, args, 0)? != 0.0;
                if on && m.plan.shown() == m.plan.current().map_or(0, |r| r.steps()) {
                    m.plan.step = 0;
                }
                m.plan.playing = on && m.plan.current().is_some();
            }
            "refine" if m.playing() => return Ok(false),
            // The edge-test comparison is one long pass: it waits for the drag's end, not for a frame between moves.
            "refine" if m.misses_pending() && !matches!(m.grab, Grab::Obstacle(..)) => {
                return Ok(m.refine_misses())
            }
            "refine" => return Ok(m.certify.step(&m.scene, STEP_BUDGET)),
            // "Refine the pocket": certify, refined to 0.125° cells on a 1° raster.
            "refine-pocket" => {
                m.set_certify(true);
                m.certify.set_depth(POCKET_DEPTH as f64)?;
            }
            "pick" => {
                let k = arg(name, args, 0)?.max(0.0) as usize;
                m.pick = if k < m.scene.obstacles.len() {
                    k
                } else {
                    m.pick
                };
            }
            "move-obstacle" => {
                let k = arg(name, args, 0)?.max(0.0) as usize;
                return Ok(m.move_obstacle_to(k, v2(arg(name, args, 1)?, arg(name, args, 2)?)));
            }
            _ => return Err(unknown("action", name, ACTIONS)),
        }
        Ok(true)
    }
    fn to_screen(&self, k: usize, x: f64, y: f64) -> (f64, f64) {
        if k == TORUS {
            let (px, py, _) = self
                .torus
                .view
                .project_angles(x.to_radians(), y.to_radians());
            return (px, py);
        }
        self.v.to_screen(k, x, y)
    }
    fn set_offload(&mut self, on: bool) {
        self.model.jobs.offload = on;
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
    fn legend(&self) -> Vec<Key> {
        paint::legend(&self.model, self.torus.shown)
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
                CHART,
                ARROWS,
                "move q, or the start or goal, one cell (Shift: ten cells)",
            ),
            help(
                CHART,
                &["n", "N"],
                "choose what the arrow keys move: q, the start, the goal",
            ),
            help(TORUS, ARROWS, "turn the torus 10° (Shift: 45°)"),
        ]
    }
    fn state(&self) -> String {
        // The camera to a hundredth of a degree: the same text after a permalink's round trip.
        let hundredth = |x: f64| Num(libm::round(x * 100.0) / 100.0 + 0.0);
        let view = &self.torus.view;
        // Yaw lives in [−180, 180): one that rounds up to 180 is written as −180, as it reads back.
        let yaw = match hundredth(view.yaw) {
            Num(y) if y >= 180.0 => Num(y - 360.0),
            y => y,
        };
        property::json(&MorphState {
            scene: property::raw(&self.model.scene.to_json()),
            q: nums([self.model.q.th1(), self.model.q.th2()].map(deg_clean)),
            view: ViewState {
                yaw,
                pitch: hundredth(view.pitch),
                roll: hundredth(view.rolling_to.unwrap_or(view.roll)),
            },
            certify: if self.model.certify.on { "on" } else { "off" },
            refine: self.model.certify.depth,
            planner: self.model.plan.name(),
            plan_step: match self.model.plan.step {
                usize::MAX => serde_json::json!("end"),
                k => serde_json::json!(k),
            },
        })
    }
}

/// What a Morph permalink carries.
#[derive(Serialize)]
struct MorphState {
    scene: serde_json::Value,
    q: [Num; 2],
    view: ViewState,
    certify: &'static str,
    refine: u32,
    planner: &'static str,
    #[serde(rename = "plan-step")]
    plan_step: serde_json::Value,
}

/// A playing planner run advances so that the whole run takes about three seconds; it stops at the end.
fn step_plan(m: &mut MorphModel, dt: f64) -> bool {
    if !m.plan.playing || !dt.is_finite() {
        return false;
    }
    let total = m.plan.current().map_or(0, |r| r.steps()) as f64;
    let d = (total * dt.clamp(0.0, 0.25) / 3.0).ceil().max(1.0) as i64;
    let moved = m.plan.step_by(Some(d));
    if m.plan.shown() as f64 >= total {
        m.plan.playing = false;
    }
    moved
}

/// The glued torus's camera, in degrees (roll: 0 the square, 2 the torus).
#[derive(Serialize)]
struct ViewState {
    yaw: Num,
    pitch: Num,
    roll: Num,
}

crate::export_widget!(Morph, Morph::numbers);

/// The Morph in the registry of widgets.
pub const ENTRY: Entry = Entry {
    tag: "cspace-morph",
    name: "morph",
    preset: "lab",
    presets: &cspace::presets::SCENE_PRESETS,
    figure_canvases: 2,
    open: |p| Ok(Box::new(Morph::wrap(MorphModel::from_preset(p)?))),
};

#[wasm_bindgen]
impl Morph {
    /// The glued torus's mesh for a WebGL2 layer: 8 floats a vertex (position, unit normal, texture s = θ2's and
    /// t = θ1's chart coordinate), at the current roll.
    #[wasm_bindgen(js_name = torusVertices)]
    pub fn torus_vertices(&self) -> Vec<f32> {
        let mesh = self.torus.view.gl_mesh();
        let mut out = Vec::with_capacity(8 * mesh.positions.len());
        for a in 0..=mesh.m1 {
            for b in 0..=mesh.m2 {
                let k = mesh.index(a, b);
                let (u, v) = mesh.uv(a, b);
                out.extend(
                    mesh.positions[k]
                        .iter()
                        .chain(&mesh.normals[k])
                        .map(|&x| x as f32),
                );
                out.extend([v as f32, u as f32]);
            }
        }
        out
    }
    /// The mesh's triangles (vertex indices, three a triangle).
    #[wasm_bindgen(js_name = torusIndices)]
    pub fn torus_indices(&self) -> Vec<u32> {
        self.torus.view.gl_mesh().triangles()
    }
    /// The world-to-clip matrix (column-major 4 × 4) and the camera's rotation (3 × 3), 25 floats.
    #[wasm_bindgen(js_name = torusMatrices)]
    pub fn torus_matrices(&self) -> Vec<f32> {
        self.torus.view.gl_matrices().to_vec()
    }
    /// The raster's colours as last painted on the chart, RGBA bytes, n1 rows (θ1) of n2 pixels (θ2): the texture.
    /// Empty when they are the ones last sent, unless `always` (a turn or a roll repaints without new texels).
    #[wasm_bindgen(js_name = torusTexture)]
    pub fn torus_texture(&mut self, always: bool) -> Vec<u8> {
        let px = self.cells.pixels();
        if !always && px == self.sent.as_slice() {
            return Vec::new();
        }
        self.sent.clear();
        self.sent.extend_from_slice(px);
        bytemuck::cast_slice(px).to_vec()
    }
    /// A Morph on a scene preset (`micro`, `workbench`, `lab`).
    #[wasm_bindgen(constructor)]
    pub fn new(preset: &str) -> Result<Morph, JsError> {
        MorphModel::from_preset(preset)
            .map(Morph::wrap)
            .map_err(js_err)
    }
}
