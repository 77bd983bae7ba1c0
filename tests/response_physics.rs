//! Frequency-domain response with vortex forces (DBG88 eqs. 44-45, figures
//! 7-12): the issue's Must-show trends on the default barge (B 1 m, T 0.1 m,
//! L 3.25 m, KG 0.3 m, k 0.4 m), with the Morison coefficients of the edge
//! solver (the stored 1000-cycle bilge table, `edge_vortex::bilge`, which
//! `tests/edge_bilge_table.rs` recomputes).

use num_complex::Complex64 as C64;
use vortex_barge::edge_velocity::DEFAULT_EDGE_PANELS;
use vortex_barge::edge_vortex::bilge_coefficients;
use vortex_barge::response::*;
use vortex_barge::vortex_force::MorisonInput;

fn model() -> ResponseModel {
    let mc = bilge_coefficients();
    // The default barge (B 1 m, T 0.1 m, L 3.25 m, KG 0.3 m, k 0.4 m).
    let spec = vortex_barge::barge::Parameters::default().response_spec(DEFAULT_EDGE_PANELS);
    ResponseModel::new(spec, MorisonInput::from_coefficients(&mc)).unwrap()
}

/// Figure 7: at the natural frequency of roll about the centre, the vortex
/// damping ratio is a straight line through the origin in the roll
/// amplitude (within 3 %) and the wave damping ratio is constant. (With the
/// bilge's KC exponent 0 the first harmonic is exactly `|u_b| u_b`, so the
/// line is exact up to round-off: this checks the assembly, not a fit.)
#[test]
fn forced_roll_vortex_damping_linear_in_amplitude() {
    let m = model();
    for z in [0.1, 0.3] {
        let y_r = z - 0.1;
        let wn = m.natural_roll_frequency(y_r).unwrap();
        let d = m.frequency(wn).unwrap();
        let amps = [0.05, 0.1, 0.15, 0.2, 0.25, 0.3];
        let rows: Vec<ForcedRoll> = amps
            .iter()
            .map(|&a| m.forced_roll(&d, y_r, a).unwrap())
            .collect();
        // slope through the origin by least squares
        let sxy: f64 = rows
            .iter()
            .map(|r| r.roll_amplitude * r.damping_ratio_vortex())
            .sum();
        let sxx: f64 = rows
            .iter()
            .map(|r| r.roll_amplitude * r.roll_amplitude)
            .sum();
        let slope = sxy / sxx;
        assert!(slope > 0.0);
        for r in &rows {
            let line = slope * r.roll_amplitude;
            assert!((r.damping_ratio_vortex() - line).abs() <= 0.03 * line);
            assert!((r.damping_ratio_wave() - rows[0].damping_ratio_wave()).abs() <= 1e-12);
            // critical damping at the natural frequency: 2 w_n (I + A44)
        }
        println!(
            "Z {z}: w_n {wn:.4}, zeta_wave {:.4}, zeta_vortex/roll {slope:.4} per rad",
            rows[0].damping_ratio_wave()
        );
    }
}

fn sweep(
    m: &ResponseModel,
    omegas: &[f64],
    amps: &[f64],
) -> Vec<(FrequencyData, Vec<FreeResponse>)> {
    omegas
        .iter()
        .map(|&w| {
            let d = m.frequency(w).unwrap();
            let r = amps
                .iter()
                .map(|&a| match m.solve_free(&d, a, true) {
                    Ok(r) => r,
                    Err(e) => panic!("w {w} a {a}: {e}"),
                })
                .collect();
            (d, r)
        })
        .collect()
}

