//! The time-domain edge-velocity model of `vortex_barge::edge_flow`: its
//! table (the same solve as the frequency-domain response), the state-space
//! fit, the time-domain consistency with the transfer functions, stability,
//! causality and `H(∞)`.

use vortex_barge::barge::hydro_link::{
    edge_flow_panels, edge_flow_solve, edge_flow_window, edge_flow_with, table_frequencies,
};
use vortex_barge::barge::Parameters;
use vortex_barge::response::{BargeSpec, ResponseModel};
use vortex_barge::vortex_force::MorisonInput;

type C64 = num_complex::Complex64;

fn spec_of(p: &Parameters, panels: usize) -> BargeSpec {
    p.response_spec(panels)
}

/// The FMU's table is the frequency-domain response's own solve: at a
/// table frequency the calibrated `edge_flow_solve` with the FMU's panel
/// count and window (`edge_flow_for`'s) and `ResponseModel::frequency` with
/// the same panel count give the same `u_B` to round-off (same matrices,
/// same extraction weights, same calibration; 1e-12 relative allows for the
/// thread split only).
#[test]
fn table_equals_response_model() {
    let p = Parameters::default();
    let omegas = table_frequencies(&p).unwrap();
    let w = omegas[20];
    let n = edge_flow_panels(&p).unwrap();
    let (t, _) = edge_flow_solve(&p, n, &[w, omegas[21]], &edge_flow_window(), true).unwrap();
    let morison = MorisonInput {
        a_bar: 1.0,
        b_bar: 0.0,
    };
    let m = ResponseModel::new(spec_of(&p, n), morison).unwrap();
    let d = m.frequency(w).unwrap();
    let scale = d
        .u_radiation
        .iter()
        .flatten()
        .map(|c| c.norm())
        .fold(0.0, f64::max);
    for i in 0..2 {
        for j in 0..3 {
            let e = (t.radiation[0][i][j] - d.u_radiation[i][j]).norm();
            assert!(e <= 1e-12 * scale, "radiation [{i}][{j}]: {e:e}");
        }
        let e = (t.diffraction[0][i] - d.u_diffraction[i]).norm();
        assert!(
            e <= 1e-12 * d.u_diffraction[i].norm(),
            "diffraction [{i}]: {e:e}"
        );
    }
    assert_eq!(t.length_scale, m.vortex().length_scale);
    assert_eq!(t.projection, m.vortex().coefficients);
    // Interpolation: exact at the nodes, the mean at the midpoint, None outside.
    assert_eq!(t.radiation_at(w).unwrap(), t.radiation[0]);
    assert_eq!(t.diffraction_at(omegas[21]).unwrap(), t.diffraction[1]);
    let mid = t.diffraction_at(0.5 * (w + omegas[21])).unwrap();
    let mean = (t.diffraction[0][1] + t.diffraction[1][1]) * 0.5;
    assert!((mid[1] - mean).norm() <= 1e-14 * mean.norm());
    assert!(t.radiation_at(0.99 * w).is_none());
    assert!(t.diffraction_at(f64::NAN).is_none());
    // Parity (crate::edge_velocity::EdgeVelocityTable): sway and roll about a
    // centreline point equal at both bilges, heave opposite.
    let r = t.radiation[0];
    let tol = 1e-9 * scale;
    assert!((r[0][0] - r[1][0]).norm() < tol && (r[0][2] - r[1][2]).norm() < tol);
    assert!((r[0][1] + r[1][1]).norm() < tol);
}

use std::sync::OnceLock;
use vortex_barge::barge::hydro_link::edge_flow_for;
use vortex_barge::edge_flow::{EdgeFlowModel, EdgeFlowReport, EdgeFlowTable, Pole};

/// The default barge (B/T = 10) and B/T = 2 and 20 at the same beam, KG
/// 0.3 m (positive GM for all three; GM does not enter the edge flow).
fn barge(bt: f64) -> Parameters {
    let d = Parameters::default();
    Parameters {
        draft: d.beam / bt,
        ..d
    }
}

struct Fitted {
    table: EdgeFlowTable,
    model: EdgeFlowModel,
    report: EdgeFlowReport,
}

