//! A comparison of systems on one hardware: each piece of measured hardware is fitted to every
//! compared system's run that has its device, and refused only where it fits none of them.

use super::build::ModelSpec;
use super::VehicleModel;
use crate::error::Result;
use crate::model::Hardware;
use crate::SystemKind;

/// Whether each piece that fits some devices only is given: the damper table (the passive
/// damper), the band (the variable damper) and the MR damper.
fn device_pieces(h: &Hardware) -> [bool; 3] {
    [
        h.damper.is_some(),
        h.damper_band.is_some(),
        h.mr_damper.is_some(),
    ]
}

/// `spec` built by `build` as the base of a comparison of `systems`: every setting checked as
/// a run checks it, and each device's hardware where one of the systems' runs has the device
/// ([`check_compared`]).
pub fn build_compared(
    build: fn(&ModelSpec) -> Result<Box<dyn VehicleModel>>,
    spec: &ModelSpec,
    systems: &[SystemKind],
) -> Result<Box<dyn VehicleModel>> {
    let bare = ModelSpec {
        hardware: Hardware {
            damper: None,
            damper_band: None,
            mr_damper: None,
            ..spec.hardware.clone()
        },
        ..spec.clone()
    };
    let Some(model) = build(&bare)?.with_hardware(&spec.hardware) else {
        return build(spec);
    };
    check_compared(&*model, systems)?;
    Ok(model)
}

/// Checks a comparison's base `model`: each of `systems`' runs (which keep the hardware where
/// they have its device), and each device's hardware kept by one of them; one that none keeps
/// is refused with the reason of the last system's run.
pub fn check_compared(model: &dyn VehicleModel, systems: &[SystemKind]) -> Result<()> {
    let Some(given) = model.hardware() else {
        return model.check();
    };
    let runs: Vec<Box<dyn VehicleModel>> = systems.iter().map(|&s| model.on_system(s)).collect();
    for run in &runs {
        run.check()?;
    }
    let kept = runs
        .iter()
        .filter_map(|r| r.hardware())
        .fold([false; 3], |acc, h| {
            let k = device_pieces(h);
            [acc[0] || k[0], acc[1] || k[1], acc[2] || k[2]]
        });
    let unfitted = device_pieces(given)
        .iter()
        .zip(kept)
        .any(|(&given, kept)| given && !kept);
    if unfitted {
        // The reason of the last system's run (the semi-active, whose device is the likeliest
        // home) with the hardware given.
        for &s in systems.iter().rev() {
            if let Some(run) = model.on_system(s).with_hardware(given) {
                run.check()?;
            }
        }
        model.check()?;
    }
    Ok(())
}
