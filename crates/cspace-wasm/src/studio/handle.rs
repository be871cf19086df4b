//! The Studio's `#[wasm_bindgen]` handle: the model, the plane's window, the second canvas and the look. Canvas 0
//! is the plane, canvas 1 the mode's second view (normal circle, SE(2) stack or Z); the shared methods come from
//! [`crate::export_widget!`].
use cspace::{v2, Vec2};
use wasm_bindgen::prelude::*;

use super::model::{Body, Grab, Mode, StudioModel};
use super::{paint_aux, paint_plane};
use crate::draw::{Surface, View};
use crate::property::{self, nums, prop, Num, Prop, PropInfo};
use crate::registry::Entry;
use crate::widget::{arg, arrow, cycle, help, size, unknown, KeyHelp, Look, Widget, ARROWS};
use crate::{input, js_err};
use serde::Serialize;

const PLANE: usize = 0;
const AUX: usize = 1;

/// The Minkowski Studio handle.
#[wasm_bindgen]
pub struct Studio {
    model: StudioModel,
    plane: View,
    aux: View,
    look: Look,
    /// Where a drag that turns the stack was last.
    rotating: Option<(f64, f64)>,
}

impl Studio {
    fn wrap(model: StudioModel) -> Studio {
        let mut s = Studio {
            model,
            plane: View::new(300.0, 300.0, 0.0, 0.0, 1.0),
            aux: View::new(300.0, 300.0, 0.0, 0.0, 1.0),
            look: Look::new(2),
            rotating: None,
        };
        s.refit();
        s
    }
    fn refit(&mut self) {
        let (c, half) = self.model.fit();
        self.plane = View::new(self.plane.w, self.plane.h, c.x, c.y, half);
    }
    /// Refit the plane when the bodies or the C-obstacle have grown past the visible window (after a reshape).
    fn refit_if_outside(&mut self) {
        let (c, half) = self.model.fit();
        let v = self.plane;
        let m = v.w.min(v.h);
        let (hw, hh) = (v.half * v.w / m, v.half * v.h / m);
        let outside = c.x - half < v.cx - hw
            || c.x + half > v.cx + hw
            || c.y - half < v.cy - hh
            || c.y + half > v.cy + hh;
        if outside {
            self.refit();
        }
    }
    fn slack(&self) -> f64 {
        9.0 / self.plane.scale()
    }
    /// A plane point in the world, kept inside the window (drags may leave the canvas).
    fn world(&self, x: f64, y: f64) -> Vec2 {
        let v = self.plane;
        let (wx, wy) = v.to_world(x, y);
        let m = v.w.min(v.h);
        let (hw, hh) = (v.half * (v.w / m), v.half * (v.h / m));
        // max/min rather than clamp: never a panic, whatever the sizes.
        v2(
            wx.max(v.cx - hw).min(v.cx + hw),
            wy.max(v.cy - hh).min(v.cy + hh),
        )
    }
}