fn fitted(bt: f64) -> &'static Fitted {
    static CELLS: [OnceLock<Fitted>; 4] = [
        OnceLock::new(),
        OnceLock::new(),
        OnceLock::new(),
        OnceLock::new(),
    ];
    let k = match bt {
        10.0 => 0,
        2.0 => 1,
        20.0 => 2,
        _ => 3,
    };
    CELLS[k].get_or_init(|| {
        let table = edge_flow_for(&barge(bt)).unwrap();
        let (model, report) = EdgeFlowModel::fit(&table).unwrap();
        Fitted {
            table,
            model,
            report,
        }
    })
}

/// The fit reproduces the table at every table frequency within 1% of each
/// element's scale `max_ω |H_ij|` (the target of the brief; the radiation
/// force fit of `cummins::fit` is held to 2%). Measured independently of the
/// fit's own report, from `transfer` against the table rows. B/T = 40 is the
/// case that needs poles up to twice the top of the table (`POLE_REJECT`).
#[test]
fn fit_reproduces_table() {
    for bt in [10.0, 2.0, 20.0, 40.0] {
        let f = fitted(bt);
        let mut worst = 0.0f64;
        for i in 0..2 {
            for j in 0..3 {
                let scale = f
                    .table
                    .radiation
                    .iter()
                    .map(|r| r[i][j].norm())
                    .fold(0.0, f64::max);
                for (k, &w) in f.table.omega.iter().enumerate() {
                    let h = f.model.transfer(w)[i][j];
                    let e = (h - f.table.radiation[k][i][j]).norm() / scale;
                    worst = worst.max(e);
                    assert!(e <= 0.01, "B/T {bt} [{i}][{j}] at {w}: {e:e}");
                }
            }
        }
        // The report states the same worst error.
        assert!((f.report.worst_error() - worst).abs() <= 1e-12);
        println!(
            "B/T {bt}: orders {:?}, {} states, worst error {:.4}%, fastest pole {:.2} (w_N {:.2})",
            f.report.orders,
            f.report.n_states,
            100.0 * worst,
            f.report.fastest_pole,
            f.report.omega_max
        );
        assert_eq!(f.model.n_states(), f.report.n_states);
    }
}

/// Stability: every pole strictly in the left half plane; none faster than
/// twice the top of the table (the FMU bounds its step by `|p| dt <= 1`,
/// so the poles must not be much faster than the motion it resolves).
#[test]
fn poles_stable_and_bounded() {
    for bt in [10.0, 2.0, 20.0, 40.0] {
        let f = fitted(bt);
        let w_n = *f.table.omega.last().unwrap();
        let mut fastest = 0.0f64;
        for j in 0..3 {
            for p in f.model.poles(j) {
                let (re, mag) = match *p {
                    Pole::Real(v) => (v, v.abs()),
                    Pole::Pair { sigma, beta } => {
                        assert!(beta > 0.0);
                        (sigma, sigma.hypot(beta))
                    }
                };
                assert!(re < 0.0, "B/T {bt}: unstable pole {p:?}");
                fastest = fastest.max(mag);
            }
        }
        assert!(fastest <= 2.0 * w_n, "B/T {bt}: {fastest} vs {w_n}");
        assert!((fastest - f.model.fastest_pole()).abs() <= 1e-12 * fastest);
    }
}

/// RK4 of `dz/dt` with the velocity evaluated at each stage time.
fn rk4_step(m: &EdgeFlowModel, z: &mut [f64], t: f64, h: f64, v: &dyn Fn(f64) -> [f64; 3]) {
    let n = z.len();
    let (mut k1, mut k2, mut k3, mut k4) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut tmp = vec![0.0; n];
    m.derivative(z, &v(t), &mut k1);
    for q in 0..n {
        tmp[q] = z[q] + 0.5 * h * k1[q];
    }
    m.derivative(&tmp, &v(t + 0.5 * h), &mut k2);
    for q in 0..n {
        tmp[q] = z[q] + 0.5 * h * k2[q];
    }
    m.derivative(&tmp, &v(t + 0.5 * h), &mut k3);
    for q in 0..n {
        tmp[q] = z[q] + h * k3[q];
    }
    m.derivative(&tmp, &v(t + h), &mut k4);
    for q in 0..n {
        z[q] += h / 6.0 * (k1[q] + 2.0 * k2[q] + 2.0 * k3[q] + k4[q]);
    }
}

