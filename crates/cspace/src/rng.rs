//! A portable seeded PRNG (SplitMix64): the same stream on x86_64 and wasm32, unlike `SmallRng`
//! (docs/conventions.md, "Tests"). For tests, benchmarks and the Morph's seeded "play" path.

/// SplitMix64 (Steele, Lea, Flood 2014).
#[derive(Debug, Clone)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    pub fn new(seed: u64) -> Self {
        SplitMix64(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    /// Uniform integer in [lo, hi].
    pub fn int(&mut self, lo: usize, hi: usize) -> usize {
        lo + (self.next_u64() % ((hi - lo + 1) as u64)) as usize
    }
}

impl SplitMix64 {
    /// A random convex counterclockwise polygon: the hull of 3–9 points at random angles, at 0.3…1 × `size` from
    /// `centre` (tests, fuzzing and benchmarks share this one generator).
    pub fn convex_polygon(
        &mut self,
        centre: crate::math::Vec2,
        size: f64,
    ) -> crate::polygon::ConvexPolygon {
        loop {
            let n = self.int(3, 9);
            let pts: alloc::vec::Vec<crate::math::Vec2> = (0..n)
                .map(|_| {
                    let a = self.range(0.0, crate::math::TAU);
                    let r = size * self.range(0.3, 1.0);
                    centre + crate::math::v2(r * crate::math::cos(a), r * crate::math::sin(a))
                })
                .collect();
            if let Ok(p) = crate::polygon::convex_hull(&pts) {
                return p;
            }
        }
    }
}
