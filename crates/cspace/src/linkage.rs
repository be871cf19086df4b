//! Closed chains (§3.3, Choset problem 3.7): the planar four-bar linkage, its configuration space as a curve on the
//! torus T² of (θ2, θ4), Grashof's rule as a count of that curve's pieces, and Grübler's formula.
//!
//! Norton's convention (`docs/linkage.md`): ground pivots O2 = (0, 0) and O4 = (r1, 0); the crank r2 turns about O2
//! at angle θ2 from +x, so A = r2·u(θ2); the rocker r4 turns about O4 at θ4, so B = O4 + r4·u(θ4); the coupler joins
//! them, |B − A| = r3, at angle θ3 = arg(B − A). Loop closure for a crank angle: with D = O4 − A,
//!
//! |D + r4·u(θ4)|² = r3²  ⇔  D·u(θ4) = K := (r3² − r4² − |D|²) / (2·r4)  ⇔  θ4 = arg D ± arccos(K / |D|),
//!
//! two assembly solutions while |K| ≤ |D|, none beyond. Where |K| = |D| the two meet: a limit (toggle) position,
//! where the crank turns back. The C-space is the closed set g(θ2) = |D|² − K² ≥ 0 traced along both branches; each
//! maximal θ2-interval of it is one closed curve, and with no limit at all the two branches are two curves round θ2.
use alloc::vec;
use alloc::vec::Vec;

use crate::math::{acos_clamped, atan2, cos, floor, hypot, sin, sqrt, v2, wrap_pi, Vec2, PI, TAU};
use crate::polygon::{capsule_hits, ConvexPolygon};

/// The four lengths: ground r1, crank r2, coupler r3, rocker r4 (metres).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FourBar {
    pub r: [f64; 4],
}

/// Why lengths were refused.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinkageError {
    pub r: [f64; 4],
}

impl core::fmt::Display for LinkageError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "lengths {:?} are not accepted; give four finite lengths r1 (ground), r2 (crank), r3 (coupler), r4 (rocker), each from 0.01 to 100, no one of them longer than the other three together",
            self.r
        )
    }
}

/// Grashof's classes (Norton's names): by the sign of s + l − (p + q) and which link is the shortest.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Class {
    /// Shortest link the crank: the crank turns fully, the rocker swings.
    CrankRocker,
    /// Shortest link the rocker: the rocker turns fully, the crank swings.
    RockerCrank,
    /// Shortest link the ground: both turn fully.
    DoubleCrank,
    /// Shortest link the coupler: both swing (Grashof).
    DoubleRocker,
    /// s + l > p + q: no link turns fully relative to another (a triple rocker).
    NonGrashof,
    /// s + l = p + q: the two circuits touch at a singular configuration.
    ChangePoint,
}

impl Class {
    pub fn name(self) -> &'static str {
        match self {
            Class::CrankRocker => "crank-rocker",
            Class::RockerCrank => "rocker-crank",
            Class::DoubleCrank => "double-crank",
            Class::DoubleRocker => "double-rocker",
            Class::NonGrashof => "non-Grashof",
            Class::ChangePoint => "change point",
        }
    }
}

/// One closed curve of the C-space: the θ2 interval it spans (None when it goes all the way round θ2), the θ4 range
/// it covers (None when it goes all the way round θ4), whether it wraps each axis, and the branch it starts on.
#[derive(Debug, Clone, PartialEq)]
pub struct Circuit {
    /// [start, end] of its θ2 interval, radians, going counterclockwise (end may exceed π); None: all of S¹.
    pub theta2: Option<[f64; 2]>,
    /// [min, max] of θ4 along it, radians (as an interval possibly past π); None: it winds round θ4.
    pub theta4: Option<[f64; 2]>,
    pub wraps: [bool; 2],
    /// How a parameter p walks round it ([`FourBar::walk_at`]).
    pub walk: Walk,
}

/// How a circuit is walked by a parameter p, periodic with [`Walk::period`]: every p is one exact configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Walk {
    /// Between two crank limits a and b: p ∈ [0, 1] out along branch 0, p ∈ [1, 2] back along branch 1, with
    /// θ2 = a + (b − a)(1 − cos πs)/2 so that the rocker moves smoothly through the folds (θ4 − θ4(a) ∝ √(θ2 − a)).
    Swing { a: f64, b: f64 },
    /// All the way round θ2 on one branch, from θ2 = −π: p ∈ [0, 1).
    Round { branch: usize },
    /// A change point's two branches, joined where they touch at θ2 = `at`: branch 0 for p ∈ [0, 1), then branch 1.
    Touching { at: f64 },
}

