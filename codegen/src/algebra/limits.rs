//! The limits that bound the work of exact algebra on hostile input: terms of one polynomial,
//! term products of one multiplication, and a per-thread count of the products formed, which
//! a derivation reads to bound its total work.

use std::cell::Cell;

use super::poly::{AlgebraError, Expr};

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

/// Term products formed by [`Expr::checked_mul`] on this thread so far. A derivation reads it
/// before and during its work to bound the total, whatever the shape of the model.
pub fn work_done() -> u64 {
    WORK.with(Cell::get)
}

/// Records `products` term products formed outside [`Expr::checked_mul`].
pub(crate) fn add_work(products: u64) {
    WORK.with(|w| w.set(w.get().saturating_add(products)));
}

impl Expr {
    /// `self * rhs`, refused before any work when it would form more than [`MAX_PRODUCTS`]
    /// term products, or after when it holds more than [`MAX_TERMS`] terms.
    pub fn checked_mul(&self, rhs: &Expr) -> Result<Expr, AlgebraError> {
        self.count_product(rhs)?;
        (self * rhs).checked_size()
    }

    /// `sum_k a_k b_k`, each product refused and counted as [`Expr::checked_mul`] does, all
    /// summed in one accumulation (a dot product of a beam's velocities), the sum refused
    /// when it holds more than [`MAX_TERMS`] terms.
    pub(crate) fn checked_inner<'a>(
        pairs: impl Iterator<Item = (&'a Expr, &'a Expr)>,
    ) -> Result<Expr, AlgebraError> {
        let pairs: Vec<_> = pairs.collect();
        for (a, b) in &pairs {
            a.count_product(b)?;
        }
        Expr::sum_of_products(&pairs).checked_size()
    }

    /// Refuses `self * rhs` when it would form more than [`MAX_PRODUCTS`] term products, and
    /// records them as work otherwise.
    fn count_product(&self, rhs: &Expr) -> Result<(), AlgebraError> {
        let products = self.len().saturating_mul(rhs.len());
        if products > MAX_PRODUCTS {
            return Err(AlgebraError::TooLarge {
                what: format!(
                    "a product of a {}-term and a {}-term polynomial",
                    self.len(),
                    rhs.len()
                ),
                limit: MAX_PRODUCTS,
                unit: "term products",
            });
        }
        WORK.with(|w| w.set(w.get().saturating_add(products as u64)));
        Ok(())
    }

    /// The expression itself, or an error when it holds more than [`MAX_TERMS`] terms.
    pub fn checked_size(self) -> Result<Expr, AlgebraError> {
        if self.len() > MAX_TERMS {
            return Err(AlgebraError::TooLarge {
                what: format!("a polynomial of {} terms", self.len()),
                limit: MAX_TERMS,
                unit: "terms",
            });
        }
        Ok(self)
    }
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
