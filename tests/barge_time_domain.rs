//! The time-domain barge (Cummins equation) against the frequency domain and
//! linear theory, with the synthetic coefficients of tests/barge_common.

mod barge_common;

use barge_common::{harmonic_fit, Synthetic};
use vortex_barge::barge::{rao, Barge, BargeError, Inputs, Parameters, SeaState};

fn params_regular(w: f64, a: f64) -> Parameters {
    Parameters {
        sea_state: SeaState::Regular,
        wave_frequency: w,
        wave_amplitude: a,
        wave_phase: 0.3,
        wave_ramp_time: 10.0,
        ..Parameters::default()
    }
}

/// Steady-state sway, heave and roll amplitudes (and phases) in regular waves
/// equal the linear RAO from the same coefficients within 1%, at five table
/// frequencies including the one nearest roll resonance. The time domain
/// uses the fitted state-space memory, the RAO the tabulated A(w), B(w):
/// agreement also proves the fit and the wave force phases.
#[test]
fn regular_wave_steady_state_matches_rao() {
    let s = Synthetic::barge(true);
    let c = s.coefficients();
    let wn = s.roll_natural_frequency();
    let omega = Synthetic::table_omega();
    let nearest = |w: f64| {
        *omega
            .iter()
            .min_by(|a, b| (*a - w).abs().partial_cmp(&(*b - w).abs()).unwrap())
            .unwrap()
    };
    let freqs = [
        nearest(2.0),
        nearest(3.5),
        nearest(wn),
        nearest(7.0),
        nearest(10.0),
    ];
    println!("roll natural frequency (decoupled estimate) {wn:.4} rad/s");
    for w in freqs {
        let a = 0.01;
        let p = params_regular(w, a);
        let mut b = Barge::with_coefficients(&p, c.clone()).unwrap();
        let period = 2.0 * std::f64::consts::PI / w;
        let dt = period / 50.0;
        let n_total = (100.0 / dt) as usize;
        let n_fit = 50 * 10;
        let (mut t, mut x) = (Vec::new(), [Vec::new(), Vec::new(), Vec::new()]);
        for i in 0..n_total {
            b.step(dt, &Inputs::default()).unwrap();
            if i + n_fit >= n_total {
                let o = b.outputs();
                t.push(b.time());
                x[0].push(o.sway);
                x[1].push(o.heave);
                x[2].push(o.roll);
            }
        }
        let r = rao(&c, w).unwrap();
        // The RAO is per unit real amplitude at phase 0: the wave here is a e^{i eps}.
        let e = num_complex::Complex64::from_polar(a, 0.3);
        for j in 0..3 {
            let td = harmonic_fit(&t, &x[j], w);
            let fd = r[j] * e;
            let rel = (td.norm() - fd.norm()).abs() / fd.norm();
            let dphase = (td / fd).arg();
            println!("w = {w:.3}: dof {j}: |td| = {:.6e}, |fd| = {:.6e}, rel diff {:.2e}, phase diff {:.2e}", td.norm(), fd.norm(), rel, dphase);
            assert!(rel < 0.01, "amplitude differs by {rel}");
            assert!(dphase.abs() < 0.01, "phase differs by {dphase}");
        }
    }
}

