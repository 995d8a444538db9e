//! The core's integration tests, one binary: each module is one concern (a shared binary
//! compiles and links the core and its generics once, not once per file).

mod actuator;
mod batch;
mod clairvoyant;
mod damper_band;
mod element_range;
mod extension_points;
mod frequency;
mod full_car;
mod half_car;
mod hardware;
mod iso;
mod lanes;
mod laws;
mod liftoff;
mod model_registry;
mod models;
mod mr_damper;
mod optimize;
mod rosenbrock;
mod semi_active;
mod solver;
mod states;
mod sweep;
mod switching;
mod vehicle_model;
