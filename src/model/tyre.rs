//! Vertical tyre loads: what each tyre presses on the road.
//!
//! The half-car's coordinates are measured from static equilibrium, so a tyre's load is its
//! static share of the weight plus its stiffness times the change of its deflection:
//! `F = F₀ + k₂·(z_r − z_u)`, with `z_r` the road under the wheel and `z_u` the wheel. The
//! paper's linear tyre lets `F` go negative (the road pulling the wheel down); a real tyre
//! cannot pull, so a negative `F` means the wheel has left the road (see [`crate::TyreContact`]).

use crate::model::contact::TyreContact;
use crate::model::response::Response;
use crate::model::vehicle::{StaticLoads, Vehicle};

/// What the load of one tyre depends on, besides the motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TyreAxle {
    /// Static load F₀ (N).
    pub static_load_n: f64,
    /// Tyre stiffness k₂ (N/m).
    pub tyre_stiffness_n_per_m: f64,
    /// Signed distance from the centre of gravity to the axle along the pitch lever (m): the
    /// wheel sits under the body point `z_s + arm·θ`, so `−l_f` at the front and `+l_r` at the
    /// rear.
    pub arm_m: f64,
}

/// The tyre axles of a vehicle, front then rear.
pub fn tyre_axles(vehicle: &Vehicle) -> [TyreAxle; 2] {
    let loads = StaticLoads::of(vehicle);
    [
        TyreAxle {
            static_load_n: loads.front_n,
            tyre_stiffness_n_per_m: vehicle.front.tyre_stiffness_n_per_m,
            arm_m: -vehicle.cg_to_front_axle_m(),
        },
        TyreAxle {
            static_load_n: loads.rear_n,
            tyre_stiffness_n_per_m: vehicle.rear.tyre_stiffness_n_per_m,
            arm_m: vehicle.cg_to_rear_axle_m(),
        },
    ]
}

/// Smallest and largest value of a series, each with the index of its first occurrence.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Extremes {
    /// Smallest value and its index.
    pub min: (f64, usize),
    /// Largest value and its index.
    pub max: (f64, usize),
}

/// What [`load_series`] finds while it fills the loads, so that nothing reads them twice.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct LoadScan {
    /// Front tyre load extremes (N).
    pub front_load: Extremes,
    /// Rear tyre load extremes (N).
    pub rear_load: Extremes,
    /// Front compression extremes (m).
    pub front_compression: Extremes,
    /// Rear compression extremes (m).
    pub rear_compression: Extremes,
}

/// Lane-wise running minima and maxima, so that a scan vectorizes.
#[derive(Clone, Copy)]
struct Lanes {
    lo: [f64; LANES],
    hi: [f64; LANES],
}

const LANES: usize = 8;

impl Lanes {
    const EMPTY: Lanes = Lanes {
        lo: [f64::INFINITY; LANES],
        hi: [f64::NEG_INFINITY; LANES],
    };

    /// Takes in one chunk, lane by lane.
    #[inline(always)]
    fn take(&mut self, chunk: &[f64]) {
        for ((lo, hi), &v) in self.lo.iter_mut().zip(self.hi.iter_mut()).zip(chunk) {
            *lo = if v < *lo { v } else { *lo };
            *hi = if v > *hi { v } else { *hi };
        }
    }

    /// The extremes of `values`, whose lanes this scanned; the first index of each is found by
    /// a search from the start.
    #[inline(always)]
    fn finish(&self, values: &[f64]) -> Extremes {
        if values.is_empty() {
            return Extremes::default();
        }
        let lo = self
            .lo
            .iter()
            .fold(f64::INFINITY, |m, &v| if v < m { v } else { m });
        let hi = self
            .hi
            .iter()
            .fold(f64::NEG_INFINITY, |m, &v| if v > m { v } else { m });
        Extremes {
            min: (lo, values.iter().position(|&v| v == lo).unwrap_or(0)),
            max: (hi, values.iter().position(|&v| v == hi).unwrap_or(0)),
        }
    }
}

/// The extremes of a series.
#[inline(always)]
pub fn extremes(values: &[f64]) -> Extremes {
    let mut lanes = Lanes::EMPTY;
    let chunks = values.chunks_exact(LANES);
    let tail = chunks.remainder();
    for chunk in chunks {
        lanes.take(chunk);
    }
    lanes.take(tail);
    lanes.finish(values)
}

/// One wheel's load series and the extremes of its loads and compressions, in one pass.
#[inline(always)]
fn wheel_loads(
    axle: &TyreAxle,
    floor: f64,
    road: &[f64],
    compression: &[f64],
    bounce: &[f64],
    pitch_deg: &[f64],
    loads: &mut [f64],
) -> (Extremes, Extremes) {
    let (f0, k2) = (axle.static_load_n, axle.tyre_stiffness_n_per_m);
    let arm = axle.arm_m * std::f64::consts::PI / 180.0;
    let (mut load_lanes, mut compression_lanes) = (Lanes::EMPTY, Lanes::EMPTY);
    let load_at = |road: f64, compression: f64, bounce: f64, pitch: f64| {
        let linear = f0 + k2 * (road - (compression + bounce + arm * pitch));
        if linear < floor { floor } else { linear }
    };
    let chunks = loads.chunks_exact_mut(LANES).zip(
        road.chunks_exact(LANES)
            .zip(compression.chunks_exact(LANES))
            .zip(
                bounce
                    .chunks_exact(LANES)
                    .zip(pitch_deg.chunks_exact(LANES)),
            ),
    );
    for (out, ((road, compression), (bounce, pitch))) in chunks {
        // Fixed-size arrays, so that the loop vectorizes; the loads stay in registers for the
        // extremes instead of being read back from memory.
        let as_chunk = |s: &[f64]| -> [f64; LANES] { s.try_into().expect("a whole chunk") };
        let (road, compression) = (as_chunk(road), as_chunk(compression));
        let (bounce, pitch) = (as_chunk(bounce), as_chunk(pitch));
        let mut values = [0.0; LANES];
        for j in 0..LANES {
            values[j] = load_at(road[j], compression[j], bounce[j], pitch[j]);
        }
        out.copy_from_slice(&values);
        load_lanes.take(&values);
        compression_lanes.take(&compression);
    }
    let whole = loads.len() - loads.len() % LANES;
    for k in whole..loads.len() {
        loads[k] = load_at(road[k], compression[k], bounce[k], pitch_deg[k]);
    }
    load_lanes.take(&loads[whole..]);
    compression_lanes.take(&compression[whole..]);
    (
        load_lanes.finish(loads),
        compression_lanes.finish(compression),
    )
}

