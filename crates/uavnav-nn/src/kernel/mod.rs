//! The small-shape f32 matrix product every linear layer runs on:
//! `C[m×n] = init + A[m×k]·B[k×n]`, with `A` read one element at a time
//! (broadcast, so any strides do) and `B`, `C` row-major.
//!
//! Why our own: at these sizes (k and n from 1 to 64, m a batch of ~128 or
//! one observation) a general GEMM spends its time packing operands and in
//! edge tiles; here nothing is packed. A register tile holds `MR` rows of
//! `C` times `NV` vectors of columns; for each `p` it loads `NV` vectors of
//! row `p` of `B` and adds `A[r, p]·B[p, ·]` to every row `r` with one FMA
//! each. Columns beyond `n` are masked, so a narrow layer (n = 1..16) is one
//! partly filled vector, not a scalar edge loop. The three products of a
//! layer are all of this shape (`linear.rs`): the forward with the packed
//! `Wᵀ` as `B`, the input gradient with `W`, and the weight gradient with
//! `dyᵀ` (a strided `A`) and `x`.
//!
//! Each element of `C` is one chain of FMAs in `p` order (in the narrow
//! dot-product form, sixteen chains and a fixed tree), so a product is
//! deterministic and rounds the same on AVX-512 and AVX2. Other CPUs take
//! the general GEMM (`scalar::general_product`).

// std::arch intrinsics; every pointer offset is inside the operands the
// caller checked with `scalar::fits`.
#![allow(unsafe_code)]
// The generic kernel is instantiated only for x86's vector units.
#![cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]

mod dot;
mod lanes;
#[cfg(all(test, target_arch = "x86_64"))]
mod tests;

#[cfg(target_arch = "x86_64")]
use super::simd::{level, Level};
#[cfg(target_arch = "x86_64")]
use lanes::x86;
use lanes::{relu_v, tanh_v, Lanes};

/// What `C` starts from before `A·B` is added.
#[derive(Clone, Copy, Debug)]
pub enum Init<'a, T> {
    /// `C = A·B`.
    Zero,
    /// `C = 1·biasᵀ + A·B`: every row starts from `bias` (length `n`).
    Bias(&'a [T]),
    /// `C += A·B`.
    Accumulate,
}

/// What is applied to each element of `C` before it is stored: the
/// layer's activation, fused so that the output is written once. The
/// same operations in the same order as `fast_math::tanh_f32` and
/// `Activation::forward`, so the bits equal the unfused passes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Epilogue {
    None,
    Tanh,
    Relu,
}

/// One product `C[m×n] = then(init + A[m×k]·B[k×n])`: `A[r, p]` at
/// `a[r·rsa + p·csa]`, `B` and `C` row-major with row strides `rsb` and
/// `rsc`. Named fields, because a layer's three products differ only in
/// which operand goes where (`linear.rs`).
pub struct Product<'a, T> {
    pub m: usize,
    pub k: usize,
    pub n: usize,
    pub a: &'a [T],
    pub rsa: usize,
    pub csa: usize,
    pub b: &'a [T],
    pub rsb: usize,
    pub init: Init<'a, T>,
    pub then: Epilogue,
    pub c: &'a mut [T],
    pub rsc: usize,
}

/// Runs `p` (already checked by `scalar::product`) on the widest kernel
/// this CPU has; `false` if it has none (neither AVX-512F nor AVX2 + FMA),
/// and `p.c` is left untouched.
pub(crate) fn product_f32(p: &mut Product<f32>) -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        return product_on(level(), p);
    }
    #[allow(unreachable_code)]
    {
        let _ = p;
        false
    }
}

/// `product_f32` on a given vector unit (the tests run both).
#[cfg(target_arch = "x86_64")]
pub(crate) fn product_on(level: Level, p: &mut Product<f32>) -> bool {
    let g = Geometry::of(p);
    match level {
        // SAFETY: the CPU has the features (`level` checked them), and the
        // caller checked that every strided access of `p` is in bounds.
        Level::Avx512 => unsafe { product_avx512(&g) },
        Level::Avx2 => unsafe { product_avx2(&g) },
        Level::Base => return false,
    }
    true
}

/// The product as raw pointers and strides.
#[derive(Clone, Copy)]
struct Geometry {
    m: usize,
    k: usize,
    n: usize,
    a: *const f32,
    rsa: usize,
    csa: usize,
    b: *const f32,
    rsb: usize,
    /// Null unless the rows start from a bias.
    bias: *const f32,
    accumulate: bool,
    then: Epilogue,
    c: *mut f32,
    rsc: usize,
}

