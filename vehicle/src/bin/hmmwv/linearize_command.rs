//! `hmmwv linearize`: the modes of the model linearised at straight running (the
//! generic modal table: every eigenvalue once, frequencies and damping for oscillatory
//! modes only) and the ride transmissibility from the road inputs.

use vehicle::cli::{println, Failure};
use vehicle::hmmwv::study::{
    linearize as modes_of, mode_label, plot_transmissibility_png, transmissibility, VehicleModel,
};
use vehicle::sim::modal_table;

use crate::cli::LinearizeArgs;
use crate::models::{load_model, with_model};

/// Runs `hmmwv linearize`.
pub fn linearize(args: &LinearizeArgs) -> Result<(), Failure> {
    if let Some(path) = &args.plot {
        if path.extension().is_none_or(|extension| extension != "png") {
            return Err(Failure::BadInput(format!(
                "--plot `{}`: the plot is a PNG; the path must end in `.png`",
                path.display()
            )));
        }
    }
    with_model!(args.model.model, M => print_modes::<M>(args))
}

fn print_modes<M: VehicleModel>(args: &LinearizeArgs) -> Result<(), Failure> {
    let model: M = load_model::<M>(&args.params)?.model;
    let modes = modes_of(&model, args.speed / 3.6)
        .map_err(|error| Failure::BadInput(format!("linearize: {error}")))?;
    println(format_args!(
        "{} linearised at straight running, {} km/h: {}",
        M::NAME,
        args.speed,
        modal_table(&modes, mode_label)
    ))?;
    print_transmissibility(&model, args)
}

/// Frequencies of the transmissibility table: one-third-octave centres 0.5 to 31.5 Hz.
fn table_frequencies_hz() -> Vec<f64> {
    (-3..=15)
        .map(|k| 10_f64.powf(f64::from(k) / 10.0))
        .collect()
}

/// Points of the transmissibility plot, log-spaced from 0.3 to 50 Hz.
const PLOT_POINTS: i32 = 400;

fn print_transmissibility<M: VehicleModel>(model: &M, args: &LinearizeArgs) -> Result<(), Failure> {
    let speed_mps = args.speed / 3.6;
    let table = transmissibility(model, speed_mps, &table_frequencies_hz());
    println(
        "Ride transmissibility from the road height under each corner: body vertical \
         acceleration [(m/s^2)/m] and that corner's tire load [kN/m]",
    )?;
    println(format_args!(
        "{:>8} {:>9} {:>9} {:>9} {:>9}   {:>9} {:>9} {:>9} {:>9}",
        "f [Hz]", "az/fl", "az/fr", "az/rl", "az/rr", "Fz_fl", "Fz_fr", "Fz_rl", "Fz_rr"
    ))?;
    for (row, f) in table.frequency_hz.iter().enumerate() {
        let accel = table.body_accel.each_ref().map(|gains| gains[row]);
        let load = table.tire_load.each_ref().map(|gains| 1e-3 * gains[row]);
        println(format_args!(
            "{f:>8.2} {:>9.2} {:>9.2} {:>9.2} {:>9.2}   {:>9.1} {:>9.1} {:>9.1} {:>9.1}",
            accel[0], accel[1], accel[2], accel[3], load[0], load[1], load[2], load[3]
        ))?;
    }
    if let Some(path) = &args.plot {
        let frequencies: Vec<f64> = (0..PLOT_POINTS)
            .map(|k| 0.3 * (50.0_f64 / 0.3).powf(f64::from(k) / f64::from(PLOT_POINTS - 1)))
            .collect();
        let curves = transmissibility(model, speed_mps, &frequencies);
        let title = format!("{} ride transmissibility, {} km/h", M::NAME, args.speed);
        plot_transmissibility_png(&curves, &title, path)
            .map_err(|error| Failure::Io(format!("`{}`: {error}", path.display())))?;
        println(format_args!("transmissibility plot: {}", path.display()))?;
    }
    Ok(())
}
