//! Three levels of each generated map, for training and testing at each:
//! fewer and lower obstacles (`easy`), the paper's maps (`medium`, the
//! default, bit-identical to the generators before levels existed), more
//! and taller ones (`hard`). What each level sets is in the generators.

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Difficulty {
    Easy,
    #[default]
    Medium,
    Hard,
}

impl Difficulty {
    pub fn is_medium(&self) -> bool {
        *self == Difficulty::Medium
    }

    /// The value of a per-level setting.
    pub fn pick<T: Copy>(self, [easy, medium, hard]: [T; 3]) -> T {
        match self {
            Difficulty::Easy => easy,
            Difficulty::Medium => medium,
            Difficulty::Hard => hard,
        }
    }
}
