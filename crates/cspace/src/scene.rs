//! The Workbench: an arm, named convex obstacles, a raster and an optional query, and its one JSON format
//! (`docs/scene-format.md`). Every rejection names the field or obstacle, says what is wrong and what is accepted.
use alloc::string::{String, ToString};
use alloc::vec::Vec;
use core::fmt;

use crate::math::Vec2;
use crate::polygon::{ConvexPolygon, PolygonError};
use crate::robot::{Arm, T2};

/// A named convex obstacle.
#[derive(Debug, Clone, PartialEq)]
pub struct Obstacle {
    pub name: String,
    pub polygon: ConvexPolygon,
}

/// The query: a start and a goal configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Query {
    pub start: T2,
    pub goal: T2,
}

/// Raster sizes accepted per axis.
pub const RASTER_MIN: usize = 8;
pub const RASTER_MAX: usize = 1440;

/// The thickest link a scene may have (its radius, m): the Morph's thickness control goes as far.
pub const LINK_RADIUS_MAX: f64 = 0.1;

/// A Workbench scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    pub arm: Arm,
    pub obstacles: Vec<Obstacle>,
    pub n1: usize,
    pub n2: usize,
    pub query: Option<Query>,
}

/// Why a scene was refused. `Display` is the one message every surface shows.
#[derive(Debug, Clone, PartialEq)]
pub enum SceneError {
    /// The text is not valid JSON, or has the wrong shape; carries serde's message with line and column.
    Json(String),
    /// A field holds a bad value.
    Field { field: String, problem: String },
    /// An obstacle's polygon is invalid.
    Polygon {
        obstacle: String,
        reason: PolygonError,
    },
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SceneError::Json(m) => write!(f, "scene JSON: {m}"),
            SceneError::Field { field, problem } => write!(f, "scene field `{field}`: {problem}"),
            SceneError::Polygon { obstacle, reason } => {
                write!(f, "obstacle \"{obstacle}\" {reason}")
            }
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for SceneError {}

pub(crate) fn field(field: &str, problem: impl Into<String>) -> SceneError {
    SceneError::Field {
        field: field.to_string(),
        problem: problem.into(),
    }
}

#[cfg(feature = "serde")]
pub(crate) fn check_number(name: &str, x: f64) -> Result<f64, SceneError> {
    if !x.is_finite() {
        return Err(field(
            name,
            alloc::format!("{x} is not a finite number; give a number between -1e6 and 1e6"),
        ));
    }
    if x.abs() > 1e6 {
        return Err(field(
            name,
            alloc::format!("{x} is absurd; numbers must lie between -1e6 and 1e6"),
        ));
    }
    Ok(x)
}

impl Scene {
    /// A scene from parts, validated the same way as the JSON.
    ///
    /// # Errors
    /// A [`SceneError`] naming the bad part.
    pub fn try_new(
        arm: Arm,
        obstacles: Vec<Obstacle>,
        n1: usize,
        n2: usize,
        query: Option<Query>,
    ) -> Result<Self, SceneError> {
        if arm.links() < 2 {
            return Err(field("arm.lengths", "give two or more link lengths"));
        }
        for (k, &l) in arm.lengths().iter().enumerate() {
            if !(l > 0.0) {
                return Err(field(
                    &alloc::format!("arm.lengths[{k}]"),
                    alloc::format!("{l} is not positive; link lengths must be > 0"),
                ));
            }
        }
        for (name, n) in [("raster.n1", n1), ("raster.n2", n2)] {
            if !(RASTER_MIN..=RASTER_MAX).contains(&n) {
                return Err(field(
                    name,
                    alloc::format!(
                        "{n} cells is out of range; use {RASTER_MIN}…{RASTER_MAX} cells per axis"
                    ),
                ));
            }
        }
        Ok(Scene {
            arm,
            obstacles,
            n1,
            n2,
            query,
        })
    }

    /// The obstacle polygons in order.
    pub fn polygons(&self) -> impl Iterator<Item = &ConvexPolygon> {
        self.obstacles.iter().map(|o| &o.polygon)
    }

