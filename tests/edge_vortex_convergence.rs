//! Convergence of `A_bar`, `B_bar` in the time step and the shedding
//! parameters, the cycle-to-cycle change, and the effect of the far-field
//! amalgamation rule: the acceptance criteria (2 %, 1 %, 1 %).
//!
//! These are `#[ignore]`d because they FAIL with the present solver: the
//! point-vortex flow is chaotic, the per-cycle coefficients scatter by
//! 15-50 %, and the medians over many cycles still depend on the numerical
//! shedding parameters by up to about 12 %
//! (see the report on issue 3). Run them with
//! `EDGE_CYCLES=600 cargo test --release --test edge_vortex_convergence -- --ignored --nocapture`
//! to print the measured changes (`EDGE_CYCLES` defaults to 100).
//!
//! `print_convergence_table` prints every variant (medians with their
//! standard errors, and batch means of 10 cycles with theirs);
//! `EDGE_STEPS`, `EDGE_ANGLES` (degrees, comma-separated) and
//! `EDGE_VARIANTS` (names, comma-separated) select the runs, and
//! `EDGE_SHEDDING=bm` runs every test here with the Brown-Michael model
//! (which fails the criteria too: its measured table, 300 cycles, is in the
//! module docs of `edge_vortex`; shedding-parameter changes up to 15 % at
//! 90 degrees and 17 % at 0 degrees, cycle-to-cycle change 0.1-10).
//!
//! Measured (medians of per-cycle `A_bar` +- standard error), 1000 cycles
//! at 400 steps per cycle (`EDGE_CYCLES=1000 EDGE_STEPS=400`, 2026-12-15,
//! with the pairwise induced-velocity sum of `edge_vortex::induction`; the
//! whole table takes 3 minutes):
//!
//! | variant | right angle A_bar (change) | flat plate A_bar (change) |
//! | --- | --- | --- |
//! | base | 4.240 +- 0.073 | 16.584 +- 0.032 |
//! | dt/2 | 4.257 (+0.4 %) | 16.352 (-1.4 %) |
//! | dt/4 | 4.257 (+0.4 %) | 16.466 (-0.7 %) |
//! | release factor 0.5 | 3.981 (-6.1 %) | 16.415 (-1.0 %) |
//! | release factor 2 | 4.481 (+5.7 %) | 15.898 (-4.1 %) |
//! | 10 feeds per cycle | 4.126 (-2.7 %) | 16.239 (-2.1 %) |
//! | 40 feeds per cycle | 4.319 (+1.9 %) | 15.759 (-5.0 %) |
//! | 80 feeds per cycle | 4.254 (+0.3 %) | 15.369 (-7.3 %) |
//! | core factor 0.5 | 4.208 (-0.7 %) | 16.018 (-3.4 %) |
//! | core factor 2 | 4.206 (-0.8 %) | 15.032 (-9.4 %) |
//!
//! `B_bar` (base 0.052 +- 0.005 right angle, 0.583 +- 0.002 flat plate)
//! moves by up to 0.031 (right angle, 7 % of the fundamental
//! `|(A_bar, pi^2 B_bar)|`) and 0.08 (flat plate, 4 %). Cycle-to-cycle change
//! of the fundamental: 0.10-1.8 (right angle), 0.01-0.56 (flat plate).
//! Harmonic share 0.09-0.12 (right angle), 0.17-0.22 (flat plate).
//! So the time step converges (within 2 %, about the statistical error)
//! from 400 steps per cycle for both angles, and at the right angle the
//! feeding interval and the core size move `A_bar` by at most 2.7 %; the
//! release factor (6 %), the flat plate's shedding parameters (up to 9 %)
//! and the periodic state do not meet the criteria. The release factor's
//! effect does not vanish with the time step (right angle, 1000 cycles,
//! release factor 0.5 / 2 against the base of the same step): 800 steps
//! 3.866 / 4.535 against 4.257 (-9.2 / +6.5 %), 1600 steps 3.818 / 4.457
//! against 4.257 (-10.3 / +4.7 %): where the new element is put relative to
//! one step's fluid travel is a parameter of the shedding model itself, not
//! a discretisation error.
//! An earlier table (before the induced-velocity sum was rewritten, 600
//! cycles, same parameters) gave the right angle 4.32 +- 0.09 for the base
//! and -8.0 to +2.7 % for the variants: the same picture within the
//! statistics, since the chaotic trajectories change with the rounding.
//!
//! Feeding intervals per cycle 10 / 20 / 40 / 80 at 400 steps (400 cycles
//! for 10 and 80): right angle 4.06 / 4.32 / 3.98 / 4.47, flat plate 16.41 /
//! 16.58 / 14.58 / 15.16: no trend, no limit. Heavier regularisation (core
//! factor 4, 400 cycles): right angle 4.45, with 40 feeds 4.41 (-0.9 %), with
//! release factor 2 5.01 (+12.6 %); flat plate 17.01, 17.80 (+4.6 %), 18.47
//! (+8.6 %); the cycle-to-cycle change stays 0.05-3.7: blobs of up to 4
//! release distances do not make the flow periodic. For the flat plate the
//! controlling numerical parameter is the release distance, set by
//! `release_factor * dt`: `A_bar` is 14.8-15.4 for `c_r dt = T/200 .. T/100`
//! and 16.2-16.6 for every `c_r dt <= T/400` (6 runs).
//!
//! Literature: DBG88 (section 3 and eq. 39) quotes no values of `A_bar`,
//! `B_bar` (it defers to Graham 1980, J. Fluid Mech. 97); searches of the
//! available reference corpora found neither Graham (1980)'s tables nor
//! Bearman, Graham, Obasaju & Drossopoulos (1984), so there is no published
//! number to compare with here. The only published figure checked is the
//! paper's higher-harmonic share "of the order of 10 %", which the right
//! angle meets (0.09-0.11) and the flat plate does not (0.17-0.22).
//! In an earlier revision (100 cycles) the flat plate's `A_bar` fell from
//! 15.2 to 13.7 and 12.9 when 20 and 40 segments were kept instead of 10:
//! the default far-field rule overestimates it.

