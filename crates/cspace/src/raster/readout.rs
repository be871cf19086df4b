//! The numbers of a scene's torus raster, computed once for the Morph and for `cspace raster`.
use alloc::vec::Vec;

use super::path::{PathSearch, TorusPath};
use super::{BitGrid, Components, TorusGrid};
use crate::math::{deg, deg_clean, TAU};
use crate::robot::T2;
use crate::scene::Query;

/// Where a query configuration lands: the cell whose centre is nearest (scene format: queries are looked up there).
/// An angle exactly on a cell boundary goes to the cell above it (the larger angle): 57° at 2° per cell is 58°.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct QueryEnd {
    /// (row i, column j).
    pub cell: [usize; 2],
    /// The cell's centre (θ1, θ2) in degrees.
    pub deg: [f64; 2],
    pub free: bool,
    /// The free component (0-based, in row-major order of first appearance), when free.
    pub component: Option<u32>,
}

/// The readout of a raster with its components (§3.2.2): what the chart shows, in numbers.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct RasterReadout {
    pub n1: usize,
    pub n2: usize,
    pub occupied: usize,
    /// 100 · occupied / (n1 · n2).
    pub percent: f64,
    pub qo_components: usize,
    pub free_components: usize,
    /// Some occupied cell lies in the first or last row or column of the chart.
    pub touches_seam: bool,
    /// The θ1 rows that are wholly occupied (link 1 alone collides), as [first, last] bands in degrees.
    pub full_row_bands_deg: Vec<[f64; 2]>,
    /// Occupied cells per row i (θ1 = −π + i·2π/n1).
    pub row_counts: Vec<usize>,
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub start: Option<QueryEnd>,
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub goal: Option<QueryEnd>,
    /// Start and goal free and in one free component (only with a query).
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub same_component: Option<bool>,
    /// The breadth-first distance from the start cell to the goal cell over free cells (4-neighbour, both seams
    /// wrapping: the components' graph); None without a query or a path.
    pub path_moves: Option<usize>,
    /// How many moves of that path cross the θ1 seam and the θ2 seam.
    pub path_wraps: Option<[usize; 2]>,
}

/// The end of a query: its nearest cell and that cell's free component.
pub fn query_end(grid: TorusGrid, free: &Components, q: T2) -> QueryEnd {
    let (i, j) = grid.nearest_cell(q);
    let component = free.label_at(i, j);
    QueryEnd {
        cell: [i, j],
        deg: [deg(grid.theta1(i)), deg(grid.theta2(j))],
        free: component.is_some(),
        component,
    }
}

/// Consecutive wholly occupied rows as [first, last] bands of θ1 in degrees.
pub fn full_row_bands_deg(bits: &BitGrid) -> Vec<[f64; 2]> {
    let grid = TorusGrid::new(bits.n1(), bits.n2());
    let mut bands: Vec<[f64; 2]> = Vec::new();
    let mut last_row: Option<usize> = None;
    for i in (0..bits.n1()).filter(|&i| bits.row_count(i) == bits.n2()) {
        let t = deg_clean(grid.theta1(i));
        match bands.last_mut() {
            Some(b)
                if last_row.is_some_and(|k| {
                    grid.theta1(i) - grid.theta1(k) < 1.5 * TAU / bits.n1() as f64
                }) =>
            {
                b[1] = t
            }
            _ => bands.push([t, t]),
        }
        last_row = Some(i);
    }
    bands
}

/// The readout of a raster `bits` whose occupied and free components are `qo` and `free`, with the query's
/// shortest path searched here.
pub fn readout(
    bits: &BitGrid,
    qo: &Components,
    free: &Components,
    query: Option<Query>,
) -> RasterReadout {
    let path = query_path(bits, free, query, &mut PathSearch::new());
    readout_with_path(bits, qo, free, query, path.as_ref())
}

/// The shortest path between the query's cells (None without a query or when they are apart).
pub fn query_path(
    bits: &BitGrid,
    free: &Components,
    query: Option<Query>,
    search: &mut PathSearch,
) -> Option<TorusPath> {
    let grid = TorusGrid::new(bits.n1(), bits.n2());
    let q = query?;
    let (s, g) = (
        query_end(grid, free, q.start),
        query_end(grid, free, q.goal),
    );
    let together = s.component.is_some() && s.component == g.component;
    together
        .then(|| search.shortest(bits, s.cell, g.cell))
        .flatten()
}

/// [`readout`] with the query's path already searched (by [`query_path`] on the same raster).
pub fn readout_with_path(
    bits: &BitGrid,
    qo: &Components,
    free: &Components,
    query: Option<Query>,
    path: Option<&TorusPath>,
) -> RasterReadout {
    let grid = TorusGrid::new(bits.n1(), bits.n2());
    let ends = query.map(|q| {
        (
            query_end(grid, free, q.start),
            query_end(grid, free, q.goal),
        )
    });
    RasterReadout {
        n1: bits.n1(),
        n2: bits.n2(),
        occupied: bits.count(),
        percent: bits.percent(),
        qo_components: qo.count(),
        free_components: free.count(),
        touches_seam: bits.touches_seam(),
        full_row_bands_deg: full_row_bands_deg(bits),
        row_counts: bits.row_counts(),
        start: ends.map(|e| e.0),
        goal: ends.map(|e| e.1),
        same_component: ends.map(|(s, g)| s.component.is_some() && s.component == g.component),
        path_moves: path.map(TorusPath::moves),
        path_wraps: path.map(TorusPath::wraps),
    }
}