/// The tyre-load series of a response of `vehicle`, read from its road, compression, bounce and
/// pitch series (clamped at zero with the unilateral tyre), with the extremes of the loads and
/// compressions, found in the same pass.
#[inline(always)]
pub fn load_series(
    vehicle: &Vehicle,
    response: &Response,
    front_loads_n: &mut Vec<f64>,
    rear_loads_n: &mut Vec<f64>,
) -> LoadScan {
    let [front, rear] = tyre_axles(vehicle);
    let floor = match response.tyre_contact {
        TyreContact::Linear => f64::NEG_INFINITY,
        TyreContact::Unilateral => 0.0,
    };
    let r = response;
    let n = r.t_s.len();
    front_loads_n.clear();
    front_loads_n.resize(n, 0.0);
    rear_loads_n.clear();
    rear_loads_n.resize(n, 0.0);
    let (bounce, pitch) = (&r.bounce_m[..n], &r.pitch_deg[..n]);
    let (front_load, front_compression) = wheel_loads(
        &front,
        floor,
        &r.road_front_m[..n],
        &r.front_compression_m[..n],
        bounce,
        pitch,
        front_loads_n,
    );
    let (rear_load, rear_compression) = wheel_loads(
        &rear,
        floor,
        &r.road_rear_m[..n],
        &r.rear_compression_m[..n],
        bounce,
        pitch,
        rear_loads_n,
    );
    LoadScan {
        front_load,
        rear_load,
        front_compression,
        rear_compression,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::contact::TyreContact;

    fn response(road: &[f64], compression: &[f64], bounce: &[f64], pitch: &[f64]) -> Response {
        let n = road.len();
        Response {
            t_s: (0..n).map(|k| k as f64).collect(),
            road_front_m: road.to_vec(),
            road_rear_m: vec![0.0; n],
            front_compression_m: compression.to_vec(),
            rear_compression_m: vec![0.0; n],
            bounce_m: bounce.to_vec(),
            pitch_deg: pitch.to_vec(),
            ..Response::default()
        }
    }

    #[test]
    fn loads_follow_the_deflection_and_clamp_only_when_unilateral() {
        let mut vehicle = crate::model::vehicle::Vehicle::default_for_tests();
        vehicle.front.tyre_stiffness_n_per_m = 2e5;
        let f0 = StaticLoads::of(&vehicle).front_n;
        let zeros = [0.0; 4];
        // Body still, no pitch: the wheel sits at the compression.
        let (mut front, mut rear) = (Vec::new(), Vec::new());
        let mut r = response(
            &[0.0, 0.01, 0.0, 0.0],
            &[0.0, 0.0, 0.01, 0.08],
            &zeros,
            &zeros,
        );
        let scan = load_series(&vehicle, &r, &mut front, &mut rear);
        let expected = [f0, f0 + 2000.0, f0 - 2000.0, f0 - 16000.0];
        for (got, want) in front.iter().zip(expected) {
            assert!((got - want).abs() < 1e-9, "{got} vs {want}");
        }
        assert_eq!(scan.front_load.min.1, 3);
        assert_eq!(scan.front_load.max.1, 1);
        assert_eq!(scan.front_compression.max, (0.08, 3));
        r.tyre_contact = TyreContact::Unilateral;
        load_series(&vehicle, &r, &mut front, &mut rear);
        assert_eq!(front[3], 0.0);
        // A body that rises by 1 cm at the axle, through bounce or through pitch, lifts the
        // wheel with it for the same compression: 2000 N less either way.
        let up = [0.01; 4];
        let r = response(&zeros, &zeros, &up, &zeros);
        load_series(&vehicle, &r, &mut front, &mut rear);
        assert!((front[0] - (f0 - 2000.0)).abs() < 1e-9);
        let nose_up = [-(0.01 / vehicle.cg_to_front_axle_m()).to_degrees(); 4];
        let r = response(&zeros, &zeros, &zeros, &nose_up);
        load_series(&vehicle, &r, &mut front, &mut rear);
        assert!((front[0] - (f0 - 2000.0)).abs() < 1e-9);
    }

    #[test]
    fn extremes_find_the_first_occurrence() {
        let values = [3.0, -1.0, 5.0, -1.0, 5.0, 0.0, 2.0, 1.0, 4.0, -0.5];
        let e = extremes(&values);
        assert_eq!(e.min, (-1.0, 1));
        assert_eq!(e.max, (5.0, 2));
    }
}
