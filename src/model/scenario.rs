//! A scenario: everything that defines one run (vehicle, bump, profile mode, enveloping, speed,
//! time step, tyre model), its checks, and its timing (the time step, the number of samples and
//! when each wheel meets the bump), known before anything is simulated. Also here: the road input
//! the scenario feeds the model ([`Scenario::road_profile`]) and the raw and effective profiles
//! side by side for a plot ([`Scenario::profile_plot`]).

use serde::Serialize;

use crate::error::{Error, Result, at_least, num, require_finite, require_positive};
use crate::model::contact::TyreContact;
use crate::model::road::bump::{Bump, ProfileMode};
use crate::model::road::envelope::EnvelopedProfile;
use crate::model::road::surface::{RoadProfile, Segment};
use crate::model::suspension::SuspensionModel;
use crate::model::vehicle::Vehicle;

/// Distance from the front wheel to the bump when the simulation starts, at rest (m).
pub const LEAD_IN_M: f64 = 1.0;
/// Time simulated after the rear wheel leaves the bump (s).
pub const SETTLE_S: f64 = 3.0;
/// Time step used unless the bump demands a finer one (s).
pub const DEFAULT_TIME_STEP_S: f64 = 1e-3;
/// Finest time step accepted when one is given (s). The automatic step may go lower for a short
/// feature at high speed, where the sample limit then refuses the run with advice.
pub const MIN_TIME_STEP_S: f64 = 1e-6;
/// A wheel's passage over the bump is resolved by at least this many time steps.
pub const MIN_STEPS_ON_BUMP: f64 = 200.0;
/// Each straight segment of a profile given point by point is crossed in at least this many
/// time steps by the automatic step. The road is read linearly between samples, so a sample
/// interval that holds a corner of the profile misreads the road there; with this many steps
/// on the shortest segment a spike of two such segments (2 cm wide, 3 cm high, at 50 km/h) is
/// within 0.2 % of the converged peaks (tests/time_step.rs).
pub const MIN_STEPS_ON_SEGMENT: f64 = 20.0;
/// Highest speed accepted (km/h).
pub const MAX_SPEED_KMH: f64 = 300.0;
/// Largest number of samples a scenario may need: about 2 M samples of seven signals is the
/// point where memory (≈ 110 MB) rather than physics becomes the limit.
pub const MAX_SAMPLES: usize = 2_000_000;

/// Everything that defines one run.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// The vehicle.
    pub vehicle: Vehicle,
    /// The bump.
    pub bump: Bump,
    /// How the bump is turned into a road input.
    pub profile: ProfileMode,
    /// Whether the road input is seen through the tyre (rigid-circle enveloping with the
    /// vehicle's `tyre_radius_m`) rather than by a point contact (the paper's model, the default).
    pub enveloping: bool,
    /// Constant forward speed (m/s).
    pub speed_mps: f64,
    /// Time step (s); `None` chooses one (see [`Scenario::time_step_s`]).
    pub time_step_s: Option<f64>,
    /// The tyre model: the paper's linear tyre (the default) or one that cannot pull.
    pub tyre_contact: TyreContact,
    /// The suspension model: the paper's linear one (the default) or the vehicle's non-linear
    /// suspension with its stops ([`crate::model::suspension`]).
    pub suspension: SuspensionModel,
}

/// Checks a speed in km/h: above 0 and at most [`MAX_SPEED_KMH`], the upper end included
/// whatever unit the speed was typed in (300 km/h arrives as 300.00000000000006 after its trip
/// through m/s). `field` names the option or key in the message.
pub fn check_speed_kmh(field: &str, kmh: f64) -> Result<()> {
    require_positive(field, kmh, "km/h")?;
    if !crate::error::at_most(kmh, MAX_SPEED_KMH) {
        return Err(Error::input(
            field,
            format!(
                "{} km/h is not allowed; the speed must be above 0 and at most {MAX_SPEED_KMH} km/h",
                crate::error::num_apart(kmh, MAX_SPEED_KMH)
            ),
        ));
    }
    Ok(())
}

/// `value` rounded to 12 significant digits: what a unit conversion's last-bit noise hides.
pub fn tidy(value: f64) -> f64 {
    if !value.is_finite() || value == 0.0 {
        return value;
    }
    format!("{value:.11e}").parse().unwrap_or(value)
}

/// Converts km/h to m/s.
pub fn kmh_to_mps(kmh: f64) -> f64 {
    kmh / 3.6
}

/// Converts m/s to km/h.
pub fn mps_to_kmh(mps: f64) -> f64 {
    mps * 3.6
}