/// Time domain against frequency domain: driven from rest by
/// `V_j(t) = Re{V̂_j e^{-iωt}}` in all three modes at once (RK4, 400 steps
/// per period, so the RK4 error `(ωh)^4/120 ~ 4e-9` is negligible), after
/// the transient (40 time constants of the slowest pole) the edge velocity
/// equals `Re{Σ_j H_ij(ω) V̂_j e^{-iωt}}` with `H` the **table** values at
/// three table frequencies, within 0.5% of its amplitude over a period; its
/// time derivative `edge_velocity_rate` equals the derivative of that
/// harmonic likewise.
#[test]
fn time_response_matches_transfer_functions() {
    let f = fitted(10.0);
    let m = &f.model;
    let slowest = (0..3)
        .flat_map(|j| m.poles(j).iter())
        .map(|p| match *p {
            Pole::Real(v) => v.abs(),
            Pole::Pair { sigma, .. } => sigma.abs(),
        })
        .fold(f64::INFINITY, f64::min);
    let vhat = [C64::new(1.0, 0.0), C64::new(0.0, 0.5), C64::new(0.3, -0.2)];
    for k in [5usize, 25, 50] {
        let w = f.table.omega[k];
        let period = 2.0 * std::f64::consts::PI / w;
        let h = period / 400.0;
        let v = |t: f64| {
            let e = C64::new(0.0, -w * t).exp();
            [0, 1, 2].map(|j| (vhat[j] * e).re)
        };
        let a = |t: f64| {
            let e = C64::new(0.0, -w * t).exp();
            [0, 1, 2].map(|j| (C64::new(0.0, -w) * vhat[j] * e).re)
        };
        let settle = 40.0 / slowest;
        let n_settle = (settle / period).ceil() as usize * 400;
        let mut z = vec![0.0; m.n_states()];
        let mut t = 0.0;
        for _ in 0..n_settle {
            rk4_step(m, &mut z, t, h, &v);
            t += h;
        }
        let uhat = [0, 1].map(|i| {
            (0..3)
                .map(|j| f.table.radiation[k][i][j] * vhat[j])
                .sum::<C64>()
        });
        let mut worst = [0.0f64; 2];
        for _ in 0..400 {
            rk4_step(m, &mut z, t, h, &v);
            t += h;
            let e = C64::new(0.0, -w * t).exp();
            let u = m.edge_velocity(&z, &v(t));
            let du = m.edge_velocity_rate(&z, &v(t), &a(t));
            for i in 0..2 {
                let exact = (uhat[i] * e).re;
                let rate = (C64::new(0.0, -w) * uhat[i] * e).re;
                worst[0] = worst[0].max((u[i] - exact).abs() / uhat[i].norm());
                worst[1] = worst[1].max((du[i] - rate).abs() / (w * uhat[i].norm()));
            }
        }
        println!(
            "w = {w:.3}: time vs frequency domain {:.4}% (rate {:.4}%)",
            100.0 * worst[0],
            100.0 * worst[1]
        );
        assert!(worst[0] <= 0.005 && worst[1] <= 0.005, "w {w}: {worst:?}");
    }
}

/// `H(∞)` two ways: exactly through the map (`radiation_inf_exact`, the
/// Keldysh-Sedov solution differentiated at the bilge) and by the panel
/// method with the `φ = 0` Green function through the same edge-velocity
/// extraction as the table (`radiation_inf_panel`). The panel values
/// converge to the exact ones: the error at 768 panels is under 0.15% of
/// each mode's value and at least halves from 384 (first-order panels:
/// measured ratio 3.5-4.2, error at 384 panels 0.1-0.35%). Independent facts: the exact values obey
/// the parity of `EdgeVelocityTable` (sway, roll equal at both bilges,
/// heave opposite) to 1e-9, and for B/T = 2 the heave value is exactly
/// `∓1`: the `φ = 0` heave problem of the half square is the full B x B
/// square translating in unbounded fluid, i.e. (rotated by 90°) the
/// rigid-lid sway problem of the same section, whose `u_B2 = 1` is exact
/// (`conformal::rigid_lid`).
#[test]
fn infinite_frequency_edge_velocity() {
    use vortex_barge::conformal::ConformalMap;
    use vortex_barge::edge_flow::{radiation_inf_exact, radiation_inf_panel};
    use vortex_barge::edge_velocity::{EdgeVelocityTable, WindowFit};
    use vortex_barge::section::Section;
    for bt in [10.0, 2.0, 20.0] {
        let p = barge(bt);
        let y_g = p.kg - p.draft;
        let map = ConformalMap::new(p.beam, p.draft).unwrap();
        let exact = radiation_inf_exact(&map, y_g).unwrap();
        for j in 0..3 {
            let sign = if j == 1 { -1.0 } else { 1.0 };
            assert!(
                (exact[0][j] - sign * exact[1][j]).abs() <= 1e-9 * exact[0][j].abs(),
                "B/T {bt} parity mode {j}: {exact:?}"
            );
        }
        if bt == 2.0 {
            assert!((exact[0][1] + 1.0).abs() < 1e-9 && (exact[1][1] - 1.0).abs() < 1e-9);
        }
        let panel = |n: usize| {
            let s = Section::rectangle(p.beam, p.draft, n).unwrap();
            let e = EdgeVelocityTable::for_section(&map, &s, y_g, &WindowFit::default()).unwrap();
            radiation_inf_panel(&s, &e, y_g).unwrap()
        };
        let (p384, p768) = (panel(384), panel(768));
        for i in 0..2 {
            for j in 0..3 {
                let e384 = (p384[i][j] - exact[i][j]).abs() / exact[i][j].abs();
                let e768 = (p768[i][j] - exact[i][j]).abs() / exact[i][j].abs();
                println!(
                    "B/T {bt} [{i}][{j}] exact {:.6}: panel 384 {e384:.2e}, 768 {e768:.2e}",
                    exact[i][j]
                );
                assert!(e768 <= 1.5e-3 && e768 <= 0.5 * e384, "B/T {bt} [{i}][{j}]");
            }
        }
        // The table carries the exact value.
        assert_eq!(fitted(bt).table.radiation_inf, exact);
    }
}

