//! Bilge-vortex force and moment on the barge (DBG88 eqs. 37-43).
//!
//! # Edge flow and the Morison form (eqs. 37-39)
//!
//! Each bilge sees, in the edge solver's local mapped plane
//! `ζ_loc = -(ζ - ζ_D)` ([`crate::edge_velocity`]), the attached edge flow
//! `W = U(t) ζ_loc` with
//!
//! ```text
//! U(t) = Re{ u_b e^{-iωt} } = |u_b| cos(ωt - arg u_b) = |u_b| sin θ,
//! θ = ωt - arg u_b + π/2,
//! ```
//!
//! (`cos x = sin(x + π/2)`), `u_b` the complex amplitude of the edge velocity
//! **relative to the body** (the mapped radiation velocities already are,
//! see [`crate::edge_velocity`]). For `U = Û sin θ` the isolated-edge
//! solution gives the edge force (eq. 2 with the `KC` exponent
//! `(3 - 2λ)/(2λ - 1) = 0` for the right-angled bilge, `λ = 3/2`)
//!
//! ```text
//! F_v(θ) = ½ ρ Û² L Ψ(θ),   Ψ ≈ Ā sin θ |sin θ| + π² B̄ cos θ,          (39)
//! ```
//!
//! `L = a_l l` (eq. 25), `Ā`, `B̄` from the edge solver (for the bilge its
//! stored 1000-cycle table [`crate::edge_vortex::bilge_coefficients`]; any
//! angle: [`crate::edge_vortex::morison_coefficients`]), passed in as
//! [`MorisonInput`], never hard-coded here. `F_v` is the
//! force on the wall along `+ξ_loc`, the direction of `U`: `Ā > 0` is a drag
//! on the body along the relative flow.
//!
//! # First harmonic (eqs. 41-43)
//!
//! `sin θ |sin θ|` has the first Fourier sine coefficient
//! `(2/π)∫_0^π sin³θ dθ = 8/(3π)` (no cosine part). With `sin θ ↔ u_b/|u_b|`
//! (the phasor of `U/Û`) and `cos θ = d(sin θ)/dθ ↔ -i u_b/|u_b|` (the
//! phasor of `(dU/dt)/(ωÛ)`), the first harmonic `F_1(t) = Re{F̂ e^{-iωt}}` is
//!
//! ```text
//! F̂ = ½ ρ L |u_b| u_b [ 8Ā/(3π) - i π² B̄ ] = κ |u_b| u_b.
//! ```
//!
//! # Force and moment on the barge (eqs. 19-22, 40)
//!
//! The edge force produces the force `Z_v = X + iY = F_v a_fv` and the moment
//! `M_r = F_v a_mv(y_r)` about the centreline point `(0, y_r)` on the section
//! ([`ConformalMap::a_fv`], [`ConformalMap::a_mv_about`], same local frame as
//! `u_b`). `F_v` is real, so the generalised force per unit length is
//! `F_v c` with `c = (Re a_fv, Im a_fv, a_mv(y_r))` (sway, heave, roll, all
//! positive in the conventions' senses); the barge of length `L_b` carries
//! `L_b F_v c` (strip theory). Both bilges are summed, each with its own
//! `u_b`, `a_fv`, `a_mv`.
//!
//! # Energy (sign check)
//!
//! In the rigid-lid limit Green's theorem gives `c_j = -u_Bj/2` (the
//! dipole pressure's generalised force is the mode's edge velocity: checked
//! for sway, `Re a_fv = -1/2`, `u_B2 = 1`, and for roll about any height in
//! `tests/vortex_force_energy.rs`), so the power of the vortex force on the
//! body, `L_b F_v Σ c_j V_j = -½ L_b F_v U`, has the mean
//! `-½ L_b <F_v U> = -½ L_b ½ ρ L Û³ Ā (4/(3π)) < 0`: the vortices take
//! energy out of the body's motion.

use crate::conformal::ConformalMap;
use crate::conventions::Bilge;
use num_complex::Complex64;
use std::f64::consts::PI;
use std::fmt;

/// Errors of this module.
#[derive(Debug, Clone, PartialEq)]
pub enum VortexForceError {
    /// A non-finite or out-of-range input.
    BadInput {
        /// Which input.
        name: &'static str,
        /// Its value.
        value: f64,
    },
}

impl fmt::Display for VortexForceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            VortexForceError::BadInput { name, value } => {
                write!(f, "vortex force: {name} = {value} is not valid")
            }
        }
    }
}

impl std::error::Error for VortexForceError {}

/// The Morison coefficients of eq. (39) for the bilge (from
/// [`crate::edge_vortex::bilge_coefficients`], the edge solver's stored
/// 1000-cycle run for `δ = π/2`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MorisonInput {
    /// Drag-like `Ā` (dissipative, `> 0`).
    pub a_bar: f64,
    /// Inertia-like `B̄`.
    pub b_bar: f64,
}

impl MorisonInput {
    /// From the edge solver's result.
    pub fn from_coefficients(c: &crate::edge_vortex::MorisonCoefficients) -> Self {
        MorisonInput {
            a_bar: c.a_bar,
            b_bar: c.b_bar,
        }
    }
}

/// The phase `θ` of the Morison form at time `t`: `U = |u_b| sin θ` with
/// `θ = ωt - arg u_b + π/2`.
pub fn morison_phase(u_b: Complex64, omega: f64, t: f64) -> f64 {
    omega * t - u_b.arg() + 0.5 * PI
}