impl Scenario {
    /// A scenario with the chosen time step left automatic.
    ///
    /// The suspension model is the one the vehicle asks for ([`Vehicle::preferred_suspension`]):
    /// the paper's linear model unless its file says `model = "nonlinear"`.
    pub fn new(vehicle: Vehicle, bump: Bump, profile: ProfileMode, speed_kmh: f64) -> Self {
        let vehicle_suspension = vehicle.preferred_suspension();
        Scenario {
            vehicle,
            bump,
            profile,
            enveloping: false,
            speed_mps: kmh_to_mps(speed_kmh),
            time_step_s: None,
            tyre_contact: TyreContact::Linear,
            suspension: vehicle_suspension,
        }
    }

    /// Speed in km/h, as typed: the trip through m/s (30 km/h is 8.333… m/s, and back
    /// 30.000000000000004) is undone by rounding to 12 significant digits, far below any
    /// speed's precision, so that reports echo `30`, and 30 mph reads 48.28032.
    pub fn speed_kmh(&self) -> f64 {
        tidy(mps_to_kmh(self.speed_mps))
    }

    /// Checks the speed: positive and at most [`MAX_SPEED_KMH`].
    pub fn validate_speed(speed_mps: f64) -> Result<()> {
        check_speed_kmh("speed", mps_to_kmh(speed_mps))
    }

    /// Checks every input; the first problem found is returned.
    pub fn validate(&self) -> Result<()> {
        self.vehicle.validate()?;
        self.bump.validate()?;
        self.profile.validate()?;
        Self::validate_speed(self.speed_mps)?;
        let profile = self.road_profile()?;
        self.timing(profile.as_ref()).map(|_| ())
    }

    /// The time step this scenario runs at (s).
    ///
    /// Without an explicit step: 1 ms, halved until a wheel's passage over the bump, and over
    /// its shortest feature ([`RoadProfile::shortest_feature_m`], a flat-top's ramp), spans at
    /// least 200 steps. Halving (rather than dividing by an arbitrary factor) keeps the number of
    /// distinct steps small, so scenarios that differ only in speed share discretizations.
    pub fn time_step_s(&self) -> Result<f64> {
        Ok(self.run_timing()?.time_step_s)
    }

    /// The time step, the number of samples and the wheel events of this run, checked as
    /// [`Scenario::validate`] checks them; what a run will cost is known before it is simulated.
    pub fn run_timing(&self) -> Result<Timing> {
        let profile = self.road_profile()?;
        self.timing(profile.as_ref())
    }

    pub(crate) fn timing(&self, profile: &dyn RoadProfile) -> Result<Timing> {
        Self::validate_speed(self.speed_mps)?;
        let v = self.speed_mps;
        let on_bump_s = profile.extent_m() / v;
        let feature_s = profile.shortest_feature_m().min(profile.extent_m()) / v;
        let coarsest = feature_s / MIN_STEPS_ON_BUMP;
        let segment = profile.shortest_segment_m();
        let segment_coarsest =
            segment.map_or(f64::INFINITY, |s| s.length_m / v / MIN_STEPS_ON_SEGMENT);
        let mut resolution = None;
        let time_step_s = match self.time_step_s {
            Some(dt) => {
                require_finite("time step", dt)?;
                if !at_least(dt, MIN_TIME_STEP_S) {
                    return Err(Error::input(
                        "time step",
                        format!(
                            "{} ms is not allowed; the step must be at least {} ms",
                            num(dt * 1e3),
                            num(MIN_TIME_STEP_S * 1e3)
                        ),
                    ));
                }
                if dt > coarsest * (1.0 + 1e-12) {
                    let over = if feature_s < on_bump_s {
                        format!(
                            "takes {} ms over the bump's shortest feature",
                            num(feature_s * 1e3)
                        )
                    } else {
                        format!("is on the bump for {} ms", num(on_bump_s * 1e3))
                    };
                    return Err(Error::input(
                        "time step",
                        format!(
                            "{} ms is too coarse for this bump and speed; a wheel {over}, so the step must be at most {} ms",
                            num(dt * 1e3),
                            num(coarsest * 1e3),
                        ),
                    ));
                }
                if let Some(segment) = segment
                    && dt > segment_coarsest * (1.0 + 1e-12)
                {
                    resolution = Some(ResolutionWarning {
                        segment,
                        time_step_s: dt,
                        crossing_s: segment.length_m / v,
                        speed_kmh: self.speed_kmh(),
                        resolving_step_s: automatic_step(segment_coarsest),
                    });
                }
                dt
            }
            None => automatic_step(coarsest.min(segment_coarsest)),
        };
        let front_on_s = LEAD_IN_M / v;
        let rear_on_s = (LEAD_IN_M + self.vehicle.wheelbase_m) / v;
        let rear_off_s = rear_on_s + on_bump_s;
        let end_s = rear_off_s + SETTLE_S;
        let steps = (end_s / time_step_s).ceil();
        if steps.is_nan() || steps >= MAX_SAMPLES as f64 {
            return Err(Error::input(
                "time step",
                format!(
                    "this scenario needs {} samples of {} ms, more than the limit of {MAX_SAMPLES}; {}",
                    num(steps),
                    num(time_step_s * 1e3),
                    self.what_would_fit(profile, end_s, coarsest)
                ),
            ));
        }
        Ok(Timing {
            time_step_s,
            resolution,
            samples: steps as usize + 1,
            events: WheelEvents {
                front_on_s,
                front_off_s: front_on_s + on_bump_s,
                rear_on_s,
                rear_off_s,
            },
        })
    }