/// Causality: the impulse response of the state-space model (from its
/// blocks, `impulse_response`) against the table's by the Fourier
/// integrals of a causal real `h`, `F = H - H(∞) = ∫ h(τ) e^{iωτ} dτ`:
///
/// ```text
/// h(t) = (2/π) ∫_0^∞ Re F(ω) cos ωt dω = (2/π) ∫_0^∞ Im F(ω) sin ωt dω,   t > 0,
/// ```
///
/// over the table from its rows (linear in `ω` between them, integrated
/// exactly against `cos`/`sin`), outside it (`[0, ω_1]` and above `ω_N`)
/// from the fitted model, whose `Im F ~ h(0)/ω` tail beyond `Ω = 200 ω_N`
/// is added by its asymptote `h(0) cos(Ωt)/(Ωt)`. The cosine transform
/// tests `Re F`, the sine transform `Im F`: both giving the same `h` as
/// the model is the Kramers-Kronig consistency of the table's real and
/// imaginary parts with one causal response. Tolerance 2% of `max|h|`:
/// the fit error (0.2% of the scale) integrated over the table width and
/// the linear interpolation of the rows (measured below 1%).
#[test]
fn impulse_response_causal() {
    let f = fitted(10.0);
    let m = &f.model;
    let om = &f.table.omega;
    let nw = om.len();
    let w_n = om[nw - 1];
    let big = 200.0 * w_n;
    let pi = std::f64::consts::PI;
    // ∫_a^b (f_a + (f_b - f_a)(ω - a)/(b - a)) {cos, sin}(ωt) dω, exactly.
    let lin = |a: f64, b: f64, fa: f64, fb: f64, t: f64, cosine: bool| {
        let (sa, ca) = (a * t).sin_cos();
        let (sb, cb) = (b * t).sin_cos();
        let slope = (fb - fa) / (b - a);
        if cosine {
            let i0 = (sb - sa) / t;
            let i1 = (b - a) * sb / t + (cb - ca) / (t * t);
            fa * i0 + slope * i1
        } else {
            let j0 = (ca - cb) / t;
            let j1 = -(b - a) * cb / t + (sb - sa) / (t * t);
            fa * j0 + slope * j1
        }
    };
    // Fitted F on a fine grid, piecewise linear, between a and b.
    let fit_part = |a: f64, b: f64, i: usize, j: usize, t: f64, cosine: bool| {
        let n = (((b - a) * t / 0.05).ceil() as usize).max(((b - a) / 0.02).ceil() as usize);
        let mut s = 0.0;
        let val = |w: f64| {
            let h = m.transfer(w)[i][j] - f.table.radiation_inf[i][j];
            if cosine {
                h.re
            } else {
                h.im
            }
        };
        let mut fa = val(a);
        for q in 0..n {
            let (x0, x1) = (
                a + (b - a) * q as f64 / n as f64,
                a + (b - a) * (q + 1) as f64 / n as f64,
            );
            let fb = val(x1);
            s += lin(x0, x1, fa, fb, t, cosine);
            fa = fb;
        }
        s
    };
    let mut worst = 0.0f64;
    for i in 0..2 {
        for j in 0..3 {
            let ts: Vec<f64> = (1..=20).map(|k| 0.25 * k as f64).collect();
            let h_max = (0..400)
                .map(|k| m.impulse_response(0.01 * k as f64)[i][j].abs())
                .fold(0.0, f64::max);
            let h0 = m.impulse_response(0.0)[i][j];
            for &t in &ts {
                let mut hc = 0.0;
                let mut hs = 0.0;
                for k in 0..nw - 1 {
                    let (fa, fb) = (
                        f.table.radiation[k][i][j] - f.table.radiation_inf[i][j],
                        f.table.radiation[k + 1][i][j] - f.table.radiation_inf[i][j],
                    );
                    hc += lin(om[k], om[k + 1], fa.re, fb.re, t, true);
                    hs += lin(om[k], om[k + 1], fa.im, fb.im, t, false);
                }
                hc += fit_part(0.0, om[0], i, j, t, true) + fit_part(w_n, big, i, j, t, true);
                hs += fit_part(1e-9, om[0], i, j, t, false) + fit_part(w_n, big, i, j, t, false);
                hs += h0 * (big * t).cos() / (big * t);
                let (hc, hs) = (2.0 / pi * hc, 2.0 / pi * hs);
                let h = m.impulse_response(t)[i][j];
                let e = (hc - h).abs().max((hs - h).abs()) / h_max;
                worst = worst.max(e);
                assert!(e <= 0.02, "[{i}][{j}] t {t}: fit {h}, cos {hc}, sin {hs}");
            }
        }
    }
    println!(
        "impulse response: worst difference {:.3}% of max|h|",
        100.0 * worst
    );
}

