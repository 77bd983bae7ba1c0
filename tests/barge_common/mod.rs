//! Synthetic, physically consistent coefficients for the time-domain tests,
//! built independently of the code under test.
//!
//! The radiation transfer function is a sum of damped modes,
//! `K(s) = sum_m R_m s / (s^2 + 2 z_m W_m s + W_m^2)` with `R_m` symmetric
//! positive semi-definite, so everything is known in closed form
//! (`s = j w`, `D = (W^2 - w^2)^2 + (2 z W w)^2`):
//!
//! ```text
//! B(w)          = sum R_m 2 z W w^2 / D          (>= 0: passive)
//! A(w) - A(inf) = sum R_m (W^2 - w^2) / D        (Im K(jw) / w)
//! K(t)          = sum R_m e^{-z W t} [cos(wd t) - (z W / wd) sin(wd t)],  wd = W sqrt(1 - z^2)
//! ```
//!
//! The body is sized like the default model barge (beam 1 m, draught 0.1 m,
//! length 3.25 m, KG 0.3 m, roll radius of gyration 0.4 m): mass 333 kg,
//! roll inertia 53.3 kg m^2, heave stiffness rho g B L, roll stiffness
//! m g GM with GM = 0.583 m. Damping levels give a roll damping ratio of a
//! few percent, heave heavily damped, as for a shallow barge.
#![allow(dead_code)]

use nalgebra::Matrix3;
use num_complex::Complex64;
use vortex_barge::barge::Coefficients;

/// One damped radiation mode.
#[derive(Clone, Copy)]
pub struct Mode {
    pub w: f64,
    pub zeta: f64,
    pub r: [[f64; 3]; 3],
}

pub struct Synthetic {
    pub modes: Vec<Mode>,
    pub mass: Matrix3<f64>,
    pub restoring: Matrix3<f64>,
    pub a_inf: Matrix3<f64>,
}

fn sym(r22: f64, r33: f64, r44: f64, r24: f64) -> [[f64; 3]; 3] {
    [[r22, 0.0, r24], [0.0, r33, 0.0], [r24, 0.0, r44]]
}

impl Synthetic {
    /// Sway-roll coupled barge (`coupled = true`) or fully decoupled.
    pub fn barge(coupled: bool) -> Synthetic {
        let c = if coupled { 1.0 } else { 0.0 };
        let m = 1025.0 * 1.0 * 0.1 * 3.25;
        let inertia = m * 0.4 * 0.4;
        let gm = 0.05 + 1.0 / (12.0 * 0.1) - 0.3;
        Synthetic {
            modes: vec![
                Mode {
                    w: 4.5,
                    zeta: 0.5,
                    r: sym(1500.0, 0.0, 135.0, -200.0 * c),
                },
                Mode {
                    w: 9.0,
                    zeta: 0.3,
                    r: sym(800.0, 0.0, 60.0, 100.0 * c),
                },
                Mode {
                    w: 3.0,
                    zeta: 0.7,
                    r: sym(0.0, 20000.0, 0.0, 0.0),
                },
                Mode {
                    w: 7.0,
                    zeta: 0.4,
                    r: sym(0.0, 15000.0, 0.0, 0.0),
                },
            ],
            mass: Matrix3::from_diagonal(&nalgebra::Vector3::new(m, m, inertia)),
            restoring: Matrix3::from_diagonal(&nalgebra::Vector3::new(
                0.0,
                1025.0 * 9.81 * 1.0 * 3.25,
                m * 9.81 * gm,
            )),
            a_inf: Matrix3::new(60.0, 0.0, 5.0 * c, 0.0, 900.0, 0.0, 5.0 * c, 0.0, 8.0),
        }
    }

    /// `K(j w) = B + j w (A - A_inf)`.
    pub fn transfer(&self, w: f64) -> Matrix3<Complex64> {
        let s = Complex64::new(0.0, w);
        let mut k = Matrix3::from_element(Complex64::new(0.0, 0.0));
        for m in &self.modes {
            let h = s / (s * s + 2.0 * m.zeta * m.w * s + m.w * m.w);
            for j in 0..3 {
                for l in 0..3 {
                    k[(j, l)] += m.r[j][l] * h;
                }
            }
        }
        k
    }

    pub fn damping(&self, w: f64) -> Matrix3<f64> {
        self.transfer(w).map(|c| c.re)
    }

    pub fn added_mass(&self, w: f64) -> Matrix3<f64> {
        self.a_inf + self.transfer(w).map(|c| c.im / w)
    }

    pub fn kernel(&self, t: f64) -> Matrix3<f64> {
        let mut k = Matrix3::zeros();
        for m in &self.modes {
            let a = m.zeta * m.w;
            let wd = m.w * (1.0 - m.zeta * m.zeta).sqrt();
            let h = (-a * t).exp() * ((wd * t).cos() - a / wd * (wd * t).sin());
            for j in 0..3 {
                for l in 0..3 {
                    k[(j, l)] += m.r[j][l] * h;
                }
            }
        }
        k
    }

