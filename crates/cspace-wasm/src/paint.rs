//! The Morph's `#[wasm_bindgen]` handle: it forwards pointer and key events (in CSS pixels) to [`MorphModel`] and
//! paints both canvases through web-sys. The element in `web/` holds one and calls `free()` when removed.
use cspace::math::{deg, PI, TAU};
use cspace::{v2, Vec2};
use wasm_bindgen::prelude::*;
use web_sys::CanvasRenderingContext2d as Ctx;

use crate::canvas::Focus;
use crate::colors::*;
use crate::js_err;
use crate::morph::{Grab, MorphModel};
use crate::view::{Chart, View};

/// The C-Space Morph handle.
#[wasm_bindgen]
pub struct Morph {
    model: MorphModel,
    ws: View,
    chart: Chart,
    dpr: f64,
    focus: Focus,
    pixels: Vec<u32>,
    offscreen: crate::canvas::Offscreen,
}

impl Morph {
    fn wrap(model: MorphModel) -> Morph {
        let mut m = Morph {
            model,
            ws: View::new(300.0, 300.0, 0.0, 0.0, 2.2),
            chart: Chart::new(300.0, 300.0),
            dpr: 1.0,
            focus: Focus::All,
            pixels: Vec::new(),
            offscreen: Default::default(),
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
    fn slack(&self) -> f64 {
        6.0 / self.ws.scale()
    }
}

#[wasm_bindgen]
impl Morph {
    /// A Morph on a scene preset (`micro`, `workbench`, `lab`).
    #[wasm_bindgen(constructor)]
    pub fn new(preset: &str) -> Result<Morph, JsError> {
        MorphModel::from_preset(preset)
            .map(Morph::wrap)
            .map_err(js_err)
    }

    /// A Morph on an author's scene (JSON in the scene format).
    #[wasm_bindgen(js_name = fromScene)]
    pub fn from_scene(json: &str) -> Result<Morph, JsError> {
        cspace::Scene::from_json(json)
            .map(|s| Morph::wrap(MorphModel::new(s)))
            .map_err(js_err)
    }

    /// Replace the scene; on error the previous scene stays.
    #[wasm_bindgen(js_name = setScene)]
    pub fn set_scene(&mut self, json: &str) -> Result<(), JsError> {
        self.model.set_scene_json(json).map_err(js_err)?;
        let (w, h) = (self.ws.w, self.ws.h);
        self.fit_view(w, h);
        Ok(())
    }

    /// The current scene as JSON (obstacles as polygons).
    #[wasm_bindgen(js_name = sceneJson)]
    pub fn scene_json(&self) -> String {
        self.model.scene.to_json()
    }

    #[wasm_bindgen(js_name = setResolution)]
    pub fn set_resolution(&mut self, degrees: f64) -> Result<(), JsError> {
        self.model.set_resolution(degrees).map_err(js_err)
    }

    #[wasm_bindgen(js_name = setThickness)]
    pub fn set_thickness(&mut self, metres: f64) -> Result<(), JsError> {
        self.model.set_thickness(metres).map_err(js_err)
    }

    /// The readout as a plain object (camelCase keys).
    pub fn readout(&self) -> Result<JsValue, JsError> {
        serde_wasm_bindgen::to_value(&self.model.readout()).map_err(js_err)
    }

    /// Canvas sizes in CSS pixels and the device pixel ratio.
    pub fn resize(&mut self, ws_w: f64, ws_h: f64, chart_w: f64, chart_h: f64, dpr: f64) {
        self.fit_view(ws_w.max(1.0), ws_h.max(1.0));
        self.chart = Chart::new(chart_w.max(1.0), chart_h.max(1.0));
        self.dpr = crate::canvas::sane_dpr(dpr);
    }

    /// Pointer down on the workspace: "tip", "obstacle" or "none".
    #[wasm_bindgen(js_name = workspaceDown)]
    pub fn workspace_down(&mut self, x: f64, y: f64) -> String {
        let (wx, wy) = self.ws.to_world(x, y);
        let slack = self.slack();
        match self.model.workspace_down(v2(wx, wy), slack) {
            Grab::Tip => "tip",
            Grab::Obstacle(..) => "obstacle",
            _ => "none",
        }
        .into()
    }

    /// Pointer moved on the workspace (drag or hover). True when the widget must repaint.
    #[wasm_bindgen(js_name = workspaceMove)]
    pub fn workspace_move(&mut self, x: f64, y: f64) -> bool {
        let (wx, wy) = self.ws.to_world(x, y);
        let slack = self.slack();
        self.model.workspace_move(v2(wx, wy), slack)
    }

    /// The pointer left the workspace.
    #[wasm_bindgen(js_name = workspaceLeave)]
    pub fn workspace_leave(&mut self) -> bool {
        let changed = self.model.hovered_obstacle.is_some();
        self.model.hovered_obstacle = None;
        changed
    }

    /// Pointer released (anywhere).
    pub fn release(&mut self) {
        self.model.release();
    }

    /// Pointer down on the chart: sets q to the cell under it. False outside the square.
    #[wasm_bindgen(js_name = chartDown)]
    pub fn chart_down(&mut self, x: f64, y: f64) -> bool {
        match self.chart.to_deg(x, y) {
            Some((a, b)) => {
                let q = self.model.snap(a.to_radians(), b.to_radians());
                self.model.set_q(q);
                self.model.grab = Grab::Chart;
                self.model.hover_chart(Some((a, b)));
                true
            }
            None => false,
        }
    }

    /// Pointer moved on the chart: ghosts the arm there, or sets q while dragging.
    #[wasm_bindgen(js_name = chartMove)]
    pub fn chart_move(&mut self, x: f64, y: f64) -> bool {
        let d = self.chart.to_deg(x, y);
        if let (Grab::Chart, Some((a, b))) = (self.model.grab, d) {
            let q = self.model.snap(a.to_radians(), b.to_radians());
            self.model.set_q(q);
        }
        self.model.hover_chart(d);
        true
    }

    #[wasm_bindgen(js_name = chartLeave)]
    pub fn chart_leave(&mut self) -> bool {
        let changed = self.model.hover.is_some();
        self.model.hover = None;
        changed
    }

    #[wasm_bindgen(js_name = obstacleCount)]
    pub fn obstacle_count(&self) -> usize {
        self.model.scene.obstacles.len()
    }

    #[wasm_bindgen(js_name = obstacleName)]
    pub fn obstacle_name(&self, k: usize) -> String {
        self.model
            .scene
            .obstacles
            .get(k)
            .map(|o| o.name.clone())
            .unwrap_or_default()
    }

    /// Keyboard focus on obstacle k (or none with k out of range).
    #[wasm_bindgen(js_name = focusObstacle)]
    pub fn focus_obstacle(&mut self, k: i32) {
        self.model.focused_obstacle = usize::try_from(k)
            .ok()
            .filter(|&k| k < self.model.scene.obstacles.len());
    }

    /// Move obstacle k by (dx, dy) metres.
    pub fn nudge(&mut self, k: usize, dx: f64, dy: f64) -> bool {
        self.model.nudge_obstacle(k, dx, dy)
    }

    /// Move obstacle k's centroid to (x, y) metres.
    #[wasm_bindgen(js_name = moveObstacle)]
    pub fn move_obstacle(&mut self, k: usize, x: f64, y: f64) -> bool {
        self.model.move_obstacle_to(k, v2(x, y))
    }

    /// Set q in degrees (snapped to the nearest cell centre).
    #[wasm_bindgen(js_name = setQDeg)]
    pub fn set_q_deg(&mut self, a: f64, b: f64) -> bool {
        if !(a.is_finite() && b.is_finite()) {
            return false;
        }
        let q = self.model.snap(a.to_radians(), b.to_radians());
        self.model.set_q(q);
        true
    }

    /// Nudge q by (da, db) degrees (arrow keys on the chart).
    #[wasm_bindgen(js_name = nudgeQ)]
    pub fn nudge_q(&mut self, da: f64, db: f64) -> bool {
        let r = self.model.readout().resolution_deg;
        let q = self.model.q;
        self.set_q_deg(deg(q.th1()) + da * r, deg(q.th2()) + db * r)
    }

    #[wasm_bindgen(js_name = toggleElbow)]
    pub fn toggle_elbow(&mut self) {
        self.model.toggle_elbow();
    }

    #[wasm_bindgen(js_name = setPlaying)]
    pub fn set_playing(&mut self, on: bool) {
        self.model.set_playing(on);
    }

    /// Advance the play path by dt seconds; true when something moved.
    pub fn step(&mut self, dt: f64) -> bool {
        self.model.step_play(dt)
    }

    /// Mute all roles but one: "cobstacle", "robot", "obstacle", or "" for none.
    #[wasm_bindgen(js_name = setFocus)]
    pub fn set_focus(&mut self, role: &str) {
        self.focus = Focus::from_role(role);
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

    /// Paint both canvases.
    pub fn paint(&mut self, ws: &Ctx, chart: &Ctx) -> Result<(), JsError> {
        self.paint_workspace(ws)
            .map_err(|e| JsError::new(&format!("{e:?}")))?;
        self.paint_chart(chart)
            .map_err(|e| JsError::new(&format!("{e:?}")))
    }
}

type R = Result<(), JsValue>;

impl Morph {
    fn path_polygon(&self, ctx: &Ctx, vs: &[Vec2]) {
        ctx.begin_path();
        for (k, v) in vs.iter().enumerate() {
            let (x, y) = self.ws.to_screen(v.x, v.y);
            if k == 0 {
                ctx.move_to(x, y);
            } else {
                ctx.line_to(x, y);
            }
        }
        ctx.close_path();
    }

    fn draw_arm(&self, ctx: &Ctx, joints: &[Vec2], width: f64, color: &str, dashed: bool) -> R {
        ctx.set_stroke_style_str(color);
        ctx.set_line_cap("round");
        ctx.set_line_join("round");
        ctx.set_line_width(width);
        if dashed {
            ctx.set_line_dash(&js_sys::Array::of2(&6.0.into(), &5.0.into()))?;
        }
        ctx.begin_path();
        for (k, p) in joints.iter().enumerate() {
            let (x, y) = self.ws.to_screen(p.x, p.y);
            if k == 0 {
                ctx.move_to(x, y);
            } else {
                ctx.line_to(x, y);
            }
        }
        ctx.stroke();
        ctx.set_line_dash(&js_sys::Array::new())?;
        Ok(())
    }

    fn paint_workspace(&mut self, ctx: &Ctx) -> R {
        let (w, h, dpr) = (self.ws.w, self.ws.h, self.dpr);
        ctx.set_transform(dpr, 0.0, 0.0, dpr, 0.0, 0.0)?;
        ctx.set_global_alpha(1.0);
        ctx.set_fill_style_str("#ffffff");
        ctx.fill_rect(0.0, 0.0, w, h);
        let s = self.ws.scale();
        // Metre grid.
        ctx.set_stroke_style_str(GRID_CSS);
        ctx.set_line_width(1.0);
        let half = self.ws.half;
        let mut g = -(half / 0.5).floor() * 0.5;
        while g <= half {
            let (x0, y0) = self.ws.to_screen(g, -half * 2.0);
            let (x1, y1) = self.ws.to_screen(g, half * 2.0);
            ctx.begin_path();
            ctx.move_to(x0, y0);
            ctx.line_to(x1, y1);
            ctx.stroke();
            let (x0, y0) = self.ws.to_screen(-half * 2.0, g);
            let (x1, y1) = self.ws.to_screen(half * 2.0, g);
            ctx.begin_path();
            ctx.move_to(x0, y0);
            ctx.line_to(x1, y1);
            ctx.stroke();
            g += 0.5;
        }
        let model = &self.model;
        let ls = model.scene.arm.lengths();
        let (outer, inner) = (
            model.scene.arm.reach(),
            (ls[0] - ls[1..].iter().sum::<f64>()).abs(),
        );
        // The reach annulus.
        ctx.set_global_alpha(self.focus.alpha(Focus::Robot));
        let (cx, cy) = self.ws.to_screen(0.0, 0.0);
        ctx.begin_path();
        ctx.arc(cx, cy, outer * s, 0.0, TAU)?;
        ctx.arc(cx, cy, inner * s, 0.0, TAU)?;
        ctx.set_fill_style_str(ANNULUS_CSS);
        ctx.fill_with_canvas_winding_rule(web_sys::CanvasWindingRule::Evenodd);
        ctx.set_stroke_style_str("rgba(37, 99, 235, 0.35)");
        ctx.set_line_dash(&js_sys::Array::of2(&3.0.into(), &4.0.into()))?;
        ctx.begin_path();
        ctx.arc(cx, cy, outer * s, 0.0, TAU)?;
        ctx.stroke();
        ctx.set_line_dash(&js_sys::Array::new())?;
        // Obstacles.
        ctx.set_global_alpha(self.focus.alpha(Focus::Obstacle));
        ctx.set_font("12px system-ui, sans-serif");
        for (k, o) in model.scene.obstacles.iter().enumerate() {
            let hot = model.hovered_obstacle == Some(k)
                || matches!(model.grab, Grab::Obstacle(g, _) if g == k);
            self.path_polygon(ctx, o.polygon.vertices());
            ctx.set_fill_style_str(if hot { SLATE_HOT_CSS } else { SLATE_CSS });
            ctx.fill();
            if model.focused_obstacle == Some(k) {
                ctx.set_stroke_style_str(AMBER_CSS);
                ctx.set_line_width(2.5);
                ctx.stroke();
            }
            let c = o.polygon.centroid();
            let top = o
                .polygon
                .vertices()
                .iter()
                .fold(f64::NEG_INFINITY, |m, v| m.max(v.y));
            let (lx, ly) = self.ws.to_screen(c.x, top);
            ctx.set_fill_style_str(INK_CSS);
            ctx.set_text_align("center");
            ctx.fill_text(&o.name, lx, ly - 5.0)?;
        }
        // The ghost arm at the hovered configuration.
        ctx.set_global_alpha(self.focus.alpha(Focus::Robot));
        let width = (2.0 * model.thickness * s).max(3.0);
        if let Some(hq) = model.hover {
            let hit = !model.contacts(hq).is_empty();
            let joints = model.joints(hq);
            self.draw_arm(
                ctx,
                &joints,
                width,
                if hit {
                    "rgba(207, 122, 0, 0.75)"
                } else {
                    "rgba(37, 99, 235, 0.45)"
                },
                true,
            )?;
        }
        // The arm at q: colliding links outlined in amber.
        let joints = model.joints(model.q);
        let contacts = model.contacts(model.q);
        self.draw_arm(ctx, &joints, width, ROBOT_CSS, false)?;
        for &(link, _) in &contacts {
            self.draw_arm(ctx, &joints[link..=link + 1], width + 3.0, AMBER_CSS, false)?;
            self.draw_arm(ctx, &joints[link..=link + 1], width, ROBOT_CSS, false)?;
        }
        for (k, p) in joints.iter().enumerate() {
            let (x, y) = self.ws.to_screen(p.x, p.y);
            ctx.begin_path();
            let last = k + 1 == joints.len();
            ctx.arc(x, y, if last { 7.0 } else { 4.0 }, 0.0, TAU)?;
            ctx.set_fill_style_str(if last { "#ffffff" } else { INK_CSS });
            ctx.fill();
            if last {
                ctx.set_stroke_style_str(ROBOT_CSS);
                ctx.set_line_width(2.5);
                ctx.stroke();
            }
        }
        ctx.set_fill_style_str(INK_CSS);
        ctx.fill_rect(cx - 6.0, cy - 6.0, 12.0, 12.0);
        ctx.set_global_alpha(1.0);
        ctx.set_text_align("left");
        ctx.set_fill_style_str("#6b7280");
        ctx.fill_text("grid: 0.5 m", 8.0, h - 8.0)?;
        Ok(())
    }

    fn paint_chart(&mut self, ctx: &Ctx) -> R {
        let (w, h, dpr) = (self.chart.w, self.chart.h, self.dpr);
        let ch = self.chart;
        ctx.set_transform(dpr, 0.0, 0.0, dpr, 0.0, 0.0)?;
        ctx.set_global_alpha(1.0);
        ctx.set_fill_style_str("#ffffff");
        ctx.fill_rect(0.0, 0.0, w, h);
        // The raster: one pixel per cell, row-major (θ1 down, θ2 across), drawn turned so θ1 runs across and θ2 up.
        let g = self.model.grid();
        let (n1, n2) = (g.n1, g.n2);
        self.pixels.resize(n1 * n2, 0);
        let muted = self.focus != Focus::All && self.focus != Focus::CObstacle;
        let (occ, free, hot) = if muted {
            (AMBER_MUTED, FREE_MUTED, AMBER_MUTED)
        } else {
            (AMBER, FREE, AMBER_HOT)
        };
        let highlight = self.model.hovered_obstacle.or(match self.model.grab {
            Grab::Obstacle(k, _) => Some(k),
            _ => None,
        });
        let hl = highlight.and_then(|k| self.model.raster().obstacle_grid(k));
        cspace::raster::paint_rgba(
            self.model.raster().combined(),
            hl,
            occ,
            free,
            hot,
            &mut self.pixels,
        );
        let off = self.offscreen.upload(&self.pixels, n2, n1)?;
        ctx.set_image_smoothing_enabled(false);
        // Image (x = column j, y = row i) → chart (θ1 = row across, θ2 = column up).
        let (sx, sy) = (ch.size / n1 as f64, ch.size / n2 as f64);
        ctx.set_transform(
            0.0,
            -sy * dpr,
            sx * dpr,
            0.0,
            ch.left * dpr,
            (ch.top + ch.size) * dpr,
        )?;
        ctx.draw_image_with_html_canvas_element(&off, 0.0, 0.0)?;
        ctx.set_transform(dpr, 0.0, 0.0, dpr, 0.0, 0.0)?;
        // Frame, ticks and the identified edges (single arrows: left ≡ right; double arrows: bottom ≡ top).
        ctx.set_stroke_style_str(INK_CSS);
        ctx.set_line_width(1.0);
        ctx.stroke_rect(ch.left, ch.top, ch.size, ch.size);
        ctx.set_font("11px system-ui, sans-serif");
        ctx.set_fill_style_str(INK_CSS);
        for d in [-180.0, -90.0, 0.0, 90.0, 180.0] {
            let (x, _) = ch.to_screen(d, 0.0);
            ctx.set_text_align("center");
            ctx.begin_path();
            ctx.move_to(x, ch.top + ch.size);
            ctx.line_to(x, ch.top + ch.size + 4.0);
            ctx.stroke();
            ctx.fill_text(&format!("{d}°"), x, ch.top + ch.size + 15.0)?;
            let (_, y) = ch.to_screen(0.0, d);
            ctx.set_text_align("right");
            ctx.begin_path();
            ctx.move_to(ch.left - 4.0, y);
            ctx.line_to(ch.left, y);
            ctx.stroke();
            ctx.fill_text(&format!("{d}"), ch.left - 6.0, y + 4.0)?;
        }
        ctx.set_text_align("center");
        ctx.fill_text("θ1 →", ch.left + ch.size / 2.0, ch.top + ch.size + 26.0)?;
        ctx.save();
        ctx.translate(10.0, ch.top + ch.size / 2.0)?;
        ctx.rotate(-PI / 2.0)?;
        ctx.fill_text("θ2 →", 0.0, 0.0)?;
        ctx.restore();
        let arrow = |x: f64, y: f64, dx: f64, dy: f64| {
            ctx.begin_path();
            ctx.move_to(x - 5.0 * dx + 4.0 * dy, y - 5.0 * dy - 4.0 * dx);
            ctx.line_to(x, y);
            ctx.line_to(x - 5.0 * dx - 4.0 * dy, y - 5.0 * dy + 4.0 * dx);
            ctx.stroke();
        };
        ctx.set_stroke_style_str("#7c2d12");
        ctx.set_line_width(1.6);
        let mid = ch.top + ch.size / 2.0;
        arrow(ch.left, mid - 4.0, 0.0, -1.0);
        arrow(ch.left + ch.size, mid - 4.0, 0.0, -1.0);
        let midx = ch.left + ch.size / 2.0;
        for off in [0.0, 7.0] {
            arrow(midx + off, ch.top, 1.0, 0.0);
            arrow(midx + off, ch.top + ch.size, 1.0, 0.0);
        }
        // Start and goal.
        ctx.set_global_alpha(self.focus.alpha(Focus::Robot));
        let r = self.model.readout();
        for (end, label) in [(&r.start, "start"), (&r.goal, "goal")] {
            if let Some(e) = end {
                let (x, y) = ch.to_screen(e.q[0], e.q[1]);
                ctx.begin_path();
                ctx.arc(x, y, 6.0, 0.0, TAU)?;
                ctx.set_fill_style_str(if label == "start" {
                    "#15803d"
                } else {
                    "#be123c"
                });
                ctx.fill();
                ctx.set_fill_style_str(INK_CSS);
                ctx.set_text_align("left");
                ctx.fill_text(label, x + 8.0, y - 6.0)?;
            }
        }
        // The current configuration and the hovered one.
        let (x, y) = ch.to_screen(r.q[0], r.q[1]);
        ctx.set_stroke_style_str(ROBOT_CSS);
        ctx.set_line_width(1.0);
        ctx.begin_path();
        ctx.move_to(x - 9.0, y);
        ctx.line_to(x + 9.0, y);
        ctx.move_to(x, y - 9.0);
        ctx.line_to(x, y + 9.0);
        ctx.stroke();
        ctx.begin_path();
        ctx.arc(x, y, 4.5, 0.0, TAU)?;
        ctx.set_fill_style_str(ROBOT_CSS);
        ctx.fill();
        if let Some(hv) = &r.hover {
            let (x, y) = ch.to_screen(hv.q[0], hv.q[1]);
            ctx.begin_path();
            ctx.arc(x, y, 5.0, 0.0, TAU)?;
            ctx.set_stroke_style_str(INK_CSS);
            ctx.stroke();
        }
        ctx.set_global_alpha(1.0);
        Ok(())
    }
}