/// The panel count of `edge_flow_for` and its calibration, for the default
/// barge against a 768-panel solve (default degree-6 window) over every 6th
/// table frequency: uncalibrated `u_B` within 1% of each element's scale
/// (measured 0.72%); calibrated within 0.2%, the fit's own accuracy target
/// (`EdgeFlowFitOptions::tolerance`), so table and fit together stay well
/// inside 1% (measured 0.07% radiation, 0.14% diffraction, against the
/// 768-panel values calibrated the same way, whose factor is 6e-4 from 1);
/// and the calibration's premise: the six `H(∞)` ratios exact/panel agree
/// with their mean within 5e-4 (measured 2.6e-4; a ratio off by that much
/// moves the table by 0.05%, inside the 0.2%). The init cost (table + fit)
/// is printed.
#[test]
fn panel_count_and_calibration() {
    use vortex_barge::barge::hydro_link::{
        edge_flow_calibrated, edge_flow_panels, edge_flow_solve, edge_flow_window,
    };
    use vortex_barge::conformal::ConformalMap;
    use vortex_barge::edge_flow::radiation_inf_panel;
    use vortex_barge::edge_velocity::EdgeVelocityTable;
    use vortex_barge::section::Section;
    assert_eq!(edge_flow_panels(&barge(2.0)).unwrap(), 96);
    assert_eq!(edge_flow_panels(&barge(20.0)).unwrap(), 192);
    let p = barge(10.0);
    let n = edge_flow_panels(&p).unwrap();
    assert_eq!(n, 160);
    let t0 = std::time::Instant::now();
    let full = edge_flow_for(&p).unwrap();
    let t_table = t0.elapsed();
    let (_, rep) = EdgeFlowModel::fit(&full).unwrap();
    println!(
        "default barge: {n} panels, {} frequencies: table {:.0} ms, with fit {:.0} ms ({} states)",
        full.omega.len(),
        1e3 * t_table.as_secs_f64(),
        1e3 * t0.elapsed().as_secs_f64(),
        rep.n_states
    );
    let sub: Vec<f64> = table_frequencies(&p)
        .unwrap()
        .into_iter()
        .step_by(6)
        .collect();
    let window = edge_flow_window();
    let (cal, c) = edge_flow_solve(&p, n, &sub, &window, true).unwrap();
    let (raw, one) = edge_flow_solve(&p, n, &sub, &window, false).unwrap();
    assert_eq!(one, 1.0);
    let (reference, c768) = edge_flow_calibrated(&p, 768, &sub).unwrap();
    let raw768 = edge_flow_with(&p, 768, &sub).unwrap();
    assert!((c768 - 1.0).abs() < 1e-3, "{c768}");
    // The premise: one factor for all modes and bilges.
    let map = ConformalMap::new(p.beam, p.draft).unwrap();
    let s = Section::rectangle(p.beam, p.draft, n).unwrap();
    let e = EdgeVelocityTable::for_section(&map, &s, p.kg - p.draft, &window).unwrap();
    let pan = radiation_inf_panel(&s, &e, p.kg - p.draft).unwrap();
    let mut spread = 0.0f64;
    for (i, row) in pan.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            let r = cal.radiation_inf[i][j] / v;
            spread = spread.max((r - c).abs());
            assert!((r - c).abs() < 5e-4, "[{i}][{j}] ratio {r} vs {c}");
        }
    }
    println!("calibration factor {c:.5}, ratios within {spread:.1e} of it");
    let mut worst = [0.0f64; 3];
    for i in 0..2 {
        for j in 0..3 {
            let sc = raw768
                .radiation
                .iter()
                .map(|r| r[i][j].norm())
                .fold(0.0, f64::max);
            for k in 0..sub.len() {
                worst[0] =
                    worst[0].max((raw.radiation[k][i][j] - raw768.radiation[k][i][j]).norm() / sc);
                worst[1] = worst[1]
                    .max((cal.radiation[k][i][j] - reference.radiation[k][i][j]).norm() / sc);
            }
        }
        let sd = raw768
            .diffraction
            .iter()
            .map(|r| r[i].norm())
            .fold(0.0, f64::max);
        for k in 0..sub.len() {
            worst[0] = worst[0].max((raw.diffraction[k][i] - raw768.diffraction[k][i]).norm() / sd);
            worst[2] =
                worst[2].max((cal.diffraction[k][i] - reference.diffraction[k][i]).norm() / sd);
        }
    }
    println!(
        "u_B at {n} panels vs 768: raw {:.3}%, calibrated radiation {:.3}%, diffraction {:.3}% (factor {c:.5})",
        100.0 * worst[0],
        100.0 * worst[1],
        100.0 * worst[2]
    );
    assert!(
        worst[0] <= 0.01 && worst[1] <= 2e-3 && worst[2] <= 2e-3,
        "{worst:?}"
    );
}

