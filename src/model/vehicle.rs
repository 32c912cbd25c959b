//! Vehicle parameters for the half-car model (paper §4 and Table 1).

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result, at_least, at_most, num, num_apart, require_finite};
use crate::model::suspension::{Suspension, SuspensionModel};

/// Standard gravity (m/s²), for static loads.
pub const GRAVITY_MPS2: f64 = 9.81;

/// Tyre radius used when a vehicle file does not give one (m): the free radius of common
/// passenger-car tyres (rim radius plus section height) runs from 0.29 m (175/65 R14) to
/// 0.33 m (215/55 R17); the paper prints none, and its point-contact model needs none.
pub const DEFAULT_TYRE_RADIUS_M: f64 = 0.30;

fn default_tyre_radius_m() -> f64 {
    DEFAULT_TYRE_RADIUS_M
}

/// One axle's suspension and tyre: linear spring and damper between body and wheel, linear
/// point-contact tyre spring between wheel and road.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axle {
    /// Unsprung mass of the axle in the half-car model, m_uf or m_ur (kg).
    pub unsprung_mass_kg: f64,
    /// Suspension spring rate, k1f or k1r (N/m).
    pub suspension_stiffness_n_per_m: f64,
    /// Suspension damping coefficient, c_sf or c_sr (N·s/m).
    pub damping_ns_per_m: f64,
    /// Tyre vertical stiffness, k2f or k2r (N/m).
    pub tyre_stiffness_n_per_m: f64,
    /// Suspension compression available from the static ride height to the bump stop (m).
    /// Optional in a file; [`DEFAULT_BUMP_TRAVEL_M`] when absent.
    #[serde(default = "default_bump_travel_m")]
    pub bump_travel_m: f64,
    /// Suspension extension available from the static ride height to the rebound stop (m).
    /// Optional in a file; [`DEFAULT_REBOUND_TRAVEL_M`] when absent.
    #[serde(default = "default_rebound_travel_m")]
    pub rebound_travel_m: f64,
    /// Distance between the axle's left and right wheel centres (m), for the full-vehicle
    /// model (twin tyres: the centre of each pair). Optional in a file;
    /// [`DEFAULT_TRACK_WIDTH_M`] when absent. The half-car does not use it.
    #[serde(default = "default_track_width_m")]
    pub track_width_m: f64,
    /// The axle's anti-roll bar alone (N·m per radian of body roll relative to the axle), for
    /// the full-vehicle model; the springs' own roll stiffness comes on top. Optional in a
    /// file; 0 (no bar) when absent. The half-car does not use it.
    #[serde(default = "default_anti_roll_stiffness_nm_per_rad")]
    pub anti_roll_stiffness_nm_per_rad: f64,
}

/// Bump (compression) travel assumed when a vehicle file gives none (m). The paper gives no
/// travel; 80 mm of compression and 100 mm of extension from ride height split the 150–200 mm
/// total wheel travel of an ordinary road car. Give the real values for a specific car.
pub const DEFAULT_BUMP_TRAVEL_M: f64 = 0.08;
/// Rebound (extension) travel assumed when a vehicle file gives none (m); see
/// [`DEFAULT_BUMP_TRAVEL_M`].
pub const DEFAULT_REBOUND_TRAVEL_M: f64 = 0.10;

fn default_bump_travel_m() -> f64 {
    DEFAULT_BUMP_TRAVEL_M
}

fn default_rebound_travel_m() -> f64 {
    DEFAULT_REBOUND_TRAVEL_M
}