impl Walk {
    /// The length of one trip round the circuit in p.
    pub fn period(self) -> f64 {
        match self {
            Walk::Round { .. } => 1.0,
            _ => 2.0,
        }
    }
}

/// One configuration of the chain: crank θ2, rocker θ4 (radians, in (−π, π]) and the assembly branch (0: θ4 =
/// arg D + arccos(K/|D|), 1: minus).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Config {
    pub theta2: f64,
    pub theta4: f64,
    pub branch: usize,
}

/// The joints of a configuration: the ground pivots O2 and O4, the crank tip A and the rocker tip B.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Joints {
    pub o2: Vec2,
    pub a: Vec2,
    pub b: Vec2,
    pub o4: Vec2,
}

/// Tolerance of the change-point test on the Grashof excess.
pub const CHANGE_POINT_TOL: f64 = 1e-12;

impl FourBar {
    /// Validated lengths.
    ///
    /// # Errors
    /// Lengths that are not finite, outside 0.01…100, or that cannot close (one longer than the other three).
    pub fn new(r: [f64; 4]) -> Result<FourBar, LinkageError> {
        let ok = r
            .iter()
            .all(|x| x.is_finite() && (0.01..=100.0).contains(x));
        let sum: f64 = r.iter().sum();
        if !ok || r.iter().any(|&x| x >= sum - x) {
            return Err(LinkageError { r });
        }
        Ok(FourBar { r })
    }

    /// Grashof's excess s + l − (p + q): negative, a link turns fully (Grashof); positive, none does.
    pub fn excess(&self) -> f64 {
        let mut s = self.r;
        s.sort_by(|a, b| a.total_cmp(b));
        s[0] + s[3] - (s[1] + s[2])
    }

    /// The class, from the excess and the shortest link.
    pub fn class(&self) -> Class {
        let e = self.excess();
        if e.abs() <= CHANGE_POINT_TOL {
            return Class::ChangePoint;
        }
        if e > 0.0 {
            return Class::NonGrashof;
        }
        let shortest = (0..4)
            .min_by(|&a, &b| self.r[a].total_cmp(&self.r[b]))
            .unwrap_or(0);
        [
            Class::DoubleCrank,
            Class::CrankRocker,
            Class::DoubleRocker,
            Class::RockerCrank,
        ][shortest]
    }

    /// D = O4 − A and K for a crank angle (see the module doc).
    fn dk(&self, t2: f64) -> (f64, f64, f64) {
        let [r1, r2, r3, r4] = self.r;
        let (dx, dy) = (r1 - r2 * cos(t2), -r2 * sin(t2));
        let d2 = dx * dx + dy * dy;
        (dx, dy, (r3 * r3 - r4 * r4 - d2) / (2.0 * r4))
    }

    /// g(θ2) = |D|² − K²: the two assemblies exist where g ≥ 0 and meet where g = 0.
    pub fn closure_margin(&self, t2: f64) -> f64 {
        let (dx, dy, k) = self.dk(t2);
        dx * dx + dy * dy - k * k
    }

    /// The rocker angles θ4 closing the loop at crank angle θ2, branch +1 and −1 (`arg D ± arccos(K/|D|)`), or None.
    pub fn rocker(&self, t2: f64) -> Option<[f64; 2]> {
        let (dx, dy, k) = self.dk(t2);
        let d = sqrt(dx * dx + dy * dy);
        if d == 0.0 || k.abs() > d * (1.0 + 1e-12) {
            return None;
        }
        let (phi, a) = (atan2(dy, dx), acos_clamped(k / d));
        Some([wrap_pi(phi + a), wrap_pi(phi - a)])
    }

    /// The coupler's angle θ3 = arg(B − A) at (θ2, θ4).
    pub fn coupler(&self, t2: f64, t4: f64) -> f64 {
        let [r1, r2, _, r4] = self.r;
        atan2(
            r4 * sin(t4) - r2 * sin(t2),
            r1 + r4 * cos(t4) - r2 * cos(t2),
        )
    }

    /// |B − A| − r3 at (θ2, θ4): zero on the C-space.
    pub fn closure_error(&self, t2: f64, t4: f64) -> f64 {
        let [r1, r2, r3, r4] = self.r;
        let (bx, by) = (
            r1 + r4 * cos(t4) - r2 * cos(t2),
            r4 * sin(t4) - r2 * sin(t2),
        );
        sqrt(bx * bx + by * by) - r3
    }

