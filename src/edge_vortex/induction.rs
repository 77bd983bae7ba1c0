//! The mutual induction of the vortex blobs: the sum over the other vortices
//! in the velocity of each one (see [`crate::edge_vortex`] for the formula).
//!
//! For vortex `n` at `zeta_n = x_n + i y_n` the other vortices contribute
//! `sum_{m != n} (i Gamma_m / 2 pi) (a_nm - b_nm)` with the blob-regularised
//! kernels of the vortex and of its image,
//!
//! ```text
//! a = conj(d) / (|d|^2 + s^2),  d = zeta_n - zeta_m = dx + i dy,
//! b = conj(e) / (|e|^2 + s^2),  e = zeta_n - conj zeta_m = dx + i ey,  ey = y_n + y_m,
//! ```
//!
//! `s^2 = (c_n^2 + c_m^2)/2`. With `N_d = |d|^2 + s^2`, `N_e = |e|^2 + s^2`,
//! `G_m = Gamma_m / 2 pi` and `p = 1 / (N_d N_e)` (one division per pair for
//! both kernels: `1/N_d = N_e p`, `1/N_e = N_d p`),
//!
//! ```text
//! i G_m (a - b) = G_m p [ (dy N_e - ey N_d) + i dx (N_e - N_d) ],   N_e - N_d = 4 y_n y_m,
//! ```
//!
//! the imaginary part without the cancellation of `N_e - N_d`. `N_d`, `N_e`
//! and `p` are symmetric in `n, m` (`dx, dy` change sign, `ey` does not), so
//! one evaluation of a pair serves both vortices: `n` gets
//! `G_m (dy A - ey B) + i 4 y_n y_m G_m dx p` and `m` gets
//! `-G_n (dy A + ey B) - i 4 y_m y_n G_n dx p`, `A = N_e p`, `B = N_d p`
//! ([`Blobs::induce_all`]). The own image, `-Gamma_n y_n / (pi (4 y_n^2 +
//! c_n^2))`, is the term `m = n` of the `b` kernel (`d = 0`), added per
//! vortex. The single-vortex sum ([`Blobs::induced`], for the multirate
//! sub-steps) runs over all `m` including `n`, whose term is exactly that
//! image. For it to stay finite every half squared core is floored at
//! `(1e-12 L)^2` (`L` the map's length scale), far below any core the
//! shedding rules make (of the order of a release distance), so point
//! vortices (core 0) get their exact image to round-off. The product
//! `N_d N_e` bounds the dynamic range: separations and cores must lie
//! between about 1e-75 and 1e75 (metres, the unit of `zeta`), far beyond
//! any flow the solver makes
//! (release distances of millimetres to metres); outside it the sums
//! overflow and the step reports a non-finite state.
//!
//! The vortices are copied into a structure of arrays padded with inert
//! blobs (zero strength, unit core, off the wall), and each sum runs in
//! [`LANES`] independent partial sums. The order of the additions is fixed by
//! this layout, not by the instruction set: the portable path (`wide`'s
//! 4-lane vectors, two SSE2 registers on x86-64) and the AVX path (one
//! 256-bit register, chosen at run time where the CPU has it) do the same
//! operations on the same lanes, without fused multiply-adds, so every
//! machine computes the same bits (a test checks it).

use std::f64::consts::PI;

use wide::f64x4;

use super::Vortex;

/// Independent partial sums per induced-velocity sum.
pub const LANES: usize = 4;

/// The vortices as a padded structure of arrays and the induction sums:
/// work buffers, rebuilt from the vortex list before each evaluation.
#[derive(Debug, Clone, Default)]
pub(super) struct Blobs {
    /// Number of (real) vortices loaded.
    n: usize,
    x: Vec<f64>,
    y: Vec<f64>,
    /// `G = Gamma / 2 pi`.
    g: Vec<f64>,
    /// `y G`.
    yg: Vec<f64>,
    /// Half the squared core, `c^2 / 2`.
    h: Vec<f64>,
    /// The sums of [`Self::induce_all`] (real, imaginary part).
    re: Vec<f64>,
    im: Vec<f64>,
}

/// Work buffers, not state: every two are equal (see `EdgeVortex`'s `==`).
impl PartialEq for Blobs {
    fn eq(&self, _: &Blobs) -> bool {
        true
    }
}

