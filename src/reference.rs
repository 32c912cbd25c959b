//! Figures printed in the paper, kept as transcribed facts so that results can be set beside
//! them. Nothing in the model reads these.

use crate::model::road::Bump;

/// One row of the paper's Table 2 ("Maximum values for each vehicle category").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Table2Row {
    /// Vehicle category.
    pub category: &'static str,
    /// Maximum vertical acceleration (m/s²).
    pub vertical_acceleration_mps2: f64,
    /// Maximum pitch angle (deg).
    pub pitch_deg: f64,
    /// Maximum compression of the front suspension (m).
    pub front_compression_m: f64,
    /// Maximum compression of the rear suspension (m).
    pub rear_compression_m: f64,
}

/// The paper's Table 2, for its 4 m × 6 cm example bump. The paper does not print the speed;
/// its text places this bump on a 50 km/h road.
pub const TABLE_2: [Table2Row; 4] = [
    Table2Row {
        category: "A",
        vertical_acceleration_mps2: 2.43,
        pitch_deg: 0.66,
        front_compression_m: 0.054,
        rear_compression_m: 0.060,
    },
    Table2Row {
        category: "C",
        vertical_acceleration_mps2: 2.049,
        pitch_deg: 0.767,
        front_compression_m: 0.054,
        rear_compression_m: 0.063,
    },
    Table2Row {
        category: "D",
        vertical_acceleration_mps2: 2.309,
        pitch_deg: 1.032,
        front_compression_m: 0.046,
        rear_compression_m: 0.052,
    },
    Table2Row {
        category: "E",
        vertical_acceleration_mps2: 2.2461,
        pitch_deg: 1.0469,
        front_compression_m: 0.039,
        rear_compression_m: 0.039,
    },
];

/// The bump of Table 2.
pub const TABLE_2_BUMP: Bump = Bump::PAPER_EXAMPLE;

/// The speed Table 2 is read at (km/h): the speed of the road the paper's text places it on.
pub const TABLE_2_SPEED_KMH: f64 = 50.0;
