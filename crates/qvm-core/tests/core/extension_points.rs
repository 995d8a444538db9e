//! The extension points at work: a control law written outside the core runs on an actuator and
//! on a dissipative device (with the core's crossing detection and Filippov sliding), and a
//! rear wheel reads the front wheel's road a delay later.

use qvm_core::model::{
    ControlLaw, Device, DeviceState, ElementForm, Elements, LawParameter, Measured, Mode,
    QuarterCar,
};
use qvm_core::ode::{solve, OdeSystem, Problem, SolverOptions};
use qvm_core::road::{BumpSequence, Delayed, Road};
use qvm_core::{simulate, Gains, SimulationConfig, SystemKind, Vehicle};

/// The skyhook of Eq. (16), written again here as a user would.
struct MySkyhook {
    bs: f64,
    bu: f64,
}

impl ControlLaw for MySkyhook {
    fn name(&self) -> &'static str {
        "my-skyhook"
    }
    fn desired_force(&self, m: &Measured) -> f64 {
        -self.bs * m.body_velocity + self.bu * m.wheel_velocity
    }
    fn force_scale(&self, m: &Measured) -> f64 {
        self.bs * m.body_velocity.abs() + self.bu * m.wheel_velocity.abs()
    }
    fn parameters(&self) -> &'static [LawParameter] {
        &[]
    }
    fn values(&self) -> Vec<f64> {
        vec![self.bs, self.bu]
    }
}

/// A body-velocity law, `D = -c ż_s`, that the paper does not have.
struct BodyDamping(f64);

impl ControlLaw for BodyDamping {
    fn name(&self) -> &'static str {
        "body-damping"
    }
    fn desired_force(&self, m: &Measured) -> f64 {
        -self.0 * m.body_velocity
    }
    fn force_scale(&self, m: &Measured) -> f64 {
        self.0 * m.body_velocity.abs()
    }
    fn parameters(&self) -> &'static [LawParameter] {
        &[LawParameter {
            name: "c",
            unit: "N s/m",
            lower: 0.0,
            upper: 5000.0,
            default: 1000.0,
            log_reference: None,
        }]
    }
    fn values(&self) -> Vec<f64> {
        vec![self.0]
    }
}

/// `(t, state, mode)` on a 1 ms grid over the paper's 4 s.
fn samples<S: OdeSystem<4, Mode = Mode>>(car: &S, road: &dyn Road) -> Vec<(f64, [f64; 4], Mode)> {
    let mut out = Vec::new();
    let rep = solve(
        car,
        &Problem::new(0.0, 4.0, [0.0; 4].into(), 1e-3).breakpoints(&road.breakpoints(0.0, 4.0)),
        &SolverOptions::default(),
        &mut |t, y, m| {
            out.push((t, [y[0], y[1], y[2], y[3]], m));
            true
        },
    )
    .unwrap();
    assert!(rep.status.is_success(), "{}", rep.status.message());
    out
}

#[test]
fn a_law_from_outside_the_core_matches_the_builtin_skyhook_on_an_actuator() {
    let road = BumpSequence::paper();
    let v = Vehicle::paper();
    let mine = QuarterCar::assemble(
        Elements::new(ElementForm::NonLinear, v),
        Device::Actuator,
        MySkyhook {
            bs: 841.0,
            bu: 2512.0,
        },
        v,
        &road,
    );
    let ours = samples(&mine, &road);
    let builtin = simulate(&SimulationConfig {
        system: SystemKind::Active,
        ..Default::default()
    })
    .unwrap();
    assert_eq!(ours.len(), builtin.samples.len());
    for ((t, x, _), s) in ours.iter().zip(&builtin.samples) {
        assert_eq!(*t, s.t);
        assert_eq!(x[0], s.body_displacement);
        assert_eq!(x[3], s.wheel_velocity);
    }
}

