//! The registry of road kinds: each with its name, its parameters (units and defaults) and
//! its builder, as a law is registered. The CLI's road flags and Python's `qvm_rs.road` read
//! it; a new kind is a module of `road/` and one line in [`ROADS`].

use super::{BumpSequence, DistanceProfile, Iso8608, RoadClass, RoadInput, Sine};

const PAPER_HEIGHTS: [f64; 2] = BumpSequence::PAPER_HEIGHTS;
const PAPER_STARTS: [f64; 2] = BumpSequence::PAPER_STARTS;
const PAPER_DURATIONS: [f64; 2] = BumpSequence::PAPER_DURATIONS;
use crate::error::{QvmError, Result};
use crate::registry::{Named, Registry};

/// A parameter of a road kind.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoadParameter {
    /// The name (the CLI's flag with `-` for `_`, Python's keyword).
    pub name: &'static str,
    /// Its unit (`-` for none).
    pub unit: &'static str,
    /// What it is, in a few words.
    pub summary: &'static str,
    /// Its default; `None` where leaving it out means something of its own (a constant speed
    /// without `speed_end`).
    pub default: Option<f64>,
    /// The span a study or a slider covers by default, low to high: not a limit (a value
    /// beyond it is taken where the road is valid), as a law parameter's box is.
    pub span: (f64, f64),
}

/// What a road is built from besides its parameters: a measured profile's samples.
#[derive(Debug, Clone, Copy, Default)]
pub struct RoadData<'a> {
    /// Distance (m) and height (m) of a measured profile.
    pub profile: Option<(&'a [f64], &'a [f64])>,
}

/// How a road is made from its parameter values (in the order of its parameters, `NaN` for
/// one left out that has no default) and its data.
pub type BuildRoad = fn(&[f64], &RoadData<'_>) -> Result<RoadInput>;

/// One kind of road.
pub struct RoadKind {
    /// The name in the CLI (`--road`) and Python (`qvm_rs.road(name)`).
    pub name: &'static str,
    /// What it is, in a line, with its source.
    pub summary: &'static str,
    /// Its parameters.
    pub parameters: &'static [RoadParameter],
    /// How a wheel behind reads it: `true` for a road given over distance (each wheel meets
    /// it where it is), `false` for one given in time (a wheel behind meets it a delay later,
    /// the wheelbase over the speed).
    pub by_distance: bool,
    /// The road from its values.
    pub build: BuildRoad,
}

impl std::fmt::Debug for RoadKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name)
    }
}

impl PartialEq for RoadKind {
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name
    }
}

const fn parameter(
    name: &'static str,
    unit: &'static str,
    summary: &'static str,
    default: Option<f64>,
    span: (f64, f64),
) -> RoadParameter {
    RoadParameter {
        name,
        unit,
        summary,
        default,
        span,
    }
}

/// The speeds a study covers: walking pace to 144 km/h, m/s.
const SPEEDS: (f64, f64) = (1.0, 40.0);
/// A bump's or a ramp's heights, m.
const HEIGHTS: (f64, f64) = (0.0, 0.2);

/// The speed along a road given over distance, at its start and its end.
const SPEED: RoadParameter = parameter(
    "speed",
    "m/s",
    "speed at the start",
    Some(Iso8608::DEFAULT_SPEED),
    SPEEDS,
);
const SPEED_END: RoadParameter = parameter(
    "speed_end",
    "m/s",
    "speed at the end (constant speed without it)",
    None,
    SPEEDS,
);

/// The flat road.
pub static FLAT: RoadKind = RoadKind {
    name: "flat",
    summary: "a flat road, z_r = 0",
    parameters: &[],
    by_distance: false,
    build: |_, _| Ok(RoadInput::Flat),
};

/// The paper's verification sine (section 3) and any other.
pub static SINE: RoadKind = RoadKind {
    name: "sine",
    summary: "z_r = amplitude sin(omega t + phase); 0.1 sin(2t) is the paper's verification input (section 3)",
    parameters: &[
        parameter("amplitude", "m", "amplitude", Some(Sine::PAPER.amplitude), HEIGHTS),
        parameter("omega", "rad/s", "angular frequency", Some(Sine::PAPER.omega), (0.5, 100.0)),
        parameter("phase", "rad", "phase", Some(Sine::PAPER.phase), (-std::f64::consts::PI, std::f64::consts::PI)),
    ],
    by_distance: false,
    build: |v, _| Ok(RoadInput::Sine(Sine::new(v[0], v[1], v[2])?)),
};

