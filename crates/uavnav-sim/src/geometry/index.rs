//! A uniform grid over the horizontal plane. Every primitive is listed in each
//! cell its footprint's bounding box touches; a query visits the cells of a
//! rectangle and reports each primitive once. Scenes are flat and wide
//! (hundreds of metres, tens of metres high), so a 2D grid is all it takes.

use super::shapes::Aabb;
use glam::DVec2;

#[derive(Clone, Debug)]
pub struct GridIndex {
    origin: DVec2,
    cell: f64,
    nx: usize,
    ny: usize,
    /// Cell `i` lists `items[starts[i]..starts[i + 1]]` (compressed rows).
    starts: Vec<u32>,
    items: Vec<u32>,
    count: usize,
}

/// Scratch marks so that a query reports a primitive once even when it lies
/// in several cells. Reused across queries: no allocation per query.
#[derive(Clone, Debug, Default)]
pub struct Visited {
    marks: Vec<u32>,
    generation: u32,
}

impl Visited {
    fn begin(&mut self, n: usize) {
        if self.marks.len() < n {
            self.marks.resize(n, 0);
        }
        self.generation = self.generation.wrapping_add(1);
        if self.generation == 0 {
            self.marks.iter_mut().for_each(|m| *m = 0);
            self.generation = 1;
        }
    }

    fn first_visit(&mut self, i: u32) -> bool {
        let m = &mut self.marks[i as usize];
        let first = *m != self.generation;
        *m = self.generation;
        first
    }
}

impl GridIndex {
    /// Builds the grid over `bounds_min..bounds_max` (the workspace) with
    /// square cells of side `cell` metres. Boxes reaching outside it are
    /// filed in the border cells, and queries outside it read those, so
    /// every query stays exact while the grid's size depends on the bounds
    /// alone (a far-away obstacle in a scene file cannot blow it up).
    pub fn build(aabbs: &[Aabb], bounds_min: DVec2, bounds_max: DVec2, cell: f64) -> Self {
        let (lo, hi) = (bounds_min, bounds_max);
        let nx = (((hi.x - lo.x) / cell).ceil() as usize).max(1);
        let ny = (((hi.y - lo.y) / cell).ceil() as usize).max(1);
        let mut grid =
            GridIndex { origin: lo, cell, nx, ny, starts: vec![0; nx * ny + 1], items: Vec::new(), count: aabbs.len() };
        // Two passes: count, then fill (compressed rows, no Vec per cell).
        for b in aabbs {
            let (x0, y0, x1, y1) = grid.cell_range(b.min.truncate(), b.max.truncate());
            for y in y0..=y1 {
                for x in x0..=x1 {
                    grid.starts[y * nx + x + 1] += 1;
                }
            }
        }
        for i in 0..nx * ny {
            grid.starts[i + 1] += grid.starts[i];
        }
        let mut fill = grid.starts.clone();
        grid.items = vec![0; grid.starts[nx * ny] as usize];
        for (k, b) in aabbs.iter().enumerate() {
            let (x0, y0, x1, y1) = grid.cell_range(b.min.truncate(), b.max.truncate());
            for y in y0..=y1 {
                for x in x0..=x1 {
                    let c = y * nx + x;
                    grid.items[fill[c] as usize] = k as u32;
                    fill[c] += 1;
                }
            }
        }
        grid
    }

    fn cell_range(&self, min: DVec2, max: DVec2) -> (usize, usize, usize, usize) {
        let clamp = |v: f64, n: usize| -> usize {
            if v.is_nan() || v < 0.0 {
                0
            } else {
                (v as usize).min(n - 1)
            }
        };
        let a = (min - self.origin) / self.cell;
        let b = (max - self.origin) / self.cell;
        (clamp(a.x, self.nx), clamp(a.y, self.ny), clamp(b.x, self.nx), clamp(b.y, self.ny))
    }

    /// Calls `f` once for every primitive whose footprint box may overlap the
    /// rectangle `min..max`.
    pub fn for_each_in_rect(&self, min: DVec2, max: DVec2, visited: &mut Visited, mut f: impl FnMut(u32)) {
        visited.begin(self.count);
        let (x0, y0, x1, y1) = self.cell_range(min, max);
        for y in y0..=y1 {
            for x in x0..=x1 {
                let c = y * self.nx + x;
                for &k in &self.items[self.starts[c] as usize..self.starts[c + 1] as usize] {
                    if visited.first_visit(k) {
                        f(k);
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    fn square(x: f64, y: f64, h: f64) -> Aabb {
        Aabb { min: DVec3::new(x - h, y - h, 0.0), max: DVec3::new(x + h, y + h, 1.0) }
    }

    #[test]
    fn query_matches_brute_force_overlap() {
        let boxes: Vec<Aabb> = (0..200)
            .map(|i| {
                let f = i as f64;
                square((f * 7.3) % 100.0 - 50.0, (f * 13.7) % 100.0 - 50.0, 0.5 + (f % 5.0))
            })
            .collect();
        let grid = GridIndex::build(&boxes, DVec2::splat(-60.0), DVec2::splat(60.0), 8.0);
        let mut visited = Visited::default();
        for q in 0..50 {
            let qf = q as f64;
            let min = DVec2::new((qf * 11.0) % 100.0 - 55.0, (qf * 17.0) % 100.0 - 55.0);
            let max = min + DVec2::new(3.0 + qf % 20.0, 5.0 + qf % 9.0);
            let mut got = Vec::new();
            grid.for_each_in_rect(min, max, &mut visited, |k| got.push(k));
            let mut sorted = got.clone();
            sorted.sort();
            sorted.dedup();
            assert_eq!(sorted.len(), got.len(), "reported twice");
            for (k, b) in boxes.iter().enumerate() {
                let overlaps = b.min.x <= max.x && b.max.x >= min.x && b.min.y <= max.y && b.max.y >= min.y;
                if overlaps {
                    assert!(got.contains(&(k as u32)), "missed primitive {k} in query {q}");
                }
            }
        }
    }
}