/// Figures 8-11 and the solver: Newton converges at every frequency of a
/// 60-frequency sweep and three wave amplitudes (residual <= 1e-10); the
/// roll RAO peak with vortex forces is below the potential-flow peak, falls
/// as the wave amplitude grows, and its frequency moves.
#[test]
fn rao_sweep_converges_and_peak_is_damped() {
    let m = model();
    let n = 60;
    let omegas: Vec<f64> = (0..n)
        .map(|k| 2.0 + 5.0 * k as f64 / (n - 1) as f64)
        .collect();
    let amps = [0.005, 0.01, 0.02];
    let s = sweep(&m, &omegas, &amps);
    let mut max_it = 0;
    for (_, rs) in &s {
        for r in rs {
            assert!(r.residual <= 1e-10);
            max_it = max_it.max(r.iterations);
        }
    }
    let peak = |f: &dyn Fn(&FreeResponse) -> f64| {
        s.iter()
            .map(|(d, rs)| (d.omega, f(&rs[0]), rs))
            .fold(
                (0.0, 0.0),
                |acc, (w, v, _)| if v > acc.1 { (w, v) } else { acc },
            )
    };
    let (w_lin, p_lin) = peak(&|r: &FreeResponse| r.linear[2].norm() / r.wave_amplitude);
    let mut last = p_lin;
    let mut w_peaks = vec![];
    for (k, &a) in amps.iter().enumerate() {
        let (w, p) = s
            .iter()
            .map(|(d, rs)| (d.omega, rs[k].motion[2].norm() / a))
            .fold((0.0, 0.0), |acc, x| if x.1 > acc.1 { x } else { acc });
        println!(
            "a {a}: roll RAO peak {p:.4} rad/m at {w:.4} rad/s (linear {p_lin:.4} at {w_lin:.4})"
        );
        assert!(p < last, "peak must fall with the amplitude");
        last = p;
        w_peaks.push(w);
    }
    assert!(
        w_peaks
            .iter()
            .any(|&w| (w - w_lin).abs() > 0.5 * 5.0 / (n - 1) as f64),
        "peak frequency does not move: {w_peaks:?} vs {w_lin}"
    );
    println!("max Newton iterations {max_it}");
}

/// Figure 12: at the natural roll frequency (about G) the roll amplitude
/// grows sublinearly with the wave amplitude (roll/wave strictly falling).
/// (The issue's "away from resonance the two curves agree within 2 %" is
/// [`off_resonance_agreement_where_the_vortex_force_is_small`].)
#[test]
fn roll_versus_wave_amplitude() {
    let m = model();
    let wn = m.natural_roll_frequency(m.y_g()).unwrap();
    let d = m.frequency(wn).unwrap();
    let amps = [0.0025, 0.005, 0.01, 0.02, 0.04];
    let mut last = f64::INFINITY;
    for &a in &amps {
        let r = m.solve_free(&d, a, true).unwrap();
        let ratio = r.motion[2].norm() / a;
        assert!(ratio < last);
        assert!(r.motion[2].norm() < r.linear[2].norm());
        last = ratio;
    }
}

/// The vortex force relative to the exciting force, per mode, at the
/// linear (potential-flow) solution: `ε_j = |f_vj(X_lin)| / |f_j a|`.
fn vortex_to_exciting(m: &ResponseModel, d: &FrequencyData, r: &FreeResponse) -> [f64; 3] {
    let a = r.wave_amplitude;
    let fv = m
        .vortex()
        .force_first_harmonic(ResponseModel::edge_velocities(d, &r.linear, a));
    [0, 1, 2].map(|j| fv[j].norm() / (d.exciting[j] * a).norm())
}