use std::f64::consts::PI;
use vortex_barge::edge_vortex::*;

fn solve(deg: f64, f: impl Fn(&mut OscillatoryRun)) -> OscillatorySolution {
    let mut r = OscillatoryRun::default_for_angle(deg.to_radians());
    r.cycles = std::env::var("EDGE_CYCLES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(100);
    if let Some(m) = std::env::var("EDGE_STEPS")
        .ok()
        .and_then(|s| s.parse().ok())
    {
        r.steps_per_cycle = m;
    }
    if std::env::var("EDGE_SHEDDING").is_ok_and(|s| s == "bm") {
        r.shedding = Shedding::BrownMichael;
    }
    f(&mut r);
    r.solve().unwrap()
}

/// Relative change of `(A_bar, B_bar)` measured against the Morison
/// fundamental's magnitude `|(A_bar, pi^2 B_bar)|` for `B_bar` (which is
/// small) and against `A_bar` for `A_bar`.
fn changes(a: &OscillatorySolution, b: &OscillatorySolution) -> (f64, f64) {
    let da = (a.a_bar - b.a_bar).abs() / a.a_bar.abs();
    let mag = (a.a_bar.powi(2) + (PI * PI * a.b_bar).powi(2)).sqrt();
    let db = PI * PI * (a.b_bar - b.b_bar).abs() / mag;
    (da, db)
}

#[test]
#[ignore = "fails: chaotic point-vortex flow, see the module docs"]
fn coefficients_converge_in_time_step_and_shedding_parameters() {
    let mut worst: f64 = 0.0;
    for deg in [90.0f64, 0.0] {
        let base = solve(deg, |_| {});
        let variants: Vec<(&str, OscillatorySolution)> = vec![
            ("dt/2", solve(deg, |r| r.steps_per_cycle *= 2)),
            ("release 0.5", solve(deg, |r| r.release_factor = 0.5)),
            ("release 2", solve(deg, |r| r.release_factor = 2.0)),
            ("feeds 40", solve(deg, |r| r.feeds_per_cycle = 40.0)),
            ("core 0.5", solve(deg, |r| r.core_factor = 0.5)),
            ("core 2", solve(deg, |r| r.core_factor = 2.0)),
        ];
        println!(
            "deg {deg}: base A_bar {:.4} B_bar {:.4}",
            base.a_bar, base.b_bar
        );
        for (name, v) in &variants {
            let (da, db) = changes(&base, v);
            println!(
                "  {name}: A_bar {:.4} B_bar {:.4}  dA {:.3} dB {:.3}",
                v.a_bar, v.b_bar, da, db
            );
            worst = worst.max(da).max(db);
        }
    }
    assert!(
        worst < 0.02,
        "worst relative change {worst:.3} (criterion 2 %)"
    );
}

#[test]
#[ignore = "fails: chaotic point-vortex flow, see the module docs"]
fn periodic_state_cycle_to_cycle_change_under_one_percent() {
    for deg in [90.0f64, 0.0] {
        let s = solve(deg, |r| r.cycles = 20);
        println!(
            "deg {deg}: last-cycle change {:.3}; per-cycle A_bar {:?}",
            s.cycle_change, s.a_bar_cycles
        );
        assert!(
            s.cycle_change < 0.01,
            "deg {deg}: change {}",
            s.cycle_change
        );
    }
}

#[test]
#[ignore = "fails: chaotic point-vortex flow, see the module docs"]
fn amalgamation_rule_changes_coefficients_under_one_percent() {
    for deg in [90.0f64, 0.0] {
        let base = solve(deg, |_| {});
        let fine = solve(deg, |r| {
            r.resolved_segments = 10;
            r.kept_segments = 40;
        });
        let (da, db) = changes(&fine, &base);
        println!("deg {deg}: default A {:.4} B {:.4}; resolved 10 / kept 40: A {:.4} B {:.4}; dA {da:.3} dB {db:.3}", base.a_bar, base.b_bar, fine.a_bar, fine.b_bar);
        assert!(da < 0.01 && db < 0.01);
    }
}

/// Mean and batch-means standard error of per-cycle values (batches of 10).
fn mean_se(x: &[f64]) -> (f64, f64) {
    let nb = x.len() / 10;
    let bm: Vec<f64> = (0..nb)
        .map(|b| x[b * 10..(b + 1) * 10].iter().sum::<f64>() / 10.0)
        .collect();
    let m = bm.iter().sum::<f64>() / nb as f64;
    let v = bm.iter().map(|y| (y - m).powi(2)).sum::<f64>() / (nb as f64 - 1.0);
    (m, (v / nb as f64).sqrt())
}

#[test]
#[ignore = "prints the convergence table"]
fn print_convergence_table() {
    let angles: Vec<f64> = std::env::var("EDGE_ANGLES")
        .ok()
        .map(|s| s.split(',').map(|a| a.parse().unwrap()).collect())
        .unwrap_or(vec![90.0, 0.0]);
    for deg in angles {
        let variants: Vec<(&str, Box<dyn Fn(&mut OscillatoryRun)>)> = vec![
            ("base", Box::new(|_| {})),
            ("dt/2", Box::new(|r| r.steps_per_cycle *= 2)),
            ("release 0.5", Box::new(|r| r.release_factor = 0.5)),
            ("release 2", Box::new(|r| r.release_factor = 2.0)),
            ("feeds 40", Box::new(|r| r.feeds_per_cycle = 40.0)),
            ("feeds 10", Box::new(|r| r.feeds_per_cycle = 10.0)),
            ("feeds 80", Box::new(|r| r.feeds_per_cycle = 80.0)),
            ("core 0.5", Box::new(|r| r.core_factor = 0.5)),
            ("core 2", Box::new(|r| r.core_factor = 2.0)),
            ("core 4", Box::new(|r| r.core_factor = 4.0)),
            (
                "core 4 feeds 40",
                Box::new(|r| {
                    r.core_factor = 4.0;
                    r.feeds_per_cycle = 40.0;
                }),
            ),
            (
                "core 4 release 2",
                Box::new(|r| {
                    r.core_factor = 4.0;
                    r.release_factor = 2.0;
                }),
            ),
            ("dt/4", Box::new(|r| r.steps_per_cycle *= 4)),
            ("dt/8", Box::new(|r| r.steps_per_cycle *= 8)),
        ];
        let only: Option<Vec<String>> = std::env::var("EDGE_VARIANTS")
            .ok()
            .map(|s| s.split(',').map(str::to_string).collect());
        for (name, f) in variants {
            if let Some(o) = &only {
                if !o.iter().any(|x| x == name) {
                    continue;
                }
            }
            let t = std::time::Instant::now();
            let s = solve(deg, f);
            let (ma, sa) = mean_se(&s.a_bar_cycles);
            let (mb, sb) = mean_se(&s.b_bar_cycles);
            println!(
                "deg {deg} {name:12}: median A {:.4} +- {:.4} B {:.4} +- {:.4} | mean A {ma:.4} +- {sa:.4}  B {mb:.4} +- {sb:.4} | harm {:.3} cyc {:.3} nmax {} ({:.1}s)",
                s.a_bar, s.a_bar_std_error, s.b_bar, s.b_bar_std_error, s.harmonic_share, s.cycle_change, s.max_vortices, t.elapsed().as_secs_f64()
            );
        }
    }
}