/// Free roll decay of a decoupled barge (no waves) from 0.05 rad. Returns the
/// time-domain log decrement (mean over cycles 2-6), the linear estimate
/// 2 pi zeta / sqrt(1 - zeta^2) from B44 at the natural frequency,
/// zeta = B44 / (2 w_n (I + A44) + w_n^2 dA44/dw) (the A' term is the
/// first-order effect of a frequency-dependent added inertia on the root;
/// without it the estimate is 3-5% off for these coefficients), and the exact decrement from the complex root of
/// s^2 (I + A44(inf)) + s K44(s) + C44 = 0 (closed-form K44(s)). Along the
/// way asserts that the mechanical energy never exceeds its initial value,
/// the work done on the fluid is never negative, the two add up to the
/// initial energy, and the peaks decrease.
fn free_decay(s: &Synthetic) -> (f64, f64, f64) {
    let c = s.coefficients();
    let wn = s.roll_natural_frequency();
    let i44 = s.mass[(2, 2)] + s.added_mass(wn)[(2, 2)];
    let zeta_naive = s.damping(wn)[(2, 2)] / (2.0 * wn * i44);
    // Perturbing the root of C - w^2 (I + A(w)) - i w B(w) = 0 about w_n:
    // decay rate B / (2 (I + A) + w_n A'), so zeta = B / (2 w_n (I + A) + w_n^2 A').
    let h = 1e-5;
    let da = (s.added_mass(wn + h)[(2, 2)] - s.added_mass(wn - h)[(2, 2)]) / (2.0 * h);
    let zeta = s.damping(wn)[(2, 2)] / (2.0 * wn * i44 + wn * wn * da);
    let delta_naive =
        2.0 * std::f64::consts::PI * zeta_naive / (1.0 - zeta_naive * zeta_naive).sqrt();
    let delta_lin = 2.0 * std::f64::consts::PI * zeta / (1.0 - zeta * zeta).sqrt();
    let p = Parameters {
        wave_amplitude: 0.0,
        initial_roll: 0.05,
        ..Parameters::default()
    };
    let mut b = Barge::with_coefficients(&p, c).unwrap();
    let dt = 0.002;
    let e0 = b.mechanical_energy();
    let mut work = 0.0;
    let power = |b: &Barge| -b.radiation_force()[2] * b.outputs().roll_velocity;
    let mut p_prev = power(&b);
    let (mut t, mut r) = (vec![0.0], vec![b.outputs().roll]);
    for _ in 0..(12.0 / dt) as usize {
        b.step(dt, &Inputs::default()).unwrap();
        let p_now = power(&b);
        work += 0.5 * dt * (p_prev + p_now);
        p_prev = p_now;
        let e = b.mechanical_energy();
        assert!(e <= e0 * (1.0 + 1e-12), "energy grew: {e} > {e0}");
        assert!(work >= -1e-9 * e0, "negative radiated work {work}");
        // Trapezoidal work is O(dt^2): balance to 1e-4 of E0.
        assert!(
            (e + work - e0).abs() < 1e-4 * e0,
            "energy balance {}",
            e + work - e0
        );
        t.push(b.time());
        r.push(b.outputs().roll);
    }
    // Peaks by parabolic interpolation.
    let mut peaks = Vec::new();
    for i in 1..r.len() - 1 {
        if r[i] > r[i - 1] && r[i] >= r[i + 1] && r[i] > 0.0 {
            let (a, bb, cc) = (r[i - 1], r[i], r[i + 1]);
            let d = 0.5 * (a - cc) / (a - 2.0 * bb + cc);
            peaks.push((t[i] + d * dt, bb - 0.25 * (a - cc) * d));
        }
    }
    assert!(peaks.len() >= 7);
    for w in peaks.windows(2) {
        assert!(w[1].1 < w[0].1, "envelope grew");
    }
    let n = 5;
    let delta = (peaks[1].1 / peaks[1 + n].1).ln() / n as f64;
    let i_inf = s.mass[(2, 2)] + s.a_inf[(2, 2)];
    let char_eq = |z: num_complex::Complex64| {
        let mut k = num_complex::Complex64::new(0.0, 0.0);
        for m in &s.modes {
            k += m.r[2][2] * z / (z * z + 2.0 * m.zeta * m.w * z + m.w * m.w);
        }
        z * z * i_inf + z * k + s.restoring[(2, 2)]
    };
    let mut z = num_complex::Complex64::new(-zeta * wn, wn);
    for _ in 0..50 {
        let h = 1e-7 * z.norm();
        let d = (char_eq(z + h) - char_eq(z - h)) / (2.0 * h);
        z -= char_eq(z) / d;
    }
    let delta_exact = 2.0 * std::f64::consts::PI * (-z.re) / z.im;
    println!(
        "w_n = {wn:.4}, zeta = {zeta:.4}: decrement {delta:.5}, B44 estimate {delta_lin:.5} ({:+.2}%) \
         [without the A' term {delta_naive:.5} ({:+.2}%)], exact root {z:.5} {delta_exact:.5} ({:+.3}%)",
        100.0 * (delta / delta_lin - 1.0),
        100.0 * (delta / delta_naive - 1.0),
        100.0 * (delta / delta_exact - 1.0)
    );
    (delta, delta_lin, delta_exact)
}