/// One lane group of a row of the pair sums (see [`Blobs::row_groups`]).
struct Group<'a> {
    x: &'a [f64; LANES],
    y: &'a [f64; LANES],
    g: &'a [f64; LANES],
    yg: &'a [f64; LANES],
    h: &'a [f64; LANES],
    re: &'a mut [f64; LANES],
    im: &'a mut [f64; LANES],
}

/// The lane group holding vortex `i + 1`: row `i` of the pair sums starts
/// there, at a whole group, so that every row loads and stores the sums at
/// the same aligned offsets (a store to a group is then read back by the
/// next row as one piece, without a store-forwarding stall).
fn first_group(i: usize) -> usize {
    (i + 1) / LANES * LANES
}

/// All bits set: the mask of a lane that counts.
const KEEP: f64 = f64::from_bits(u64::MAX);

/// The bit mask of the first group of row `i`: cleared for the lanes
/// `j <= i` (pairs counted by an earlier row, or the vortex itself, whose
/// `1/(N_d N_e)` the mask discards whatever it is), set otherwise.
fn first_mask(i: usize) -> [f64; LANES] {
    let start = first_group(i);
    std::array::from_fn(|l| if start + l > i { KEEP } else { 0.0 })
}

/// Buffer length for `n` vortices: a whole number of lane groups, and room
/// for a full group after the last one.
fn padded_len(n: usize) -> usize {
    n.div_ceil(LANES) * LANES + LANES
}

impl Blobs {
    /// Buffers for up to `n` vortices.
    pub(super) fn with_capacity(n: usize) -> Self {
        let mut b = Blobs::default();
        b.reserve(n);
        b
    }

    /// Make room for `n` vortices (allocates only if there is none).
    pub(super) fn reserve(&mut self, n: usize) {
        let len = padded_len(n);
        for v in self.buffers() {
            if v.capacity() < len {
                v.reserve_exact(len - v.len());
            }
        }
    }

    fn buffers(&mut self) -> [&mut Vec<f64>; 7] {
        [
            &mut self.x,
            &mut self.y,
            &mut self.g,
            &mut self.yg,
            &mut self.h,
            &mut self.re,
            &mut self.im,
        ]
    }

    /// Allocated length of the buffers (vortices).
    pub(super) fn capacity(&self) -> usize {
        self.x.capacity()
    }

    /// Copy `vs` in, padded with inert blobs; `length_scale` is the map's
    /// `L` (for the core floor).
    pub(super) fn load(&mut self, vs: &[Vortex], length_scale: f64) {
        let floor = (1e-12 * length_scale).powi(2);
        let len = padded_len(vs.len());
        self.n = vs.len();
        // Inert padding: zero strength, unit core, off the wall.
        for (v, pad) in self
            .buffers()
            .into_iter()
            .zip([0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0])
        {
            v.clear();
            v.resize(len, pad);
        }
        let inv2pi = 1.0 / (2.0 * PI);
        let slots = (self.x.iter_mut().zip(self.y.iter_mut()))
            .zip(self.g.iter_mut().zip(self.yg.iter_mut()))
            .zip(self.h.iter_mut());
        for ((((x, y), (g, yg)), h), v) in slots.zip(vs) {
            *x = v.position.re;
            *y = v.position.im;
            *g = v.gamma * inv2pi;
            *yg = v.position.im * *g;
            *h = (0.5 * v.core * v.core).max(floor);
        }
    }

    /// Copy the positions of `vs` in again (the vortices moved; strengths
    /// and cores are those of the last [`Self::load`]).
    pub(super) fn reload_positions(&mut self, vs: &[Vortex]) {
        let slots = (self.x.iter_mut().zip(self.y.iter_mut())).zip(self.yg.iter_mut().zip(&self.g));
        for (((x, y), (yg, g)), v) in slots.zip(vs) {
            *x = v.position.re;
            *y = v.position.im;
            *yg = v.position.im * g;
        }
    }

    /// `(re, im)` of the induction at vortex `i` computed by the last
    /// [`Self::induce_all`]: `sum_{m != i} (i G_m)(a_im - b_im)` plus the own
    /// image.
    pub(super) fn sum(&self, i: usize) -> (f64, f64) {
        (self.re[i], self.im[i])
    }

