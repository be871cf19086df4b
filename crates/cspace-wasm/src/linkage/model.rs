//! The four-bar's state (issue 31): the lengths, the configuration as a point walking one circuit of the C-space
//! curve ([`cspace::linkage::Walk`]), a block that cuts the curve into arcs, and what the pointer and the keys do.
//! Every motion moves along the current circuit, so the linkage never jumps to the other assembly.
use cspace::linkage::{Circuit, Class, Config, FourBar, Joints, Walk};
use cspace::math::{cos, deg, floor, hypot, norm, rad, sqrt, wrap_pi, PI};
use cspace::{v2, ConvexPolygon, Vec2};

/// The presets, one per Grashof class: name, lengths (r1 ground, r2 crank, r3 coupler, r4 rocker).
pub const PRESETS: &[(&str, [f64; 4])] = &[
    ("crank-rocker", [1.0, 0.5, 1.2, 0.8]),
    ("non-grashof", [1.0, 0.9, 0.9, 0.85]),
    ("double-crank", [0.5, 1.0, 1.2, 0.8]),
    ("double-rocker", [1.0, 0.8, 0.5, 1.2]),
    ("change-point", [1.0, 0.5, 1.2, 0.7]),
];
pub use cspace::linkage::{BLOCK_HALF, LINK_RADIUS};
/// Curve samples per unit of a walk's parameter (drawing, and the other circuits' nearest points).
pub const CURVE_SAMPLES: usize = 720;
/// The crank's speed under Play, degrees per second.
pub const PLAY_DEG_PER_S: f64 = 60.0;
/// The default crank angle, degrees (on the first assembly).
pub const THETA2_DEFAULT: f64 = 60.0;

/// What the pointer can hold on the workspace.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Item {
    /// The crank's tip A (turns the crank).
    Crank,
    /// The coupler's midpoint.
    Coupler,
    /// The rocker's tip B.
    Rocker,
    /// The ground pivot O4 (sets the ground length r1).
    Pivot,
    Block,
}

impl Item {
    pub const ALL: [Item; 5] = [
        Item::Crank,
        Item::Coupler,
        Item::Rocker,
        Item::Pivot,
        Item::Block,
    ];
    pub fn name(self) -> &'static str {
        match self {
            Item::Crank => "crank",
            Item::Coupler => "coupler",
            Item::Rocker => "rocker",
            Item::Pivot => "pivot",
            Item::Block => "block",
        }
    }
}

/// What one circuit looks like after the lengths or the block changed.
#[derive(Debug, Clone)]
pub struct Piece {
    pub circuit: Circuit,
    /// Sampled configurations round it, `CURVE_SAMPLES` per unit of p (the last equals the first).
    pub curve: Vec<Config>,
    /// Its arcs in collision with the block, parameter intervals, and each sampled as the curve is (for drawing;
    /// made here once, not on every paint).
    pub blocked: Vec<[f64; 2]>,
    pub blocked_curves: Vec<Vec<Config>>,
}

/// The four-bar widget's state.
#[derive(Debug, Clone)]
pub struct LinkageModel {
    bar: FourBar,
    preset: &'static str,
    pieces: Vec<Piece>,
    /// The crank's limit angles (radians) and whether the assemblies begin past each.
    limits: Vec<(f64, bool)>,
    /// The configuration: its circuit and parameter.
    pub circuit: usize,
    pub p: f64,
    block: Option<Vec2>,
    pub dragging: Option<Item>,
    /// Pointer minus the held point at the grab (m).
    grab: Vec2,
    /// Dragging the chart's point.
    pub dragging_chart: bool,
    pub hovered: Option<Item>,
    /// What the arrow keys move on the workspace: the linkage, or the block.
    pub keys_move_block: bool,
    pub keyboard: bool,
    /// A sentence for what was refused or where a motion stopped.
    pub notice: Option<String>,
    pub playing: bool,
    /// The way Play drives the crank: +1 (θ2 increasing) or −1.
    pub drive: f64,
    /// A prediction asks how many pieces the C-space has: the chart, the torus and the count are not drawn.
    pub concealed: bool,
}

impl LinkageModel {
    /// The crank-rocker preset at the default configuration.
    pub fn new() -> LinkageModel {
        let mut m = LinkageModel {
            bar: FourBar { r: PRESETS[0].1 },
            preset: PRESETS[0].0,
            pieces: Vec::new(),
            limits: Vec::new(),
            circuit: 0,
            p: 0.0,
            block: None,
            dragging: None,
            grab: v2(0.0, 0.0),
            dragging_chart: false,
            hovered: None,
            keys_move_block: false,
            keyboard: false,
            notice: None,
            playing: false,
            drive: 1.0,
            concealed: false,
        };
        m.rebuild();
        m.go_home();
        m
    }