/// Track width assumed when a vehicle file gives none (m): a mid-size passenger car's
/// 1.50–1.60 m, rounded down. Only the full-vehicle model uses it; give the real value for any
/// other vehicle (a bus's is about 2.1 m).
pub const DEFAULT_TRACK_WIDTH_M: f64 = 1.50;
/// Anti-roll bar stiffness assumed when a vehicle file gives none (N·m/rad): no bar.
pub const DEFAULT_ANTI_ROLL_STIFFNESS_NM_PER_RAD: f64 = 0.0;
/// Roll inertia of the sprung mass assumed when a vehicle file gives none (kg·m²): an
/// estimate for a mid-size car (about 1500 kg with a roll radius of gyration near 0.55 m).
/// Only the full-vehicle model uses it; give the real value for any other vehicle.
pub const DEFAULT_ROLL_INERTIA_KGM2: f64 = 450.0;

fn default_track_width_m() -> f64 {
    DEFAULT_TRACK_WIDTH_M
}

fn default_anti_roll_stiffness_nm_per_rad() -> f64 {
    DEFAULT_ANTI_ROLL_STIFFNESS_NM_PER_RAD
}

fn default_roll_inertia_kgm2() -> f64 {
    DEFAULT_ROLL_INERTIA_KGM2
}

/// A vehicle as the half-car model sees it. Field names are the keys of a vehicle file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Vehicle {
    /// Short name shown in lists (the category letter for the presets).
    pub name: String,
    /// One line saying what the vehicle is.
    pub description: String,
    /// Share of the weight carried by the front axle, w_f (paper Table 1, "percentage of front
    /// weight"), strictly between 0 and 1.
    pub front_weight_fraction: f64,
    /// Distance between the axles (m).
    pub wheelbase_m: f64,
    /// Sprung mass m_s (kg).
    pub sprung_mass_kg: f64,
    /// Pitch moment of inertia J_y about the centre of gravity (kg·m²).
    pub pitch_inertia_kgm2: f64,
    /// Tyre radius for tyre enveloping (m); optional in files, default
    /// [`DEFAULT_TYRE_RADIUS_M`]. The point-contact model does not use it.
    #[serde(default = "default_tyre_radius_m")]
    pub tyre_radius_m: f64,
    /// Roll moment of inertia J_x of the sprung mass about the longitudinal axis through its
    /// centre of gravity (kg·m²), for the full-vehicle model. Optional in a file;
    /// [`DEFAULT_ROLL_INERTIA_KGM2`] when absent. The half-car does not use it.
    #[serde(default = "default_roll_inertia_kgm2")]
    pub roll_inertia_kgm2: f64,
    /// Front axle.
    pub front: Axle,
    /// Rear axle.
    pub rear: Axle,
    /// The non-linear suspension (stops, asymmetric damper, tables); optional in a file, and
    /// used only when a run asks for [`SuspensionModel::Nonlinear`] (or the section's `model`
    /// key does). See [`crate::model::suspension`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub suspension: Option<Suspension>,
    /// Occupant points (`[[occupant]]` tables in a file, optional): where the full-vehicle
    /// model reads a seat's vertical acceleration and its ISO 2631-1 comfort. The half-car does
    /// not use them.
    #[serde(default, rename = "occupant", skip_serializing_if = "Vec::is_empty")]
    pub occupants: Vec<Occupant>,
}

/// A point on the body where an occupant sits (a seat), from the centre of gravity in the
/// body's axes: x forward, y to the left, z up (m).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Occupant {
    /// What the point is (`driver`, `rear seat`).
    pub name: String,
    /// Forward of the centre of gravity (m).
    pub x_m: f64,
    /// To the left of it (m).
    pub y_m: f64,
    /// Above it (m); small-angle vertical acceleration does not depend on it.
    pub z_m: f64,
    /// The occupant's mass on a seat cushion at the point (kg). With the cushion's stiffness
    /// and damping (all three or none), the point's comfort is read on the cushion; see
    /// [`crate::model::fullcar::seat`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seat_mass_kg: Option<f64>,
    /// The seat cushion's vertical stiffness (N/m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seat_stiffness_n_per_m: Option<f64>,
    /// The seat cushion's vertical damping (N·s/m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seat_damping_n_s_per_m: Option<f64>,
}