/// The issue's "away from resonance the vortex and potential-flow curves
/// agree within 2 %", asserted where it is physically meant to hold: where
/// the vortex force is a small perturbation of the linear problem. The
/// first-order change of the response is `ΔX = K⁻¹ f_v(X_lin)`; off
/// resonance `K⁻¹` maps force to motion as it maps `f a` to `X_lin`, so
/// `|ΔX_j| / |X_j| ~ ε_j = |f_vj(X_lin)| / |f_j a|`. Hence the band: every
/// (frequency, wave amplitude) of the 60-frequency sweep (`ω²B/2g` 0.05-3)
/// at 5, 10, 20, 40 mm with `max_j ε_j <= 2 %`; there the sway, heave and
/// roll RAOs with vortex forces must agree with the potential-flow ones
/// within 2 %. (Resonance excludes itself: `X_lin` and so `f_v` are large.)
///
/// Measured on the default barge (`ω_n` = 4.365 rad/s about G): the band
/// is `ω` <= 3.255, 3.029, 2.689, 2.463 rad/s (0.746, 0.694, 0.616, 0.564
/// `ω_n`) at 5, 10, 20, 40 mm, and the largest difference inside it is
/// 0.31 % (sway at 5 mm, `ω` = 3.255 rad/s), well inside the 2 %.
///
/// **Finding: above resonance the curves do not agree**, because the wave's
/// own edge flow `u_BD` (|u_BD| = 7.1-8.3 per metre of wave amplitude at
/// the weather bilge for `ω >= 1.25 ω_n`) sheds vortices while the barge
/// hardly moves: `ε_4` stays at 0.27-0.31 per 5 mm of wave amplitude there,
/// so no amplitude of the figures is "small" above resonance. Largest
/// relative differences `|vortex / potential - 1|` over the bands (default
/// barge, printed by this test):
///
/// ```text
/// band (ω/ω_n)  a (mm)   roll    sway   heave | roll with u_BD = 0
/// < 0.8            5      0.1 %   0.7 %  0.3 % |  2.7 %
/// < 0.8           10      0.5 %   1.3 %  0.5 % |  5.4 %
/// < 0.8           20      2.0 %   1.9 %  1.0 % |  9.8 %
/// < 0.8           40      7.4 %   1.4 %  1.9 % | 13.3 %
/// >= 1.25          5      9.4 %   2.7 %  4.4 % |  8.2 %
/// >= 1.25         10     15.8 %   6.6 %  8.1 % | 15.6 %
/// >= 1.25         20     22.6 %  14.3 % 14.1 % | 27.3 %
/// >= 1.25         40     47.8 %  24.4 % 21.8 % | 40.6 %
/// ```
///
/// (stored bilge coefficients `A_bar` 4.240, `B_bar` 0.052; the `< 0.8` band's largest differences are at its top, on the
/// resonance flank, outside the `ε` band). Above resonance the roll with
/// vortex forces is first below the potential-flow roll and, from about
/// 1.45 `ω_n` (40 mm), 1.50 (20 mm), 1.60 (10 mm; 5 mm: not below 1.76, the top
/// of the `rao` range), above it: the vortex force
/// driven by `u_BD` excites roll there. Omitting the diffraction edge flow
/// (`u_BD = 0`, a hypothesis for why the paper saw agreement) does **not**
/// reproduce the statement: below resonance it makes the agreement worse
/// (up to 13.3 % at 40 mm, because the barge then rolls through still water
/// instead of following the wave's flow), and above resonance the roll
/// stays up to 41 % below the potential-flow value.
#[test]
fn off_resonance_agreement_where_the_vortex_force_is_small() {
    let m = model();
    let wn = m.natural_roll_frequency(m.y_g()).unwrap();
    let s = *m.spec();
    let lo = (2.0 * s.g * 0.05 / s.beam).sqrt();
    let hi = (2.0 * s.g * 3.0 / s.beam).sqrt();
    let omegas: Vec<f64> = (0..60).map(|k| lo + (hi - lo) * k as f64 / 59.0).collect();
    let data = m.frequencies(&omegas).unwrap();
    let amps = [0.005, 0.01, 0.02, 0.04];
    let rel = |x: C64, l: C64| x.norm() / l.norm() - 1.0;
    // [band][amplitude][roll, sway, heave, roll with u_BD = 0]
    let mut table = [[[0.0f64; 4]; 4]; 2];
    let mut band_top = [0.0f64; 4];
    let mut inside_worst: (f64, f64, f64, usize) = (0.0, 0.0, 0.0, 0);
    for d in &data {
        let w = d.omega;
        let mut d0 = *d;
        d0.u_diffraction = [C64::new(0.0, 0.0); 2];
        for (ia, &a) in amps.iter().enumerate() {
            let r = m.solve_free(d, a, true).unwrap();
            let r0 = m.solve_free(&d0, a, true).unwrap();
            let diffs = [
                rel(r.motion[2], r.linear[2]),
                rel(r.motion[0], r.linear[0]),
                rel(r.motion[1], r.linear[1]),
                rel(r0.motion[2], r0.linear[2]),
            ];
            let eps = vortex_to_exciting(&m, d, &r);
            if eps.iter().all(|&e| e <= 0.02) {
                band_top[ia] = band_top[ia].max(w);
                for (j, &x) in diffs[..3].iter().enumerate() {
                    if x.abs() > inside_worst.0 {
                        inside_worst = (x.abs(), w, a, j);
                    }
                    assert!(
                        x.abs() <= 0.02,
                        "w {w} a {a} mode {j}: eps {eps:?} <= 2 % but RAOs differ by {:.2} %",
                        100.0 * x
                    );
                }
            }
            let band = if w < 0.8 * wn {
                Some(0)
            } else if w >= 1.25 * wn {
                Some(1)
            } else {
                None
            };
            if let Some(b) = band {
                for k in 0..4 {
                    table[b][ia][k] = table[b][ia][k].max(diffs[k].abs());
                }
            }
        }
    }
    println!("w_n {wn:.4} rad/s");
    for (ia, a) in amps.iter().enumerate() {
        println!(
            "a {a}: band max eps <= 2 % up to w = {:.3} rad/s ({:.3} w_n)",
            band_top[ia],
            band_top[ia] / wn
        );
    }
    println!(
        "largest difference inside the band: {:.2} % (mode {} [roll, sway, heave], w {:.3}, a {})",
        100.0 * inside_worst.0,
        ["roll", "sway", "heave"][inside_worst.3],
        inside_worst.1,
        inside_worst.2
    );
    println!("band      a (mm)  roll    sway    heave   | roll, u_BD = 0");
    for (b, name) in ["< 0.8 w_n", ">= 1.25 w_n"].iter().enumerate() {
        for (ia, a) in amps.iter().enumerate() {
            let t = table[b][ia];
            println!(
                "{name:11} {:4.0}  {:5.1} % {:5.1} % {:5.1} % | {:5.1} %",
                a * 1e3,
                100.0 * t[0],
                100.0 * t[1],
                100.0 * t[2],
                100.0 * t[3]
            );
        }
    }
    // The band must not be empty at any amplitude (else the test is void).
    assert!(band_top.iter().all(|&w| w > 0.0));
}

