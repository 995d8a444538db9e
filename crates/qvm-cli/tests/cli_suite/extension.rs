//! A vehicle model and a road kind written outside the core, registered with it, run through
//! the CLI's commands as a program that embeds the CLI runs them. The model is the quarter car
//! under another name, reached only through the door, so every command that takes it must
//! print the quarter car's numbers; the road is a step, read a wheelbase later by a half car's
//! rear wheel.

use qvm_core::analysis::comfort::Weighting;
use qvm_core::analysis::linear_model::LinearModel;
use qvm_core::model::laws::LawSpec;
use qvm_core::model::DamperSetting;
use qvm_core::ode::SolverStatus;
use qvm_core::optimize::Bounds;
use qvm_core::paper::Measure;
use qvm_core::road::{OpenRoad, Road, RoadKind, RoadParameter};
use qvm_core::vehicle_model::{
    register, ComfortAxis, ModelInfo, ModelSpec, RunReport, VehicleModel, DEFAULT_MODEL,
};
use qvm_core::{Result, RoadInput, SystemKind};

/// The quarter car through the door under the name `twin`.
struct Twin(Box<dyn VehicleModel>);

impl VehicleModel for Twin {
    fn name(&self) -> &'static str {
        "twin"
    }
    fn corners(&self) -> Vec<&'static str> {
        self.0.corners()
    }
    fn check(&self) -> Result<()> {
        self.0.check()
    }
    fn parameter_names(&self) -> Vec<String> {
        self.0.parameter_names()
    }
    fn values(&self) -> Vec<f64> {
        self.0.values()
    }
    fn tuning_box(&self) -> Result<Bounds> {
        self.0.tuning_box()
    }
    fn objective_at(&self, x: &[f64]) -> Result<(f64, SolverStatus)> {
        self.0.objective_at(x)
    }
    fn linear_model(&self) -> Result<LinearModel> {
        self.0.linear_model()
    }
    fn actuated(&self) -> Result<LinearModel> {
        self.0.actuated()
    }
    fn wheel_roads(&self) -> Result<(Vec<RoadInput>, f64)> {
        self.0.wheel_roads()
    }
    fn alpha(&self) -> f64 {
        self.0.alpha()
    }
    fn passive_travel(&self, dt_out: f64) -> Result<f64> {
        self.0.passive_travel(dt_out)
    }
    fn columns(&self) -> Vec<String> {
        self.0.columns()
    }
    fn stream(&self, row: &mut dyn FnMut(&[f64]) -> bool, stats: bool) -> Result<RunReport> {
        self.0.stream(row, stats)
    }
    fn on_system(&self, system: SystemKind) -> Box<dyn VehicleModel> {
        Box::new(Twin(self.0.on_system(system)))
    }
    fn laws(&self) -> Vec<Option<&'static str>> {
        self.0.laws()
    }
    fn dt_out(&self) -> f64 {
        self.0.dt_out()
    }
    fn static_loads(&self) -> Vec<f64> {
        self.0.static_loads()
    }
    fn compared(&self) -> Vec<(&'static str, String)> {
        self.0.compared()
    }
    fn comfort_axes(&self, weighting: Weighting) -> Result<Vec<ComfortAxis>> {
        self.0.comfort_axes(weighting)
    }
    fn vehicle_parameters(&self) -> Vec<(String, f64, &'static str)> {
        self.0.vehicle_parameters()
    }
    fn vehicle_reads(&self) -> Vec<&'static str> {
        self.0.vehicle_reads()
    }
    fn with_law(
        &self,
        law: LawSpec,
        system: SystemKind,
        damper: DamperSetting,
    ) -> Box<dyn VehicleModel> {
        Box::new(Twin(self.0.with_law(law, system, damper)))
    }
    fn measure_at(&self, x: &[f64]) -> Result<Measure> {
        self.0.measure_at(x)
    }
}

static TWIN: ModelInfo = ModelInfo {
    name: "twin",
    summary: "the quarter car under another name (a test's)",
    corners: &[],
    follows: false,
    build: |spec: &ModelSpec| Ok(Box::new(Twin((DEFAULT_MODEL.build)(spec)?))),
};

/// A step up of `step_height` at `step_time`.
#[derive(Debug, Clone, Copy)]
struct Step {
    height: f64,
    time: f64,
}

impl Road for Step {
    fn height(&self, t: f64) -> f64 {
        if t >= self.time {
            self.height
        } else {
            0.0
        }
    }
    fn breakpoints(&self, t0: f64, t1: f64) -> Vec<f64> {
        [self.time]
            .into_iter()
            .filter(|&b| b > t0 && b < t1)
            .collect()
    }
}

impl OpenRoad for Step {
    fn kind(&self) -> &'static RoadKind {
        &STEP
    }
    fn values(&self) -> Vec<f64> {
        vec![self.height, self.time]
    }
    fn behind(&self, distance: f64, speed: Option<f64>) -> Result<RoadInput> {
        let v = speed.expect("a step given in time is read behind at the vehicle's speed");
        Ok(RoadInput::open(Step {
            time: self.time + distance / v,
            ..*self
        }))
    }
    fn last_bump_end(&self) -> Option<f64> {
        Some(self.time)
    }
}