#[test]
fn any_law_on_a_dissipative_device_switches_slides_and_never_injects_power() {
    let road = BumpSequence::paper();
    let v = Vehicle::paper();
    let car = QuarterCar::assemble(
        Elements::new(ElementForm::NonLinear, v),
        Device::Dissipative,
        BodyDamping(3000.0),
        v,
        &road,
    );
    let run = samples(&car, &road);
    let (mut on, mut off, mut sliding) = (0, 0, 0);
    for (t, x, mode) in &run {
        let f = car.forces(&(*x).into(), *mode, road.height(*t), None);
        let rel = x[2] - x[3];
        // D v <= 0 up to rounding of the force's size.
        assert!(
            f.device * rel <= 1e-9 * (1.0 + f.device.abs()),
            "t = {t}: D v = {}",
            f.device * rel
        );
        match mode.device {
            DeviceState::On => {
                // ON, the device produces exactly the law's force.
                assert_eq!(f.device, -3000.0 * x[2], "t = {t}");
                on += 1
            }
            DeviceState::Off => off += 1,
            DeviceState::Sliding => sliding += 1,
            DeviceState::Smooth => panic!("a dissipative device is never smooth"),
        }
    }
    assert!(on > 0 && off > 0, "ON {on}, OFF {off}");
    assert!(sliding > 0, "the law's device never slid");
}

#[test]
fn a_rear_wheel_meets_the_front_wheels_bump_a_delay_later() {
    let front = BumpSequence::paper();
    let delay = 0.25;
    let rear = Delayed::new(&front, delay).unwrap();
    let v = Vehicle::paper();
    let on = |road: &dyn Road| {
        let car = QuarterCar::new(SystemKind::Passive, v, Gains::paper_best(), road);
        let out = samples(&car, road);
        out.iter()
            .max_by(|a, b| a.1[0].abs().total_cmp(&b.1[0].abs()))
            .map(|s| s.0)
            .unwrap()
    };
    let (t_front, t_rear) = (on(&front), on(&rear));
    assert!(
        (t_rear - t_front - delay).abs() < 2e-3,
        "{t_front} {t_rear}"
    );
    assert!(Delayed::new(&front, -1.0).is_err());
}

/// A road kind written outside the core: a rectangular pothole of a depth over a time,
/// smoothed by nothing (its edges are breakpoints).
#[derive(Debug)]
struct Pothole {
    depth: f64,
    start: f64,
    duration: f64,
}

static POTHOLE: qvm_core::road::RoadKind = qvm_core::road::RoadKind {
    name: "pothole",
    summary: "a rectangular pothole",
    parameters: &[
        qvm_core::road::RoadParameter {
            name: "depth",
            unit: "m",
            summary: "depth",
            default: Some(0.02),
            span: (0.0, 0.1),
        },
        qvm_core::road::RoadParameter {
            name: "start",
            unit: "s",
            summary: "start",
            default: Some(0.5),
            span: (0.0, 4.0),
        },
        qvm_core::road::RoadParameter {
            name: "duration",
            unit: "s",
            summary: "duration",
            default: Some(0.1),
            span: (0.01, 1.0),
        },
    ],
    by_distance: false,
    build: |v, _| {
        Ok(qvm_core::RoadInput::open(Pothole {
            depth: v[0],
            start: v[1],
            duration: v[2],
        }))
    },
};

impl Road for Pothole {
    fn height(&self, t: f64) -> f64 {
        if t >= self.start && t < self.start + self.duration {
            -self.depth
        } else {
            0.0
        }
    }
    fn breakpoints(&self, t0: f64, t1: f64) -> Vec<f64> {
        [self.start, self.start + self.duration]
            .into_iter()
            .filter(|&b| b > t0 && b < t1)
            .collect()
    }
}

impl qvm_core::road::OpenRoad for Pothole {
    fn kind(&self) -> &'static qvm_core::road::RoadKind {
        &POTHOLE
    }
    fn values(&self) -> Vec<f64> {
        vec![self.depth, self.start, self.duration]
    }
    fn last_bump_end(&self) -> Option<f64> {
        Some(self.start + self.duration)
    }
    fn behind(&self, distance: f64, speed: Option<f64>) -> qvm_core::Result<qvm_core::RoadInput> {
        let v = speed.expect("a pothole given in time needs the speed");
        Ok(qvm_core::RoadInput::open(Pothole {
            start: self.start + distance / v,
            ..*self
        }))
    }
}