    /// Advice for a scenario over [`MAX_SAMPLES`] that names only what the tool accepts: a
    /// coarser step that is still fine enough, or the speeds (tried from 1 to 300 km/h, with
    /// the automatic step) at which this bump and vehicle fit.
    fn what_would_fit(&self, profile: &dyn RoadProfile, end_s: f64, coarsest: f64) -> String {
        let needed = end_s / (MAX_SAMPLES as f64 - 1.0);
        if self.time_step_s.is_some() && needed <= coarsest {
            return format!(
                "a time step from {} ms to {} ms fits",
                num(needed * 1e3),
                num(coarsest * 1e3)
            );
        }
        let distance_m = LEAD_IN_M + self.vehicle.wheelbase_m + profile.extent_m();
        let feature_m = profile.shortest_feature_m().min(profile.extent_m());
        let segment_m = profile
            .shortest_segment_m()
            .map_or(f64::INFINITY, |s| s.length_m);
        let fits = |kmh: f64| {
            let v = kmh_to_mps(kmh);
            let dt = automatic_step(
                (feature_m / v / MIN_STEPS_ON_BUMP).min(segment_m / v / MIN_STEPS_ON_SEGMENT),
            );
            ((distance_m / v + SETTLE_S) / dt).ceil() < MAX_SAMPLES as f64
        };
        // The whole km/h nearest the requested speed that fits, and the unbroken run of
        // whole km/h around it that fit too.
        let requested = self.speed_kmh().round().clamp(1.0, MAX_SPEED_KMH);
        let nearest = (0..MAX_SPEED_KMH as u32)
            .map(f64::from)
            .flat_map(|d| [requested - d, requested + d])
            .find(|&kmh| (1.0..=MAX_SPEED_KMH).contains(&kmh) && fits(kmh));
        match nearest {
            Some(kmh) => {
                let mut low = kmh;
                while low > 1.0 && fits(low - 1.0) {
                    low -= 1.0;
                }
                let mut high = kmh;
                while high < MAX_SPEED_KMH && fits(high + 1.0) {
                    high += 1.0;
                }
                format!(
                    "with the automatic time step, speeds from {} km/h to {} km/h fit",
                    num(low),
                    num(high)
                )
            }
            None => format!(
                "the bump's shortest feature ({} m) is too short to follow over a whole run at any speed; lengthen it",
                num(feature_m)
            ),
        }
    }
}

/// The automatic time step: 1 ms, halved until it is at most `coarsest` (and never below
/// [`MIN_TIME_STEP_S`] / 2, where the sample limit refuses the run anyway).
fn automatic_step(coarsest: f64) -> f64 {
    let mut dt = DEFAULT_TIME_STEP_S;
    while dt > coarsest && dt >= MIN_TIME_STEP_S {
        dt /= 2.0;
    }
    dt
}

/// How a scenario is sampled (see [`Scenario::run_timing`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Timing {
    /// The time step (s).
    pub time_step_s: f64,
    /// Set when a time step given by the user is coarser than the profile's shortest segment
    /// needs (the run goes ahead; the user should be told).
    pub resolution: Option<ResolutionWarning>,
    /// Samples in the run, the one at t = 0 included.
    pub samples: usize,
    /// When each wheel meets and leaves the bump.
    pub events: WheelEvents,
}

/// A time step given by the user that crosses a profile's shortest segment in fewer than
/// [`MIN_STEPS_ON_SEGMENT`] steps: the corners of that segment fall between samples and the
/// peaks they cause come out low.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResolutionWarning {
    /// The segment.
    pub segment: Segment,
    /// The step given (s).
    pub time_step_s: f64,
    /// How long a wheel takes over the segment (s).
    pub crossing_s: f64,
    /// At this speed (km/h).
    pub speed_kmh: f64,
    /// The step the automatic choice would take for it (s).
    pub resolving_step_s: f64,
}