/// Roll-centre sensitivity: the vortex damping depends on the roll-centre
/// height and nearly vanishes at the height of least edge velocity: at that
/// height (found analytically) the forced-roll vortex damping is below 2 % of
/// its value about G, a brute-force scan finds no smaller `|u|`, and at low
/// frequency (rigid-lid limit) `|u|` there tends to 0.
#[test]
fn roll_centre_of_vanishing_vortex_damping() {
    let m = model();
    let wn = m.natural_roll_frequency(m.y_g()).unwrap();
    let d = m.frequency(wn).unwrap();
    let (y_star, u_min) = m.least_edge_velocity_centre(&d);
    let u_of = |y: f64| {
        let [u2, _, u4] = d.u_radiation[0];
        (u4 + u2 * (y - m.y_g())).norm()
    };
    for k in 0..2001 {
        let y = -1.0 + 1.5 * k as f64 / 2000.0;
        assert!(u_of(y) >= u_min * (1.0 - 1e-12));
    }
    let at_g = m.forced_roll(&d, m.y_g(), 0.1).unwrap().b44_vortex;
    let at_star = m.forced_roll(&d, y_star, 0.1).unwrap().b44_vortex;
    println!("w_n {wn:.4}: least |u_B4| {u_min:.4} at y = {y_star:.4} (Z = {:.4} m above keel); b44_vortex there {at_star:.4e} vs {at_g:.4} about G", y_star + 0.1);
    assert!(at_star.abs() < 0.02 * at_g);
    let d_low = m.frequency(0.3).unwrap();
    let (_, u_low) = m.least_edge_velocity_centre(&d_low);
    let u2 = d_low.u_radiation[0][0].norm();
    println!("w 0.3: least |u_B4| / |u_B2| = {:.3e}", u_low / u2);
    assert!(u_low < 0.02 * u2);
    let _ = C64::new(0.0, 0.0);
}