static STEP: RoadKind = RoadKind {
    name: "step",
    summary: "a step up (a test's)",
    parameters: &[
        RoadParameter {
            name: "step_height",
            unit: "m",
            summary: "height",
            default: Some(0.02),
            span: (0.0, 0.1),
        },
        RoadParameter {
            name: "step_time",
            unit: "s",
            summary: "when",
            default: Some(0.5),
            span: (0.0, 4.0),
        },
    ],
    by_distance: false,
    build: |v, _| {
        Ok(RoadInput::open(Step {
            height: v[0],
            time: v[1],
        }))
    },
};

fn registered() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        register(&TWIN).unwrap();
        qvm_core::road::register_road(&STEP).unwrap();
    });
}

/// The exit code and the CSV of one command line.
fn cli(args: &[&str]) -> (u8, String) {
    registered();
    let mut line = vec!["qvm-cli"];
    line.extend_from_slice(args);
    qvm_cli::capture(|| qvm_cli::run(line))
}

/// The CSV of a command line that succeeds.
fn csv(args: &[&str]) -> String {
    let (code, out) = cli(args);
    assert_eq!(code, 0, "{args:?}");
    assert!(out.lines().count() > 1, "{args:?}: {out}");
    out
}

/// The last cell of the last row, as a number.
fn last(out: &str) -> f64 {
    let row = out.lines().last().unwrap();
    row.rsplit(',').next().unwrap().parse().unwrap()
}

#[test]
fn an_outside_model_runs_through_every_command_that_takes_a_model() {
    // The commands whose output is the model's door alone print the quarter car's.
    for args in [
        &["simulate", "--system", "semi-active", "--t-end", "1"][..],
        &["compare"],
        &["comfort", "--t-end", "2"],
        &["frequency", "--system", "active"],
        &["landscape", "--bs-steps", "3", "--bu-steps", "2"],
    ] {
        let with = |model: &str| {
            let mut a = args.to_vec();
            a.extend(["--model", model]);
            csv(&a)
        };
        assert_eq!(with("twin"), with("quarter-car"), "{args:?}");
    }
    // The commands with a paper format for the quarter car give the same numbers through the
    // generic path.
    let f = |args: &[&str]| last(&csv(args));
    for objective in [
        &["objective", "--system", "active", "--bs", "1500"][..],
        &["objective", "--system", "passive"],
    ] {
        assert_eq!(f(&[objective, &["--model", "twin"]].concat()), f(objective));
    }
    let twin = csv(&["optimize", "--model", "twin", "--start", "2500,1400"]);
    let quarter = csv(&["optimize", "--start", "2500,1400"]);
    let row = |out: &str| -> Vec<f64> {
        let cells: Vec<f64> = out
            .lines()
            .nth(1)
            .unwrap()
            .split(',')
            .filter_map(|c| c.parse().ok())
            .collect();
        cells
    };
    let (t, q) = (row(&twin), row(&quarter));
    assert!(
        t.iter()
            .zip(&q)
            .all(|(a, b)| (a - b).abs() <= 1e-9 * b.abs().max(1.0)),
        "{twin}\n{quarter}"
    );
    // What the model does not have is refused, as on the quarter car.
    assert_eq!(cli(&["simulate", "--model", "twin", "--seat", "0.1"]).0, 2);
    assert_eq!(cli(&["simulate", "--model", "twin", "--ms", "-1"]).0, 2);
}

#[test]
fn an_outside_road_runs_under_the_quarter_car_and_a_half_cars_rear_wheel() {
    let out = csv(&[
        "simulate",
        "--road",
        "step",
        "--step-height",
        "0.03",
        "--t-end",
        "2",
    ]);
    let header: Vec<&str> = out.lines().next().unwrap().split(',').collect();
    let road = header.iter().position(|h| *h == "road_m").unwrap();
    for line in out.lines().skip(1) {
        let cells: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
        let expected = if cells[0] >= 0.5 { 0.03 } else { 0.0 };
        assert_eq!(cells[road], expected, "t = {}", cells[0]);
    }
    // The half car's rear wheel meets the step a wheelbase later at the vehicle's speed.
    let out = csv(&[
        "simulate", "--model", "half-car", "--road", "step", "--speed", "6", "--t-end", "2",
    ]);
    let header: Vec<&str> = out.lines().next().unwrap().split(',').collect();
    let rear = header.iter().position(|h| *h == "rear_road_m").unwrap();
    let delay = qvm_core::half_car::HalfCarVehicle::default().wheelbase() / 6.0;
    for line in out.lines().skip(1) {
        let cells: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
        let expected = if cells[0] >= 0.5 + delay { 0.02 } else { 0.0 };
        assert_eq!(cells[rear], expected, "t = {}", cells[0]);
    }
    // Its flags are refused where they do not apply, and its name is taken.
    assert_eq!(cli(&["simulate", "--step-height", "0.01"]).0, 2);
    assert!(qvm_core::road::register_road(&STEP).is_err());
    assert!(register(&TWIN).is_err());
}