#[test]
fn a_road_kind_from_outside_the_core_runs_under_the_quarter_and_the_half_car() {
    let road = POTHOLE
        .road(&[("depth", 0.03)], &Default::default())
        .unwrap();
    assert_eq!(road.height(0.55), -0.03);
    assert!(POTHOLE
        .road(&[("speed", 1.0)], &Default::default())
        .is_err());
    // The quarter car lands on both edges and ends at rest on the level road again.
    let cfg = SimulationConfig {
        system: SystemKind::PassiveLinear,
        road: road.clone(),
        t_end: 6.0,
        ..Default::default()
    };
    let run = simulate(&cfg).unwrap();
    assert!(run.summary.status.is_success());
    let dip = run
        .samples
        .iter()
        .map(|s| s.wheel_displacement)
        .fold(0.0, f64::min);
    assert!(dip < -0.01, "{dip}");
    assert!(run.samples.last().unwrap().body_displacement.abs() < 1e-5);
    // The half car's rear wheel meets it a wheelbase over the speed later.
    let half = qvm_core::half_car::HalfCarConfig {
        road,
        speed: Some(5.0),
        ..Default::default()
    };
    let h = qvm_core::half_car::simulate_half_car(&half).unwrap();
    let delay = half.vehicle.wheelbase() / 5.0;
    for s in &h.samples {
        let since = s.t - delay;
        let front_then = if (0.5..0.6).contains(&since) {
            -0.03
        } else {
            0.0
        };
        assert_eq!(s.axles[1].road, front_then, "t = {}", s.t);
    }
    // Both wheels settle after a late pothole: the window runs 1.5 s past the rear wheel's.
    let late = POTHOLE
        .road(&[("start", 3.0)], &Default::default())
        .unwrap();
    let end = qvm_core::half_car::HalfCarConfig::end_time(&half.vehicle, &late, Some(5.0), None);
    assert!((end.unwrap() - (3.1 + delay + 1.5)).abs() < 1e-12);
    assert_eq!(qvm_core::SimulationConfig::end_time(&late, None), 3.1 + 1.5);
}

/// A vehicle model written outside the core: one mass on a spring `k` with a skyhook damper
/// `bs` and a second spring `bu` to the road, H(s) = (k + bu) / (m s^2 + bs s + k + bu). Its
/// objective is the body acceleration's squared gain summed over three frequencies.
#[derive(Clone, Copy)]
struct Bouncer {
    m: f64,
    k: f64,
    x: [f64; 2],
}

impl Bouncer {
    const BAND: [f64; 3] = [1.0, 2.0, 5.0];

    fn gain(&self, x: &[f64], f: f64) -> nalgebra::Complex<f64> {
        let s = nalgebra::Complex::new(0.0, 2.0 * std::f64::consts::PI * f);
        let k = self.k + x[1];
        nalgebra::Complex::new(k, 0.0) / (s * s * self.m + s * x[0] + k)
    }
}