/// `diffraction_at` / `radiation_at` (linear in re/im between the 60 table
/// frequencies) against direct solves at the midpoints of every other
/// interval, for the default barge and B/T = 2: within 1% of each element's
/// scale. Linear interpolation errs by `Δω² |F''| / 8`; `u_BD` turns with
/// the incident wave's phase `K B / 2 = ω² B / (2g)` (up to 6 rad at the top),
/// the fastest variation in the table (measured 0.24% and 0.48%).
#[test]
fn interpolation_between_table_frequencies() {
    use vortex_barge::barge::hydro_link::{edge_flow_panels, edge_flow_solve, edge_flow_window};
    for bt in [10.0, 2.0] {
        let p = barge(bt);
        let t = &fitted(bt).table;
        let mids: Vec<f64> = t
            .omega
            .windows(2)
            .step_by(2)
            .map(|w| 0.5 * (w[0] + w[1]))
            .collect();
        let n = edge_flow_panels(&p).unwrap();
        let (m, _) = edge_flow_solve(&p, n, &mids, &edge_flow_window(), true).unwrap();
        let (mut ed, mut er) = (0.0f64, 0.0f64);
        for i in 0..2 {
            let sd = t
                .diffraction
                .iter()
                .map(|r| r[i].norm())
                .fold(0.0, f64::max);
            for (k, &w) in mids.iter().enumerate() {
                ed = ed.max((t.diffraction_at(w).unwrap()[i] - m.diffraction[k][i]).norm() / sd);
            }
            for j in 0..3 {
                let sr = t
                    .radiation
                    .iter()
                    .map(|r| r[i][j].norm())
                    .fold(0.0, f64::max);
                for (k, &w) in mids.iter().enumerate() {
                    er = er
                        .max((t.radiation_at(w).unwrap()[i][j] - m.radiation[k][i][j]).norm() / sr);
                }
            }
        }
        println!(
            "B/T {bt}: interpolation error diffraction {:.3}%, radiation {:.3}%",
            100.0 * ed,
            100.0 * er
        );
        assert!(ed <= 0.01 && er <= 0.01, "B/T {bt}: {ed} {er}");
    }
}