    /// The crank's limit angles, where g changes sign: found by a scan of 4,096 steps and bisection to 1e−14 rad,
    /// each with the sign g takes just past it (true: the assemblies begin).
    pub fn limits(&self) -> Vec<(f64, bool)> {
        const N: usize = 4096;
        let at = |k: usize| -PI + TAU * k as f64 / N as f64;
        let mut out = Vec::new();
        for k in 0..N {
            let (a, b) = (at(k), at(k + 1));
            let (ga, gb) = (self.closure_margin(a), self.closure_margin(b));
            if (ga < 0.0) != (gb < 0.0) {
                out.push((
                    bisect(|t| self.closure_margin(t) < 0.0, a, b, ga < 0.0),
                    ga < 0.0,
                ));
            }
        }
        out
    }

    /// The closed curves of the C-space (module doc): between consecutive limits where the assemblies exist, one
    /// curve; with no limit, the two branches round θ2 (a change point's touching circuits count as one curve).
    pub fn circuits(&self) -> Vec<Circuit> {
        // At a change point g only touches zero, and rounding may split the touch into two limits a hair apart.
        let limits = if self.class() == Class::ChangePoint {
            Vec::new()
        } else {
            self.limits()
        };
        if limits.is_empty() {
            if self.closure_margin(0.0) < 0.0 {
                return Vec::new();
            }
            let wraps4 = self.r[1] > self.r[0];
            let n = if self.class() == Class::ChangePoint {
                1
            } else {
                2
            };
            let touch = self.touch_angle();
            return (0..n)
                .map(|b| Circuit {
                    theta2: None,
                    theta4: (!wraps4).then(|| self.theta4_range(-PI, PI, (n == 2).then_some(b))),
                    wraps: [true, wraps4],
                    walk: if n == 2 {
                        Walk::Round { branch: b }
                    } else {
                        Walk::Touching { at: touch }
                    },
                })
                .collect();
        }
        let mut out = Vec::new();
        for (k, &(a, begins)) in limits.iter().enumerate() {
            if !begins {
                continue;
            }
            let next = limits[(k + 1) % limits.len()].0;
            let b = if next > a { next } else { next + TAU };
            // θ4 moves by 2·(α(b) − α(a)) round the curve: a full turn when one end is a fold (α = 0) and the
            // other a stretch (α = π).
            let alpha = |t: f64| {
                let (dx, dy, kk) = self.dk(t);
                acos_clamped(kk / sqrt(dx * dx + dy * dy))
            };
            let wraps4 = (alpha(a) - alpha(b)).abs() > PI / 2.0;
            out.push(Circuit {
                theta2: Some([a, b]),
                theta4: (!wraps4).then(|| self.theta4_range(a, b, None)),
                wraps: [false, wraps4],
                walk: Walk::Swing { a, b },
            });
        }
        out
    }

    /// The least and greatest θ4 over crank angles in [a, b] on one branch (or both), unwrapped from the first
    /// point: a scan of 4,096 steps refined by golden section at the extremes.
    fn theta4_range(&self, a: f64, b: f64, branch: Option<usize>) -> [f64; 2] {
        const N: usize = 4096;
        let branches: &[usize] = match branch {
            Some(0) => &[0],
            Some(_) => &[1],
            None => &[0, 1],
        };
        let reference = self
            .rocker(a + (b - a) * 0.5)
            .map_or(0.0, |r| r[branches[0]]);
        let unwrap = |t4: f64| reference + wrap_pi(t4 - reference);
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for &br in branches {
            let value = |t: f64| self.rocker(t).map(|r| unwrap(r[br]));
            let h = (b - a) / N as f64;
            // The extreme samples first, then one golden-section refinement about each.
            let (mut at_lo, mut at_hi) = ((f64::INFINITY, a), (f64::NEG_INFINITY, a));
            for k in 0..=N {
                let t = a + h * k as f64;
                if let Some(v) = value(t) {
                    if v < at_lo.0 {
                        at_lo = (v, t);
                    }
                    if v > at_hi.0 {
                        at_hi = (v, t);
                    }
                }
            }
            lo = lo.min(refine(&value, at_lo.1, h, false).min(at_lo.0));
            hi = hi.max(refine(&value, at_hi.1, h, true).max(at_hi.0));
        }
        [lo, hi]
    }
}

