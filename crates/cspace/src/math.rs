//! One arithmetic path: every transcendental function through `libm`, natively and in wasm alike, so "29 cells"
//! is the same bit pattern in `cargo test`, in node and in Chromium (docs/conventions.md, "One arithmetic path").

/// A point or a vector of the plane, in metres.
pub type Vec2 = nalgebra::Vector2<f64>;

/// The vector (x, y).
#[inline]
pub const fn v2(x: f64, y: f64) -> Vec2 {
    Vec2::new(x, y)
}

pub use core::f64::consts::{FRAC_PI_2, PI, TAU};

#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}
#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}
#[inline]
pub fn asin(x: f64) -> f64 {
    libm::asin(x)
}
#[inline]
pub fn atan(x: f64) -> f64 {
    libm::atan(x)
}
/// √x. IEEE 754 requires sqrt, floor and ceil to be correctly rounded, so the hardware instruction (through std,
/// on the host and on wasm32 as `f64.sqrt`) gives the same bits as libm's software routine, only faster.
#[inline]
pub fn sqrt(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.sqrt()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::sqrt(x)
    }
}
#[inline]
pub fn floor(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.floor()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::floor(x)
    }
}
#[inline]
pub fn ceil(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.ceil()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::ceil(x)
    }
}
#[inline]
pub fn round(x: f64) -> f64 {
    libm::round(x)
}
#[inline]
pub fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
}

/// Degrees to radians.
#[inline]
pub fn rad(deg: f64) -> f64 {
    deg * (PI / 180.0)
}
/// Radians to degrees.
#[inline]
pub fn deg(rad: f64) -> f64 {
    rad * (180.0 / PI)
}

/// Radians to degrees without rounding noise: to 1e−9°, so cell centres print as whole (or even) degrees.
#[inline]
pub fn deg_clean(rad: f64) -> f64 {
    round(deg(rad) * 1e9) / 1e9
}

/// The z-component of a × b.
#[inline]
pub fn cross(a: Vec2, b: Vec2) -> f64 {
    a.x * b.y - a.y * b.x
}
/// Euclidean length: √(x² + y²) by the correctly rounded square root, so native and wasm agree to the bit (libm's
/// hypot takes a software square root in wasm: a tenth of the doorway's drag step). Coordinates here are at most
/// metres to kilometres, far from where the squares would overflow or underflow.
#[inline]
pub fn norm(a: Vec2) -> f64 {
    sqrt(a.x * a.x + a.y * a.y)
}
/// (cos θ, sin θ).
#[inline]
pub fn unit(theta: f64) -> Vec2 {
    Vec2::new(cos(theta), sin(theta))
}
/// a rotated by θ counterclockwise.
#[inline]
pub fn rotate(a: Vec2, theta: f64) -> Vec2 {
    let (s, c) = (sin(theta), cos(theta));
    Vec2::new(c * a.x - s * a.y, s * a.x + c * a.y)
}
/// The angle of a in [0, 2π).
#[inline]
pub fn angle_0_tau(a: Vec2) -> f64 {
    let t = atan2(a.y, a.x);
    if t < 0.0 {
        t + TAU
    } else {
        t
    }
}
/// θ wrapped into [−π, π).
#[inline]
pub fn wrap_pi(theta: f64) -> f64 {
    if !theta.is_finite() {
        return theta;
    }
    let t = theta - TAU * floor((theta + PI) / TAU);
    if t >= PI {
        t - TAU
    } else {
        t
    }
}

/// The closest point of the closed segment [a, b] to p.
pub fn closest_on_segment(p: Vec2, a: Vec2, b: Vec2) -> Vec2 {
    let ab = b - a;
    let len2 = ab.dot(&ab);
    let t = if len2 > 0.0 {
        ((p - a).dot(&ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    a + ab * t
}

/// Squared distance from p to the closed segment [a, b].
pub fn point_segment_dist_sq(p: Vec2, a: Vec2, b: Vec2) -> f64 {
    let d = p - closest_on_segment(p, a, b);
    d.dot(&d)
}

/// Orientation of (a, b, c): > 0 counterclockwise, < 0 clockwise, 0 collinear.
#[inline]
pub fn orient(a: Vec2, b: Vec2, c: Vec2) -> f64 {
    cross(b - a, c - a)
}

/// Whether the closed segments [a, b] and [c, d] share a point.
pub fn segments_meet(a: Vec2, b: Vec2, c: Vec2, d: Vec2) -> bool {
    let (d1, d2) = (orient(c, d, a), orient(c, d, b));
    let (d3, d4) = (orient(a, b, c), orient(a, b, d));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    let on = |p: Vec2, q: Vec2, r: Vec2| {
        r.x >= p.x.min(q.x) && r.x <= p.x.max(q.x) && r.y >= p.y.min(q.y) && r.y <= p.y.max(q.y)
    };
    (d1 == 0.0 && on(c, d, a))
        || (d2 == 0.0 && on(c, d, b))
        || (d3 == 0.0 && on(a, b, c))
        || (d4 == 0.0 && on(a, b, d))
}

/// Squared distance between the closed segments [a, b] and [c, d] (0 when they meet).
pub fn segment_segment_dist_sq(a: Vec2, b: Vec2, c: Vec2, d: Vec2) -> f64 {
    if segments_meet(a, b, c, d) {
        return 0.0;
    }
    point_segment_dist_sq(a, c, d)
        .min(point_segment_dist_sq(b, c, d))
        .min(point_segment_dist_sq(c, a, b))
        .min(point_segment_dist_sq(d, a, b))
}

/// acos with its argument clamped into [−1, 1] (libm).
#[inline]
pub fn acos_clamped(x: f64) -> f64 {
    libm::acos(x.clamp(-1.0, 1.0))
}