    /// Exciting forces per unit wave amplitude: Froude-Krylov-like long-wave
    /// limits (heave rho g B L, roll C44 times the wave slope k, sway growing
    /// like w^2) with the deep-water attenuation e^{-k T}.
    pub fn excitation(&self, w: f64) -> [Complex64; 3] {
        let k = w * w / 9.81;
        let att = (-k * 0.1).exp();
        let i = Complex64::i();
        [
            i * 1025.0 * 9.81 * 0.1 * 3.25 * k * att,
            Complex64::new(self.restoring[(1, 1)] * att, 0.0),
            i * self.restoring[(2, 2)] * k * att * Complex64::from_polar(1.0, -0.2 * w),
        ]
    }

    pub fn table_omega() -> Vec<f64> {
        (0..60).map(|i| 0.3 + 14.7 * i as f64 / 59.0).collect()
    }

    pub fn coefficients(&self) -> Coefficients {
        let omega = Self::table_omega();
        Coefficients {
            mass: self.mass,
            restoring: self.restoring,
            added_mass: omega.iter().map(|&w| self.added_mass(w)).collect(),
            damping: omega.iter().map(|&w| self.damping(w)).collect(),
            added_mass_inf: self.a_inf,
            excitation: omega.iter().map(|&w| self.excitation(w)).collect(),
            omega,
        }
    }

    /// Roll natural frequency: root of C44 = w^2 (I + A44(w)) by bisection.
    pub fn roll_natural_frequency(&self) -> f64 {
        let f = |w: f64| {
            self.restoring[(2, 2)] - w * w * (self.mass[(2, 2)] + self.added_mass(w)[(2, 2)])
        };
        let (mut lo, mut hi) = (1.0, 15.0);
        assert!(f(lo) > 0.0 && f(hi) < 0.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if f(mid) > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }
}

/// One-sided Welch PSD (per rad/s) of `x` sampled at `dt`, non-overlapping
/// Hann segments of `seg` samples, at bins `k = 1..k_max` (w_k = 2 pi k / (seg dt)).
/// Returns `(w_k, S_k, number of segments)`.
pub fn welch(x: &[f64], dt: f64, seg: usize, k_max: usize) -> (Vec<f64>, Vec<f64>, usize) {
    let nseg = x.len() / seg;
    let win: Vec<f64> = (0..seg)
        .map(|n| 0.5 * (1.0 - (2.0 * std::f64::consts::PI * n as f64 / seg as f64).cos()))
        .collect();
    let u: f64 = win.iter().map(|w| w * w).sum();
    let mut s = vec![0.0; k_max];
    for g in 0..nseg {
        let xs = &x[g * seg..(g + 1) * seg];
        let mean = xs.iter().sum::<f64>() / seg as f64;
        for (k, sk) in s.iter_mut().enumerate() {
            let th = 2.0 * std::f64::consts::PI * (k + 1) as f64 / seg as f64;
            let (mut re, mut im) = (0.0, 0.0);
            for (n, v) in xs.iter().enumerate() {
                let (sn, cn) = (th * n as f64).sin_cos();
                re += win[n] * (v - mean) * cn;
                im -= win[n] * (v - mean) * sn;
            }
            // Two-sided P(f) = dt |X|^2 / U; one-sided x2; per rad/s / (2 pi).
            *sk += 2.0 * dt * (re * re + im * im) / u / (2.0 * std::f64::consts::PI);
        }
    }
    let w = (1..=k_max)
        .map(|k| 2.0 * std::f64::consts::PI * k as f64 / (seg as f64 * dt))
        .collect();
    (w, s.iter().map(|v| v / nseg as f64).collect(), nseg)
}

/// Wilson-Hilferty approximation of the chi-square quantile with `nu`
/// degrees of freedom at standard-normal quantile `z`.
pub fn chi2_quantile(nu: f64, z: f64) -> f64 {
    let a = 2.0 / (9.0 * nu);
    nu * (1.0 - a + z * a.sqrt()).powi(3)
}

/// Least-squares fit of `c0 + c1 t + p cos(w t) + q sin(w t)` (the linear
/// term detrends a slow drift, e.g. the free sway); returns the complex
/// amplitude `p + i q` (so `x = Re{(p + i q) e^{-i w t}}`).
pub fn harmonic_fit(t: &[f64], x: &[f64], w: f64) -> Complex64 {
    let a = nalgebra::DMatrix::from_fn(t.len(), 4, |i, j| match j {
        0 => 1.0,
        1 => t[i],
        2 => (w * t[i]).cos(),
        _ => (w * t[i]).sin(),
    });
    let b = nalgebra::DVector::from_column_slice(x);
    let sol = a.svd(true, true).solve(&b, 1e-14).unwrap();
    Complex64::new(sol[2], sol[3])
}