    /// Which (link, obstacle) pairs touch at joint angles q (0-based; empty when q is free).
    pub fn contacts_at(&self, q: &[f64]) -> Vec<(usize, usize)> {
        let joints = self.arm.joints(q);
        let r = self.arm.radius();
        let mut out = Vec::new();
        for k in 0..self.arm.links() {
            for (o, ob) in self.obstacles.iter().enumerate() {
                if crate::polygon::capsule_hits(joints[k], joints[k + 1], r, &ob.polygon) {
                    out.push((k, o));
                }
            }
        }
        out
    }

    /// Whether q collides with some obstacle.
    pub fn collides(&self, q: &[f64]) -> bool {
        !self.contacts_at(q).is_empty()
    }

    /// Replace obstacle k's polygon by its translate so that its centroid is at `centre`.
    pub fn move_obstacle_to(&mut self, k: usize, centre: Vec2) -> bool {
        match self.obstacles.get_mut(k) {
            Some(o) if centre.x.is_finite() && centre.y.is_finite() && centre.amax() <= 1e6 => {
                let c = o.polygon.centroid();
                o.polygon = o.polygon.translated(centre - c);
                true
            }
            _ => false,
        }
    }

    /// Half the side of the square about the base that a workspace view shows: a little more than the arm's reach,
    /// or every obstacle, whichever is larger.
    pub fn view_half_width(&self) -> f64 {
        let reach = self.arm.reach() * 1.12 + 0.05;
        let far = self
            .obstacles
            .iter()
            .flat_map(|o| o.polygon.vertices())
            .fold(0.0f64, |m, v| m.max(v.amax()));
        reach.max(far * 1.05)
    }

    /// [`Scene::move_obstacle_to`], with the centre clamped so that the whole obstacle stays inside the square of
    /// half-side `half` about the base (a dragged obstacle cannot be lost off the view).
    pub fn move_obstacle_within(&mut self, k: usize, centre: Vec2, half: f64) -> bool {
        let Some(o) = self.obstacles.get(k) else {
            return false;
        };
        if !(centre.x.is_finite() && centre.y.is_finite()) {
            return false;
        }
        let (lo, hi) = o.polygon.aabb();
        let at = o.polygon.centroid();
        let keep = |x: f64, lo: f64, hi: f64, at: f64| {
            x.max(-half + at - lo)
                .min((half - (hi - at)).max(-half + at - lo))
        };
        let c = Vec2::new(
            keep(centre.x, lo.x, hi.x, at.x),
            keep(centre.y, lo.y, hi.y, at.y),
        );
        self.move_obstacle_to(k, c)
    }
}

#[cfg(feature = "serde")]
pub(crate) mod json {
    use super::*;
    use serde::{Deserialize, Serialize};

    #[derive(Deserialize, Serialize)]
    #[serde(deny_unknown_fields)]
    struct ArmJson {
        lengths: Vec<f64>,
        #[serde(default)]
        link_radius: f64,
    }
    #[derive(Deserialize, Serialize)]
    #[serde(deny_unknown_fields)]
    pub(crate) struct ObstacleJson {
        #[serde(default, skip_serializing_if = "Option::is_none")]
        name: Option<String>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        rect: Option<[f64; 4]>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        polygon: Option<Vec<[f64; 2]>>,
    }
    impl ObstacleJson {
        /// A named polygon obstacle, as `to_json` writes obstacles.
        pub(crate) fn polygon(name: &str, vs: Vec<[f64; 2]>) -> ObstacleJson {
            ObstacleJson {
                name: Some(name.to_string()),
                rect: None,
                polygon: Some(vs),
            }
        }
    }
    #[derive(Deserialize, Serialize)]
    #[serde(deny_unknown_fields)]
    struct RasterJson {
        n1: i64,
        n2: i64,
    }
    #[derive(Deserialize, Serialize)]
    #[serde(deny_unknown_fields)]
    struct QueryJson {
        start_deg: [f64; 2],
        goal_deg: [f64; 2],
    }
    #[derive(Deserialize, Serialize)]
    #[serde(deny_unknown_fields)]
    struct SceneJson {
        arm: ArmJson,
        obstacles: Vec<ObstacleJson>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        raster: Option<RasterJson>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        query: Option<QueryJson>,
        /// Free text, ignored (presets.json carries it).
        #[serde(default, skip_serializing)]
        #[allow(dead_code)]
        about: Option<String>,
    }

