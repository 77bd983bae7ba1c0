//! The stored Morison coefficients of the bilge (`src/edge_vortex/bilge.rs`)
//! are the result of the run they name: the run is repeated (about 3 s) and
//! compared. On Linux x86-64 (the reference platform, where the table was
//! made) the run is deterministic, so the comparison is to round-off; on
//! other platforms the last bits of the libm functions may differ and the
//! chaotic flow diverges, so the comparison is statistical (within three
//! standard errors). A failure prints the values to store.

use vortex_barge::edge_vortex::{bilge_run, morison_coefficients, BILGE};

#[test]
fn stored_bilge_coefficients_are_fresh() {
    let s = bilge_run().solve().unwrap();
    let fresh = format!(
        "a_bar: {:?}, b_bar: {:?}, a_bar_std_error: {:?}, b_bar_std_error: {:?}, harmonic_share: {:?}",
        s.a_bar, s.b_bar, s.a_bar_std_error, s.b_bar_std_error, s.harmonic_share
    );
    let reference = cfg!(all(target_os = "linux", target_arch = "x86_64"));
    let pairs = [
        ("a_bar", s.a_bar, BILGE.a_bar, BILGE.a_bar_std_error),
        ("b_bar", s.b_bar, BILGE.b_bar, BILGE.b_bar_std_error),
    ];
    for (name, got, stored, se) in pairs {
        let tol = if reference {
            1e-12 * stored.abs()
        } else {
            3.0 * se * std::f64::consts::SQRT_2
        };
        assert!(
            (got - stored).abs() <= tol,
            "{name}: run {got}, stored {stored}; store: {fresh}"
        );
    }
}

/// The quick 50-cycle run of `morison_coefficients` (any angle, e.g. the
/// `edge` command's default) agrees with the stored 1000-cycle medians
/// within three standard errors of the difference (the quick run's own is
/// about 8 times the table's).
#[test]
fn quick_run_agrees_with_the_table_statistically() {
    let quick =
        vortex_barge::edge_vortex::OscillatoryRun::default_for_angle(std::f64::consts::FRAC_PI_2)
            .solve()
            .unwrap();
    let mc = morison_coefficients(std::f64::consts::FRAC_PI_2).unwrap();
    assert_eq!(mc.a_bar, quick.a_bar);
    let se_a = quick.a_bar_std_error.hypot(BILGE.a_bar_std_error);
    let se_b = quick.b_bar_std_error.hypot(BILGE.b_bar_std_error);
    println!(
        "50 cycles: A_bar {:.4} +- {:.4}, B_bar {:.4} +- {:.4}; stored {:.4} +- {:.4}, {:.4} +- {:.4}",
        quick.a_bar,
        quick.a_bar_std_error,
        quick.b_bar,
        quick.b_bar_std_error,
        BILGE.a_bar,
        BILGE.a_bar_std_error,
        BILGE.b_bar,
        BILGE.b_bar_std_error
    );
    assert!((quick.a_bar - BILGE.a_bar).abs() < 3.0 * se_a);
    assert!((quick.b_bar - BILGE.b_bar).abs() < 3.0 * se_b);
}