impl std::fmt::Display for ResolutionWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "a time step of {} ms under-resolves the profile's shortest segment ({} m long at x = {} m, crossed in {} ms at {} km/h); its corners fall between samples and the peaks they cause come out low: a time step of {} ms resolves it",
            num(self.time_step_s * 1e3),
            num(self.segment.length_m),
            num(self.segment.start_m),
            num(self.crossing_s * 1e3),
            num(self.speed_kmh),
            num(self.resolving_step_s * 1e3)
        )
    }
}

/// When each wheel meets and leaves the bump (s from the start of the run).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct WheelEvents {
    /// Front wheel reaches the bump.
    pub front_on_s: f64,
    /// Front wheel leaves the bump.
    pub front_off_s: f64,
    /// Rear wheel reaches the bump.
    pub rear_on_s: f64,
    /// Rear wheel leaves the bump.
    pub rear_off_s: f64,
}

/// The raw and the effective profile of a scenario on a common grid, for a plot.
#[derive(Debug, Clone, PartialEq)]
pub struct ProfilePlot {
    /// Distance along the road (m), 0 where the raw bump starts; from −r to L + r with
    /// enveloping (the stretch where the tyre can touch the bump), 0 to L without.
    pub x_m: Vec<f64>,
    /// The bump's own profile (m).
    pub raw_m: Vec<f64>,
    /// The profile the model is fed (m): the enveloped one with enveloping on, else `raw_m`.
    pub effective_m: Vec<f64>,
    /// The tyre radius when enveloping is on.
    pub tyre_radius_m: Option<f64>,
}

impl Scenario {
    /// The road input the model is fed: the bump's profile in the scenario's mode, seen through
    /// the vehicle's tyre (radius `tyre_radius_m`) when enveloping is on.
    pub fn road_profile(&self) -> Result<Box<dyn RoadProfile>> {
        let raw = self.bump.profile(self.profile)?;
        if self.enveloping {
            Ok(Box::new(EnvelopedProfile::new(
                raw,
                self.vehicle.tyre_radius_m,
            )?))
        } else {
            Ok(raw)
        }
    }

    /// The bump's own profile (before any enveloping) under the front and the rear wheel at the
    /// times `t_s`, on the time axis of the response's `road_front_m` and `road_rear_m` (which
    /// hold the effective profile), so the two can be drawn together.
    pub fn raw_road_at(&self, t_s: &[f64]) -> Result<(Vec<f64>, Vec<f64>)> {
        let raw = self.bump.profile(self.profile)?;
        // The enveloped profile starts where the tyre first touches the bump, `lead` before it.
        let lead = if self.enveloping {
            EnvelopedProfile::new(self.bump.profile(self.profile)?, self.vehicle.tyre_radius_m)?
                .lead_m()
        } else {
            0.0
        };
        let v = self.speed_mps;
        let under = |behind: f64| -> Vec<f64> {
            t_s.iter()
                .map(|&t| raw.height_m(v * t - LEAD_IN_M - lead - behind))
                .collect()
        };
        Ok((under(0.0), under(self.vehicle.wheelbase_m)))
    }

    /// The raw and effective profiles at `points` evenly spaced positions (at least 2). Every
    /// value is finite.
    pub fn profile_plot(&self, points: usize) -> Result<ProfilePlot> {
        let points = points.max(2);
        let raw = self.bump.profile(self.profile)?;
        let extent = raw.extent_m();
        let enveloped = if self.enveloping {
            Some(EnvelopedProfile::new(
                self.bump.profile(self.profile)?,
                self.vehicle.tyre_radius_m,
            )?)
        } else {
            None
        };
        let margin = enveloped.as_ref().map_or(0.0, |e| e.radius_m());
        let (from, to) = (-margin, extent + margin);
        let x_m: Vec<f64> = (0..points)
            .map(|i| from + (to - from) * i as f64 / (points - 1) as f64)
            .collect();
        let raw_m: Vec<f64> = x_m.iter().map(|&x| raw.height_m(x)).collect();
        let effective_m = match &enveloped {
            Some(e) => x_m.iter().map(|&x| e.height_at(x)).collect(),
            None => raw_m.clone(),
        };
        Ok(ProfilePlot {
            x_m,
            raw_m,
            effective_m,
            tyre_radius_m: enveloped.map(|e| e.radius_m()),
        })
    }
}
