//! The robots of the chapter: the planar arm Reach with any number of capsule links, and the disc.
use alloc::vec::Vec;
use core::fmt;

use crate::math::Vec2;
use crate::math::{acos_clamped, atan2, cos, norm, sin, wrap_pi};

/// A configuration of a two-joint arm on the torus T² = S¹ × S¹ (Choset §3.1, figure 3.2).
/// Both angles are kept wrapped into [−π, π): the chart the widgets draw.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct T2 {
    th1: f64,
    th2: f64,
}

impl T2 {
    /// (θ1, θ2) in radians, wrapped into [−π, π).
    pub fn new(th1: f64, th2: f64) -> Self {
        T2 {
            th1: wrap_pi(th1),
            th2: wrap_pi(th2),
        }
    }
    /// (θ1, θ2) in degrees.
    pub fn from_deg(d1: f64, d2: f64) -> Self {
        T2::new(crate::math::rad(d1), crate::math::rad(d2))
    }
    pub fn th1(&self) -> f64 {
        self.th1
    }
    pub fn th2(&self) -> f64 {
        self.th2
    }
    /// As a joint-angle slice for [`Arm`].
    pub fn angles(&self) -> [f64; 2] {
        [self.th1, self.th2]
    }
}

/// The most links an arm may have (the widgets draw two or three; a thousand-link scene cost 25 s per raster).
pub const ARM_LINKS_MAX: usize = 16;

/// Why arm parameters were refused.
#[derive(Debug, Clone, PartialEq)]
pub enum ArmError {
    TooFewLinks {
        got: usize,
    },
    /// More links than [`ARM_LINKS_MAX`]: each costs every collision test of every cell.
    TooManyLinks {
        got: usize,
    },
    BadLength {
        link: usize,
        value: f64,
    },
    BadRadius {
        value: f64,
    },
}

impl fmt::Display for ArmError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            ArmError::TooFewLinks { got } => write!(f, "arm.lengths has {got} entries; give two or more link lengths"),
            ArmError::TooManyLinks { got } => write!(f, "arm.lengths has {got} entries; at most {ARM_LINKS_MAX} links"),
            ArmError::BadLength { link, value } => write!(
                f,
                "arm.lengths[{link}] is {value}; link lengths must be finite, positive and at most 1e6 m"
            ),
            ArmError::BadRadius { value } => write!(
                f,
                "arm.link_radius is {value}; it must be finite, ≥ 0 and at most 1e6 m"
            ),
        }
    }
}

/// The arm Reach: base at the origin, revolute joints, link k a capsule of length L_k and radius r.
/// φ(q) = (Σ L_k cos(θ1+…+θk), Σ L_k sin(θ1+…+θk)).
#[derive(Debug, Clone, PartialEq)]
pub struct Arm {
    lengths: Vec<f64>,
    radius: f64,
}