impl Widget for Studio {
    fn resize(&mut self, sizes: &[(f64, f64)]) {
        let ((pw, ph), (aw, ah)) = (
            size(sizes, 0, (300.0, 300.0)),
            size(sizes, 1, (300.0, 300.0)),
        );
        let v = self.plane;
        self.plane = View::new(pw, ph, v.cx, v.cy, v.half);
        self.aux = View::new(aw, ah, 0.0, 0.0, 1.0);
    }
    fn paint(&mut self, k: usize, s: &mut dyn Surface, look: &Look) {
        let m = &self.model;
        match (k, m.mode) {
            (PLANE, _) => paint_plane::plane(m, &mut look.pen(s, self.plane)),
            (_, Mode::Star) => paint_aux::normal_circle(m, &mut look.pen(s, self.aux)),
            (_, Mode::Stack) => paint_aux::stack(m, &mut look.pen(s, self.aux)),
            (_, Mode::Gjk) => paint_aux::difference(m, &mut look.pen(s, self.aux)),
        }
    }
    fn hit(&self, k: usize, x: f64, y: f64) -> bool {
        k == PLANE && self.model.hit(self.world(x, y), self.slack()).is_some()
    }
    fn pointer_down(&mut self, k: usize, x: f64, y: f64) -> &'static str {
        if k != PLANE {
            if self.model.mode != Mode::Stack {
                return "none";
            }
            self.rotating = Some((x, y));
            return "view";
        }
        let (p, slack) = (self.world(x, y), self.slack());
        match self.model.plane_down(p, slack) {
            Grab::Vertex(..) => "vertex",
            Grab::Pose(_) => "robot",
            Grab::None => "none",
        }
    }
    fn pointer_move(&mut self, k: usize, x: f64, y: f64) -> Result<bool, String> {
        if k == PLANE {
            let (p, slack) = (self.world(x, y), self.slack());
            return self.model.plane_move(p, slack);
        }
        let Some((x0, y0)) = self.rotating else {
            return Ok(false);
        };
        self.rotating = Some((x, y));
        let a = self
            .model
            .set_yaw_deg(self.model.yaw_deg() + 0.5 * (x - x0));
        let b = self
            .model
            .set_elevation_deg(self.model.elevation_deg() + 0.4 * (y - y0));
        Ok(a || b)
    }
    fn pointer_leave(&mut self, k: usize) -> bool {
        k == PLANE && self.model.hover.take().is_some()
    }
    fn release(&mut self) -> bool {
        let reshaped = matches!(self.model.grab, Grab::Vertex(..));
        self.model.release();
        self.rotating = None;
        if reshaped {
            self.refit_if_outside();
        }
        true
    }
    fn key(&mut self, k: usize, key: &str, shift: bool) -> Result<bool, String> {
        if k != PLANE {
            let m = &mut self.model;
            match key {
                "PageDown" => return Ok(m.step_forward()),
                "PageUp" => return Ok(m.step_back()),
                "Home" => return Ok(m.set_step(0)),
                "End" => return Ok(m.set_step(usize::MAX)),
                _ => {}
            }
            let (Some((dx, dy)), Mode::Stack) = (arrow(key), self.model.mode) else {
                return Ok(false);
            };
            let s = if shift { 15.0 } else { 5.0 };
            return Ok(if dx != 0.0 {
                self.model.set_yaw_deg(self.model.yaw_deg() + dx * s)
            } else {
                self.model
                    .set_elevation_deg(self.model.elevation_deg() + dy * s)
            });
        }
        if let Some((dx, dy)) = arrow(key) {
            let s = if shift { 0.1 } else { 0.02 };
            let moved = self.model.nudge(dx * s, dy * s)?;
            if moved {
                self.refit_if_outside();
            }
            return Ok(moved);
        }
        Ok(
            match cycle(key, self.model.pick_index(), self.model.picks().len()) {
                Some(n) => {
                    self.model.set_pick_index(n);
                    true
                }
                None => false,
            },
        )
    }
    fn set_keyboard_focus(&mut self, k: usize, on: bool) -> bool {
        if k == PLANE {
            self.model.keyboard = on;
        }
        true
    }
    fn set(&mut self, name: &str, value: Option<&str>) -> Result<(), String> {
        property::set(self, PROPS, name, value)
    }
    fn properties(&self) -> Vec<PropInfo> {
        property::info(PROPS)
    }
    fn act(&mut self, name: &str, args: &[f64]) -> Result<bool, String> {
        let m = &mut self.model;
        let x = || arg(name, args, 0);
        Ok(match name {
            "next" => m.step_forward(),
            "prev" => m.step_back(),
            "step" => m.set_step(x()?.max(0.0) as usize),
            "brute" => {
                m.show_brute = x()? != 0.0;
                true
            }
            "tween" => {
                let t = x()?.clamp(0.0, 1.0);
                let changed = t != m.tween;
                m.tween = t;
                changed
            }
            "hover-step" => {
                let k = x()?;
                let h =
                    (k >= 1.0 && (k as usize) <= m.star_result().steps.len()).then_some(k as usize);
                let changed = h != m.hover_step;
                m.hover_step = h;
                changed
            }
            "yaw" => m.set_yaw_deg(x()?),
            "elevation" => m.set_elevation_deg(x()?),
            "pick" => {
                m.set_pick_index(x()?.max(0.0) as usize);
                true
            }
            "move-vertex" => {
                let body = if x()? == 0.0 {
                    Body::Robot
                } else {
                    Body::Obstacle
                };
                let (k, px, py) = (
                    arg(name, args, 1)?,
                    arg(name, args, 2)?,
                    arg(name, args, 3)?,
                );
                m.move_vertex(body, k.max(0.0) as usize, v2(px, py))?
            }
            _ => return Err(unknown("action", name, ACTIONS)),
        })
    }
    fn to_screen(&self, _k: usize, x: f64, y: f64) -> (f64, f64) {
        self.plane.to_screen(x, y)
    }
    fn legend(&self) -> Vec<crate::draw::Key> {
        paint_plane::legend(&self.model)
    }
    fn keys(&self) -> Vec<KeyHelp> {
        vec![
            help(
                PLANE,
                ARROWS,
                "move the selected handle 2 cm (Shift: 10 cm)",
            ),
            help(
                PLANE,
                &["n", "N"],
                "select the next (previous) handle: the robot, then each vertex",
            ),
            help(
                AUX,
                &["PageDown", "PageUp"],
                "the next (previous) step, slice or iteration",
            ),
            help(AUX, &["Home", "End"], "the first (last) step"),
            help(AUX, ARROWS, "in the stack, rotate the view 5° (Shift: 15°)"),
        ]
    }
    fn state(&self) -> String {
        let r = self.model.readout();
        let list = |v: &[[f64; 2]]| v.iter().map(|&p| nums(p)).collect::<Vec<_>>();
        property::json(&StudioState {
            robot: list(&r.robot),
            obstacle: list(&r.obstacle),
            theta: Num(r.theta),
            pose: nums(r.pose),
            mode: r.mode,
        })
    }
}

