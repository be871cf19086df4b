//! Union–find over `u32` labels with path halving; the smaller root wins a union, so labels stay in scan order.
//! Shared by the torus components, the doorway's lattice and the translation planner's cells.

/// The root of x (path halving).
pub fn find(parent: &mut [u32], mut x: u32) -> u32 {
    while parent[x as usize] != x {
        let p = parent[parent[x as usize] as usize];
        parent[x as usize] = p;
        x = p;
    }
    x
}

/// Joins the sets of a and b under the smaller root.
pub fn union(parent: &mut [u32], a: u32, b: u32) {
    let (ra, rb) = (find(parent, a), find(parent, b));
    if ra != rb {
        let (lo, hi) = if ra < rb { (ra, rb) } else { (rb, ra) };
        parent[hi as usize] = lo;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn smaller_root_wins() {
        let mut p: alloc::vec::Vec<u32> = (0..5).collect();
        union(&mut p, 3, 1);
        union(&mut p, 4, 3);
        assert_eq!((find(&mut p, 4), find(&mut p, 0)), (1, 0));
    }
}
