//! The translation scene's JSON format (docs/scene-format.md, "Translation at a heading"), validated with the
//! Workbench scene's rules and messages: obstacles as `rect` or convex counterclockwise `polygon`, the robot a
//! convex counterclockwise polygon about its reference point, `bounds` a box, start and goal inside it.
use alloc::string::{String, ToString};
use alloc::vec::Vec;

use serde::{Deserialize, Serialize};

use super::TranslationScene;
use crate::math::rad;
use crate::math::Vec2;
use crate::scene::json::{obstacles_from, polygon_from, ObstacleJson};
use crate::scene::{check_number, field, SceneError};

#[derive(Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct TranslationJson {
    robot: Vec<[f64; 2]>,
    obstacles: Vec<ObstacleJson>,
    bounds: [f64; 4],
    #[serde(default)]
    theta_deg: f64,
    start: [f64; 2],
    goal: [f64; 2],
    /// Free text, ignored (presets.json carries it).
    #[serde(default, skip_serializing)]
    #[allow(dead_code)]
    about: Option<String>,
}

impl TranslationScene {
    /// Parse and validate a translation scene from its JSON text.
    ///
    /// # Errors
    /// Malformed JSON (with line and column), unknown or missing fields, non-finite or absurd numbers, invalid
    /// polygons and rects, an empty box, a start or goal outside it.
    pub fn from_json(text: &str) -> Result<TranslationScene, SceneError> {
        if text.len() > 4_000_000 {
            return Err(SceneError::Json(
                "the text is over 4 MB; a scene is a few kB".to_string(),
            ));
        }
        let raw: TranslationJson = serde_json::from_str(text).map_err(|e| {
            SceneError::Json(e.to_string().replace(
                "struct TranslationJson",
                "a translation scene {robot, obstacles, bounds, theta_deg?, start, goal}",
            ))
        })?;
        let at = |what: &str| alloc::format!("robot {what}");
        let robot = polygon_from(&at, &raw.robot)?.map_err(|reason| SceneError::Polygon {
            obstacle: "robot".to_string(),
            reason,
        })?;
        let obstacles = obstacles_from(raw.obstacles)?;
        let bounds = bounds_from(raw.bounds)?;
        let theta = rad(check_number("theta_deg", raw.theta_deg)?);
        let start = point_in("start", raw.start, bounds)?;
        let goal = point_in("goal", raw.goal, bounds)?;
        Ok(TranslationScene {
            robot,
            obstacles,
            bounds,
            theta,
            start,
            goal,
        })
    }
}

impl TranslationScene {
    /// The scene as JSON in the same format (obstacles as polygons).
    pub fn to_json(&self) -> String {
        let pts =
            |p: &crate::polygon::ConvexPolygon| p.vertices().iter().map(|v| [v.x, v.y]).collect();
        let raw = TranslationJson {
            robot: pts(&self.robot),
            obstacles: self
                .obstacles
                .iter()
                .map(|o| ObstacleJson::polygon(&o.name, pts(&o.polygon)))
                .collect(),
            bounds: self.bounds,
            theta_deg: crate::math::deg_clean(self.theta),
            start: [self.start.x, self.start.y],
            goal: [self.goal.x, self.goal.y],
            about: None,
        };
        serde_json::to_string(&raw).unwrap_or_default()
    }
}

/// [xmin, ymin, xmax, ymax] with xmin < xmax and ymin < ymax.
fn bounds_from(b: [f64; 4]) -> Result<[f64; 4], SceneError> {
    for (c, v) in ["xmin", "ymin", "xmax", "ymax"].iter().zip(b) {
        check_number(&alloc::format!("bounds {c}"), v)?;
    }
    if b[0] >= b[2] || b[1] >= b[3] {
        return Err(field(
            "bounds",
            alloc::format!(
                "{b:?} is empty; give [xmin, ymin, xmax, ymax] with xmin < xmax and ymin < ymax"
            ),
        ));
    }
    Ok(b)
}

/// A point inside the closed box.
fn point_in(name: &str, [x, y]: [f64; 2], b: [f64; 4]) -> Result<Vec2, SceneError> {
    check_number(&alloc::format!("{name} x"), x)?;
    check_number(&alloc::format!("{name} y"), y)?;
    if !(b[0]..=b[2]).contains(&x) || !(b[1]..=b[3]).contains(&y) {
        return Err(field(
            name,
            alloc::format!(
                "[{x}, {y}] is outside bounds {b:?}; the reference point ranges over bounds"
            ),
        ));
    }
    Ok(Vec2::new(x, y))
}
