//! `vehicle::batch`: a grid's parameter sets in order, variants checked against the
//! parameter table before anything runs, and results in job order on any thread count.

use vehicle::batch::{grid, variants, Batch, BatchError};
use vehicle::hmmwv::Hmmwv14Published;
use vehicle::meta::ParamError;
use vehicle::nalgebra::SVector;
use vehicle::Model;

#[test]
fn a_grid_varies_its_last_axis_fastest() {
    let sets = grid(&[("ksf", &[1e4, 2e4]), ("csf", &[1e3, 2e3, 3e3])]);
    assert_eq!(sets.len(), 6);
    assert_eq!(sets[0], [("ksf".to_owned(), 1e4), ("csf".to_owned(), 1e3)]);
    assert_eq!(sets[1], [("ksf".to_owned(), 1e4), ("csf".to_owned(), 2e3)]);
    assert_eq!(sets[5], [("ksf".to_owned(), 2e4), ("csf".to_owned(), 3e3)]);
    assert_eq!(grid(&[]), [Vec::new()]);
}

#[test]
fn variants_refuse_a_value_the_table_refuses_and_name_the_set() {
    let base = Hmmwv14Published::default();
    let sets = grid(&[("ms", &[2000.0, -1.0])]);
    match variants(&base, &sets) {
        Err(BatchError::Param { set, name, error }) => {
            assert_eq!((set, name.as_str()), (1, "ms"));
            assert!(matches!(error, ParamError::OutOfRange { .. }));
        }
        other => panic!("{other:?}"),
    }
    let unknown = variants(&base, &[vec![("mass".to_owned(), 1.0)]]).unwrap_err();
    assert_eq!(
        unknown.to_string(),
        "parameter set 0: the model has no parameter `mass`"
    );
}

#[test]
fn results_come_in_job_order_on_any_number_of_threads() {
    let base = Hmmwv14Published::default();
    let springs: Vec<f64> = (0..64).map(|i| 2.0e4 + 500.0 * i as f64).collect();
    let models = variants(&base, &grid(&[("ksf", &springs)])).unwrap();
    let mut x = SVector::<f64, 28>::zeros();
    x[Hmmwv14Published::IDX_ZS] = 0.02;
    let u = SVector::<f64, { Hmmwv14Published::NU }>::zeros();
    // the heave acceleration of a raised body grows with the front spring rate
    let heave = |m: &Hmmwv14Published| m.rhs(0.0, &x, &u)[Hmmwv14Published::IDX_ZS_DOT];
    let serial: Vec<f64> = models.iter().map(heave).collect();
    for threads in [1, 2, 3] {
        let batch = Batch::with_threads(threads).unwrap();
        assert_eq!(batch.map(&models, heave), serial, "{threads}");
    }
    assert_eq!(Batch::new().map(&models, heave), serial);
    assert!(serial.windows(2).all(|w| w[1] < w[0]), "{serial:?}");
    assert_eq!(Batch::with_threads(0).unwrap_err(), BatchError::NoThreads);
}