impl Arm {
    /// An arm with the given link lengths (≥ 0, at least one link) and link radius (≥ 0).
    /// Scenes require two or more positive lengths; a zero length is allowed here for Exercise 5's L3 = 0 check.
    ///
    /// # Errors
    /// An [`ArmError`] naming the bad value.
    pub fn try_new(lengths: Vec<f64>, radius: f64) -> Result<Self, ArmError> {
        if lengths.is_empty() {
            return Err(ArmError::TooFewLinks { got: 0 });
        }
        if lengths.len() > ARM_LINKS_MAX {
            return Err(ArmError::TooManyLinks { got: lengths.len() });
        }
        for (k, &l) in lengths.iter().enumerate() {
            if !(0.0..=1e6).contains(&l) {
                return Err(ArmError::BadLength { link: k, value: l });
            }
        }
        if !(0.0..=1e6).contains(&radius) {
            return Err(ArmError::BadRadius { value: radius });
        }
        Ok(Arm { lengths, radius })
    }
    /// Choset's Reach: L1 = L2 = 1, zero-thickness links.
    pub fn choset() -> Self {
        Arm {
            lengths: alloc::vec![1.0, 1.0],
            radius: 0.0,
        }
    }
    pub fn lengths(&self) -> &[f64] {
        &self.lengths
    }
    pub fn links(&self) -> usize {
        self.lengths.len()
    }
    pub fn radius(&self) -> f64 {
        self.radius
    }
    /// The same arm with another link radius (the `thicken` of §3.2.2).
    pub fn with_radius(&self, radius: f64) -> Result<Self, ArmError> {
        Arm::try_new(self.lengths.clone(), radius)
    }
    /// Total reach Σ L_k.
    pub fn reach(&self) -> f64 {
        self.lengths.iter().sum()
    }
    /// Joint positions p_0 = base, p_1 = elbow, …, p_N = tip, for joint angles q (missing angles count as 0).
    pub fn joints(&self, q: &[f64]) -> Vec<Vec2> {
        let mut out = Vec::with_capacity(self.links() + 1);
        let mut p = Vec2::zeros();
        let mut heading = 0.0;
        out.push(p);
        for (k, &l) in self.lengths.iter().enumerate() {
            heading += q.get(k).copied().unwrap_or(0.0);
            p = link_end(p, l, heading);
            out.push(p);
        }
        out
    }
    /// The tip φ(q).
    pub fn tip(&self, q: &[f64]) -> Vec2 {
        *self.joints(q).last().unwrap_or(&Vec2::zeros())
    }
    /// The capsule axis of link k at q: (start, end).
    pub fn link_segment(&self, q: &[f64], k: usize) -> (Vec2, Vec2) {
        let j = self.joints(q);
        (j[k], j[k + 1])
    }
    /// Inverse kinematics of the first two links: both branches (elbow with θ2 ≥ 0 first, then θ2 ≤ 0).
    /// `None` when the point is outside the annulus |L1 − L2| ≤ |p| ≤ L1 + L2 (or the arm has no two links).
    pub fn ik2(&self, p: Vec2) -> Option<[T2; 2]> {
        if self.links() < 2 || !p.x.is_finite() || !p.y.is_finite() {
            return None;
        }
        let (l1, l2) = (self.lengths[0], self.lengths[1]);
        let d = norm(p);
        if d > l1 + l2 + 1e-12 || d < (l1 - l2).abs() - 1e-12 || l1 == 0.0 || l2 == 0.0 {
            return None;
        }
        let c2 = (d * d - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
        let th2 = acos_clamped(c2);
        let base = atan2(p.y, p.x);
        let branch = |t2: f64| {
            let t1 = base - atan2(l2 * sin(t2), l1 + l2 * cos(t2));
            T2::new(t1, t2)
        };
        Some([branch(th2), branch(-th2)])
    }

    /// The other elbow branch with the same tip: θ2 → −θ2 and θ1 turned by twice the angle the elbow puts between
    /// link 1 and the tip (§4.2's two inverse-kinematics solutions). Straight and folded arms are their own mirror.
    pub fn other_elbow(&self, q: T2) -> T2 {
        if self.links() < 2 {
            return q;
        }
        let (l1, l2) = (self.lengths[0], self.lengths[1]);
        let bend = atan2(l2 * sin(q.th2()), l1 + l2 * cos(q.th2()));
        T2::new(q.th1() + 2.0 * bend, -q.th2())
    }

    /// The configuration of the first two links that brings the tip to p on the elbow-up (θ2 ≥ 0) or elbow-down
    /// branch: the one clamped inverse kinematics of every widget. Beyond the reach the arm points straight at p
    /// (θ2 = 0); inside the inner radius |L1 − L2| it folds (θ2 = π) with the tip toward p, keeping `th1` when p is
    /// at the base. `None` for a non-finite p or an arm without two links.
    pub fn reach_toward(&self, p: Vec2, elbow_up: bool, th1: f64) -> Option<T2> {
        if self.links() < 2 || !(p.x.is_finite() && p.y.is_finite()) {
            return None;
        }
        let (l1, l2) = (self.lengths[0], self.lengths[1]);
        let d = norm(p);
        if d >= l1 + l2 {
            return Some(T2::new(atan2(p.y, p.x), 0.0));
        }
        if d <= (l1 - l2).abs() {
            let t1 = if d < 1e-12 {
                th1
            } else if l1 >= l2 {
                atan2(p.y, p.x)
            } else {
                atan2(p.y, p.x) + crate::math::PI
            };
            return Some(T2::new(t1, crate::math::PI));
        }
        self.ik2(p)
            .map(|[up, down]| if elbow_up { up } else { down })
    }
}

/// The elbow branch q is on (θ2 > 0 is "up"); a straight or folded arm is on both, so it keeps `was`.
pub fn elbow_up_at(q: T2, was: bool) -> bool {
    let s = sin(q.th2());
    if s.abs() > 1e-12 {
        s > 0.0
    } else {
        was
    }
}

/// p + L (cos h, sin h), the one formula every rasterizer uses for a link's far end.
#[inline]
pub fn link_end(p: Vec2, l: f64, heading: f64) -> Vec2 {
    Vec2::new(p.x + l * cos(heading), p.y + l * sin(heading))
}

/// A disc robot translating in the plane: its configuration is its centre (Choset §3.2.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disc {
    pub radius: f64,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::rad;

    #[test]
    fn fk_and_both_ik_branches() {
        let arm = Arm::choset();
        let tip = arm.tip(&[rad(45.0), rad(-90.0)]);
        assert!((tip.x - 2f64.sqrt()).abs() < 1e-12 && tip.y.abs() < 1e-12);
        let [up, down] = arm.ik2(Vec2::new(1.2, 0.7)).unwrap();
        for q in [up, down] {
            let t = arm.tip(&q.angles());
            assert!((t - Vec2::new(1.2, 0.7)).norm() < 1e-12);
        }
        assert!(up.th2() > 0.0 && down.th2() < 0.0);
        assert!(arm.ik2(Vec2::new(2.5, 0.0)).is_none());
        assert_eq!(T2::new(crate::math::PI, 0.0).th1(), -crate::math::PI);
    }
}