    pub fn bar(&self) -> &FourBar {
        &self.bar
    }
    pub fn preset(&self) -> &'static str {
        self.preset
    }
    pub fn pieces(&self) -> &[Piece] {
        &self.pieces
    }
    pub fn limits(&self) -> &[(f64, bool)] {
        &self.limits
    }
    pub fn block(&self) -> Option<Vec2> {
        self.block
    }
    /// The block as a polygon, if there is one.
    pub fn block_polygon(&self) -> Option<ConvexPolygon> {
        let c = self.block?;
        ConvexPolygon::try_rect(
            c.x - BLOCK_HALF,
            c.y - BLOCK_HALF,
            c.x + BLOCK_HALF,
            c.y + BLOCK_HALF,
        )
        .ok()
    }
    fn obstacles(&self) -> Vec<ConvexPolygon> {
        self.block_polygon().into_iter().collect()
    }

    /// The walk of the current circuit.
    pub fn walk(&self) -> Walk {
        self.pieces[self.circuit].circuit.walk
    }
    /// The current configuration.
    pub fn config(&self) -> Config {
        self.bar.walk_at(self.walk(), self.p)
    }
    pub fn joints(&self) -> Joints {
        self.bar.joints(self.config())
    }
    /// The coupler's midpoint (the coupler point the workspace traces).
    pub fn coupler_point(j: &Joints) -> Vec2 {
        v2(0.5 * (j.a.x + j.b.x), 0.5 * (j.a.y + j.b.y))
    }
    pub fn in_collision(&self) -> bool {
        self.bar.hits(self.config(), LINK_RADIUS, &self.obstacles())
    }
    /// The other assembly at the same crank angle, when it is a different configuration.
    pub fn mirror(&self) -> Option<Config> {
        let q = self.config();
        self.bar.rocker(q.theta2).and_then(|r| {
            let t4 = r[1 - q.branch];
            (wrap_pi(t4 - q.theta4).abs() > 1e-6).then_some(Config {
                theta2: q.theta2,
                theta4: t4,
                branch: 1 - q.branch,
            })
        })
    }
    /// Whether the configuration is at a crank limit (a toggle).
    pub fn at_toggle(&self) -> bool {
        match self.walk() {
            Walk::Swing { .. } => {
                let s = if self.p <= 1.0 { self.p } else { 2.0 - self.p };
                !(1e-9..=1.0 - 1e-9).contains(&s)
            }
            _ => false,
        }
    }

    /// Circuits, curves, limits and blocked arcs again (after the lengths or the block changed).
    fn rebuild(&mut self) {
        let obstacles = self.obstacles();
        let bar = self.bar;
        self.pieces = bar
            .circuits()
            .into_iter()
            .map(|circuit| {
                let w = circuit.walk;
                let n = (CURVE_SAMPLES as f64 * w.period()) as usize;
                let curve = (0..=n)
                    .map(|k| bar.walk_at(w, w.period() * k as f64 / n as f64))
                    .collect();
                let blocked = bar.blocked_arcs(w, LINK_RADIUS, &obstacles);
                let blocked_curves = blocked.iter().map(|a| sample(&bar, w, *a)).collect();
                Piece {
                    circuit,
                    curve,
                    blocked,
                    blocked_curves,
                }
            })
            .collect();
        self.limits = if bar.class() == Class::ChangePoint {
            Vec::new()
        } else {
            bar.limits()
        };
    }

    /// The default configuration: θ2 = 60° on the first assembly, or the nearest point of the curve.
    pub fn go_home(&mut self) {
        let t2 = rad(THETA2_DEFAULT);
        self.place(t2, self.bar.rocker_on(t2, 0));
    }

    /// Puts the configuration at the curve point nearest (θ2, θ4) radians.
    pub fn place(&mut self, t2: f64, t4: f64) {
        let circuits: Vec<Circuit> = self.pieces.iter().map(|p| p.circuit.clone()).collect();
        if let Some((c, p)) = self.bar.locate(&circuits, t2, t4) {
            (self.circuit, self.p) = (c, p);
        }
    }

    /// The `preset` property: its lengths and the default configuration.
    ///
    /// # Errors
    /// A name that is not a preset.
    pub fn set_preset(&mut self, name: &str) -> Result<(), String> {
        if name == "custom" {
            // The lengths attribute's own (a permalink of edited lengths names this).
            self.preset = "custom";
            return Ok(());
        }
        let (n, r) = PRESETS.iter().find(|(n, _)| *n == name).ok_or_else(|| {
            let names: Vec<&str> = PRESETS.iter().map(|p| p.0).collect();
            format!("preset \"{name}\" is not accepted; use one of: {}, or custom (the lengths attribute's)", names.join(", "))
        })?;
        self.bar = FourBar { r: *r };
        self.preset = n;
        self.rebuild();
        self.go_home();
        self.notice = None;
        Ok(())
    }

    /// New lengths, keeping the configuration as near as the new curve allows.
    ///
    /// # Errors
    /// Lengths the core refuses (in its words).
    pub fn set_lengths(&mut self, r: [f64; 4]) -> Result<(), String> {
        let bar = FourBar::new(r).map_err(|e| e.to_string())?;
        let q = self.config();
        self.bar = bar;
        self.preset = PRESETS
            .iter()
            .find(|(_, pr)| *pr == r)
            .map_or("custom", |p| p.0);
        self.rebuild();
        self.place(q.theta2, q.theta4);
        Ok(())
    }

    /// The `block` property: its centre, or none.
    pub fn set_block(&mut self, at: Option<Vec2>) {
        self.block = at;
        self.keys_move_block &= at.is_some();
        self.rebuild();
    }

    /// The point of item `it` at configuration q.
    fn point_of(&self, it: Item, q: Config) -> Vec2 {
        let j = self.bar.joints(q);
        match it {
            Item::Crank => j.a,
            Item::Rocker => j.b,
            Item::Coupler => Self::coupler_point(&j),
            Item::Pivot => j.o4,
            Item::Block => self.block.unwrap_or(j.o2),
        }
    }

    /// The item under a workspace point, within `slack` m (the block's whole square counts).
    pub fn item_at(&self, at: Vec2, slack: f64) -> Option<Item> {
        let q = self.config();
        let near = [Item::Crank, Item::Rocker, Item::Coupler, Item::Pivot]
            .into_iter()
            .map(|it| (it, norm(self.point_of(it, q) - at)))
            .filter(|(_, d)| *d <= slack)
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(it, _)| it);
        near.or_else(|| {
            let b = self.block?;
            ((at.x - b.x).abs() <= BLOCK_HALF + 0.5 * slack
                && (at.y - b.y).abs() <= BLOCK_HALF + 0.5 * slack)
                .then_some(Item::Block)
        })
    }

    /// The pointer went down on the workspace: what it holds.
    pub fn pointer_down(&mut self, at: Vec2, slack: f64) -> Option<Item> {
        let it = self.item_at(at, slack)?;
        self.grab = at - self.point_of(it, self.config());
        self.dragging = Some(it);
        self.playing = false;
        self.notice = None;
        Some(it)
    }

    /// A drag step on the workspace (or a hover); true when something changed.
    ///
    /// # Errors
    /// Never: a length the pivot cannot take is said in the notice, and the pivot stays.
    pub fn pointer_move(&mut self, at: Vec2, slack: f64) -> bool {
        let Some(it) = self.dragging else {
            let h = self.item_at(at, slack);
            return core::mem::replace(&mut self.hovered, h) != h;
        };
        let target = at - self.grab;
        match it {
            Item::Block => {
                self.set_block(Some(target));
            }
            Item::Pivot => {
                let [_, r2, r3, r4] = self.bar.r;
                if self
                    .set_lengths([(target.x * 1000.0).round() / 1000.0, r2, r3, r4])
                    .is_err()
                {
                    self.notice = Some(String::from(
                        "The ground cannot be that long or that short: no link may be longer than the other three together (and each is 0.01 to 100 m).",
                    ));
                }
            }
            _ => self.follow(|m, q| norm(m.point_of(it, q) - target), slack, it),
        }
        true
    }

    /// The drag ended.
    pub fn release(&mut self) {
        self.dragging = None;
        self.dragging_chart = false;
    }

    /// Moves along the current circuit to the nearest local minimum of `dist` (a walk downhill in steps of 1/720
    /// of p, then golden section): the motion a hand pulling on the linkage makes, never a jump to the other
    /// assembly. When the pull stays far and another circuit comes close, the notice says why it cannot go there.
    fn follow(&mut self, dist: impl Fn(&Self, Config) -> f64, slack: f64, it: Item) {
        let w = self.walk();
        let per = w.period();
        let (p, residual) = {
            let f = |p: f64| dist(self, self.bar.walk_at(w, p));
            let h = 1.0 / CURVE_SAMPLES as f64;
            let (mut p, mut best) = (self.p, f(self.p));
            let dir = if f(p + h) < f(p - h) { h } else { -h };
            for _ in 0..(CURVE_SAMPLES as f64 * per / 2.0) as usize {
                let v = f(p + dir);
                if v >= best {
                    break;
                }
                (p, best) = (p + dir, v);
            }
            let p = golden_min(&f, p - h, p + h);
            (p - per * floor(p / per), f(p))
        };
        self.p = p;
        self.notice = self.why_not_there(&dist, residual, slack, it);
    }

    /// The sentence for a pull the current circuit cannot follow: the other assembly, or a toggle.
    fn why_not_there(
        &self,
        dist: &impl Fn(&Self, Config) -> f64,
        residual: f64,
        slack: f64,
        it: Item,
    ) -> Option<String> {
        if residual <= 2.0 * slack {
            return None;
        }
        let other = self
            .pieces
            .iter()
            .enumerate()
            .filter(|(c, _)| *c != self.circuit)
            .find(|(_, piece)| {
                piece
                    .curve
                    .iter()
                    .any(|&q| dist(self, q) < slack.max(0.5 * residual))
            });
        if let Some((c, _)) = other {
            return Some(format!(
                "That is the other assembly, circuit {} of the C-space: no motion of this linkage reaches it. Take it apart and put it together the other way (the dashed ghost) to get there.",
                c + 1
            ));
        }
        (self.at_toggle() && it == Item::Crank).then(|| {
            format!(
                "Toggle: the crank stops at θ2 = {:.1}°, where the coupler and the rocker are in line; it can only turn back.",
                deg(self.config().theta2)
            )
        })
    }

    /// The chart's point dragged to (θ2, θ4) degrees: along the circuit, as on the workspace.
    pub fn chart_to(&mut self, d2: f64, d4: f64) {
        let (t2, t4) = (rad(d2), rad(d4));
        let dist = move |_: &Self, q: Config| hypot(wrap_pi(q.theta2 - t2), wrap_pi(q.theta4 - t4));
        self.follow(dist, rad(4.0), Item::Coupler);
    }

    /// A click on the chart: onto the current circuit's nearest point when it is within `near` degrees (one
    /// circuit is one piece of C-space: moving along it is a motion), the other assembly's sentence when another
    /// circuit is nearer.
    pub fn chart_click(&mut self, d2: f64, d4: f64, near: f64) -> bool {
        let (t2, t4) = (rad(d2), rad(d4));
        let dist = |q: &Config| hypot(wrap_pi(q.theta2 - t2), wrap_pi(q.theta4 - t4));
        let nearest = |piece: &Piece| {
            piece
                .curve
                .iter()
                .enumerate()
                .map(|(k, q)| (k, dist(q)))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .unwrap_or((0, f64::INFINITY))
        };
        let (k, d) = nearest(&self.pieces[self.circuit]);
        let other = (0..self.pieces.len())
            .filter(|&c| c != self.circuit)
            .map(|c| (c, nearest(&self.pieces[c]).1))
            .min_by(|a, b| a.1.total_cmp(&b.1));
        if let Some((c, _)) = other.filter(|o| o.1 < d && o.1 <= rad(near)) {
            self.notice = Some(format!(
                "That is circuit {} of the C-space, the other assembly: no motion of this linkage reaches it. Take it apart and put it together the other way to get there.",
                c + 1
            ));
            return true;
        }
        if d > rad(near) {
            return false;
        }
        self.p = k as f64 / CURVE_SAMPLES as f64;
        self.chart_to(d2, d4);
        self.dragging_chart = true;
        true
    }

    /// One arrow key along the circuit: 1/360 of a unit of p (Shift: 1/36), passing through the toggles.
    pub fn step_along(&mut self, forward: bool, big: bool) {
        self.step_along_by(if big { 10.0 } else { 1.0 } / 360.0 * if forward { 1.0 } else { -1.0 });
    }

    /// Along the circuit by dp (units of p), passing through the toggles.
    pub fn step_along_by(&mut self, dp: f64) {
        let per = self.walk().period();
        let p = self.p + dp;
        self.p = p - per * floor(p / per);
        self.notice = None;
    }

    /// The block moved by (dx, dy) m.
    pub fn nudge_block(&mut self, dx: f64, dy: f64) -> bool {
        let Some(b) = self.block else { return false };
        // To the micrometre, so that 0.7 + 0.1 reads 0.8 in a permalink.
        let um = |x: f64| (x * 1e6).round() / 1e6;
        self.set_block(Some(v2(um(b.x + dx), um(b.y + dy))));
        true
    }

    /// Play on or off. Starting at a toggle the crank is driven back the way it came.
    pub fn set_playing(&mut self, on: bool) {
        if on && self.at_toggle() {
            let s_end_b = matches!(self.walk(), Walk::Swing { .. }) && (self.p - 1.0).abs() < 1e-9;
            self.drive = if s_end_b { -1.0 } else { 1.0 };
        }
        self.playing = on;
        if on {
            self.notice = None;
        }
    }

    /// One frame of Play: the crank turns by `PLAY_DEG_PER_S`·dt degrees; it stops at a toggle (a limit of the
    /// crank) or where a link would meet the block.
    pub fn play_step(&mut self, dt: f64) -> bool {
        if !self.playing {
            return false;
        }
        let w = self.walk();
        let dt2 = rad(PLAY_DEG_PER_S * dt.clamp(0.0, 0.1)) * self.drive;
        let (p_next, toggle) = self.crank_by(w, dt2);
        let hits = |p: f64| {
            self.bar
                .hits(self.bar.walk_at(w, p), LINK_RADIUS, &self.obstacles())
        };
        if !hits(self.p) && hits(p_next) {
            let stop = bisect_p(&hits, self.p, p_next);
            self.p = stop;
            self.playing = false;
            self.notice = Some(format!(
                "Blocked: a link meets the block at θ2 = {:.1}°; the free C-space ends here on this arc.",
                deg(self.config().theta2)
            ));
            return true;
        }
        self.p = p_next;
        if toggle {
            self.playing = false;
            self.notice = Some(format!(
                "Toggle at θ2 = {:.1}°: the coupler and the rocker are in line, and the crank can drive no further. Play again to drive it back.",
                deg(self.config().theta2)
            ));
        }
        true
    }

    /// The parameter after turning the crank by dθ2 (radians) along the walk, and whether a toggle stopped it.
    fn crank_by(&self, w: Walk, dt2: f64) -> (f64, bool) {
        match w {
            Walk::Round { .. } => (self.p + dt2 / (2.0 * PI), false),
            Walk::Touching { .. } => {
                let half = if self.p >= 1.0 { 1.0 } else { 0.0 };
                let s = self.p - half + dt2 / (2.0 * PI);
                (half + s - floor(s), false)
            }
            Walk::Swing { a, b } => {
                let (s, back) = if self.p <= 1.0 {
                    (self.p, false)
                } else {
                    (2.0 - self.p, true)
                };
                let t = a + (b - a) * 0.5 * (1.0 - cos(PI * s)) + dt2;
                let t = t.clamp(a, b);
                let s2 = cspace::math::acos_clamped(1.0 - 2.0 * (t - a) / (b - a)) / PI;
                let toggle = (dt2 > 0.0 && t >= b) || (dt2 < 0.0 && t <= a);
                (if back { 2.0 - s2 } else { s2 }, toggle)
            }
        }
    }
}