    /// The induction sums at every loaded vortex, each pair evaluated once
    /// (see the module docs); read them with [`Self::sum`].
    pub(super) fn induce_all(&mut self) {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx") {
                // SAFETY: the CPU supports AVX (checked just above).
                unsafe { self.induce_all_avx() };
                return;
            }
        }
        self.induce_all_lanes();
    }

    /// The lane groups of row `i` of the pair sums, from [`first_group`]
    /// to the end of the buffers: the other vortices' data and their sums.
    fn row_groups(&mut self, i: usize) -> impl Iterator<Item = Group<'_>> {
        let start = first_group(i);
        fn groups(v: &[f64], start: usize) -> std::slice::Iter<'_, [f64; LANES]> {
            v[start..].as_chunks::<LANES>().0.iter()
        }
        (groups(&self.x, start).zip(groups(&self.y, start)))
            .zip(groups(&self.g, start).zip(groups(&self.yg, start)))
            .zip(groups(&self.h, start))
            .zip(self.re[start..].as_chunks_mut::<LANES>().0)
            .zip(self.im[start..].as_chunks_mut::<LANES>().0)
            .map(|(((((x, y), (g, yg)), h), re), im)| Group {
                x,
                y,
                g,
                yg,
                h,
                re,
                im,
            })
    }

    /// [`Self::induce_all`] on `wide`'s portable 4-lane vectors.
    fn induce_all_lanes(&mut self) {
        let n = self.n;
        self.re.fill(0.0);
        self.im.fill(0.0);
        for i in 0..n {
            let (yi, hi, gi) = (self.y[i], self.h[i], self.g[i]);
            let (xv, yv) = (f64x4::splat(self.x[i]), f64x4::splat(yi));
            let (hv, gv, ygv) = (f64x4::splat(hi), f64x4::splat(gi), f64x4::splat(self.yg[i]));
            let mut acc_re = f64x4::ZERO;
            let mut acc_im = f64x4::ZERO;
            let mut mask = f64x4::from(first_mask(i));
            for Group {
                x,
                y,
                g,
                yg,
                h,
                re,
                im,
            } in self.row_groups(i)
            {
                let y = f64x4::from(*y);
                let dx = xv - f64x4::from(*x);
                let dy = yv - y;
                let ey = yv + y;
                let s2 = hv + f64x4::from(*h);
                let dx2 = dx * dx;
                let nd = dx2 + dy * dy + s2;
                let ne = dx2 + ey * ey + s2;
                let p = (f64x4::ONE / (nd * ne)) & mask;
                mask = f64x4::splat(KEEP);
                let t1 = dy * (ne * p);
                let t2 = ey * (nd * p);
                let w = dx * p;
                acc_re += f64x4::from(*g) * (t1 - t2);
                acc_im += w * f64x4::from(*yg);
                *re = (f64x4::from(*re) - gv * (t1 + t2)).to_array();
                *im = (f64x4::from(*im) - w * ygv).to_array();
            }
            self.finish_row(i, acc_re.to_array(), acc_im.to_array());
        }
    }

    /// [`Self::induce_all`] with 256-bit AVX registers: the same operations
    /// on the same lanes in the same order as [`Self::induce_all_lanes`] (no
    /// fused multiply-add), hence the same bits.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx")]
    fn induce_all_avx(&mut self) {
        use std::arch::x86_64::*;
        let n = self.n;
        self.re.fill(0.0);
        self.im.fill(0.0);
        let one = _mm256_set1_pd(1.0);
        let keep = _mm256_set1_pd(KEEP);
        for i in 0..n {
            let (yi, hi, gi) = (self.y[i], self.h[i], self.g[i]);
            let (xv, yv) = (_mm256_set1_pd(self.x[i]), _mm256_set1_pd(yi));
            let (hv, gv) = (_mm256_set1_pd(hi), _mm256_set1_pd(gi));
            let ygv = _mm256_set1_pd(self.yg[i]);
            let mut acc_re = _mm256_setzero_pd();
            let mut acc_im = _mm256_setzero_pd();
            let m0 = first_mask(i);
            // SAFETY: 4 contiguous f64.
            let mut mask = unsafe { _mm256_loadu_pd(m0.as_ptr()) };
            for Group {
                x,
                y,
                g,
                yg,
                h,
                re,
                im,
            } in self.row_groups(i)
            {
                // SAFETY: each is a reference to 4 contiguous f64 (unaligned
                // loads and stores).
                let (x, y, g, yg, h, r, m) = unsafe {
                    (
                        _mm256_loadu_pd(x.as_ptr()),
                        _mm256_loadu_pd(y.as_ptr()),
                        _mm256_loadu_pd(g.as_ptr()),
                        _mm256_loadu_pd(yg.as_ptr()),
                        _mm256_loadu_pd(h.as_ptr()),
                        _mm256_loadu_pd(re.as_ptr()),
                        _mm256_loadu_pd(im.as_ptr()),
                    )
                };
                let dx = _mm256_sub_pd(xv, x);
                let dy = _mm256_sub_pd(yv, y);
                let ey = _mm256_add_pd(yv, y);
                let s2 = _mm256_add_pd(hv, h);
                let dx2 = _mm256_mul_pd(dx, dx);
                let nd = _mm256_add_pd(_mm256_add_pd(dx2, _mm256_mul_pd(dy, dy)), s2);
                let ne = _mm256_add_pd(_mm256_add_pd(dx2, _mm256_mul_pd(ey, ey)), s2);
                let p = _mm256_and_pd(_mm256_div_pd(one, _mm256_mul_pd(nd, ne)), mask);
                mask = keep;
                let t1 = _mm256_mul_pd(dy, _mm256_mul_pd(ne, p));
                let t2 = _mm256_mul_pd(ey, _mm256_mul_pd(nd, p));
                let w = _mm256_mul_pd(dx, p);
                acc_re = _mm256_add_pd(acc_re, _mm256_mul_pd(g, _mm256_sub_pd(t1, t2)));
                acc_im = _mm256_add_pd(acc_im, _mm256_mul_pd(w, yg));
                let r = _mm256_sub_pd(r, _mm256_mul_pd(gv, _mm256_add_pd(t1, t2)));
                let m = _mm256_sub_pd(m, _mm256_mul_pd(w, ygv));
                // SAFETY: as above.
                unsafe {
                    _mm256_storeu_pd(re.as_mut_ptr(), r);
                    _mm256_storeu_pd(im.as_mut_ptr(), m);
                }
            }
            let (mut r, mut m) = ([0.0; LANES], [0.0; LANES]);
            // SAFETY: each array holds 4 f64 (unaligned stores).
            unsafe {
                _mm256_storeu_pd(r.as_mut_ptr(), acc_re);
                _mm256_storeu_pd(m.as_mut_ptr(), acc_im);
            }
            self.finish_row(i, r, m);
        }
    }

    /// Row `i` done: its own pairs' partial sums (fixed order), the own
    /// image, and the factor `4 y_i` of the imaginary part (the rows before
    /// it have already added their share).
    #[inline(always)]
    fn finish_row(&mut self, i: usize, re: [f64; LANES], im: [f64; LANES]) {
        let (yi, hi, gi) = (self.y[i], self.h[i], self.g[i]);
        let image = -2.0 * yi * gi / (4.0 * yi * yi + 2.0 * hi);
        let [r0, r1, r2, r3] = re;
        let [i0, i1, i2, i3] = im;
        self.re[i] += image + ((r0 + r1) + (r2 + r3));
        self.im[i] = 4.0 * yi * (self.im[i] + ((i0 + i1) + (i2 + i3)));
    }

    /// `(re, im)` of `sum_m (i G_m)(a_im - b_im)` at the position of blob `i`
    /// alone (the loaded vortex `i`), its own image included (the term
    /// `m = i`), on `wide`'s 4-lane vectors.
    pub(super) fn induced(&self, i: usize) -> (f64, f64) {
        let xi = f64x4::splat(self.x[i]);
        let yi = f64x4::splat(self.y[i]);
        let hi = f64x4::splat(self.h[i]);
        let mut re = f64x4::ZERO;
        let mut im = f64x4::ZERO;
        // The buffers' lengths are multiples of LANES (`load`): no remainder.
        let chunks = (self.x.as_chunks::<LANES>().0.iter())
            .zip(self.y.as_chunks::<LANES>().0)
            .zip(self.g.as_chunks::<LANES>().0)
            .zip(self.h.as_chunks::<LANES>().0);
        for (((x, y), g), h) in chunks {
            let (x, y) = (f64x4::from(*x), f64x4::from(*y));
            let dx = xi - x;
            let dy = yi - y;
            let ey = yi + y;
            let s2 = hi + f64x4::from(*h);
            let dx2 = dx * dx;
            let nd = dx2 + dy * dy + s2;
            let ne = dx2 + ey * ey + s2;
            let q = f64x4::from(*g) / (nd * ne);
            re += (dy * ne - ey * nd) * q;
            im += dx * y * q;
        }
        let [r0, r1, r2, r3] = re.to_array();
        let [i0, i1, i2, i3] = im.to_array();
        (
            (r0 + r1) + (r2 + r3),
            4.0 * self.y[i] * ((i0 + i1) + (i2 + i3)),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_complex::Complex64;

    fn blobs(n: usize, seed: u64) -> Vec<Vortex> {
        // A small linear congruential generator: reproducible positions,
        // strengths of both signs, cores from 0 (point vortices) up.
        let mut state = seed;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        (0..n)
            .map(|k| Vortex {
                position: Complex64::new(4.0 * next() - 2.0, 1e-3 + 2.0 * next()),
                gamma: 2.0 * next() - 1.0,
                core: if k % 5 == 0 { 0.0 } else { 0.1 * next() },
                segment: 0,
                birth: 0.0,
            })
            .collect()
    }

    /// The kernel against the plain complex formula of the module docs, with
    /// the own image written separately: agreement to round-off, for counts
    /// that do and do not fill the last lane group.
    #[test]
    fn induced_matches_the_complex_formula() {
        for n in [1usize, 3, 4, 7, 42] {
            let vs = blobs(n, n as u64);
            let mut b = Blobs::with_capacity(n);
            b.load(&vs, 1.0);
            for (i, vi) in vs.iter().enumerate() {
                let (zi, ci) = (vi.position, vi.core);
                let eta = zi.im;
                let mut w =
                    Complex64::new(-vi.gamma * eta / (PI * (4.0 * eta * eta + ci * ci)), 0.0);
                for (j, vj) in vs.iter().enumerate() {
                    if j == i {
                        continue;
                    }
                    let s2 = 0.5 * (ci * ci + vj.core * vj.core);
                    let d = zi - vj.position;
                    let e = zi - vj.position.conj();
                    let ab = d.conj() / (d.norm_sqr() + s2) - e.conj() / (e.norm_sqr() + s2);
                    w += Complex64::i() * ab * (vj.gamma / (2.0 * PI));
                }
                let scale = w.norm().max(1.0);
                b.induce_all();
                for (what, (re, im)) in [("single", b.induced(i)), ("all", b.sum(i))] {
                    assert!(
                        (re - w.re).abs() < 1e-12 * scale,
                        "{what} n {n} i {i}: re {re} vs {}",
                        w.re
                    );
                    assert!(
                        (im - w.im).abs() < 1e-12 * scale,
                        "{what} n {n} i {i}: im {im} vs {}",
                        w.im
                    );
                }
            }
        }
    }

    /// The AVX path and the portable lanes give the same bits (where the CPU
    /// has AVX; elsewhere there is only one path).
    #[test]
    fn avx_and_portable_lanes_agree_bitwise() {
        for n in [1usize, 5, 45] {
            let vs = blobs(n, 7);
            let mut b = Blobs::with_capacity(vs.len());
            b.load(&vs, 1.0);
            b.induce_all_lanes();
            let portable: Vec<(f64, f64)> = (0..n).map(|i| b.sum(i)).collect();
            b.induce_all();
            for (i, p) in portable.iter().enumerate() {
                let d = b.sum(i);
                assert_eq!(p.0.to_bits(), d.0.to_bits(), "re, n {n}, vortex {i}");
                assert_eq!(p.1.to_bits(), d.1.to_bits(), "im, n {n}, vortex {i}");
            }
        }
    }

    /// A point vortex (core 0) on a length scale so small that the floored
    /// core underflows to zero: its own pair (`1/0`) is masked, its image
    /// stays exact.
    #[test]
    fn point_vortex_at_tiny_scale_stays_finite() {
        let v = |x: f64, y: f64, gamma: f64| Vortex {
            position: Complex64::new(x, y),
            gamma,
            core: 0.0,
            segment: 0,
            birth: 0.0,
        };
        let vs = [v(0.0, 1e-60, 0.3), v(2e-60, 3e-60, -0.2)];
        let mut b = Blobs::with_capacity(2);
        b.load(&vs, 1e-200);
        b.induce_all();
        let (re, im) = b.sum(0);
        assert!(re.is_finite() && im.is_finite(), "{re} {im}");
        // Own image -Gamma/(4 pi eta) plus the other vortex's induction.
        let image = -0.3 / (4.0 * PI * 1e-60);
        assert!(re.abs() > 0.1 * image.abs(), "{re} vs image {image}");
    }
}