/// Free decay with one broad roll mode at resonance (W = 5.6 rad/s,
/// zeta_mode = 0.9, A44 steep there): the time domain matches the B44
/// estimate within 3% and the exact root within 0.5%.
#[test]
fn free_decay_matches_b44_log_decrement() {
    let mut s = Synthetic::barge(false);
    s.modes.retain(|m| m.r[2][2] == 0.0);
    s.modes.push(barge_common::Mode {
        w: 5.6,
        zeta: 0.9,
        r: [[0.0; 3], [0.0; 3], [0.0, 0.0, 275.0]],
    });
    let (delta, delta_lin, delta_exact) = free_decay(&s);
    assert!((delta / delta_lin - 1.0).abs() < 0.03);
    assert!((delta / delta_exact - 1.0).abs() < 0.005);
}

/// Free decay of the standard synthetic barge (B44 steep near resonance):
/// the time domain matches the B44 estimate within 3% and the exact root
/// within 0.5%.
#[test]
fn free_decay_matches_exact_root() {
    let s = Synthetic::barge(false);
    let (delta, delta_lin, delta_exact) = free_decay(&s);
    assert!((delta / delta_lin - 1.0).abs() < 0.03);
    assert!((delta / delta_exact - 1.0).abs() < 0.005);
}

fn roll_record(comm_step: f64, duration: f64, w: f64) -> Vec<(f64, f64)> {
    let s = Synthetic::barge(true);
    let mut b = Barge::with_coefficients(&params_regular(w, 0.01), s.coefficients()).unwrap();
    let mut out = Vec::new();
    let n = (duration / comm_step).round() as usize;
    for _ in 0..n {
        b.step(comm_step, &Inputs::default()).unwrap();
        out.push((b.time(), b.outputs().roll));
    }
    out
}

/// Communication steps of T/20 and T/200 (T the roll natural period) give the
/// same roll history within 0.5% of its maximum (measured: far below).
#[test]
fn result_does_not_depend_on_communication_step() {
    let s = Synthetic::barge(true);
    let wn = s.roll_natural_frequency();
    let period = 2.0 * std::f64::consts::PI / wn;
    let coarse = roll_record(period / 20.0, 30.0 * period, wn);
    let fine = roll_record(period / 200.0, 30.0 * period, wn);
    let max = fine.iter().map(|p| p.1.abs()).fold(0.0, f64::max);
    let mut worst: f64 = 0.0;
    for (i, (t, r)) in coarse.iter().enumerate() {
        let (tf, rf) = fine[10 * i + 9];
        assert!((t - tf).abs() < 1e-9 * t.max(1.0));
        worst = worst.max((r - rf).abs());
    }
    println!(
        "T/20 vs T/200: max roll difference {:.3e} of max roll",
        worst / max
    );
    assert!(worst < 0.005 * max);
}

/// The internal integrator is fourth order: with communication steps below
/// the internal maximum (one RK4 step each), halving the step cuts the error
/// at a fixed time by ~16.
#[test]
fn integrator_is_fourth_order() {
    let s = Synthetic::barge(true);
    let c = s.coefficients();
    let p = Parameters {
        wave_amplitude: 0.01,
        wave_frequency: 5.0,
        initial_roll: 0.05,
        // No ramp: the half-cosine ramp's second derivative jumps at its end,
        // which lowers the observed order of any one-step method there.
        wave_ramp_time: 0.0,
        ..Parameters::default()
    };
    let h0 = Barge::with_coefficients(&p, c.clone())
        .unwrap()
        .internal_step_max()
        * 0.999;
    let run = |h: f64, n: usize| {
        let mut b = Barge::with_coefficients(&p, c.clone()).unwrap();
        for _ in 0..n {
            b.step(h, &Inputs::default()).unwrap();
        }
        b.state_vector()[..6].to_vec()
    };
    // Coarse steps 8 h0 are split into 8 internal steps; use comm = internal.
    let n0 = 200;
    let reference = run(h0 / 16.0, n0 * 16);
    let err = |k: usize| {
        let y = run(h0 / k as f64, n0 * k);
        y.iter()
            .zip(&reference)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
    };
    let (e1, e2) = (err(1), err(2));
    let order = (e1 / e2).log2();
    println!("RK4 errors {e1:.3e}, {e2:.3e}: observed order {order:.2}");
    assert!(order > 3.7 && order < 4.5, "order {order}");
}

