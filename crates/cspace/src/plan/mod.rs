//! The planners the chapter names, run on the torus raster (§3.2.2 and the lab's claims): graph searches that record
//! every expansion so a reader can scrub them ([`search`]: breadth-first, Dijkstra, A*), a potential-field descent
//! that can stall in a local minimum ([`field`]), and sampling planners whose roadmap or tree only ever joins free
//! cells ([`roadmap`]: PRM, RRT). All work on one occupied-cell grid with both seams glued and 4-neighbour moves,
//! so no planner can report a path the breadth-first search of the raster would not also find.
pub mod field;
pub mod roadmap;
pub mod search;

pub use field::{descend, Descent};
pub use roadmap::{prm, rrt, segment_free, Roadmap};
pub use search::{search, Order, SearchRun};

/// A cell as one index, row-major: i·n2 + j.
pub(crate) fn index(n2: usize, c: [usize; 2]) -> u32 {
    (c[0] * n2 + c[1]) as u32
}

/// A cell index back to (i, j).
pub(crate) fn cell(n2: usize, k: u32) -> [usize; 2] {
    [k as usize / n2, k as usize % n2]
}
