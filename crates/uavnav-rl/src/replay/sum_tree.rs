//! Binary trees over the buffer's slots that keep the sum and the minimum of
//! the priorities, so that PER samples in O(log N) and knows max_l w_l.
//!
//! A node's sum and minimum sit side by side, and its two children in one
//! cache line: at 50 000 slots the tree is 2 MB, larger than this core's
//! L2 share, so each level a walk visits is a miss. The batch operations walk
//! all their paths one level at a time, so that those misses overlap.

/// One node: the sum and the minimum over the slots below it.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Node {
    sum: f64,
    min: f64,
}

#[derive(Clone, Debug, PartialEq)]
pub struct SumTree {
    size: usize,
    /// Root at 1, node i's children at 2i and 2i + 1, slot s at `size + s`.
    nodes: Vec<Node>,
}

impl SumTree {
    pub fn new(capacity: usize) -> Self {
        let size = capacity.next_power_of_two();
        SumTree { size, nodes: vec![Node { sum: 0.0, min: f64::INFINITY }; 2 * size] }
    }

    pub fn set(&mut self, slot: usize, value: f64) {
        let mut i = slot + self.size;
        self.nodes[i] = Node { sum: value, min: value };
        while i > 1 {
            i /= 2;
            self.refresh(i);
        }
    }

    /// `set` for each `(slot, value)` in order (a repeated slot keeps its
    /// last value): the same tree, with each ancestor summed once.
    pub fn set_all(&mut self, items: &[(usize, f64)]) {
        let mut level: Vec<usize> = items.iter().map(|&(slot, _)| slot + self.size).collect();
        for (&i, &(_, value)) in level.iter().zip(items) {
            self.nodes[i] = Node { sum: value, min: value };
        }
        while level.first().is_some_and(|&i| i > 1) {
            level.iter_mut().for_each(|i| *i /= 2);
            level.sort_unstable();
            level.dedup();
            for &i in &level {
                self.refresh(i);
            }
        }
    }

    /// Node `i` from its children.
    fn refresh(&mut self, i: usize) {
        let (l, r) = (self.nodes[2 * i], self.nodes[2 * i + 1]);
        self.nodes[i] = Node { sum: l.sum + r.sum, min: l.min.min(r.min) };
    }

    pub fn get(&self, slot: usize) -> f64 {
        self.nodes[slot + self.size].sum
    }
    pub fn total(&self) -> f64 {
        self.nodes[1].sum
    }
    /// Smallest value over the slots that were ever set.
    pub fn min(&self) -> f64 {
        self.nodes[1].min
    }

    /// The slot whose cumulative range contains `u ∈ [0, total)`.
    pub fn find(&self, u: f64) -> usize {
        let mut walk = (1, u);
        while walk.0 < self.size {
            walk = self.descend(walk);
        }
        walk.0 - self.size
    }

    /// `find` of each `u`, the walks taken one level at a time.
    pub fn find_all(&self, us: &[f64]) -> Vec<usize> {
        let mut walks: Vec<(usize, f64)> = us.iter().map(|&u| (1, u)).collect();
        for _ in 0..self.size.trailing_zeros() {
            walks.iter_mut().for_each(|w| *w = self.descend(*w));
        }
        walks.iter().map(|&(i, _)| i - self.size).collect()
    }

    /// One step down from node `i` towards the leaf whose range holds `u`
    /// (as selects, not a branch: the way down is random, so a branch
    /// is mispredicted every other level).
    #[inline(always)]
    fn descend(&self, (i, u): (usize, f64)) -> (usize, f64) {
        let (left, right_sum) = (self.nodes[2 * i].sum, self.nodes[2 * i + 1].sum);
        let right = !((u < left) | (right_sum <= 0.0));
        // u − left·0 is u (the sums are finite and ≥ 0).
        (2 * i + usize::from(right), u - left * f64::from(u8::from(right)))
    }
}