impl Default for LinkageModel {
    fn default() -> Self {
        Self::new()
    }
}

/// The configurations of a walk over the parameter interval [p0, p1], `CURVE_SAMPLES` per unit of p.
fn sample(bar: &FourBar, w: Walk, [p0, p1]: [f64; 2]) -> Vec<Config> {
    let n = ((p1 - p0) * CURVE_SAMPLES as f64).ceil().max(1.0) as usize;
    (0..=n)
        .map(|k| bar.walk_at(w, p0 + (p1 - p0) * k as f64 / n as f64))
        .collect()
}

/// The minimum of f on [a, b], by golden section.
fn golden_min(f: &impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let r = 0.5 * (sqrt(5.0) - 1.0);
    for _ in 0..50 {
        let (c, d) = (b - r * (b - a), a + r * (b - a));
        if f(c) < f(d) {
            b = d;
        } else {
            a = c;
        }
    }
    0.5 * (a + b)
}

/// The last free parameter between a free `p0` and a blocked `p1`, by bisection.
fn bisect_p(hits: &impl Fn(f64) -> bool, mut p0: f64, mut p1: f64) -> f64 {
    for _ in 0..60 {
        let m = 0.5 * (p0 + p1);
        if hits(m) {
            p1 = m;
        } else {
            p0 = m;
        }
    }
    p0
}