/// The paper's double cosine bump (Eq. 23, Table 3).
pub static DOUBLE_BUMP: RoadKind = RoadKind {
    name: "double-bump",
    summary: "two cosine bumps (Eq. 23, Table 3): 5 cm at 0.5-0.75 s, 10 cm at 2-2.5 s by default, crossed at 20 and 10 km/h",
    parameters: &[
        parameter("height1", "m", "height of bump 1", Some(PAPER_HEIGHTS[0]), HEIGHTS),
        parameter("start1", "s", "start of bump 1", Some(PAPER_STARTS[0]), (0.0, 1.5)),
        parameter("duration1", "s", "duration of bump 1", Some(PAPER_DURATIONS[0]), (0.05, 1.25)),
        parameter("height2", "m", "height of bump 2", Some(PAPER_HEIGHTS[1]), HEIGHTS),
        parameter("start2", "s", "start of bump 2", Some(PAPER_STARTS[1]), (1.0, 10.0)),
        parameter("duration2", "s", "duration of bump 2", Some(PAPER_DURATIONS[1]), (0.05, 2.0)),
    ],
    by_distance: false,
    build: |v, _| {
        Ok(RoadInput::Bumps(BumpSequence::paper_shaped(
            [v[0], v[3]],
            [v[1], v[4]],
            [v[2], v[5]],
        )?))
    },
};

/// An ISO 8608 random road, by harmonic superposition.
pub static ISO8608: RoadKind = RoadKind {
    name: "iso8608",
    summary:
        "an ISO 8608 random road by harmonic superposition (class C, 500 m at 15 m/s by default)",
    parameters: &[
        parameter(
            "gd_n0",
            "m^3",
            "Gd(n0), the class's level (class C, the default: 256e-6)",
            Some(Iso8608::DEFAULT_CLASS.gd_n0()),
            (RoadClass::A.gd_n0(), RoadClass::H.gd_n0()),
        ),
        parameter(
            "waviness",
            "-",
            "waviness w",
            Some(Iso8608::DEFAULT_WAVINESS),
            (1.5, 3.0),
        ),
        parameter(
            "n_min",
            "cycles/m",
            "lower end of the band",
            Some(Iso8608::DEFAULT_BAND.0),
            (0.005, 0.1),
        ),
        parameter(
            "n_max",
            "cycles/m",
            "upper end of the band",
            Some(Iso8608::DEFAULT_BAND.1),
            (1.0, 10.0),
        ),
        parameter(
            "length",
            "m",
            "length",
            Some(Iso8608::DEFAULT_LENGTH),
            (10.0, 2000.0),
        ),
        SPEED,
        SPEED_END,
        parameter(
            "seed",
            "-",
            "seed of the phases (an integer)",
            Some(Iso8608::DEFAULT_SEED as f64),
            (0.0, Iso8608::MAX_SEED as f64),
        ),
        parameter(
            "harmonics",
            "-",
            "number of harmonics (without it: orthogonal over the road, at most 2048)",
            None,
            (64.0, 4096.0),
        ),
    ],
    by_distance: true,
    build: |v, _| {
        let spec = Iso8608::of_values(v)?;
        Ok(RoadInput::from(spec.realise()?))
    },
};

/// A measured profile: heights over distance, driven at a speed.
pub static MEASURED: RoadKind = RoadKind {
    name: "measured",
    summary: "a measured profile (distance_m, height_m), interpolated by a natural cubic spline",
    parameters: &[SPEED, SPEED_END],
    by_distance: true,
    build: |v, data| {
        let (x, z) = data.profile.ok_or_else(|| QvmError::Inconsistent {
            field: "profile".into(),
            reason: "a measured road needs its profile: distances (m) and heights (m)".into(),
        })?;
        Ok(RoadInput::from(DistanceProfile::from_samples(
            x.to_vec(),
            z.to_vec(),
            v[0],
            optional(v[1]),
        )?))
    },
};

/// Every road kind.
pub static ROADS: &[&RoadKind] = &[
    &DOUBLE_BUMP,
    &SINE,
    &FLAT,
    &ISO8608,
    &MEASURED,
    &super::ramp::KIND,
];

/// The core's road kinds and those registered from outside it.
static REGISTRY: Registry<RoadKind> = Registry::new("road", ROADS);

impl Named for RoadKind {
    fn name(&self) -> &'static str {
        self.name
    }
}

/// Adds a road kind from outside the core (for a program that embeds the CLI, say), after the
/// core's; a name already taken is refused.
pub fn register_road(kind: &'static RoadKind) -> Result<()> {
    REGISTRY.add(kind)
}

/// Every road kind: the core's ([`ROADS`]), then those registered.
pub fn roads() -> Vec<&'static RoadKind> {
    REGISTRY.all()
}

/// A value left out (`NaN`) as `None`.
pub fn optional(v: f64) -> Option<f64> {
    (!v.is_nan()).then_some(v)
}

/// The road kind called `name` (`_` and `-` alike).
///
/// ```
/// let k = qvm_core::road::road_named("double_bump").unwrap();
/// assert_eq!(k.parameters.len(), 6);
/// assert!(qvm_core::road::road_named("cobbles").is_err());
/// ```
pub fn road_named(name: &str) -> Result<&'static RoadKind> {
    REGISTRY.named(&name.replace('_', "-"))
}

/// Every parameter name of every road kind, once each, in registry order.
pub fn road_parameter_names() -> Vec<&'static str> {
    let mut names: Vec<&'static str> = Vec::new();
    for p in roads().iter().flat_map(|k| k.parameters.iter()) {
        if !names.contains(&p.name) {
            names.push(p.name);
        }
    }
    names
}

