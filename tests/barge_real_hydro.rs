//! The time-domain barge with the real section hydrodynamics (panel solver
//! coefficients, not the synthetic model): the radiation fit against the
//! table through Ogilvie's relations, regular-wave steady states against the
//! frequency-domain RAO, free roll decay against the linear damping, and the
//! initialisation time. Three barges: the default (B/T = 10, kg above the
//! waterline), a deep one (B/T = 2) and a shallow one (B/T = 20).
//!
//! Run with `cargo test --release --test barge_real_hydro -- --nocapture`
//! for the measured numbers.

mod barge_common;

use barge_common::harmonic_fit;
use num_complex::Complex64;
use vortex_barge::barge::{rao, Barge, Inputs, Parameters, SeaState};
use vortex_barge::cummins::kernel::ogilvie;

fn barge(beam_over_draft: f64) -> Parameters {
    let p = Parameters::default();
    Parameters {
        draft: p.beam / beam_over_draft,
        ..p
    }
}

fn cases() -> [(&'static str, Parameters); 3] {
    [
        ("default B/T = 10", Parameters::default()),
        ("B/T = 2", barge(2.0)),
        ("B/T = 20", barge(20.0)),
    ]
}

/// Barge::new succeeds for the three barges; the fit error (relative to the
/// element scale over the table, module docs of `cummins::fit`) is below the
/// brief's 2% for every element; and Ogilvie's relations evaluated
/// numerically on the fitted kernel K(t) (an independent route: time-domain
/// kernel, quadrature back to the frequency domain) reproduce the tabulated
/// A(w) and B(w) within 2% of the element scale at every table frequency.
/// Also reports the release init time of the default barge (brief: well
/// under 200 ms; asserted only loosely, at 1 s, as the machine is shared).
#[test]
fn fit_meets_ogilvie_two_percent_and_barge_initialises() {
    for (name, p) in cases() {
        let t0 = std::time::Instant::now();
        let b = Barge::new(&p).unwrap();
        let init = t0.elapsed();
        let rep = b.fit_report();
        println!(
            "{name}: Barge::new {:.1} ms, orders {:?}, {} states, fit error {:.3}%, passivity margin {:.1e}, fastest pole {:.2} rad/s",
            1e3 * init.as_secs_f64(),
            rep.orders,
            rep.n_states,
            100.0 * rep.worst_error(),
            rep.passivity_margin,
            b.radiation().fastest_pole()
        );
        if !cfg!(debug_assertions) {
            assert!(init.as_secs_f64() < 1.0, "init took {init:?}");
        }
        assert!(rep.worst_error() < 0.02);
        assert!(rep.passivity_margin >= -1e-4);
        let c = b.coefficients();
        let omega = &c.omega;
        // The slowest fitted pole sets how long the kernel must be sampled:
        // 40 of its decay times leave e^-40 of it.
        let dt = 0.002;
        let t_end = 120.0;
        let times: Vec<f64> = (0..=(t_end / dt) as usize).map(|i| dt * i as f64).collect();
        let kern: Vec<nalgebra::Matrix3<f64>> =
            times.iter().map(|&t| b.radiation().kernel(t)).collect();
        for (j, l) in [(0, 0), (1, 1), (2, 2), (0, 2)] {
            let k: Vec<f64> = kern.iter().map(|m| m[(j, l)]).collect();
            let back = ogilvie(&times, &k, omega).unwrap();
            let scale = |f: &dyn Fn(usize, usize) -> f64| {
                let m = |d| (0..omega.len()).map(|i| f(i, d).abs()).fold(0.0, f64::max);
                (m(j) * m(l)).sqrt()
            };
            let sa = scale(&|i, d| c.added_mass[i][(d, d)]);
            let sb = scale(&|i, d| c.damping[i][(d, d)]);
            let (mut ea, mut eb): (f64, f64) = (0.0, 0.0);
            for (i, (da, bb)) in back.iter().enumerate() {
                ea = ea.max((c.added_mass_inf[(j, l)] + da - c.added_mass[i][(j, l)]).abs() / sa);
                eb = eb.max((bb - c.damping[i][(j, l)]).abs() / sb);
            }
            println!(
                "  K{}{}: Ogilvie A error {:.3}%, B error {:.3}% of the element scale",
                j + 2,
                l + 2,
                100.0 * ea,
                100.0 * eb
            );
            assert!(ea < 0.02 && eb < 0.02, "K{}{}", j + 2, l + 2);
        }
    }
}

/// The one-DOF roll impedance with sway eliminated (no external sway force),
/// `Z(w) = Z44 - Z24^2 / Z22`, `Z_jk = C_jk - w^2 (M + A(w))_jk - i w B(w)_jk`
/// from the table, and the linear estimate of the free roll root from it:
/// the real `w_n` with `Re Z(w_n) = 0` (bisection), then the complex root by
/// Newton steps `z = w - Z(w) / Z'(w)` taken from the real frequency
/// `w = Re z` (the table is only known on the real axis), repeated until `w`
/// settles: the damping (B44 with the sway coupling) and the first-order
/// effect of the frequency dependence of A44, both at the damped natural
/// frequency. Returns `(w_n, root)`.
fn roll_root(c: &vortex_barge::barge::Coefficients) -> (f64, Complex64) {
    let z = |w: f64| {
        let (a, bb, _) = c.interpolate(w).unwrap();
        let zz = |j: usize, k: usize| {
            Complex64::new(
                c.restoring[(j, k)] - w * w * (c.mass[(j, k)] + a[(j, k)]),
                -w * bb[(j, k)],
            )
        };
        zz(2, 2) - zz(0, 2) * zz(2, 0) / zz(0, 0)
    };
    let (mut lo, mut hi) = (c.omega[1], c.omega[c.omega.len() - 2]);
    assert!(z(lo).re > 0.0 && z(hi).re < 0.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if z(mid).re > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let wn = 0.5 * (lo + hi);
    let mut w = wn;
    let mut root = Complex64::new(wn, 0.0);
    for _ in 0..20 {
        let h = 1e-3 * w;
        let dz = (z(w + h) - z(w - h)) / (2.0 * h);
        root = w - z(w) / dz;
        w = root.re;
    }
    (wn, root)
}

/// The roll RAO peak: the table frequency of largest |roll RAO|.
fn roll_peak(c: &vortex_barge::barge::Coefficients) -> f64 {
    let mut best = (0.0, 0.0);
    for &w in &c.omega {
        let r = rao(c, w).unwrap()[2].norm();
        if r > best.1 {
            best = (w, r);
        }
    }
    best.0
}

/// Steady-state sway (detrended), heave and roll amplitudes in regular waves
/// equal the frequency-domain RAO (`barge::rao`, tabulated A, B) within 1% at
/// five table frequencies including the roll RAO peak, and at both ends of
/// the table (the range of wave frequencies the model accepts: the lowest
/// end is where the heave added mass diverges logarithmically and a rational
/// fit is hardest); phases within 0.01 rad. Table frequencies, so the RAO needs no interpolation and the
/// comparison measures the fitted memory (and the integrator) only.
#[test]
fn regular_wave_steady_state_matches_rao() {
    for (name, p0) in cases() {
        let b0 = Barge::new(&p0).unwrap();
        let c = b0.coefficients().clone();
        let peak = roll_peak(&c);
        let decay = -roll_root(&c).1.im;
        let w_top = c.omega[c.omega.len() - 1];
        let nearest = |w: f64| {
            *c.omega
                .iter()
                .min_by(|a, b| (*a - w).abs().partial_cmp(&(*b - w).abs()).unwrap())
                .unwrap()
        };
        let freqs = [
            c.omega[0],
            nearest(0.3 * peak),
            nearest(0.6 * peak),
            nearest(0.85 * peak),
            peak,
            nearest((1.2 * peak).min(0.95 * w_top)),
            w_top,
        ];
        println!("{name}: roll RAO peak at {peak:.4} rad/s");
        for w in freqs {
            let a = 0.01;
            let p = Parameters {
                sea_state: SeaState::Regular,
                wave_frequency: w,
                wave_amplitude: a,
                wave_phase: 0.3,
                wave_ramp_time: 10.0,
                ..p0.clone()
            };
            let mut b = Barge::with_coefficients(&p, c.clone()).unwrap();
            let period = 2.0 * std::f64::consts::PI / w;
            let dt = period / 50.0;
            // Long enough for the lightly damped roll transient to die out
            // (to e^-15 of its start after the ramp), and for the slow
            // sway transient (no restoring, little damping at low frequency)
            // at least 40 periods.
            let run = (15.0 / decay + 50.0).max(40.0 * period);
            let n_total = ((p.wave_ramp_time + run) / dt) as usize;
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
            let e = Complex64::from_polar(a, 0.3);
            for j in 0..3 {
                let td = harmonic_fit(&t, &x[j], w);
                let fd = r[j] * e;
                let rel = (td.norm() - fd.norm()).abs() / fd.norm();
                let dphase = (td / fd).arg();
                println!(
                    "  w = {w:.3}: dof {j}: |td| = {:.5e}, |fd| = {:.5e}, rel diff {:.2e}, phase diff {:.2e}",
                    td.norm(),
                    fd.norm(),
                    rel,
                    dphase
                );
                assert!(
                    rel < 0.01,
                    "{name} w = {w} dof {j}: amplitude differs by {rel}"
                );
                assert!(
                    dphase.abs() < 0.01,
                    "{name} w = {w} dof {j}: phase {dphase}"
                );
            }
        }
    }
}

/// Free roll decay from 0.02 rad, no waves, against the linear damping from
/// the table at the natural frequency. Roll of `G` is coupled to sway by
/// `A24`, `B24` and sway has no restoring, so the one-DOF roll impedance is
/// `Z(w) = Z44 - Z24^2 / Z22`, `Z_jk = C_jk - w^2 (M + A)_jk - i w B_jk`
/// (sway eliminated with no external sway force). The estimate (see
/// [`roll_root`]) is the first-order complex root of `Z` about the real
/// frequency: `z = w - Z(w) / Z'(w)`; for an uncoupled roll that is the
/// decay rate `w B44 / (2 w (I + A44) + w^2 A44')` of
/// tests/barge_time_domain.rs, i.e. the B44 estimate with the first-order
/// effect of the frequency dependence of A44. Taken at `w = w_n` it is
/// within 0.7% for the default barge and B/T = 2 but about 4% off for the
/// heavily damped B/T = 20 (zeta about 0.1, where the second-order shift of
/// the damped frequency matters), hence it is evaluated at the damped
/// frequency (`w = Re z`, iterated). The naive uncoupled `B44 / (2 w (I +
/// A44))` is printed for comparison: the sway coupling changes it by a
/// factor of 3 for B/T = 2. Decrement `2 pi (-Im z) / Re z` within 3% of the time
/// domain's (the brief). Energy: the memory starts at rest and is passive,
/// so the mechanical energy never exceeds its initial value (asserted at
/// every step) and the roll peaks decrease.
#[test]
fn free_roll_decay_matches_linear_damping() {
    for (name, p0) in cases() {
        let p = Parameters {
            wave_amplitude: 0.0,
            initial_roll: 0.02,
            ..p0
        };
        let mut b = Barge::new(&p).unwrap();
        let c = b.coefficients().clone();
        let (wn, root) = roll_root(&c);
        let delta_lin = 2.0 * std::f64::consts::PI * (-root.im) / root.re;
        let e0 = b.mechanical_energy();
        let dt = 2.0 * std::f64::consts::PI / wn / 200.0;
        let (mut t, mut r) = (vec![0.0], vec![b.outputs().roll]);
        for _ in 0..(40.0 * 2.0 * std::f64::consts::PI / wn / dt) as usize {
            b.step(dt, &Inputs::default()).unwrap();
            let e = b.mechanical_energy();
            assert!(e <= e0 * (1.0 + 1e-9), "{name}: energy grew: {e} > {e0}");
            t.push(b.time());
            r.push(b.outputs().roll);
        }
        let mut peaks = Vec::new();
        for i in 1..r.len() - 1 {
            if r[i] > r[i - 1] && r[i] >= r[i + 1] && r[i] > 0.0 {
                let (a, bb, cc) = (r[i - 1], r[i], r[i + 1]);
                let d = 0.5 * (a - cc) / (a - 2.0 * bb + cc);
                peaks.push((t[i] + d * dt, bb - 0.25 * (a - cc) * d));
            }
        }
        assert!(peaks.len() >= 8, "{name}: {} peaks", peaks.len());
        for w in peaks.windows(2) {
            assert!(w[1].1 < w[0].1, "{name}: envelope grew");
        }
        let n = 5;
        let delta = (peaks[1].1 / peaks[1 + n].1).ln() / n as f64;
        let zeta_b44 = {
            let (a, bb, _) = c.interpolate(wn).unwrap();
            bb[(2, 2)] / (2.0 * wn * (c.mass[(2, 2)] + a[(2, 2)]))
        };
        println!(
            "{name}: w_n = {wn:.4} rad/s, root {root:.5}; decrement {delta:.5}, linear estimate {delta_lin:.5} ({:+.2}%), \
             [naive uncoupled B44 estimate {:.5}]",
            100.0 * (delta / delta_lin - 1.0),
            2.0 * std::f64::consts::PI * zeta_b44
        );
        assert!((delta / delta_lin - 1.0).abs() < 0.03, "{name}");
    }
}