/// Walking the curve, the chain's joints, and obstacles cutting the curve into arcs.
impl FourBar {
    /// Where a change point's two branches touch: the crank angle of least closure margin g (a scan, then golden
    /// section).
    fn touch_angle(&self) -> f64 {
        const N: usize = 720;
        let at = |k: usize| -PI + TAU * k as f64 / N as f64;
        let k = (0..N)
            .min_by(|&i, &j| {
                self.closure_margin(at(i))
                    .total_cmp(&self.closure_margin(at(j)))
            })
            .unwrap_or(0);
        let f = |t: f64| Some(-self.closure_margin(t));
        wrap_pi(argmax(&f, at(k), TAU / N as f64))
    }

    /// θ4 on one branch at crank angle θ2, with arccos's argument clamped to [−1, 1] (at a limit rounding may
    /// leave |K| a hair above |D|).
    pub fn rocker_on(&self, t2: f64, branch: usize) -> f64 {
        let (dx, dy, k) = self.dk(t2);
        let d = sqrt(dx * dx + dy * dy).max(1e-300);
        let a = acos_clamped(k / d);
        wrap_pi(atan2(dy, dx) + if branch == 0 { a } else { -a })
    }

    /// The configuration at parameter p of a walk (p taken modulo the period).
    pub fn walk_at(&self, w: Walk, p: f64) -> Config {
        let per = w.period();
        let p = modulo(p, per);
        let (t2, branch) = match w {
            Walk::Swing { a, b } => {
                let (s, branch) = if p <= 1.0 { (p, 0) } else { (2.0 - p, 1) };
                (a + (b - a) * 0.5 * (1.0 - cos(PI * s)), branch)
            }
            Walk::Round { branch } => (-PI + TAU * p, branch),
            Walk::Touching { at } => (at + TAU * modulo(p, 1.0), usize::from(p >= 1.0)),
        };
        Config {
            theta2: wrap_pi(t2),
            theta4: self.rocker_on(t2, branch),
            branch,
        }
    }

    /// The point of the C-space nearest (θ2, θ4) on the torus: its circuit and parameter. Within a circuit's crank
    /// range the nearer of the two assemblies at θ2 wins; outside every range, the nearest limit.
    pub fn locate(&self, circuits: &[Circuit], t2: f64, t4: f64) -> Option<(usize, f64)> {
        let mut best: Option<(f64, usize, f64)> = None;
        for (c, circuit) in circuits.iter().enumerate() {
            for p in candidates(circuit.walk, t2) {
                let q = self.walk_at(circuit.walk, p);
                let d = hypot(wrap_pi(q.theta2 - t2), wrap_pi(q.theta4 - t4));
                if best.is_none_or(|b| d < b.0 - 1e-12) {
                    best = Some((d, c, p));
                }
            }
        }
        best.map(|(_, c, p)| (c, p))
    }

    /// The joints at a configuration.
    pub fn joints(&self, q: Config) -> Joints {
        let [r1, r2, _, r4] = self.r;
        Joints {
            o2: v2(0.0, 0.0),
            a: v2(r2 * cos(q.theta2), r2 * sin(q.theta2)),
            b: v2(r1 + r4 * cos(q.theta4), r4 * sin(q.theta4)),
            o4: v2(r1, 0.0),
        }
    }

    /// Whether the moving links (crank, coupler, rocker: capsules of `radius` about their axes, the exact test of
    /// [`capsule_hits`]) meet an obstacle at q.
    pub fn hits(&self, q: Config, radius: f64, obstacles: &[ConvexPolygon]) -> bool {
        let j = self.joints(q);
        obstacles.iter().any(|o| {
            capsule_hits(j.o2, j.a, radius, o)
                || capsule_hits(j.a, j.b, radius, o)
                || capsule_hits(j.o4, j.b, radius, o)
        })
    }

    /// The arcs of a circuit in collision, as parameter intervals [p0, p1] within [0, period] (an arc across p = 0
    /// is split in two): `ARC_SAMPLES` tests per unit of p, each change located by bisection to 1e−9.
    pub fn blocked_arcs(&self, w: Walk, radius: f64, obstacles: &[ConvexPolygon]) -> Vec<[f64; 2]> {
        let per = w.period();
        let n = (ARC_SAMPLES as f64 * per) as usize;
        let p_at = |k: usize| per * k as f64 / n as f64;
        let hit = |p: f64| self.hits(self.walk_at(w, p), radius, obstacles);
        let mut arcs = Vec::new();
        let mut open = hit(0.0).then_some(0.0);
        let mut prev = open.is_some();
        for k in 1..=n {
            let now = if k == n { hit(0.0) } else { hit(p_at(k)) };
            if now != prev {
                let edge = bisect(|p| hit(p) == prev, p_at(k - 1), p_at(k), true);
                match open.take() {
                    Some(start) => arcs.push([start, edge]),
                    None => open = Some(edge),
                }
                prev = now;
            }
        }
        if let Some(start) = open {
            arcs.push([start, per]);
        }
        arcs
    }
}