/// Independent estimate: Ikeda's eddy-making damping of a sharp-cornered
/// barge (ITTC 7.5-02-07-04.5 component method) at the same amplitude,
/// frequency and roll axis. Not expected equal; the issue asks for a factor
/// within 0.3-3 or an explanation. Measured (0.1 rad, natural frequency
/// about each centre): 1.51 about G (Z = 0.3 m), 1.09 at Z = 0.2 m, 0.64
/// at the waterline; about the keel (Z = 0) 0.28, where the roll-centre
/// sensitivity of the vortex model (its damping nearly vanishes at
/// Z = -0.25 to -0.35 m, below the keel)
/// and Ikeda's (vanishing only at the bilge radius zero) differ. The test
/// asserts the band for the free-floating axis G and the waterline.
#[test]
fn vortex_damping_versus_ikeda() {
    let m = model();
    let s = *m.spec();
    for z in [0.1, 0.3] {
        let y_r = z - s.draft;
        let wn = m.natural_roll_frequency(y_r).unwrap();
        let d = m.frequency(wn).unwrap();
        let r = m.forced_roll(&d, y_r, 0.1).unwrap();
        let ikeda = ikeda_eddy_damping_barge(s.rho, s.length, s.beam, s.draft, -y_r, 0.1, wn);
        let ratio = r.b44_vortex / ikeda;
        println!(
            "Z {z}: b44_vortex {:.3}, Ikeda {ikeda:.3}, ratio {ratio:.3}",
            r.b44_vortex
        );
        assert!((0.3..=3.0).contains(&ratio), "Z {z}: ratio {ratio}");
    }
    // Ikeda's second factor is the squared axis-to-bilge distance over d^2:
    // rolling about the bilge height (OG = d) with B -> 0 gives no damping.
    assert!(ikeda_eddy_damping_barge(1025.0, 1.0, 1e-9, 0.1, 0.1, 0.1, 4.0) < 1e-20);
}

/// Limits: with `A_bar = B_bar = 0` the Newton solution is the linear one
/// (0 iterations needed beyond the start); as the wave amplitude falls the
/// vortex force (quadratic in the amplitude) becomes negligible: at
/// resonance the roll ratio to the linear roll tends to 1 like the amplitude.
#[test]
fn small_amplitude_and_zero_coefficient_limits() {
    let m0 = {
        let s = *model().spec();
        ResponseModel::new(
            s,
            MorisonInput {
                a_bar: 0.0,
                b_bar: 0.0,
            },
        )
        .unwrap()
    };
    let wn = m0.natural_roll_frequency(m0.y_g()).unwrap();
    let d = m0.frequency(wn).unwrap();
    let r = m0.solve_free(&d, 0.01, true).unwrap();
    assert_eq!(r.iterations, 0);
    assert_eq!(r.motion, r.linear);
    let m = model();
    let d = m.frequency(wn).unwrap();
    let dev = |a: f64| {
        let r = m.solve_free(&d, a, true).unwrap();
        1.0 - r.motion[2].norm() / r.linear[2].norm()
    };
    let (d1, d2) = (dev(1e-7), dev(2e-7));
    println!("1 - roll/linear: {d1:e} at 1e-7 m, {d2:e} at 2e-7 m");
    // first order in the amplitude: doubling a doubles the deviation (5 %:
    // the next term is O(a^2) relative, about d1 here)
    assert!(d1 > 0.0 && (d2 / d1 - 2.0).abs() < 0.1);
}

/// The parallel sweep ([`ResponseModel::frequencies`], section solves
/// shared between threads) is the same computation as one
/// [`ResponseModel::frequency`] per frequency: identical results (bitwise:
/// the same floating-point operations in the same order per frequency),
/// in the order given, and bad frequencies rejected with a typed error.
#[test]
fn parallel_sweep_equals_frequency_by_frequency() {
    let m = model();
    let omegas = [0.9, 4.4, 2.0, 7.6, 3.3];
    let all = m.frequencies(&omegas).unwrap();
    assert_eq!(all.len(), omegas.len());
    for (d, &w) in all.iter().zip(&omegas) {
        assert_eq!(*d, m.frequency(w).unwrap());
    }
    let sweep = m.free_response_sweep(&omegas, 0.02, true).unwrap();
    for (r, d) in sweep.iter().zip(&all) {
        assert_eq!(*r, m.solve_free(d, 0.02, true).unwrap());
    }
    for bad in [0.0, -1.0, f64::NAN] {
        assert!(matches!(
            m.frequencies(&[1.0, bad]),
            Err(ResponseError::BadInput { name: "omega", .. })
        ));
    }
    assert!(matches!(
        m.free_response_sweep(&omegas, 0.0, true),
        Err(ResponseError::BadInput { .. })
    ));
}