impl qvm_core::vehicle_model::VehicleModel for Bouncer {
    fn name(&self) -> &'static str {
        "bouncer"
    }
    fn corners(&self) -> Vec<&'static str> {
        Vec::new()
    }
    fn check(&self) -> qvm_core::Result<()> {
        if self.m > 0.0 {
            Ok(())
        } else {
            Err(qvm_core::QvmError::invalid("m", self.m, "must be positive"))
        }
    }
    fn parameter_names(&self) -> Vec<String> {
        vec!["bs".into(), "bu".into()]
    }
    fn values(&self) -> Vec<f64> {
        self.x.to_vec()
    }
    fn tuning_box(&self) -> qvm_core::Result<qvm_core::optimize::Bounds> {
        qvm_core::optimize::Bounds::new(vec![100.0, 0.0], vec![5000.0, 20000.0])
    }
    fn objective_at(&self, x: &[f64]) -> qvm_core::Result<(f64, qvm_core::SolverStatus)> {
        let f = Self::BAND
            .iter()
            .map(|&f| (self.gain(x, f) * (2.0 * std::f64::consts::PI * f).powi(2)).norm_sqr())
            .sum();
        Ok((f, qvm_core::SolverStatus::Success))
    }
    fn linear_model(&self) -> qvm_core::Result<qvm_core::analysis::linear_model::LinearModel> {
        use qvm_core::analysis::linear_model::{LinearModel, LinearOutput};
        let (m, k) = (self.m, self.k + self.x[1]);
        Ok(LinearModel {
            a: nalgebra::DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -k / m, -self.x[0] / m]),
            road: nalgebra::DMatrix::from_column_slice(2, 1, &[0.0, k / m]),
            behind: vec![0.0],
            force: nalgebra::DMatrix::from_column_slice(2, 1, &[0.0, 1.0 / m]),
            static_loads: vec![m * 9.81],
            // Its spring to the road is its suspension and its tire at once.
            outputs: vec![
                LinearOutput::of_states("body_displacement", "", 2, 1, &[(0, 1.0)], 0),
                LinearOutput::of_states("suspension_travel", "", 2, 1, &[(0, 1.0)], 0)
                    .with_road(0, -1.0),
                LinearOutput::of_states("tire_force", "_N_m", 2, 1, &[(0, k)], 0).with_road(0, -k),
            ],
            mode_names: vec!["bounce".into()],
            parameters: vec![("bs".into(), self.x[0]), ("bu".into(), self.x[1])],
            corners: Vec::new(),
        })
    }
    fn actuated(&self) -> qvm_core::Result<qvm_core::analysis::linear_model::LinearModel> {
        Bouncer {
            x: [0.0, 0.0],
            ..*self
        }
        .linear_model()
    }
    fn wheel_roads(&self) -> qvm_core::Result<(Vec<qvm_core::RoadInput>, f64)> {
        Ok((vec![qvm_core::RoadInput::double_bump()], 4.0))
    }
    fn alpha(&self) -> f64 {
        5.0
    }
    fn columns(&self) -> Vec<String> {
        [
            "t_s",
            "body_displacement_m",
            "body_acceleration_m_s2",
            "suspension_travel_m",
            "tire_force_N",
        ]
        .map(String::from)
        .to_vec()
    }
    fn stream(
        &self,
        row: &mut dyn FnMut(&[f64]) -> bool,
        _stats: bool,
    ) -> qvm_core::Result<qvm_core::vehicle_model::RunReport> {
        // Its run by semi-implicit Euler on the double bump, 0.1 ms steps, a row every 1 ms.
        use qvm_core::road::Road;
        let road = qvm_core::RoadInput::double_bump();
        let (m, k) = (self.m, self.k + self.x[1]);
        let (mut z, mut v, h) = (0.0, 0.0, 1e-4);
        for i in 0..=40_000 {
            let t = i as f64 * h;
            let travel = z - road.height(t);
            let a = (-k * travel - self.x[0] * v) / m;
            if i % 10 == 0 && !row(&[t, z, a, travel, -k * travel]) {
                break;
            }
            v += h * a;
            z += h * v;
        }
        Ok(qvm_core::vehicle_model::RunReport {
            failure: None,
            stats: Vec::new(),
            contact_loss: Vec::new(),
            range_exit: None,
        })
    }
    fn on_system(
        &self,
        _system: qvm_core::SystemKind,
    ) -> Box<dyn qvm_core::vehicle_model::VehicleModel> {
        // Its one damper is its system.
        Box::new(*self)
    }
    fn laws(&self) -> Vec<Option<&'static str>> {
        vec![Some("skyhook")]
    }
    fn dt_out(&self) -> f64 {
        1e-3
    }
    fn static_loads(&self) -> Vec<f64> {
        vec![self.m * 9.81]
    }
    fn compared(&self) -> Vec<(&'static str, String)> {
        vec![
            ("body_displacement", "body_displacement_m".into()),
            ("body_acceleration", "body_acceleration_m_s2".into()),
        ]
    }
    fn comfort_axes(
        &self,
        weighting: qvm_core::analysis::comfort::Weighting,
    ) -> qvm_core::Result<Vec<qvm_core::vehicle_model::ComfortAxis>> {
        Ok(vec![qvm_core::vehicle_model::ComfortAxis {
            name: "vertical",
            column: "body_acceleration_m_s2".into(),
            unit: "m_s2",
            weighting,
            factor: 1.0,
        }])
    }
    fn vehicle_parameters(&self) -> Vec<(String, f64, &'static str)> {
        vec![("m".into(), self.m, "kg"), ("k".into(), self.k, "N/m")]
    }
    fn vehicle_reads(&self) -> Vec<&'static str> {
        vec!["m", "k"]
    }
    fn with_law(
        &self,
        _law: qvm_core::model::laws::LawSpec,
        _system: qvm_core::SystemKind,
        _damper: qvm_core::model::DamperSetting,
    ) -> Box<dyn qvm_core::vehicle_model::VehicleModel> {
        Box::new(*self)
    }
    fn measure_at(&self, x: &[f64]) -> qvm_core::Result<qvm_core::paper::Measure> {
        let at = Bouncer {
            x: [x[0], x[1]],
            ..*self
        };
        let (mut travel, mut force) = (0.0f64, 0.0f64);
        at.stream(
            &mut |r| {
                travel = travel.max(r[3].abs());
                force = force.max(r[4].abs());
                true
            },
            false,
        )?;
        Ok(qvm_core::paper::Measure {
            f: at.objective_at(x)?.0,
            peak_travel: travel,
            min_contact_force: self.m * 9.81 - force,
            peak_force: force,
            static_load: self.m * 9.81,
            stop_contacts: 0,
        })
    }
    fn passive_travel(&self, _dt_out: f64) -> qvm_core::Result<f64> {
        Err(qvm_core::QvmError::Inconsistent {
            field: "travel_limit".into(),
            reason: "a bouncer has no passive system: give a travel limit".into(),
        })
    }
}