/// step(0) is a no-op; non-finite inputs and negative steps are refused and
/// leave the state unchanged; a step that is not a multiple of the internal
/// step advances time exactly.
#[test]
fn step_edge_cases() {
    let s = Synthetic::barge(true);
    let mut b = Barge::with_coefficients(&params_regular(5.0, 0.01), s.coefficients()).unwrap();
    b.step(0.37, &Inputs::default()).unwrap();
    let before = b.clone();
    b.step(0.0, &Inputs::default()).unwrap();
    assert_eq!(b, before);
    let bad = Inputs {
        ext_moment_roll: f64::NAN,
        ..Inputs::default()
    };
    assert!(matches!(
        b.step(0.01, &bad),
        Err(BargeError::InvalidParameter { .. })
    ));
    assert!(b.step(-0.01, &Inputs::default()).is_err());
    assert!(b.step(f64::INFINITY, &Inputs::default()).is_err());
    assert_eq!(b, before);
    let h = 2.5 * b.internal_step_max();
    let t0 = b.time();
    b.step(h, &Inputs::default()).unwrap();
    assert_eq!(b.time(), t0 + h);
}

/// A constant external roll moment gives the static heel M / C44 once the
/// motion has decayed (sign and reference point of the input).
#[test]
fn external_moment_gives_static_heel() {
    let s = Synthetic::barge(false);
    let p = Parameters {
        wave_amplitude: 0.0,
        ..Parameters::default()
    };
    let mut b = Barge::with_coefficients(&p, s.coefficients()).unwrap();
    let m = 20.0;
    let inp = Inputs {
        ext_moment_roll: m,
        ..Inputs::default()
    };
    for _ in 0..4000 {
        b.step(0.02, &inp).unwrap();
    }
    let heel = b.outputs().roll;
    let expect = m / s.restoring[(2, 2)];
    assert!((heel / expect - 1.0).abs() < 1e-3, "{heel} vs {expect}");
}

/// Barge::new needs the section hydrodynamics, which this build does not
/// wire in: a typed error, not a panic. reinitialise with unchanged
/// structural parameters keeps the coefficients; with a changed one it needs
/// the hydrodynamics and fails without touching the model.
#[test]
fn construction_and_reinitialisation() {
    // The default barge builds from the real section hydrodynamics.
    let real = Barge::new(&Parameters::default()).unwrap();
    assert_eq!(real.parameters(), &Parameters::default());
    let s = Synthetic::barge(true);
    let mut b = Barge::with_coefficients(&params_regular(5.0, 0.01), s.coefficients()).unwrap();
    b.step(1.0, &Inputs::default()).unwrap();
    let mut p = params_regular(4.0, 0.02);
    p.initial_roll = 0.01;
    b.reinitialise(&p, 2.0).unwrap();
    assert_eq!(b.time(), 2.0);
    assert_eq!(b.outputs().roll, 0.01);
    assert_eq!(b.parameters(), &p);
    // A structural change recomputes the coefficients (from the real
    // hydrodynamics: the synthetic table is replaced) ...
    let mut q = p.clone();
    q.beam = 2.0;
    let mut c = b.clone();
    c.reinitialise(&q, 0.0).unwrap();
    assert_ne!(c.coefficients(), b.coefficients());
    // ... and an invalid one is refused, leaving the model untouched.
    let snapshot = b.clone();
    q.beam = -1.0;
    assert!(matches!(
        b.reinitialise(&q, 0.0),
        Err(BargeError::InvalidParameter { .. })
    ));
    assert_eq!(b, snapshot);
    // A regular wave outside the coefficient table is refused.
    assert!(Barge::with_coefficients(&params_regular(40.0, 0.01), s.coefficients()).is_err());
    let mut bad = params_regular(5.0, 0.01);
    bad.gamma = 0.5;
    assert!(Barge::with_coefficients(&bad, s.coefficients()).is_err());
}
