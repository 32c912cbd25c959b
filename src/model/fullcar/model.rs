//! The 7-degree-of-freedom full vehicle as matrices: bounce, pitch and roll of the body and the
//! four unsprung masses, each wheel on its own suspension spring, damper and tyre, with an
//! optional anti-roll bar per axle.
//!
//! Coordinates `q = [z, θ, φ, z_FL, z_FR, z_RL, z_RR]`, z up, every displacement from static
//! equilibrium. Axes on the body at the centre of gravity (ISO 8855): x forward, y to the left;
//! pitch θ positive nose-down, roll φ positive when the left side rises. A wheel at `(x_i, y_i)`
//! (front `x = l_f`, rear `x = −l_r`, left `y = +t/2`, right `y = −t/2`) sits under the body
//! point `z − x_i·θ + y_i·φ`, and its suspension compression is
//! `c_i = z_ui − (z − x_i·θ + y_i·φ)`, positive when compressed.
//!
//! A vehicle file's `[front]`/`[rear]` values are whole-axle values, as the half-car uses them:
//! each wheel gets half of its axle's suspension stiffness, damping, tyre stiffness and
//! unsprung mass (and half its static load). With equal left and right road inputs the roll
//! and the left–right differences stay at zero and the equations are the half-car's (eq.
//! 13–14) exactly: the two half wheels of an axle move as the half-car's one.
//!
//! An axle's anti-roll bar `k_b` (N·m/rad) resists the body's roll relative to the axle,
//! `(c_L − c_R)/t`: its energy is `½·k_b·((c_L − c_R)/t)²`. The springs' own roll stiffness,
//! `k_axle·t²/4`, comes on top. Roll is about the longitudinal axis through the centre of
//! gravity: the model has no roll centre, no lateral dynamics, and small angles throughout.

use nalgebra::{SMatrix, SVector};
use serde::Serialize;

use crate::model::vehicle::{Axle, AxleSide, StaticLoads, Vehicle};

/// Number of generalised coordinates.
pub const DOF: usize = 7;
/// Number of states, `x = [q, q̇]`.
pub const STATES: usize = 2 * DOF;
/// Number of road inputs: the road under each wheel, in [`Corner`] order.
pub const INPUTS: usize = 4;
/// Number of series the simulator tracks (see [`Tracked`]).
pub const TRACKED: usize = 11;

/// 7 × 7 matrix over the coordinates.
pub type Matrix7 = SMatrix<f64, DOF, DOF>;
/// State matrix A.
pub type StateMatrix = SMatrix<f64, STATES, STATES>;
/// Input matrix B.
pub type InputMatrix = SMatrix<f64, STATES, INPUTS>;
/// Output matrix mapping the state to the tracked series.
pub type TrackedMatrix = SMatrix<f64, TRACKED, STATES>;
/// State vector.
pub type State = SVector<f64, STATES>;

/// The rows of the tracked output, in order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tracked {
    /// Vertical acceleration z̈ at the centre of gravity (m/s²).
    VerticalAcceleration = 0,
    /// Pitch θ (deg), positive nose-down.
    Pitch = 1,
    /// Roll φ (deg), positive when the left side rises.
    Roll = 2,
    /// Roll rate φ̇ (deg/s).
    RollRate = 3,
    /// Compression of the front-left suspension (m); the next three rows are FR, RL, RR.
    CompressionFrontLeft = 4,
    /// Bounce z of the centre of gravity (m).
    Bounce = 8,
    /// Pitch acceleration θ̈ (rad/s²), for the occupant points.
    PitchAcceleration = 9,
    /// Roll acceleration φ̈ (rad/s²), for the occupant points.
    RollAcceleration = 10,
}

/// One wheel of the full vehicle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Corner {
    /// Front left.
    FrontLeft = 0,
    /// Front right.
    FrontRight = 1,
    /// Rear left.
    RearLeft = 2,
    /// Rear right.
    RearRight = 3,
}

impl Corner {
    /// Every wheel: front left, front right, rear left, rear right.
    pub const ALL: [Corner; 4] = [
        Corner::FrontLeft,
        Corner::FrontRight,
        Corner::RearLeft,
        Corner::RearRight,
    ];

    /// Position in [`Corner::ALL`] and in the road inputs.
    pub fn index(self) -> usize {
        self as usize
    }

