//! Narrow products, `n ≤ 3` columns: the critics' and actors' output
//! heads (`n` = 1 or the action's dimension) and a critic's action
//! gradient. A register tile would fill at most 3 of a vector's 16 lanes;
//! here each element of `C` is a dot product of a row of `A` (contiguous)
//! and a column of `B` (copied contiguous first), sixteen lanes at a time.
//!
//! The lanes are always sixteen partial sums, `s_l = Σ_{p ≡ l (mod 16)}
//! A[r, p]·B[p, j]` in `p` order (one AVX-512 vector, or two AVX2 ones),
//! then added pairwise in a fixed tree (l with l + 8, + 4, + 2, + 1), and
//! the start (bias or the old `C`) added last: the same bits on both units.

// std::arch intrinsics on pointers the caller checked.
#![allow(unsafe_code)]

use super::lanes::Lanes;
use super::Geometry;

/// The widest `C` taken in this form.
const MAX_N: usize = 3;
/// The longest column of `B` copied to the stack.
const MAX_K: usize = 512;
/// Partial sums per element, whatever the vector width.
const LANES: usize = 16;

/// Whether `g` takes the dot-product form: narrow, rows of `A` contiguous,
/// and enough `k` to pay for the sum of lanes (`examples/kernel_shapes`:
/// one column is faster here from k = 16, 2.2× at k = 64; three columns
/// from k = 32, at k = 16 twice as slow).
pub(super) fn suits(g: &Geometry) -> bool {
    g.n <= MAX_N && (g.n == 1 || g.k >= 32) && g.csa == 1 && g.k <= MAX_K
}

/// `C = init + A·B` for a `g` that `suits`, column by column.
#[inline(always)]
pub(super) unsafe fn columns<L: Lanes>(g: &Geometry) {
    let groups = LANES / L::N;
    let mut col = [0f32; MAX_K];
    for j in 0..g.n {
        // SAFETY: p < k, j < n inside the checked B; rows r < m of A and
        // C; loads past k are masked off (their addresses never touched).
        unsafe {
            for (p, x) in col[..g.k].iter_mut().enumerate() {
                *x = *g.b.add(p * g.rsb + j);
            }
            for r in 0..g.m {
                let a = g.a.add(r * g.rsa);
                let mut acc = [L::zero(); 2];
                let mut p0 = 0;
                while p0 + LANES <= g.k {
                    for (i, s) in acc.iter_mut().enumerate().take(groups) {
                        let off = p0 + i * L::N;
                        *s = L::fma(L::load(a.add(off)), L::load(col.as_ptr().add(off)), *s);
                    }
                    p0 += LANES;
                }
                if p0 < g.k {
                    for (i, s) in acc.iter_mut().enumerate().take(groups) {
                        let off = p0 + i * L::N;
                        let m = L::mask(g.k.saturating_sub(off));
                        let (pa, pc) = (a.wrapping_add(off), col.as_ptr().wrapping_add(off));
                        *s = L::fma(L::load_masked(pa, m), L::load_masked(pc, m), *s);
                    }
                }
                let s = L::sum16(acc);
                let c = g.c.add(r * g.rsc + j);
                *c = if g.accumulate {
                    *c + s
                } else if !g.bias.is_null() {
                    *g.bias.add(j) + s
                } else {
                    s
                };
            }
        }
    }
}