    /// serde's message with our internal type names replaced by what an author writes.
    fn plain_serde_message(m: &str) -> String {
        let mut s = String::from(m);
        for (from, to) in [
            (
                "struct SceneJson",
                "a scene object {arm, obstacles, raster?, query?}",
            ),
            ("struct ArmJson", "an arm object {lengths, link_radius?}"),
            (
                "struct ObstacleJson",
                "an obstacle object {name?, rect | polygon}",
            ),
            ("struct RasterJson", "a raster object {n1, n2}"),
            ("struct QueryJson", "a query object {start_deg, goal_deg}"),
        ] {
            s = s.replace(from, to);
        }
        s
    }

    impl Scene {
        /// Parse and validate a scene from its JSON text.
        ///
        /// # Errors
        /// Malformed JSON (with line and column), unknown or missing fields, non-finite or absurd numbers,
        /// invalid polygons and rects, negative radius or lengths, rasters outside 8…1440.
        pub fn from_json(text: &str) -> Result<Scene, SceneError> {
            if text.len() > 4_000_000 {
                return Err(SceneError::Json(
                    "the text is over 4 MB; a scene is a few kB".to_string(),
                ));
            }
            let raw: SceneJson = serde_json::from_str(text)
                .map_err(|e| SceneError::Json(plain_serde_message(&e.to_string())))?;
            let arm = arm_from(raw.arm)?;
            let obstacles = obstacles_from(raw.obstacles)?;
            let (n1, n2) = raster_from(raw.raster)?;
            let query = query_from(raw.query)?;
            Scene::try_new(arm, obstacles, n1, n2, query)
        }

        /// The scene as JSON in the same format (obstacles as polygons).
        pub fn to_json(&self) -> String {
            let deg = crate::math::deg;
            let raw = SceneJson {
                arm: ArmJson {
                    lengths: self.arm.lengths().to_vec(),
                    link_radius: self.arm.radius(),
                },
                obstacles: self
                    .obstacles
                    .iter()
                    .map(|o| ObstacleJson {
                        name: Some(o.name.clone()),
                        rect: None,
                        polygon: Some(o.polygon.vertices().iter().map(|v| [v.x, v.y]).collect()),
                    })
                    .collect(),
                raster: Some(RasterJson {
                    n1: self.n1 as i64,
                    n2: self.n2 as i64,
                }),
                query: self.query.map(|q| QueryJson {
                    start_deg: [deg(q.start.th1()), deg(q.start.th2())],
                    goal_deg: [deg(q.goal.th1()), deg(q.goal.th2())],
                }),
                about: None,
            };
            serde_json::to_string(&raw).unwrap_or_default()
        }
    }

    /// The arm: two or more positive lengths and a radius ≥ 0.
    fn arm_from(raw: ArmJson) -> Result<Arm, SceneError> {
        let lengths = raw.lengths;
        if lengths.len() < 2 {
            return Err(field(
                "arm.lengths",
                alloc::format!(
                    "has {} entries; give two or more link lengths",
                    lengths.len()
                ),
            ));
        }
        for (k, &l) in lengths.iter().enumerate() {
            let name = alloc::format!("arm.lengths[{k}]");
            check_number(&name, l)?;
            if l <= 0.0 {
                return Err(field(
                    &name,
                    alloc::format!("{l} is not positive; link lengths must be > 0 m"),
                ));
            }
        }
        let r = check_number("arm.link_radius", raw.link_radius)?;
        if !(0.0..=LINK_RADIUS_MAX).contains(&r) {
            let what = if r < 0.0 {
                "is negative"
            } else {
                "is thicker than the widgets draw"
            };
            return Err(field(
                "arm.link_radius",
                alloc::format!(
                    "{r} {what}; the link radius must be 0 to {LINK_RADIUS_MAX} m (left out, it is 0: links of zero thickness)"
                ),
            ));
        }
        Arm::try_new(lengths, r).map_err(|e| field("arm", e.to_string()))
    }

    /// At most 256 named obstacles, each a valid rect or convex counterclockwise polygon.
    pub(crate) fn obstacles_from(raw: Vec<ObstacleJson>) -> Result<Vec<Obstacle>, SceneError> {
        if raw.len() > 256 {
            return Err(field(
                "obstacles",
                alloc::format!("has {} entries; at most 256 obstacles", raw.len()),
            ));
        }
        raw.into_iter()
            .enumerate()
            .map(|(k, o)| obstacle_from(k, o))
            .collect()
    }

