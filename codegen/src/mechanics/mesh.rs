//! Element location on a mesh: the one rule that the reference evaluation, the interpreted
//! kernels and the emitted `locate` (see `emit::mesh`) all follow.

use crate::algebra::poly::AlgebraError;

use super::evaluate::Scalar;
use super::{EquationsOfMotion, RegionEquations};

/// The element that holds `x` among increasing `nodes` (the lower one at a shared node), and
/// whether `x` lies on the mesh at all; outside it the end element is returned, so that an
/// integrator's trial stage a little beyond the mesh still gets finite numbers.
///
/// Works for `f64` (where NaN lies outside every mesh, in element 0) and exact rationals alike.
pub fn locate<T: PartialOrd>(nodes: &[T], x: &T) -> (usize, bool) {
    let Some(last) = nodes.len().checked_sub(1) else {
        return (0, false);
    };
    let inside = *x >= nodes[0] && *x <= nodes[last];
    let inner = nodes.get(1..last).unwrap_or(&[]);
    (inner.iter().take_while(|b| *x > **b).count(), inside)
}

impl EquationsOfMotion {
    /// The mesh element that holds the selecting coordinate (the lower one at a shared node).
    pub fn element(
        &self,
        regions: &RegionEquations,
        env: &dyn Fn(&str) -> Option<f64>,
    ) -> Result<usize, AlgebraError> {
        self.element_of(regions, env)
    }

    /// [`EquationsOfMotion::element`] over any scalar; outside the mesh is an error.
    pub(crate) fn element_of<T: Scalar>(
        &self,
        regions: &RegionEquations,
        env: &dyn Fn(&str) -> Option<T>,
    ) -> Result<usize, AlgebraError> {
        let name = &self.coordinates[regions.coordinate].name.name;
        let value = env(name).ok_or_else(|| AlgebraError::Unbound { name: name.clone() })?;
        let nodes: Vec<T> = regions
            .breaks
            .iter()
            .map(|b| T::eval(b, env))
            .collect::<Result<_, _>>()?;
        match locate(&nodes, &value) {
            (e, true) => Ok(e),
            (_, false) => Err(AlgebraError::OutsideMesh {
                coordinate: name.clone(),
                value: value.to_f64(),
                lower: nodes.first().map_or(f64::NAN, T::to_f64),
                upper: nodes.last().map_or(f64::NAN, T::to_f64),
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::rational::Rational;

    #[test]
    fn locate_takes_the_lower_element_at_a_node_and_the_end_ones_outside() {
        let nodes = [0.0, 1.0, 2.0, 3.0];
        let cases = [
            (0.0, (0, true)),
            (0.5, (0, true)),
            (1.0, (0, true)),
            (1.0 + 1e-12, (1, true)),
            (2.0, (1, true)),
            (3.0, (2, true)),
            (3.5, (2, false)),
            (-0.1, (0, false)),
            (f64::NAN, (0, false)),
        ];
        for (x, want) in cases {
            assert_eq!(locate(&nodes, &x), want, "x = {x}");
        }
        assert_eq!(locate::<f64>(&[], &1.0), (0, false));
    }

    #[test]
    fn locate_is_exact_on_rationals() {
        let nodes: Vec<Rational> = (0..4).map(|k| Rational::new(k, 3).unwrap()).collect();
        assert_eq!(locate(&nodes, &Rational::new(1, 3).unwrap()), (0, true));
        assert_eq!(locate(&nodes, &Rational::new(2, 5).unwrap()), (1, true));
        assert_eq!(locate(&nodes, &Rational::integer(2)), (2, false));
    }
}