    /// `front-left`, …, as in JSON keys and messages.
    pub fn name(self) -> &'static str {
        match self {
            Corner::FrontLeft => "front-left",
            Corner::FrontRight => "front-right",
            Corner::RearLeft => "rear-left",
            Corner::RearRight => "rear-right",
        }
    }

    /// `fl`, `fr`, `rl`, `rr`: the suffix of CSV columns.
    pub fn short(self) -> &'static str {
        match self {
            Corner::FrontLeft => "fl",
            Corner::FrontRight => "fr",
            Corner::RearLeft => "rl",
            Corner::RearRight => "rr",
        }
    }

    /// The wheel's axle.
    pub fn axle(self) -> AxleSide {
        match self {
            Corner::FrontLeft | Corner::FrontRight => AxleSide::Front,
            Corner::RearLeft | Corner::RearRight => AxleSide::Rear,
        }
    }

    /// True for the left wheels.
    pub fn is_left(self) -> bool {
        matches!(self, Corner::FrontLeft | Corner::RearLeft)
    }

    /// Index of the wheel's coordinate in `q`.
    pub fn coordinate(self) -> usize {
        3 + self.index()
    }

    /// The tracked row of the wheel's compression.
    pub fn compression_row(self) -> usize {
        Tracked::CompressionFrontLeft as usize + self.index()
    }

    /// The axle's values in `vehicle`.
    pub fn axle_of(self, vehicle: &Vehicle) -> &Axle {
        match self.axle() {
            AxleSide::Front => &vehicle.front,
            AxleSide::Rear => &vehicle.rear,
        }
    }
}

/// Where a wheel is on the body, from the centre of gravity (m).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WheelPosition {
    /// Forward (front axle `l_f`, rear axle `−l_r`).
    pub x_m: f64,
    /// To the left (`±t/2`).
    pub y_m: f64,
}

impl WheelPosition {
    /// The gradient of the body point over the wheel, `z − x·θ + y·φ`, in `(z, θ, φ)`.
    pub fn body_row(&self) -> [f64; 3] {
        [1.0, -self.x_m, self.y_m]
    }
}

/// The wheel positions of a vehicle, in [`Corner`] order.
pub fn wheel_positions(vehicle: &Vehicle) -> [WheelPosition; 4] {
    let (lf, lr) = (vehicle.cg_to_front_axle_m(), vehicle.cg_to_rear_axle_m());
    Corner::ALL.map(|corner| {
        let x_m = match corner.axle() {
            AxleSide::Front => lf,
            AxleSide::Rear => -lr,
        };
        let half_track = corner.axle_of(vehicle).track_width_m / 2.0;
        WheelPosition {
            x_m,
            y_m: if corner.is_left() {
                half_track
            } else {
                -half_track
            },
        }
    })
}

/// Static tyre load of each wheel (N): half of its axle's.
pub fn static_wheel_loads(vehicle: &Vehicle) -> [f64; 4] {
    let loads = StaticLoads::of(vehicle);
    Corner::ALL.map(|corner| match corner.axle() {
        AxleSide::Front => loads.front_n / 2.0,
        AxleSide::Rear => loads.rear_n / 2.0,
    })
}

/// The full vehicle: second-order matrices and their state-space form.
#[derive(Debug, Clone, PartialEq)]
pub struct FullCar {
    /// Mass matrix M = diag(m_s, J_y, J_x, m_u/2 per wheel).
    pub mass: Matrix7,
    /// Damping matrix C.
    pub damping: Matrix7,
    /// Stiffness matrix K (suspension springs, anti-roll bars, tyres).
    pub stiffness: Matrix7,
    /// Road input matrix F (7 × 4): the tyre springs.
    pub input: SMatrix<f64, DOF, INPUTS>,
    /// The wheel positions.
    pub wheels: [WheelPosition; 4],
}

impl FullCar {
    /// Assembles the matrices for a (valid) vehicle.
    pub fn new(vehicle: &Vehicle) -> Self {
        let wheels = wheel_positions(vehicle);
        // The gradient of each compression c_i in q.
        let gradient = |corner: Corner| {
            let mut g = SVector::<f64, DOF>::zeros();
            let body = wheels[corner.index()].body_row();
            for (j, b) in body.iter().enumerate() {
                g[j] = -b;
            }
            g[corner.coordinate()] = 1.0;
            g
        };
        let mut stiffness = Matrix7::zeros();
        let mut damping = Matrix7::zeros();
        let mut input = SMatrix::<f64, DOF, INPUTS>::zeros();
        let mut masses = [0.0; DOF];
        masses[0] = vehicle.sprung_mass_kg;
        masses[1] = vehicle.pitch_inertia_kgm2;
        masses[2] = vehicle.roll_inertia_kgm2;
        for corner in Corner::ALL {
            let axle = corner.axle_of(vehicle);
            let g = gradient(corner);
            stiffness += g * g.transpose() * (axle.suspension_stiffness_n_per_m / 2.0);
            damping += g * g.transpose() * (axle.damping_ns_per_m / 2.0);
            let (c, kt) = (corner.coordinate(), axle.tyre_stiffness_n_per_m / 2.0);
            stiffness[(c, c)] += kt;
            input[(c, corner.index())] = kt;
            masses[c] = axle.unsprung_mass_kg / 2.0;
        }
        for (left, right) in [
            (Corner::FrontLeft, Corner::FrontRight),
            (Corner::RearLeft, Corner::RearRight),
        ] {
            let axle = left.axle_of(vehicle);
            let bar = axle.anti_roll_stiffness_nm_per_rad;
            if bar > 0.0 {
                let d = gradient(left) - gradient(right);
                let t = axle.track_width_m;
                stiffness += d * d.transpose() * (bar / (t * t));
            }
        }
        FullCar {
            mass: Matrix7::from_diagonal(&SVector::<f64, DOF>::from(masses)),
            damping,
            stiffness,
            input,
            wheels,
        }
    }