    /// Obstacle k, named `#k+1` when it has no name.
    fn obstacle_from(k: usize, o: ObstacleJson) -> Result<Obstacle, SceneError> {
        let name = o.name.unwrap_or_else(|| alloc::format!("#{}", k + 1));
        let at = |what: &str| alloc::format!("obstacles[{k}] (\"{name}\").{what}");
        let polygon = match (o.rect, o.polygon) {
            (Some(_), Some(_)) => return Err(field(&at("rect"), "an obstacle has either `rect` or `polygon`, not both")),
            (None, None) => return Err(field(&at("rect"), "missing: give `rect` [xmin, ymin, xmax, ymax] or a convex counterclockwise `polygon`")),
            (Some(r), None) => rect_from(&at, r)?,
            (None, Some(vs)) => polygon_from(&at, &vs)?,
        };
        let polygon = polygon.map_err(|reason| SceneError::Polygon {
            obstacle: name.clone(),
            reason,
        })?;
        Ok(Obstacle { name, polygon })
    }

    pub(crate) type Built = Result<ConvexPolygon, PolygonError>;

    fn rect_from(
        at: &dyn Fn(&str) -> String,
        [x0, y0, x1, y1]: [f64; 4],
    ) -> Result<Built, SceneError> {
        for (c, v) in ["xmin", "ymin", "xmax", "ymax"]
            .iter()
            .zip([x0, y0, x1, y1])
        {
            check_number(&at(&alloc::format!("rect {c}")), v)?;
        }
        if x0 >= x1 {
            return Err(field(
                &at("rect"),
                alloc::format!(
                    "xmin {x0} ≥ xmax {x1}; a rect is [xmin, ymin, xmax, ymax] with xmin < xmax"
                ),
            ));
        }
        if y0 >= y1 {
            return Err(field(
                &at("rect"),
                alloc::format!(
                    "ymin {y0} ≥ ymax {y1}; a rect is [xmin, ymin, xmax, ymax] with ymin < ymax"
                ),
            ));
        }
        Ok(ConvexPolygon::try_rect(x0, y0, x1, y1))
    }

    pub(crate) fn polygon_from(
        at: &dyn Fn(&str) -> String,
        vs: &[[f64; 2]],
    ) -> Result<Built, SceneError> {
        if vs.len() > 1000 {
            return Err(field(
                &at("polygon"),
                alloc::format!("has {} vertices; at most 1000", vs.len()),
            ));
        }
        for (v, p) in vs.iter().enumerate() {
            check_number(&at(&alloc::format!("polygon[{v}]")), p[0])?;
            check_number(&at(&alloc::format!("polygon[{v}]")), p[1])?;
        }
        Ok(ConvexPolygon::try_new(
            vs.iter().map(|p| Vec2::new(p[0], p[1])).collect(),
        ))
    }

    fn raster_from(raw: Option<RasterJson>) -> Result<(usize, usize), SceneError> {
        let Some(RasterJson { n1, n2 }) = raw else {
            return Ok((360, 360));
        };
        for (f, n) in [("raster.n1", n1), ("raster.n2", n2)] {
            if !(RASTER_MIN as i64..=RASTER_MAX as i64).contains(&n) {
                return Err(field(
                    f,
                    alloc::format!(
                        "{n} cells is out of range; use {RASTER_MIN}…{RASTER_MAX} cells per axis"
                    ),
                ));
            }
        }
        Ok((n1 as usize, n2 as usize))
    }

    fn query_from(raw: Option<QueryJson>) -> Result<Option<Query>, SceneError> {
        let Some(q) = raw else { return Ok(None) };
        for (f, v) in [
            ("query.start_deg", q.start_deg),
            ("query.goal_deg", q.goal_deg),
        ] {
            for x in v {
                check_number(f, x)?;
            }
        }
        Ok(Some(Query {
            start: T2::from_deg(q.start_deg[0], q.start_deg[1]),
            goal: T2::from_deg(q.goal_deg[0], q.goal_deg[1]),
        }))
    }
}
