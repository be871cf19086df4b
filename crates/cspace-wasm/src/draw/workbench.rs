//! The Workbench as the arm widgets draw it (§3.2.2): the obstacles in slate with their names, an arm of capsule
//! links (a dashed ghost at the hovered configuration, links in collision in the danger colour over the blue,
//! joints, tip and base) and a collision said in words at the top left.
use cspace::{v2, Scene, Vec2};

use super::{key, Align, Focus, Font, Key, Mark, Pen, Stroke};

/// The obstacles, the `hot` one darker (under the pointer or dragged), the `ringed` one outlined in amber (the one
/// the arrow keys move while the canvas has the keyboard). Their names come after the arm ([`obstacle_names`]).
pub fn obstacles(pen: &mut Pen, scene: &Scene, hot: Option<usize>, ringed: Option<usize>) {
    pen.role(Focus::Obstacle);
    for (k, o) in scene.obstacles.iter().enumerate() {
        let c = if hot == Some(k) {
            pen.pal.slate_hot
        } else {
            pen.pal.slate
        };
        pen.fill_poly(o.polygon.vertices(), c);
        if ringed == Some(k) {
            pen.stroke_poly(o.polygon.vertices(), true, Stroke::new(pen.pal.amber, 2.5));
        }
    }
}

/// Each obstacle named above itself (or below, if that is taken), once the arm is drawn: the names keep clear of
/// its links, joints and tip, and read over them (a name placed first sat under the tip's handle).
pub fn obstacle_names(pen: &mut Pen, scene: &Scene) {
    pen.role(Focus::Obstacle);
    for o in &scene.obstacles {
        let (lo, hi) = o.polygon.aabb();
        let c = o.polygon.centroid();
        let (x, top) = pen.px(v2(c.x, hi.y));
        let (_, bottom) = pen.px(v2(c.x, lo.y));
        let ink = pen.pal.ink;
        pen.label(
            &o.name,
            Font::new(12.0),
            ink,
            &[
                (x, top - 5.0, Align::Center),
                (x, bottom + 15.0, Align::Center),
            ],
        );
    }
}

/// An arm: the ghost at the hovered configuration (its joints, and whether it collides) dashed, then the arm's
/// `joints` with the `colliding` links (0-based) drawn wider in the danger colour, its joints, tip ring and base.
/// `width` is the drawn link width in pixels.
pub fn arm(
    pen: &mut Pen,
    joints: &[Vec2],
    colliding: &[usize],
    width: f64,
    ghost: Option<(&[Vec2], bool)>,
) {
    pen.role(Focus::Robot);
    if let Some((g, hits)) = ghost {
        let c = if hits {
            pen.pal.danger.a(0.75)
        } else {
            pen.pal.robot.a(0.45)
        };
        pen.stroke_poly(g, false, Stroke::new(c, width).dashed(6.0, 5.0));
    }
    let robot = pen.pal.robot;
    pen.stroke_poly(joints, false, Stroke::new(robot, width));
    for &link in colliding {
        pen.stroke_poly(
            &joints[link..=link + 1],
            false,
            Stroke::new(pen.pal.danger, width + 3.0),
        );
    }
    pen.keep_clear_path(joints, width / 2.0 + 1.0);
    for (k, &p) in joints.iter().enumerate() {
        if k + 1 == joints.len() {
            pen.dot(p, 7.0, pen.pal.bg);
            pen.ring(p, 7.0, Stroke::new(robot, 2.5));
        } else {
            pen.dot(p, 4.0, pen.pal.ink);
        }
        let (x, y) = pen.px(p);
        pen.labels.keep_clear(x, y, 7.0);
    }
    pen.base(v2(0.0, 0.0));
}

/// "Collision: link 2 meets the block", pinned at the top left while `contacts` (link, obstacle) is not empty.
pub fn collision_banner(pen: &mut Pen, scene: &Scene, contacts: &[(usize, usize)]) {
    let Some(&(link, k)) = contacts.first() else {
        return;
    };
    let more = if contacts.len() > 1 {
        " (and more)"
    } else {
        ""
    };
    let text = format!(
        "Collision: link {} meets {}{more}",
        link + 1,
        scene.obstacles[k].name
    );
    pen.pin(
        &text,
        Font::bold(13.0),
        pen.pal.danger,
        (10.0, 20.0, Align::Left),
    );
}

/// The legend's line for the block under the pointer.
pub fn hot_block_key() -> Key {
    key("--cs-slate-hot", Mark::Fill, "the block under the pointer")
}

/// The legend's line for the ring around the block the arrow keys move.
pub fn picked_block_key() -> Key {
    key(
        "--cs-amber",
        Mark::Ring,
        "outline: the block the arrow keys move",
    )
}

/// The legend's line for the arm's base symbol.
pub fn base_key() -> Key {
    key(
        "--cs-robot",
        Mark::Dot,
        "triangle on hatching: the arm's base, its fixed first joint",
    )
}