impl Geometry {
    fn of(p: &mut Product<f32>) -> Self {
        let (bias, accumulate) = match p.init {
            Init::Zero => (std::ptr::null(), false),
            Init::Bias(b) => (b.as_ptr(), false),
            Init::Accumulate => (std::ptr::null(), true),
        };
        Geometry {
            m: p.m,
            k: p.k,
            n: p.n,
            a: p.a.as_ptr(),
            rsa: p.rsa,
            csa: p.csa,
            b: p.b.as_ptr(),
            rsb: p.rsb,
            bias,
            accumulate,
            then: p.then,
            c: p.c.as_mut_ptr(),
            rsc: p.rsc,
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,fma")]
unsafe fn product_avx512(g: &Geometry) {
    // SAFETY: as `product_on`.
    unsafe { panels::<x86::Avx512>(g) }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn product_avx2(g: &Geometry) {
    // SAFETY: as `product_on`.
    unsafe { panels::<x86::Avx2>(g) }
}

/// The product, then the activation. A narrow `C` (the heads, a critic's
/// action gradient) takes the dot-product form (`dot.rs`); the rest, the
/// register tiles.
#[inline(always)]
unsafe fn panels<L: Lanes>(g: &Geometry) {
    // SAFETY (both): as `product_on`.
    unsafe {
        if dot::suits(g) {
            dot::columns::<L>(g);
        } else {
            tiles::<L>(g);
        }
        activate::<L>(g);
    }
}

/// Column panels of up to `PANEL` vectors; rows per tile chosen so the
/// accumulators, one row of `B` and a broadcast fit the register file
/// (32 registers with AVX-512, 16 with AVX2). Only a panel whose width is
/// not a whole number of vectors masks its last vector.
#[inline(always)]
unsafe fn tiles<L: Lanes>(g: &Geometry) {
    let width = L::PANEL * L::N;
    let mut j0 = 0;
    while j0 < g.n {
        let w = width.min(g.n - j0);
        let nv = w.div_ceil(L::N);
        let last = L::mask(w - (nv - 1) * L::N);
        let tail = w % L::N != 0;
        // SAFETY (the calls below): the tiles stay inside m × [j0, j0 + w).
        macro_rules! panel {
            ($nv:literal, $mr:literal) => {
                if tail {
                    rows::<L, $nv, $mr, true>(g, j0, last)
                } else {
                    rows::<L, $nv, $mr, false>(g, j0, last)
                }
            };
        }
        unsafe {
            match (L::PANEL, nv) {
                (4, 4) => panel!(4, 6),
                (4, 3) => panel!(3, 8),
                (4, 2) => panel!(2, 12),
                (4, 1) => panel!(1, 24),
                (_, 2) => panel!(2, 6),
                _ => panel!(1, 12),
            }
        }
        j0 += w;
    }
}

/// The activation, over C while it is still in cache. Not in the tile:
/// its constants there were hoisted above the product's loop and took the
/// registers the accumulators need (the kernel ran at half speed). No
/// closure in this loop either: one the compiler left un-inlined was
/// compiled without the vector unit's features, its intrinsics became
/// calls (40× slower). A `C` without padding is one run of `m·n` values,
/// so that no masked store of one row overlaps the next row's load (a
/// one-column `C` ran 7× slower row by row).
#[inline(always)]
unsafe fn activate<L: Lanes>(g: &Geometry) {
    let then = match g.then {
        Epilogue::None => return,
        then => then,
    };
    let (rows, width) = if g.rsc == g.n { (1, g.m * g.n) } else { (g.m, g.n) };
    for r in 0..rows {
        // SAFETY: row r < m, columns j..j + N inside the row's width (the
        // last vector masked to it).
        unsafe {
            let row = g.c.add(r * g.rsc);
            let mut j = 0;
            while j + L::N <= width {
                L::store(row.add(j), apply::<L>(then, L::load(row.add(j))));
                j += L::N;
            }
            if j < width {
                let m = L::mask(width - j);
                L::store_masked(row.add(j), apply::<L>(then, L::load_masked(row.add(j), m)), m);
            }
        }
    }
}

#[inline(always)]
unsafe fn apply<L: Lanes>(then: Epilogue, x: L::V) -> L::V {
    // SAFETY: register arithmetic only.
    unsafe {
        if then == Epilogue::Tanh {
            tanh_v::<L>(x)
        } else {
            relu_v::<L>(x)
        }
    }
}

/// All rows of one column panel: tiles of `MR` rows, then the remainder in
/// tiles of 16, 8, 4, 2 and 1. `TAIL`: the last of the `NV` vectors is
/// partial, its lanes `last`.
#[inline(always)]
unsafe fn rows<L: Lanes, const NV: usize, const MR: usize, const TAIL: bool>(g: &Geometry, j0: usize, last: L::M) {
    let mut i = 0;
    // SAFETY (all tiles): rows i..i + rows are below m.
    unsafe {
        while i + MR <= g.m {
            // The next tile's rows of A, a cache line at a time.
            if g.csa == 1 && i + 2 * MR <= g.m {
                for r in i + MR..i + 2 * MR {
                    let row = g.a.add(r * g.rsa);
                    let mut p = 0;
                    while p < g.k {
                        L::prefetch(row.add(p));
                        p += 16;
                    }
                }
            }
            tile::<L, NV, MR, TAIL>(g, i, j0, last);
            i += MR;
        }
        macro_rules! rest {
            ($($t:literal),*) => {$(
                if $t < MR && g.m - i >= $t {
                    tile::<L, NV, $t, TAIL>(g, i, j0, last);
                    i += $t;
                }
            )*};
        }
        rest!(16, 8, 4, 2, 1);
    }
    debug_assert_eq!(i, g.m);
}

/// Vector `v` of a tile's row at `p`: masked only if it is the partial last.
#[inline(always)]
unsafe fn load_v<L: Lanes, const NV: usize, const TAIL: bool>(p: *const f32, v: usize, last: L::M) -> L::V {
    // SAFETY: the caller's `p` holds N lanes, or those of `last`.
    unsafe {
        if TAIL && v == NV - 1 {
            L::load_masked(p, last)
        } else {
            L::load(p)
        }
    }
}

#[inline(always)]
unsafe fn store_v<L: Lanes, const NV: usize, const TAIL: bool>(p: *mut f32, x: L::V, v: usize, last: L::M) {
    // SAFETY: as `load_v`.
    unsafe {
        if TAIL && v == NV - 1 {
            L::store_masked(p, x, last)
        } else {
            L::store(p, x)
        }
    }
}

/// `C[i0..i0+MR, j0..j0+NV·N] (=|+=) init + A[i0.., ·]·B[·, j0..]`.
#[inline(always)]
unsafe fn tile<L: Lanes, const NV: usize, const MR: usize, const TAIL: bool>(
    g: &Geometry,
    i0: usize,
    j0: usize,
    last: L::M,
) {
    // SAFETY: every offset below is a row < m, a column < n or a p < k of
    // an operand the caller checked; masked lanes are not accessed.
    unsafe {
        let c = g.c.add(i0 * g.rsc + j0);
        let mut acc = [[L::zero(); NV]; MR];
        if g.accumulate {
            for (r, row) in acc.iter_mut().enumerate() {
                for (v, x) in row.iter_mut().enumerate() {
                    *x = load_v::<L, NV, TAIL>(c.add(r * g.rsc + v * L::N), v, last);
                }
            }
        } else if !g.bias.is_null() {
            for v in 0..NV {
                let bias = load_v::<L, NV, TAIL>(g.bias.add(j0 + v * L::N), v, last);
                for row in acc.iter_mut() {
                    row[v] = bias;
                }
            }
        }
        // One pointer per row of A and one into B, each moved once per p.
        let mut ap = [g.a; MR];
        for (r, p) in ap.iter_mut().enumerate() {
            *p = g.a.add((i0 + r) * g.rsa);
        }
        let mut bp = g.b.add(j0);
        for _ in 0..g.k {
            let mut bv = [L::zero(); NV];
            for (v, x) in bv.iter_mut().enumerate() {
                *x = load_v::<L, NV, TAIL>(bp.add(v * L::N), v, last);
            }
            for (row, p) in acc.iter_mut().zip(ap.iter_mut()) {
                let av = L::splat(*p);
                *p = p.add(g.csa);
                for (x, &bv) in row.iter_mut().zip(&bv) {
                    *x = L::fma(av, bv, *x);
                }
            }
            bp = bp.add(g.rsb);
        }
        for (r, row) in acc.iter().enumerate() {
            for (v, &x) in row.iter().enumerate() {
                store_v::<L, NV, TAIL>(c.add(r * g.rsc + v * L::N), x, v, last);
            }
        }
    }
}