/// Farthest an occupant point may be from the centre of gravity along x (m): the half-length of
/// the longest vehicle the wheelbase bound allows.
pub const MAX_OCCUPANT_X_M: f64 = 15.0;
/// Farthest sideways (m): half the widest track with room for a body overhang.
pub const MAX_OCCUPANT_Y_M: f64 = 2.0;
/// Farthest up or down (m).
pub const MAX_OCCUPANT_Z_M: f64 = 5.0;
/// Most occupant points a vehicle may have.
pub const MAX_OCCUPANTS: usize = 16;
/// The seat cushion's accepted ranges, each end included: the occupant's mass on it (kg), its
/// stiffness (N/m) and damping (N·s/m). They hold a child on a firm seat to a heavy adult on a
/// soft one, and suspension seats (about 1.5 Hz) to stiff car seats (about 8 Hz) with room.
pub const SEAT_RANGES: [(&str, f64, f64, &str); 3] = [
    ("occupant.seat_mass_kg", 10.0, 200.0, "kg"),
    ("occupant.seat_stiffness_n_per_m", 1e3, 1e6, "N/m"),
    ("occupant.seat_damping_n_s_per_m", 0.0, 2e4, "N·s/m"),
];

impl Occupant {
    /// Checks the point: a name, and each coordinate finite and within its bound.
    pub fn validate(&self) -> Result<()> {
        if self.name.trim().is_empty() {
            return Err(Error::input(
                "occupant.name",
                "an occupant point needs a name",
            ));
        }
        for (key, value, max) in [
            ("occupant.x_m", self.x_m, MAX_OCCUPANT_X_M),
            ("occupant.y_m", self.y_m, MAX_OCCUPANT_Y_M),
            ("occupant.z_m", self.z_m, MAX_OCCUPANT_Z_M),
        ] {
            require_finite(key, value)?;
            if value.abs() > max {
                return Err(Error::input(
                    key,
                    format!(
                        "{} m is not allowed for `{}`; it must be from -{} m to {} m",
                        num(value),
                        self.name,
                        num(max),
                        num(max)
                    ),
                ));
            }
        }
        let seat = [
            self.seat_mass_kg,
            self.seat_stiffness_n_per_m,
            self.seat_damping_n_s_per_m,
        ];
        if seat.iter().any(Option::is_some) && !seat.iter().all(Option::is_some) {
            return Err(Error::input(
                "occupant.seat_mass_kg",
                format!(
                    "the seat cushion of `{}` needs all three of seat_mass_kg, \
                     seat_stiffness_n_per_m and seat_damping_n_s_per_m (or none)",
                    self.name
                ),
            ));
        }
        for ((key, lo, hi, unit), value) in SEAT_RANGES.iter().zip(seat) {
            let Some(value) = value else { continue };
            require_finite(key, value)?;
            if !(*lo..=*hi).contains(&value) {
                return Err(Error::input(
                    *key,
                    format!(
                        "{} {unit} is not allowed for `{}`; it must be from {} to {} {unit}",
                        num(value),
                        self.name,
                        num(*lo),
                        num(*hi)
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The seat cushion at the point, if the file gives one.
    pub fn cushion(&self) -> Option<SeatCushion> {
        Some(SeatCushion {
            mass_kg: self.seat_mass_kg?,
            stiffness_n_per_m: self.seat_stiffness_n_per_m?,
            damping_n_s_per_m: self.seat_damping_n_s_per_m?,
        })
    }
}

/// A seat cushion under an occupant point: the occupant's mass on a spring and damper standing
/// on the body (the full vehicle's `fullcar::seat` steps it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeatCushion {
    /// The occupant's mass resting on the cushion (kg).
    pub mass_kg: f64,
    /// The cushion's vertical stiffness (N/m).
    pub stiffness_n_per_m: f64,
    /// The cushion's vertical damping (N·s/m).
    pub damping_n_s_per_m: f64,
}

impl SeatCushion {
    /// The undamped natural frequency √(k/m)/2π (Hz).
    pub fn natural_frequency_hz(&self) -> f64 {
        (self.stiffness_n_per_m / self.mass_kg).sqrt() / std::f64::consts::TAU
    }

    /// The damping ratio c / (2·√(k·m)).
    pub fn damping_ratio(&self) -> f64 {
        self.damping_n_s_per_m / (2.0 * (self.stiffness_n_per_m * self.mass_kg).sqrt())
    }

    /// The steady-state ratio of the occupant's acceleration amplitude to the point's for a
    /// sinusoid of `frequency_hz`: √((1 + (2ζr)²) / ((1 − r²)² + (2ζr)²)), r = f/fₙ.
    pub fn transmissibility(&self, frequency_hz: f64) -> f64 {
        let r = frequency_hz / self.natural_frequency_hz();
        let z = 2.0 * self.damping_ratio() * r;
        ((1.0 + z * z) / ((1.0 - r * r).powi(2) + z * z)).sqrt()
    }
}

/// Which axle a parameter belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AxleSide {
    /// Front axle.
    Front,
    /// Rear axle.
    Rear,
}

/// The plausible range of a parameter, both ends included.
///
/// The ranges are wide enough for anything from a motorcycle to a 40 t truck or a 12 m bus,
/// and narrow enough that the model's matrices stay well conditioned: inside them the fastest
/// motion (a 1 kg wheel on a 10⁸ N/m tyre) keeps the matrix exponential's exponent below
/// about 2·10⁵ at the default 1 ms step (see [`crate::model::discretization::MAX_EXPONENT_NORM`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bound {
    /// Smallest value allowed.
    pub min: f64,
    /// Largest value allowed.
    pub max: f64,
}

impl Bound {
    const fn new(min: f64, max: f64) -> Bound {
        Bound { min, max }
    }
}

/// A share of the weight (front axle).
const FRACTION: Bound = Bound::new(0.05, 0.95);
/// A wheelbase (m): a small motorcycle's 1 m to the 20 m of an articulated vehicle.
const WHEELBASE: Bound = Bound::new(0.5, 20.0);
/// The sprung mass (kg): a 10 kg trailer body to a 100 t vehicle.
const SPRUNG_MASS: Bound = Bound::new(10.0, 100_000.0);
/// The pitch inertia (kg·m²): a 40 t truck with an 8 m wheelbase is about 2·10⁵.
const PITCH_INERTIA: Bound = Bound::new(1.0, 1e7);
/// A tyre's free radius (m): a scooter's 0.1 m to 1 m, above any road vehicle's.
const TYRE_RADIUS: Bound = Bound::new(0.1, 1.0);
/// An axle's unsprung mass (kg): a bicycle wheel to a heavy twin-tyre axle.
const UNSPRUNG_MASS: Bound = Bound::new(1.0, 10_000.0);
/// An axle's suspension rate (N/m): a car's is 10⁴–10⁵, a truck axle's a few 10⁶.
const SUSPENSION_STIFFNESS: Bound = Bound::new(100.0, 1e8);
/// An axle's damping (N·s/m): 0 (no damper) to 10⁶, beyond any real damper.
const DAMPING: Bound = Bound::new(0.0, 1e6);
/// An axle's tyre stiffness (N/m): a car tyre is 2·10⁵, four truck tyres about 4·10⁶.
const TYRE_STIFFNESS: Bound = Bound::new(1_000.0, 1e8);
/// Suspension travel to a stop (m).
const TRAVEL: Bound = Bound::new(0.001, 1.0);
/// The roll inertia (kg·m²): a small car's body is a few hundred, a loaded 12 m bus's about
/// 2·10⁴, a 40 t truck's below 10⁵.
const ROLL_INERTIA: Bound = Bound::new(1.0, 1e7);
/// A track width (m): a quadricycle's 0.5 m to the 2.55 m legal width of a bus or truck, with
/// room above.
const TRACK_WIDTH: Bound = Bound::new(0.5, 3.0);
/// An anti-roll bar (N·m/rad): none up to 10⁷, beyond a heavy truck axle's bar.
const ANTI_ROLL: Bound = Bound::new(0.0, 1e7);

/// Describes one numeric vehicle parameter: the key used in files and on the command line, how
/// to read and write it, and what values it may take. The one list of parameters that the file
/// loader, `--set`, the vehicle form and the sensitivity analysis share.
#[derive(Debug, Clone, Copy)]
pub struct Parameter {
    /// Dotted key as in a vehicle file (`wheelbase_m`, `front.damping_ns_per_m`).
    pub key: &'static str,
    /// Short human label.
    pub label: &'static str,
    /// Unit for display.
    pub unit: &'static str,
    /// Allowed range.
    pub bound: Bound,
    /// Reads the value.
    pub get: fn(&Vehicle) -> f64,
    /// Writes the value (unchecked; call [`Parameter::check`] first).
    pub set: fn(&mut Vehicle, f64),
}

impl Parameter {
    /// Checks a candidate value against this parameter's range (both ends included).
    pub fn check(&self, value: f64) -> Result<f64> {
        require_finite(self.key, value)?;
        if at_least(value, self.bound.min) && at_most(value, self.bound.max) {
            // A value a rounding step outside an end is that end.
            Ok(value.clamp(self.bound.min, self.bound.max))
        } else {
            let nearest = if value < self.bound.min {
                self.bound.min
            } else {
                self.bound.max
            };
            let value = num_apart(value, nearest);
            let value = if self.unit.is_empty() {
                value
            } else {
                format!("{value} {}", self.unit)
            };
            Err(Error::input(
                self.key,
                format!("{value} is not allowed; {}", self.range_text()),
            ))
        }
    }

    /// The allowed range in words.
    pub fn range_text(&self) -> String {
        format!(
            "it must be from {} to {}",
            self.with_unit(self.bound.min),
            self.with_unit(self.bound.max)
        )
    }

    fn with_unit(&self, value: f64) -> String {
        if self.unit.is_empty() {
            num(value)
        } else {
            format!("{} {}", num(value), self.unit)
        }
    }
}

macro_rules! vehicle_param {
    ($key:literal, $label:literal, $unit:literal, $bound:ident, $($field:ident).+) => {
        Parameter {
            key: $key,
            label: $label,
            unit: $unit,
            bound: $bound,
            get: |v| v.$($field).+,
            set: |v, x| v.$($field).+ = x,
        }
    };
}

/// Every numeric vehicle parameter, in file order.
pub const PARAMETERS: &[Parameter] = &[
    vehicle_param!(
        "front_weight_fraction",
        "front weight fraction",
        "",
        FRACTION,
        front_weight_fraction
    ),
    vehicle_param!("wheelbase_m", "wheelbase", "m", WHEELBASE, wheelbase_m),
    vehicle_param!(
        "sprung_mass_kg",
        "sprung mass",
        "kg",
        SPRUNG_MASS,
        sprung_mass_kg
    ),
    vehicle_param!(
        "pitch_inertia_kgm2",
        "pitch inertia",
        "kg·m²",
        PITCH_INERTIA,
        pitch_inertia_kgm2
    ),
    vehicle_param!(
        "tyre_radius_m",
        "tyre radius",
        "m",
        TYRE_RADIUS,
        tyre_radius_m
    ),
    vehicle_param!(
        "roll_inertia_kgm2",
        "roll inertia",
        "kg·m²",
        ROLL_INERTIA,
        roll_inertia_kgm2
    ),
    vehicle_param!(
        "front.unsprung_mass_kg",
        "front unsprung mass",
        "kg",
        UNSPRUNG_MASS,
        front.unsprung_mass_kg
    ),
    vehicle_param!(
        "front.suspension_stiffness_n_per_m",
        "front suspension stiffness",
        "N/m",
        SUSPENSION_STIFFNESS,
        front.suspension_stiffness_n_per_m
    ),
    vehicle_param!(
        "front.damping_ns_per_m",
        "front damping",
        "N·s/m",
        DAMPING,
        front.damping_ns_per_m
    ),
    vehicle_param!(
        "front.tyre_stiffness_n_per_m",
        "front tyre stiffness",
        "N/m",
        TYRE_STIFFNESS,
        front.tyre_stiffness_n_per_m
    ),
    vehicle_param!(
        "front.bump_travel_m",
        "front bump travel",
        "m",
        TRAVEL,
        front.bump_travel_m
    ),
    vehicle_param!(
        "front.rebound_travel_m",
        "front rebound travel",
        "m",
        TRAVEL,
        front.rebound_travel_m
    ),
    vehicle_param!(
        "front.track_width_m",
        "front track width",
        "m",
        TRACK_WIDTH,
        front.track_width_m
    ),
    vehicle_param!(
        "front.anti_roll_stiffness_nm_per_rad",
        "front anti-roll bar",
        "N·m/rad",
        ANTI_ROLL,
        front.anti_roll_stiffness_nm_per_rad
    ),
    vehicle_param!(
        "rear.unsprung_mass_kg",
        "rear unsprung mass",
        "kg",
        UNSPRUNG_MASS,
        rear.unsprung_mass_kg
    ),
    vehicle_param!(
        "rear.suspension_stiffness_n_per_m",
        "rear suspension stiffness",
        "N/m",
        SUSPENSION_STIFFNESS,
        rear.suspension_stiffness_n_per_m
    ),
    vehicle_param!(
        "rear.damping_ns_per_m",
        "rear damping",
        "N·s/m",
        DAMPING,
        rear.damping_ns_per_m
    ),
    vehicle_param!(
        "rear.tyre_stiffness_n_per_m",
        "rear tyre stiffness",
        "N/m",
        TYRE_STIFFNESS,
        rear.tyre_stiffness_n_per_m
    ),
    vehicle_param!(
        "rear.bump_travel_m",
        "rear bump travel",
        "m",
        TRAVEL,
        rear.bump_travel_m
    ),
    vehicle_param!(
        "rear.rebound_travel_m",
        "rear rebound travel",
        "m",
        TRAVEL,
        rear.rebound_travel_m
    ),
    vehicle_param!(
        "rear.track_width_m",
        "rear track width",
        "m",
        TRACK_WIDTH,
        rear.track_width_m
    ),
    vehicle_param!(
        "rear.anti_roll_stiffness_nm_per_rad",
        "rear anti-roll bar",
        "N·m/rad",
        ANTI_ROLL,
        rear.anti_roll_stiffness_nm_per_rad
    ),
];

impl Vehicle {
    /// Looks up a parameter by its dotted key.
    pub fn parameter(key: &str) -> Result<&'static Parameter> {
        PARAMETERS.iter().find(|p| p.key == key).ok_or_else(|| {
            let keys: Vec<&str> = PARAMETERS.iter().map(|p| p.key).collect();
            Error::input(
                "vehicle parameter",
                format!(
                    "unknown vehicle parameter `{key}`; known keys: {}",
                    keys.join(", ")
                ),
            )
        })
    }

    /// Sets one parameter by key after checking it; on error the vehicle is unchanged.
    pub fn set(&mut self, key: &str, value: f64) -> Result<()> {
        let parameter = Self::parameter(key)?;
        let value = parameter.check(value)?;
        (parameter.set)(self, value);
        Ok(())
    }

    /// Checks every parameter; the first violation is returned.
    pub fn validate(&self) -> Result<()> {
        for parameter in PARAMETERS {
            parameter.check((parameter.get)(self))?;
        }
        if self.occupants.len() > MAX_OCCUPANTS {
            return Err(Error::input(
                "occupant",
                format!(
                    "{} occupant points given; at most {MAX_OCCUPANTS} are accepted",
                    self.occupants.len()
                ),
            ));
        }
        for occupant in &self.occupants {
            occupant.validate()?;
        }
        if let Some(suspension) = &self.suspension {
            suspension.validate()?;
        }
        Ok(())
    }

    /// Distance from the centre of gravity to the front axle, `l_f = (1 − w_f)·wheelbase` (m).
    pub fn cg_to_front_axle_m(&self) -> f64 {
        (1.0 - self.front_weight_fraction) * self.wheelbase_m
    }

    /// Distance from the centre of gravity to the rear axle, `l_r = w_f·wheelbase` (m).
    pub fn cg_to_rear_axle_m(&self) -> f64 {
        self.front_weight_fraction * self.wheelbase_m
    }

    /// The suspension model a run of this vehicle uses when none is asked for: the `model` key
    /// of its `[suspension]` section, the paper's linear model without one.
    pub fn preferred_suspension(&self) -> SuspensionModel {
        self.suspension
            .as_ref()
            .map_or(SuspensionModel::Linear, |s| s.model)
    }

    /// Makes `model` the one this vehicle's runs use by default (see
    /// [`Vehicle::preferred_suspension`]); asking for the non-linear model of a vehicle without a
    /// `[suspension]` section gives it the default one (linear spring and damper, the default
    /// stops past its travels).
    pub fn prefer_suspension(&mut self, model: SuspensionModel) {
        if model == SuspensionModel::Linear && self.suspension.is_none() {
            return;
        }
        self.suspension
            .get_or_insert_with(Suspension::default)
            .model = model;
    }

    /// A copy with every damping coefficient (linear and non-linear, dampers only, not the
    /// stops) scaled by `factor`: `0.6` is a damper worn by 40 %.
    pub fn with_damping_scaled(&self, factor: f64) -> Vehicle {
        let mut v = self.clone();
        v.front.damping_ns_per_m *= factor;
        v.rear.damping_ns_per_m *= factor;
        if let Some(s) = &mut v.suspension {
            for axle in [&mut s.front, &mut s.rear] {
                if let Some(d) = &mut axle.damper {
                    for c in [
                        &mut d.compression_ns_per_m,
                        &mut d.rebound_ns_per_m,
                        &mut d.compression_high_ns_per_m,
                        &mut d.rebound_high_ns_per_m,
                    ]
                    .into_iter()
                    .flatten()
                    {
                        *c *= factor;
                    }
                    if let Some(table) = &mut d.table {
                        for point in table {
                            point[1] *= factor;
                        }
                    }
                }
            }
        }
        v
    }

    /// The parameter values as an array in [`PARAMETERS`] order (used as a cache key).
    pub fn parameter_values(&self) -> [f64; PARAMETERS.len()] {
        let mut values = [0.0; PARAMETERS.len()];
        for (slot, parameter) in values.iter_mut().zip(PARAMETERS) {
            *slot = (parameter.get)(self);
        }
        values
    }
}

/// Static tyre loads of the half-car at rest on a flat road (N).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct StaticLoads {
    /// Front tyre: the front axle's share of the sprung weight plus the front unsprung weight.
    pub front_n: f64,
    /// Rear tyre: the rear axle's share of the sprung weight plus the rear unsprung weight.
    pub rear_n: f64,
}

impl StaticLoads {
    /// The static loads of a vehicle, with g = [`GRAVITY_MPS2`].
    ///
    /// The sprung weight splits by moment balance about the centre of gravity:
    /// `F_f·l_f = F_r·l_r` with `l_f = (1 − w_f)·L` and `l_r = w_f·L` gives the front axle
    /// `w_f·m_s·g`, the paper's "percentage of front weight".
    pub fn of(vehicle: &Vehicle) -> Self {
        let w_f = vehicle.front_weight_fraction;
        StaticLoads {
            front_n: (w_f * vehicle.sprung_mass_kg + vehicle.front.unsprung_mass_kg) * GRAVITY_MPS2,
            rear_n: ((1.0 - w_f) * vehicle.sprung_mass_kg + vehicle.rear.unsprung_mass_kg)
                * GRAVITY_MPS2,
        }
    }