/// Collision tests per unit of a walk's parameter when cutting a circuit into free and blocked arcs.
pub const ARC_SAMPLES: usize = 720;
/// The links' radius as capsules in the widget and the command, m.
pub const LINK_RADIUS: f64 = 0.02;
/// Half the side of the square block of the widget and the command, m.
pub const BLOCK_HALF: f64 = 0.08;

/// How a circuit's blocked arcs ([`FourBar::blocked_arcs`]) leave it: blocked arcs (one across p = 0 counted
/// once), free arcs, and the blocked share of its parameter.
pub fn arc_counts(blocked: &[[f64; 2]], period: f64) -> (usize, usize, f64) {
    let length = blocked.iter().fold(0.0, |s, a| s + (a[1] - a[0]));
    if length >= period - 1e-12 {
        return (1, 0, 1.0);
    }
    let across = blocked.len() >= 2
        && blocked.first().is_some_and(|a| a[0] == 0.0)
        && blocked.last().is_some_and(|a| a[1] == period);
    let n = blocked.len() - usize::from(across);
    (n, n.max(1), length / period)
}

/// The parameters of a walk at crank angle θ2 (both assemblies), or its two ends when θ2 is outside its range.
fn candidates(w: Walk, t2: f64) -> Vec<f64> {
    match w {
        Walk::Swing { a, b } => {
            let u = a + modulo(wrap_pi(t2 - a), TAU);
            let t = if u <= b {
                u
            } else if u - b < a + TAU - u {
                b
            } else {
                a
            };
            let s = acos_clamped(1.0 - 2.0 * (t - a) / (b - a)) / PI;
            vec![s, 2.0 - s]
        }
        Walk::Round { .. } => vec![(wrap_pi(t2) + PI) / TAU],
        Walk::Touching { at } => {
            let s = modulo(t2 - at, TAU) / TAU;
            vec![s, 1.0 + s]
        }
    }
}

/// x modulo m, in [0, m).
fn modulo(x: f64, m: f64) -> f64 {
    x - m * floor(x / m)
}

/// The t within ±h of t0 where f is greatest, by golden-section search.
fn argmax(f: &impl Fn(f64) -> Option<f64>, t0: f64, h: f64) -> f64 {
    let g = |x: f64| f(x).unwrap_or(f64::NEG_INFINITY);
    let (mut a, mut b) = (t0 - h, t0 + h);
    let r = 0.5 * (sqrt(5.0) - 1.0);
    for _ in 0..80 {
        let (c, d) = (b - r * (b - a), a + r * (b - a));
        if g(c) > g(d) {
            b = d;
        } else {
            a = c;
        }
    }
    0.5 * (a + b)
}

/// The point in [a, b] where `below(t)` changes, by bisection; `starts_below` is its value at a.
fn bisect(below: impl Fn(f64) -> bool, mut a: f64, mut b: f64, starts_below: bool) -> f64 {
    while b - a > 1e-14 {
        let m = 0.5 * (a + b);
        if below(m) == starts_below {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// The extreme (max when `max`) of f near t within ±h, by golden-section search.
fn refine(f: &impl Fn(f64) -> Option<f64>, t: f64, h: f64, max: bool) -> f64 {
    let sign = if max { 1.0 } else { -1.0 };
    let g = |x: f64| f(x).map_or(f64::NEG_INFINITY, |v| sign * v);
    sign * g(argmax(&|x| Some(g(x)), t, h)).max(g(t))
}

/// Grübler's formula for planar mechanisms: M = 3·(n − 1 − k) + Σ fᵢ for n links (the ground among them) and k joints
/// with fᵢ freedoms each (1 for a revolute or a prismatic joint).
pub fn gruebler(links: usize, joint_freedoms: &[u32]) -> i64 {
    let k = joint_freedoms.len() as i64;
    3 * (links as i64 - 1 - k) + joint_freedoms.iter().map(|&f| f as i64).sum::<i64>()
}
