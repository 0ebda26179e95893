//! Binary trees over the buffer's slots that keep the sum and the minimum of
//! the priorities, so that PER samples in O(log N) and knows max_l w_l.

#[derive(Clone, Debug, PartialEq)]
pub struct SumTree {
    size: usize,
    sum: Vec<f64>,
    min: Vec<f64>,
}

impl SumTree {
    pub fn new(capacity: usize) -> Self {
        let size = capacity.next_power_of_two();
        SumTree { size, sum: vec![0.0; 2 * size], min: vec![f64::INFINITY; 2 * size] }
    }

    pub fn set(&mut self, slot: usize, value: f64) {
        let mut i = slot + self.size;
        self.sum[i] = value;
        self.min[i] = value;
        while i > 1 {
            i /= 2;
            self.sum[i] = self.sum[2 * i] + self.sum[2 * i + 1];
            self.min[i] = self.min[2 * i].min(self.min[2 * i + 1]);
        }
    }

    pub fn get(&self, slot: usize) -> f64 {
        self.sum[slot + self.size]
    }
    pub fn total(&self) -> f64 {
        self.sum[1]
    }
    /// Smallest value over the slots that were ever set.
    pub fn min(&self) -> f64 {
        self.min[1]
    }

    /// The slot whose cumulative range contains `u ∈ [0, total)`.
    pub fn find(&self, mut u: f64) -> usize {
        let mut i = 1;
        while i < self.size {
            let left = self.sum[2 * i];
            if u < left || self.sum[2 * i + 1] <= 0.0 {
                i *= 2;
            } else {
                u -= left;
                i = 2 * i + 1;
            }
        }
        i - self.size
    }
}
