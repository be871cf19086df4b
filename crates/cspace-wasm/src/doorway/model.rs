//! The disc doorway's state: the room (the crate, start and goal may move), the selected disc, and what the core
//! computed for it (Choset §3.2.1, figure 3.5). Plain Rust over `cspace::doorway`, tested natively.
use cspace::doorway::{
    self, DoorwayReadout, LatticeCache, LatticeComponents, Path, Room, RUSTY_RADIUS,
};
use cspace::math::norm;
use cspace::{v2, Vec2};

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
    pub const ALL: [Item; 3] = [Item::Crate, Item::Start, Item::Goal];
    pub fn parse(s: &str) -> Option<Item> {
        Item::ALL.into_iter().find(|it| it.name() == s)
    }
    pub fn name(self) -> &'static str {
        match self {
            Item::Crate => "crate",
            Item::Start => "start",
            Item::Goal => "goal",
        }
    }
}

/// The doorway's state: the room, the selected disc, and what the core computed.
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
    /// Whether the canvas has keyboard focus (the selected item is outlined then).
    pub keyboard: bool,
    core: DoorwayReadout,
    components: std::rc::Rc<LatticeComponents>,
    path: Option<Path>,
    /// The last lattice, reused while only the start or the goal moves.
    lattice: LatticeCache,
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
        let mut lattice = LatticeCache::default();
        let full = doorway::readout_full_cached(&room, RUSTY_RADIUS, &mut lattice);
        DoorwayModel {
            crate_at: room.crate_centre(),
            room,
            disc: Disc::Rusty,
            custom_radius: CUSTOM_DEFAULT,
            selected: Item::Crate,
            grab: None,
            hovered: None,
            keyboard: false,
            core: full.readout,
            components: full.components,
            path: full.path,
            lattice,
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
        let full = doorway::readout_full_cached(&self.room, self.radius(), &mut self.lattice);
        self.core = full.readout;
        self.components = full.components;
        self.path = full.path;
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

    pub fn components(&self) -> &LatticeComponents {
        &self.components
    }
    pub fn path(&self) -> Option<&Path> {
        self.path.as_ref()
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

    /// Move an item to p, kept in the room (a non-finite p changes nothing). True when it moved.
    pub fn move_to(&mut self, it: Item, p: Vec2) -> bool {
        if !(p.x.is_finite() && p.y.is_finite()) {
            return false;
        }
        let p = match it {
            Item::Crate => self.room.clamp_crate_centre(p),
            _ => self.room.clamp_to_bounds(p),
        };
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
        let p = m.readout();
        assert!((p.free_area - 19.60).abs() < 1e-9, "{}", p.free_area);
        assert_eq!((p.radius, p.free_components, p.path_exists), (0.0, 1, true));
        m.set_disc(Disc::Rusty);
        let r = m.readout();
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
        let y = custom(0.35).readout();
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
            let v = m.readout();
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
            let v = custom(r).readout();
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
        let before = m.readout();
        let c = m.room.crate_centre();
        let grip = c + v2(0.1, 0.05);
        assert_eq!(m.pointer_down(grip, 0.05), Some(Item::Crate));
        // Across the room and onto the dividing wall: the grown crate and the wall's capsule overlap.
        assert!(m.pointer_move(v2(3.1, 1.25), 0.05));
        assert!(m.pointer_move(v2(1.1, 2.65), 0.05));
        m.release();
        let v = m.readout();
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
        let v = m.readout();
        assert!(!v.start_free && !v.path_exists && v.path.is_empty());
        assert!(
            !m.pointer_move(v2(0.5, 0.5), 0.05),
            "released: hovering over nothing changes nothing"
        );
    }

    #[test]
    fn doorway_bad_values_keep_the_state() {
        let mut m = custom(0.2);
        let before = m.readout();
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
        assert_eq!(m.readout(), before);
        // Positions are clamped to the room.
        assert!(m.move_to(Item::Goal, v2(9.0, -3.0)));
        assert_eq!(m.readout().goal, [4.0, 0.0]);
        assert!(!m.readout().goal_free);
    }

    #[test]
    fn doorway_keys_and_hit_tests() {
        let mut m = DoorwayModel::new();
        assert_eq!(m.item_at(v2(1.05, 1.0), 0.05), Some(Item::Start));
        assert_eq!(m.item_at(v2(3.0, 3.95), 0.05), Some(Item::Goal));
        assert_eq!(m.item_at(v2(2.0, 3.7), 0.05), Some(Item::Crate));
        assert_eq!(m.item_at(v2(0.5, 4.5), 0.05), None);
        assert!(m.nudge(Item::Goal, -0.1, 0.0));
        assert_eq!(m.readout().goal, [2.9, 4.0]);
        // The crate stays inside the room.
        assert!(m.move_to(Item::Crate, v2(-1.0, 9.0)));
        let c = m.readout().crate_centre;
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
    }
}