#[test]
fn a_vehicle_model_from_outside_the_core_runs_through_the_door() {
    use qvm_core::vehicle_model::VehicleModel;
    let model = Bouncer {
        m: 300.0,
        k: 20000.0,
        x: [1500.0, 0.0],
    };
    // The frequency response is its transfer function, and its mode the pair of poles.
    let f = [0.3, 1.3, 8.0];
    let rows = model.linear_model().unwrap().response(None, &f).unwrap();
    for r in &rows {
        let h = model.gain(&model.x, r.f);
        assert!((r.gains[0] - h).norm() < 1e-12 * h.norm(), "{} Hz", r.f);
    }
    let mode = &model.linear_model().unwrap().modes()[0];
    let wn = (20000.0f64 / 300.0).sqrt();
    assert!((mode.natural_frequency - wn / (2.0 * std::f64::consts::PI)).abs() < 1e-12);
    assert!((mode.damping_ratio - 1500.0 / (2.0 * 300.0 * wn)).abs() < 1e-12);
    // The objective grid is its objective at every cell.
    let (bs, bu) = ([500.0, 2000.0, 4000.0], [0.0, 10000.0]);
    let grid = qvm_core::batch::objective_grid(&model, &bs, &bu, Some(2)).unwrap();
    for (i, b_s) in bs.iter().enumerate() {
        for (j, b_u) in bu.iter().enumerate() {
            assert_eq!(grid.at(i, j), model.objective_at(&[*b_s, *b_u]).unwrap().0);
        }
    }
    // Tuning improves on its start inside the box.
    let bounds = model.tuning_box().unwrap();
    let start = vec![1500.0, 5000.0];
    let rows = qvm_core::vehicle_model::tune(
        &model,
        std::slice::from_ref(&start),
        &bounds,
        &Default::default(),
        None,
    )
    .unwrap();
    let r = &rows[0].result;
    assert!(r.f < model.objective_at(&start).unwrap().0);
    assert!(bounds.contains(&r.x));
    // The clairvoyant optimum of its force: free forces do better than forces held near zero,
    // and a limit it gives is kept; the passive travel it lacks is its error.
    use qvm_core::analysis::clairvoyant::TravelLimit;
    use qvm_core::vehicle_model::clairvoyant::{optimum, OptimumLimits};
    let limits = OptimumLimits {
        dt: 0.01,
        travel: TravelLimit::Unlimited,
        contact: false,
        force_limit: None,
    };
    let free = optimum(&model, &limits).unwrap();
    let held = optimum(
        &model,
        &OptimumLimits {
            force_limit: Some(1.0),
            ..limits
        },
    )
    .unwrap();
    assert!(
        free.f_star < 0.5 * held.f_star,
        "{} {}",
        free.f_star,
        held.f_star
    );
    assert!(held.forces[0].iter().all(|u| u.abs() <= 1.0 + 1e-6));
    let e = optimum(&model, &OptimumLimits::default()).unwrap_err();
    assert!(e.to_string().contains("passive system"), "{e}");
    // Its run's rows follow its columns; the body rides over bump 2 (10 cm) and settles.
    let mut rows: Vec<Vec<f64>> = Vec::new();
    model
        .stream(
            &mut |r| {
                rows.push(r.to_vec());
                true
            },
            false,
        )
        .unwrap();
    assert!(rows.iter().all(|r| r.len() == model.columns().len()));
    let peak = rows.iter().map(|r| r[1]).fold(0.0, f64::max);
    assert!(peak > 0.09 && peak < 0.2, "{peak}");
    assert!(rows.last().unwrap()[1].abs() < 5e-3, "{:?}", rows.last());
    // The section 6 comparison reads its signals per bump: bump 2's peak body displacement is
    // the largest over [start of bump 2, end], its systems are one, and its limits are its
    // body's 4 m/s^2 and its one wheel's 1.4 static loads.
    let c = qvm_core::vehicle_model::comparison::compare(&model).unwrap();
    let starts: Vec<f64> = match qvm_core::RoadInput::double_bump() {
        qvm_core::RoadInput::Bumps(b) => b.bumps().iter().map(|b| b.start).collect(),
        _ => unreachable!(),
    };
    let in_bump_2 = rows.iter().filter(|r| r[0] >= starts[1]);
    let peak_2 = in_bump_2.map(|r| r[1].abs()).fold(0.0, f64::max);
    let row = c
        .rows
        .iter()
        .find(|r| r.bump == 2 && r.label() == "body_displacement")
        .unwrap();
    assert_eq!(row.passive, peak_2);
    assert_eq!((row.active, row.semi_active), (peak_2, peak_2));
    let labels: Vec<String> = c.limits.iter().map(|l| l.label()).collect();
    assert_eq!(
        labels,
        ["comfort_ok", "safety_ok", "comfort_ok", "safety_ok"]
    );
    let acc_2 = rows.iter().filter(|r| r[0] >= starts[1]);
    let peak_acc = acc_2.map(|r| r[2].abs()).fold(0.0, f64::max);
    assert_eq!(c.limits[2].passive, peak_acc < 4.0);
    // The law comparison tunes it under the limits: better than its own start, named by it.
    use qvm_core::vehicle_model::laws::{law_row, Reference};
    let skyhook = qvm_core::model::laws::LawSpec::default().info;
    let reference = Reference {
        limits: qvm_core::paper::RunLimits {
            travel: Some(0.2),
            contact: false,
            force: None,
        },
        f_passive: model.objective_at(&start).unwrap().0,
        f_star: 0.0,
        inside_stops: false,
    };
    let tuned = law_row(
        &model,
        skyhook,
        qvm_core::SystemKind::Active,
        Default::default(),
        &reference,
        &Default::default(),
    );
    assert!(
        tuned.measure.f < reference.f_passive && tuned.feasible,
        "{tuned:?}"
    );
    assert_eq!(tuned.parameters[0].0, "bs");
    assert!(tuned.gap_closed > 0.0 && tuned.gap_closed < 1.0);
    // Its ride: Wk on its body acceleration, and its one wheel's dynamic load.
    use qvm_core::analysis::comfort::{assess, Weighting};
    use qvm_core::vehicle_model::ride::{ride_columns, ride_comparison, RideValue};
    let ride = ride_comparison(&model, Weighting::Wk, &mut |_, _| ()).unwrap();
    let axes = model.comfort_axes(Weighting::Wk).unwrap();
    let columns = ride_columns(&model, &axes);
    let values = ride[1].1.values.as_ref().unwrap();
    let value = |name: &str| match values[columns.iter().position(|c| c == name).unwrap()] {
        RideValue::Number(x) => x,
        RideValue::Band(_) => f64::NAN,
    };
    let acc: Vec<f64> = rows.iter().map(|r| r[2]).collect();
    let a_w = assess(&acc, 1000.0, Weighting::Wk).unwrap().a_w;
    assert!((value("a_w_m_s2") - a_w).abs() <= 1e-9 * a_w, "{a_w}");
    let n = rows.len() as f64;
    let rms = (rows.iter().map(|r| r[4] * r[4]).sum::<f64>() / n).sqrt();
    assert!((value("rms_dynamic_tire_load_N") - rms).abs() <= 1e-12 * rms);
    assert_eq!(
        value("dynamic_load_ratio"),
        value("rms_dynamic_tire_load_N") / (300.0 * 9.81)
    );
}