crate::export_widget!(Studio);

/// The Studio in the registry of widgets.
pub const ENTRY: Entry = Entry {
    tag: "minkowski-studio",
    name: "studio",
    preset: "star",
    presets: &["star", "contacts_f7"],
    figure_canvases: 2,
    open: |p| Ok(Box::new(Studio::wrap(StudioModel::from_preset(p)?))),
};

/// The Studio's properties, in the order an element applies them.
pub const PROPS: &[Prop<Studio>] = &[
    prop("preset", Some("star"), |w, v| {
        w.model = StudioModel::from_preset(v.unwrap_or_default())?;
        w.refit();
        Ok(())
    }),
    prop("robot", None, |w, v| {
        let Some(t) = v else { return Ok(()) };
        w.model.set_robot(&input::vertices("robot", t)?)?;
        w.refit();
        Ok(())
    }),
    prop("obstacle", None, |w, v| {
        let Some(t) = v else { return Ok(()) };
        w.model.set_obstacle(&input::vertices("obstacle", t)?)?;
        w.refit();
        Ok(())
    }),
    prop("theta", Some("0"), |w, v| {
        property::with_number(v.unwrap_or_default(), |x| w.model.set_theta_deg(x))
    }),
    prop("at", None, |w, v| v.map_or(Ok(()), |t| w.model.set_at(t))),
    prop("mode", Some("star"), |w, v| {
        w.model.set_mode(v.unwrap_or_default())
    }),
    prop("pose", None, |w, v| {
        let Some(t) = v else { return Ok(()) };
        let [x, y] = input::pair(t)
            .ok_or_else(|| format!("pose \"{t}\" is not accepted; give [x, y] in metres"))?;
        w.model.set_pose(x, y);
        Ok(())
    }),
];

/// What a Studio permalink carries.
#[derive(Serialize)]
struct StudioState {
    robot: Vec<[Num; 2]>,
    obstacle: Vec<[Num; 2]>,
    theta: Num,
    pose: [Num; 2],
    mode: &'static str,
}
/// The actions `act` runs (`move-vertex`: body 0 for the robot or 1 for the obstacle, vertex k, world x, y).
pub const ACTIONS: &[&str] = &[
    "next",
    "prev",
    "step",
    "brute",
    "tween",
    "hover-step",
    "yaw",
    "elevation",
    "pick",
    "move-vertex",
];

#[wasm_bindgen]
impl Studio {
    /// A studio on a preset: `star` (the default) or `contacts_f7`.
    #[wasm_bindgen(constructor)]
    pub fn new(preset: &str) -> Result<Studio, JsError> {
        StudioModel::from_preset(preset)
            .map(Studio::wrap)
            .map_err(js_err)
    }
}