impl RoadKind {
    /// The values of this kind's parameters from those `given` by name over `base` (its
    /// defaults when `None`); a parameter this kind does not have is refused, naming the
    /// kinds that have it.
    pub fn values(&self, given: &[(&str, f64)], base: Option<&[f64]>) -> Result<Vec<f64>> {
        if let Some(b) = base.filter(|b| b.len() != self.parameters.len()) {
            return Err(QvmError::Inconsistent {
                field: "road".into(),
                reason: format!(
                    "{} takes {} parameter values, got {}",
                    self.name,
                    self.parameters.len(),
                    b.len()
                ),
            });
        }
        for (name, _) in given {
            if !self.parameters.iter().any(|p| p.name == *name) {
                let owners: Vec<&str> = roads()
                    .iter()
                    .filter(|k| k.parameters.iter().any(|p| p.name == *name))
                    .map(|k| k.name)
                    .collect();
                return Err(QvmError::Inconsistent {
                    field: (*name).into(),
                    reason: format!(
                        "applies to the {} road{}, not to {}",
                        owners.join(" and "),
                        if owners.len() > 1 { "s" } else { "" },
                        self.name
                    ),
                });
            }
        }
        Ok(self
            .parameters
            .iter()
            .enumerate()
            .map(|(i, p)| {
                given
                    .iter()
                    .rev()
                    .find(|(n, _)| *n == p.name)
                    .map(|(_, v)| *v)
                    .or_else(|| base.map(|b| b[i]))
                    .or(p.default)
                    .unwrap_or(f64::NAN)
            })
            .collect())
    }

    /// The default of parameter `name` (`NaN` for a parameter without one, or not of this
    /// kind).
    ///
    /// ```
    /// assert_eq!(qvm_core::road::SINE.default_of("omega"), 2.0);
    /// assert!(qvm_core::road::ISO8608.default_of("speed_end").is_nan());
    /// ```
    pub fn default_of(&self, name: &str) -> f64 {
        self.parameters
            .iter()
            .find(|p| p.name == name)
            .and_then(|p| p.default)
            .unwrap_or(f64::NAN)
    }

    /// The road with the parameters `given` by name (the others at their defaults).
    ///
    /// ```
    /// use qvm_core::road::{road_named, Road};
    /// let ramp = road_named("ramp").unwrap();
    /// let r = ramp.road(&[("ramp_height", 0.02)], &Default::default()).unwrap();
    /// assert_eq!(r.height(10.0), 0.02);
    /// ```
    pub fn road(&self, given: &[(&str, f64)], data: &RoadData<'_>) -> Result<RoadInput> {
        (self.build)(&self.values(given, None)?, data)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_registrys_defaults_are_the_roads_own() {
        let at_defaults = |k: &RoadKind| k.road(&[], &RoadData::default()).unwrap();
        assert_eq!(at_defaults(&FLAT), RoadInput::Flat);
        assert_eq!(at_defaults(&SINE), RoadInput::Sine(Sine::paper()));
        assert_eq!(at_defaults(&DOUBLE_BUMP), RoadInput::double_bump());
        let iso = ISO8608.values(&[], None).unwrap();
        assert_eq!(
            Iso8608::of_values(&iso).unwrap(),
            Iso8608::default_road(),
            "{iso:?}"
        );
        assert_eq!(
            at_defaults(&ISO8608),
            RoadInput::from(Iso8608::default_road().realise().unwrap())
        );
    }

    /// Every parameter's span holds its default, and each end of it builds the road (the
    /// others at their defaults): a slider or a study across the span never leaves the road.
    #[test]
    fn every_span_holds_its_default_and_builds_the_road_at_both_ends() {
        let x: Vec<f64> = (0..=400).map(|i| 5.0 * i as f64).collect();
        let z = vec![0.0; x.len()];
        let data = RoadData {
            profile: Some((&x, &z)),
        };
        for kind in ROADS {
            for p in kind.parameters {
                let (lo, hi) = p.span;
                assert!(lo < hi, "{}.{}", kind.name, p.name);
                if let Some(d) = p.default {
                    assert!((lo..=hi).contains(&d), "{}.{}: {d}", kind.name, p.name);
                }
                for end in [lo, hi] {
                    kind.road(&[(p.name, end)], &data)
                        .unwrap_or_else(|e| panic!("{}.{} = {end}: {e}", kind.name, p.name));
                }
            }
        }
    }

    #[test]
    fn a_parameter_of_another_kind_is_refused_naming_the_kinds_that_have_it() {
        let e = SINE
            .values(&[("speed", 10.0)], None)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("applies to the iso8608 and measured roads, not to sine"),
            "{e}"
        );
        assert!(MEASURED.road(&[], &RoadData::default()).is_err());
    }

    #[test]
    fn every_kind_is_named_once_and_each_parameter_has_a_unit() {
        for (i, k) in ROADS.iter().enumerate() {
            assert!(ROADS[..i].iter().all(|o| o.name != k.name), "{}", k.name);
            assert!(k.parameters.iter().all(|p| !p.unit.is_empty()));
        }
    }
}