/// Time-domain edge force `F_v(t)` (N/m, along `+ξ_loc`) of eq. (39) for
/// the edge velocity `U(t) = Re{u_b e^{-iωt}}`, length scale `length_scale`
/// (`L`, m), density `rho`.
pub fn edge_force_time(
    u_b: Complex64,
    omega: f64,
    t: f64,
    coeffs: &MorisonInput,
    rho: f64,
    length_scale: f64,
) -> f64 {
    let th = morison_phase(u_b, omega, t);
    let s = th.sin();
    let u = u_b.norm();
    0.5 * rho
        * u
        * u
        * length_scale
        * (coeffs.a_bar * s * s.abs() + PI * PI * coeffs.b_bar * th.cos())
}

/// The factor `κ = ½ ρ L [8Ā/(3π) - iπ² B̄]` of the first harmonic
/// `F̂ = κ |u_b| u_b`.
pub fn first_harmonic_factor(coeffs: &MorisonInput, rho: f64, length_scale: f64) -> Complex64 {
    0.5 * rho
        * length_scale
        * Complex64::new(8.0 * coeffs.a_bar / (3.0 * PI), -PI * PI * coeffs.b_bar)
}

/// First-harmonic complex amplitude `F̂` of the edge force (eqs. 41-43).
pub fn edge_force_first_harmonic(
    u_b: Complex64,
    coeffs: &MorisonInput,
    rho: f64,
    length_scale: f64,
) -> Complex64 {
    first_harmonic_factor(coeffs, rho, length_scale) * u_b.norm() * u_b
}

/// The geometry of the vortex forces on one barge: map length scale, the
/// generalised-force coefficients of both bilges about a reference height,
/// fluid density, barge length and Morison coefficients.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VortexForceModel {
    /// `L = a_l l` (m, eq. 25).
    pub length_scale: f64,
    /// `c = (Re a_fv, Im a_fv, a_mv(y_ref))` of the starboard and port bilge.
    pub coefficients: [[f64; 3]; 2],
    /// Reference height `y_ref` of the roll moment (crate coordinates).
    pub ref_y: f64,
    /// Water density (kg/m^3).
    pub rho: f64,
    /// Barge length (m): forces are per unit length times this.
    pub barge_length: f64,
    /// `Ā`, `B̄`.
    pub morison: MorisonInput,
}

impl VortexForceModel {
    /// Build from the map, the moment reference height `ref_y`, density,
    /// barge length and Morison coefficients.
    pub fn new(
        map: &ConformalMap,
        ref_y: f64,
        rho: f64,
        barge_length: f64,
        morison: MorisonInput,
    ) -> Result<Self, VortexForceError> {
        for (name, v) in [("rho", rho), ("barge_length", barge_length)] {
            if !(v.is_finite() && v > 0.0) {
                return Err(VortexForceError::BadInput { name, value: v });
            }
        }
        for (name, v) in [
            ("ref_y", ref_y),
            ("a_bar", morison.a_bar),
            ("b_bar", morison.b_bar),
        ] {
            if !v.is_finite() {
                return Err(VortexForceError::BadInput { name, value: v });
            }
        }
        let c = |b: Bilge| {
            let a = map.a_fv(b);
            [a.re, a.im, map.a_mv_about(b, ref_y)]
        };
        Ok(VortexForceModel {
            length_scale: map.length_scale(),
            coefficients: [c(Bilge::Starboard), c(Bilge::Port)],
            ref_y,
            rho,
            barge_length,
            morison,
        })
    }

    /// The same model with the roll moment about `y_new`
    /// (`a_mv(y) = a_mv(y_ref) + (y - y_ref) Re a_fv`).
    pub fn about(&self, y_new: f64) -> Self {
        let mut m = *self;
        for c in &mut m.coefficients {
            c[2] += (y_new - self.ref_y) * c[0];
        }
        m.ref_y = y_new;
        m
    }

    fn index(b: Bilge) -> usize {
        match b {
            Bilge::Starboard => 0,
            Bilge::Port => 1,
        }
    }

    /// Generalised force on the barge (sway N, heave N, roll N m about
    /// `ref_y`) at time `t` from the edge velocities `[starboard, port]`.
    pub fn force_time(&self, u_b: [Complex64; 2], omega: f64, t: f64) -> [f64; 3] {
        let mut f = [0.0; 3];
        for b in Bilge::ALL {
            let i = Self::index(b);
            let fv = edge_force_time(u_b[i], omega, t, &self.morison, self.rho, self.length_scale);
            for j in 0..3 {
                f[j] += self.barge_length * fv * self.coefficients[i][j];
            }
        }
        f
    }

    /// First-harmonic complex amplitude of the generalised force on the
    /// barge from the edge velocities `[starboard, port]`.
    pub fn force_first_harmonic(&self, u_b: [Complex64; 2]) -> [Complex64; 3] {
        let mut f = [Complex64::new(0.0, 0.0); 3];
        for b in Bilge::ALL {
            let i = Self::index(b);
            let fv = edge_force_first_harmonic(u_b[i], &self.morison, self.rho, self.length_scale);
            for j in 0..3 {
                f[j] += self.barge_length * fv * self.coefficients[i][j];
            }
        }
        f
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `U(t)` from the phase must equal `Re{u_b e^{-iωt}}`.
    #[test]
    fn phase_reproduces_edge_velocity() {
        let u = Complex64::new(-0.3, 0.7);
        let w = 2.3;
        for k in 0..20 {
            let t = 0.17 * k as f64;
            let direct = (u * Complex64::new(0.0, -w * t).exp()).re;
            let via = u.norm() * morison_phase(u, w, t).sin();
            assert!((direct - via).abs() < 1e-14);
        }
    }
}
