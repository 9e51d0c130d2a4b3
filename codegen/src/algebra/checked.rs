//! The products and sizes of polynomials checked against the limits of [`super::limits`]:
//! the operations a derivation from hostile input goes through.

use super::error::AlgebraError;
use super::limits::{add_work, MAX_PRODUCTS, MAX_TERMS};
use super::poly::Expr;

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
        add_work(products as u64);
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