    /// State-space form `ẋ = A x + B u` with `x = [q, q̇]`.
    pub fn state_space(&self) -> (StateMatrix, InputMatrix) {
        let inv_mass = Matrix7::from_diagonal(&self.mass.diagonal().map(|m| 1.0 / m));
        let mut a = StateMatrix::zeros();
        a.fixed_view_mut::<DOF, DOF>(0, DOF).fill_with_identity();
        a.fixed_view_mut::<DOF, DOF>(DOF, 0)
            .copy_from(&(-inv_mass * self.stiffness));
        a.fixed_view_mut::<DOF, DOF>(DOF, DOF)
            .copy_from(&(-inv_mass * self.damping));
        let mut b = InputMatrix::zeros();
        b.fixed_view_mut::<DOF, INPUTS>(DOF, 0)
            .copy_from(&(inv_mass * self.input));
        (a, b)
    }

    /// The tracked series as linear functions of the state (see [`Tracked`]); none depends
    /// directly on the road input.
    pub fn tracked_matrix(&self, a: &StateMatrix) -> TrackedMatrix {
        let mut c = TrackedMatrix::zeros();
        c.set_row(Tracked::VerticalAcceleration as usize, &a.row(DOF));
        c[(Tracked::Pitch as usize, 1)] = 1f64.to_degrees();
        c[(Tracked::Roll as usize, 2)] = 1f64.to_degrees();
        c[(Tracked::RollRate as usize, DOF + 2)] = 1f64.to_degrees();
        for corner in Corner::ALL {
            let row = corner.compression_row();
            for (j, b) in self.wheels[corner.index()].body_row().iter().enumerate() {
                c[(row, j)] = -b;
            }
            c[(row, corner.coordinate())] = 1.0;
        }
        c[(Tracked::Bounce as usize, 0)] = 1.0;
        c.set_row(Tracked::PitchAcceleration as usize, &a.row(DOF + 1));
        c.set_row(Tracked::RollAcceleration as usize, &a.row(DOF + 2));
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stiffness_and_damping_are_symmetric_and_the_bar_acts_on_roll_only() {
        let mut vehicle = crate::presets::vehicle("D").unwrap();
        vehicle.front.anti_roll_stiffness_nm_per_rad = 20_000.0;
        let car = FullCar::new(&vehicle);
        assert!((car.stiffness - car.stiffness.transpose()).abs().max() < 1e-9);
        assert!((car.damping - car.damping.transpose()).abs().max() < 1e-12);
        // A pure bounce of body and wheels together deflects nothing but the tyres.
        let mut q = SVector::<f64, DOF>::zeros();
        q[0] = 1.0;
        for corner in Corner::ALL {
            q[corner.coordinate()] = 1.0;
        }
        let force = car.stiffness * q;
        assert!(force.rows(0, 3).abs().max() < 1e-9);
        for corner in Corner::ALL {
            let kt = corner.axle_of(&vehicle).tyre_stiffness_n_per_m / 2.0;
            assert!((force[corner.coordinate()] - kt).abs() < 1e-9);
        }
        // Body roll with the wheels still: the front bar adds k_b to the roll stiffness.
        let without = {
            let mut v = vehicle.clone();
            v.front.anti_roll_stiffness_nm_per_rad = 0.0;
            FullCar::new(&v).stiffness[(2, 2)]
        };
        assert!((car.stiffness[(2, 2)] - without - 20_000.0).abs() < 1e-6);
        let t = vehicle.front.track_width_m;
        let springs = (vehicle.front.suspension_stiffness_n_per_m
            + vehicle.rear.suspension_stiffness_n_per_m * (vehicle.rear.track_width_m / t).powi(2))
            * t
            * t
            / 4.0;
        assert!((without - springs).abs() < 1e-6, "{without} vs {springs}");
    }
}
