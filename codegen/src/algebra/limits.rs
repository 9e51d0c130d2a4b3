//! The limits that bound the work of exact algebra on hostile input: terms of one polynomial,
//! term products of one multiplication, a per-thread count of the products formed, which a
//! derivation reads to bound its total work, and the angles `sin` and `cos` expand.

use std::cell::Cell;

/// Most terms one canonical polynomial may hold. The largest energy of the models in `model/`
/// has a few hundred terms, that of a 256-element mesh 3,600; a typo such as `w^99` for `w`
/// reaches millions, and the limit turns that into an error instead of a computation that
/// never ends.
pub const MAX_TERMS: usize = 50_000;

/// Most term products one multiplication may form (the product of the two term counts): the
/// work of one product is bounded before it starts. The models in `model/` and the 256-element
/// mesh form at most 6,889.
pub const MAX_PRODUCTS: usize = 250_000;

thread_local! {
    static WORK: Cell<u64> = const { Cell::new(0) };
}

/// Term products formed by [`Expr::checked_mul`](super::poly::Expr::checked_mul) on this
/// thread so far. A derivation reads it
/// before and during its work to bound the total, whatever the shape of the model.
pub fn work_done() -> u64 {
    WORK.with(Cell::get)
}

/// Records `products` term products formed outside the checked products.
pub(crate) fn add_work(products: u64) {
    WORK.with(|w| w.set(w.get().saturating_add(products)));
}

/// The most terms a `k`-term polynomial to the power `n` can have: the monomials of degree `n`
/// in `k` variables, `C(n + k - 1, k - 1)` (saturating far above any limit).
pub(super) fn power_terms_bound(k: usize, n: u32) -> u128 {
    if k <= 1 || n == 0 {
        return 1;
    }
    let (n, r) = (u128::from(n), (k as u128 - 1).min(u128::from(n)));
    let mut c: u128 = 1;
    for i in 0..r {
        // Exact at every step: c * (n + k - 1 - i) / (i + 1) is C(n + k - 1, i + 1).
        c = c.saturating_mul(n + k as u128 - 1 - i) / (i + 1);
        if c > u128::from(u64::MAX) {
            return c;
        }
    }
    c
}

/// The largest `|n|` accepted for a term `n*s` of an angle: `cos(64*t)` is a polynomial of
/// degree 64 in `sin(t)` with coefficients near `2^63`.
pub const MAX_ANGLE_COEFFICIENT: u32 = 64;

/// The largest accepted bound `prod_i (|n_i| + 1)` on the number of terms of the expansion of
/// `sin` and `cos` of `sum_i n_i*s_i` together (14 symbols with coefficient 1, or `64*a + 64*b`).
pub const MAX_ANGLE_EXPANSION_TERMS: u64 = 1 << 14;