    /// Total weight carried by both tyres (N).
    pub fn total_n(&self) -> f64 {
        self.front_n + self.rear_n
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parameter_table_covers_every_numeric_field_once() {
        assert_eq!(
            PARAMETERS.len(),
            Vehicle::default_for_tests().parameter_values().len()
        );
        let mut keys: Vec<&str> = PARAMETERS.iter().map(|p| p.key).collect();
        keys.sort_unstable();
        keys.dedup();
        assert_eq!(keys.len(), PARAMETERS.len());
        // Each setter writes the field its getter reads, and nothing else.
        for (i, parameter) in PARAMETERS.iter().enumerate() {
            let mut vehicle = Vehicle::default_for_tests();
            let before = vehicle.parameter_values();
            (parameter.set)(&mut vehicle, 0.123_456);
            let after = vehicle.parameter_values();
            for j in 0..before.len() {
                if i == j {
                    assert_eq!(after[j], 0.123_456, "{}", parameter.key);
                } else {
                    assert_eq!(
                        after[j], before[j],
                        "{} touched {}",
                        parameter.key, PARAMETERS[j].key
                    );
                }
            }
        }
    }

    #[test]
    fn set_rejects_out_of_range_and_keeps_the_old_value() {
        let mut vehicle = Vehicle::default_for_tests();
        let err = vehicle.set("front.damping_ns_per_m", -1.0).unwrap_err();
        assert!(err.to_string().contains("front.damping_ns_per_m"), "{err}");
        assert_eq!(vehicle.front.damping_ns_per_m, 1700.0);
        assert!(vehicle.set("front_weight_fraction", 1.0).is_err());
        assert!(vehicle.set("wheelbase_m", f64::NAN).is_err());
        assert!(vehicle.set("no_such_key", 1.0).is_err());
        vehicle.set("rear.damping_ns_per_m", 0.0).unwrap();
        assert_eq!(vehicle.rear.damping_ns_per_m, 0.0);
    }

    #[test]
    fn axle_positions_follow_the_weight_split() {
        let vehicle = Vehicle::default_for_tests();
        let (lf, lr) = (vehicle.cg_to_front_axle_m(), vehicle.cg_to_rear_axle_m());
        assert!((lf + lr - vehicle.wheelbase_m).abs() < 1e-12);
        // Moment balance about the CG: the front axle carries w_f of the weight.
        let front_share = lr / vehicle.wheelbase_m;
        assert!((front_share - vehicle.front_weight_fraction).abs() < 1e-12);
    }

    impl Vehicle {
        pub(crate) fn default_for_tests() -> Vehicle {
            let axle = Axle {
                unsprung_mass_kg: 70.0,
                suspension_stiffness_n_per_m: 15_000.0,
                damping_ns_per_m: 1700.0,
                tyre_stiffness_n_per_m: 200_000.0,
                bump_travel_m: DEFAULT_BUMP_TRAVEL_M,
                rebound_travel_m: DEFAULT_REBOUND_TRAVEL_M,
                track_width_m: DEFAULT_TRACK_WIDTH_M,
                anti_roll_stiffness_nm_per_rad: 0.0,
            };
            Vehicle {
                name: "test".into(),
                description: "test vehicle".into(),
                front_weight_fraction: 0.6,
                wheelbase_m: 2.47,
                sprung_mass_kg: 950.0,
                pitch_inertia_kgm2: 1000.0,
                tyre_radius_m: DEFAULT_TYRE_RADIUS_M,
                roll_inertia_kgm2: DEFAULT_ROLL_INERTIA_KGM2,
                front: axle,
                rear: axle,
                occupants: Vec::new(),
                suspension: None,
            }
        }
    }
}
