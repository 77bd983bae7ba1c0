//! The response subcommands: CSV headers, one row per value, bad arguments
//! rejected with one line and a non-zero exit.

use std::process::Command;

fn run(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_vortex-barge"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn forced_roll_columns_and_linearity() {
    let (ok, out, err) = run(&["forced-roll", "--amplitudes", "0.1,0.2", "--plot", "none"]);
    assert!(ok, "{err}");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(
        lines[0],
        "roll_amplitude,omega,b44_wave,b44_vortex,damping_ratio_wave,damping_ratio_vortex,damping_ratio_total,b44_ikeda,ratio_vortex_to_ikeda"
    );
    assert_eq!(lines.len(), 3);
    let v: Vec<Vec<f64>> = lines[1..]
        .iter()
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    // vortex damping doubles with the amplitude, wave damping unchanged
    assert!((v[1][3] / v[0][3] - 2.0).abs() < 1e-9);
    assert_eq!(v[0][2], v[1][2]);
    assert!((v[0][6] - v[0][4] - v[0][5]).abs() < 1e-12);
}

#[test]
fn rao_vortex_and_roll_vs_wave_run() {
    let (ok, out, err) = run(&[
        "rao", "--vortex", "on", "--omega", "3,4.36", "--plot", "none",
    ]);
    assert!(ok, "{err}");
    assert!(out.starts_with("omega,period,sway_rao,heave_rao,roll_rao,"));
    assert_eq!(out.lines().count(), 3);
    let (ok, out, err) = run(&[
        "roll-vs-wave",
        "--amplitudes",
        "0.01,0.02",
        "--plot",
        "none",
    ]);
    assert!(ok, "{err}");
    assert!(out.starts_with("wave_amplitude,roll_amplitude,"));
    let (ok, _, err) = run(&["roll-centre", "--n", "5", "--plot", "none"]);
    assert!(ok, "{err}");
    assert!(err.contains("least |u_B4|"));
}

#[test]
fn bad_arguments_fail_with_one_line() {
    for args in [
        &["forced-roll", "--amplitudes", "-0.1", "--plot", "none"][..],
        &["forced-roll", "--omega", "0", "--plot", "none"][..],
        &["roll-vs-wave", "--amplitudes", "nan", "--plot", "none"][..],
        &["roll-centre", "--n", "1", "--plot", "none"][..],
        &[
            "rao",
            "--vortex",
            "on",
            "--wave-amplitude",
            "0",
            "--plot",
            "none",
        ][..],
        &["forced-roll", "--beam", "-1", "--plot", "none"][..],
        &[
            "rao",
            "--vortex",
            "on",
            "--omega",
            "3",
            "--edge-panels",
            "7",
            "--plot",
            "none",
        ][..],
    ] {
        let (ok, _, err) = run(args);
        assert!(!ok, "{args:?} succeeded");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("error:"), "{args:?}: {err}");
    }
}

/// `--edge-panels` sets the section solve of `rao --vortex on`: 384 panels
/// reproduce the library's [`ResponseModel::solve_free`] at 384 panels to
/// the printed digits, and the default (`response_panels`: 160 for this
/// barge, calibrated `u_B` within 0.07 % / 0.14 % of 768 panels) differs
/// from it by less than 0.5 %.
#[test]
fn rao_vortex_edge_panels() {
    use vortex_barge::response::ResponseModel;
    let roll = |extra: &[&str]| -> f64 {
        let mut args = vec!["rao", "--vortex", "on", "--omega", "4.2", "--plot", "none"];
        args.extend_from_slice(extra);
        let (ok, out, err) = run(&args);
        assert!(ok, "{err}");
        let row: Vec<f64> = out
            .lines()
            .nth(1)
            .unwrap()
            .split(',')
            .map(|x| x.parse().unwrap())
            .collect();
        row[4]
    };
    let (r384, r_default) = (roll(&["--edge-panels", "384"]), roll(&[]));
    let mc = vortex_barge::edge_vortex::bilge_coefficients();
    let spec = vortex_barge::barge::Parameters::default().response_spec(384);
    let m = ResponseModel::new(
        spec,
        vortex_barge::vortex_force::MorisonInput::from_coefficients(&mc),
    )
    .unwrap();
    let r = m
        .solve_free(&m.frequency(4.2).unwrap(), 0.01, true)
        .unwrap();
    assert!((r.motion[2].norm() / 0.01 - r384).abs() <= 1e-12 * r384);
    println!("roll RAO at 4.2 rad/s: default panels {r_default}, 384 panels {r384}");
    assert!(
        (r_default / r384 - 1.0).abs() < 0.005,
        "{r_default} vs {r384}"
    );
}
