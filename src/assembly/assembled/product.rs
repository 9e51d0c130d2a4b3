//! The choice between the plain and the compensated product of `K q`, made at each Newton
//! matrix from the rounding the plain product leaves there.

use crate::linalg::{ArrowLu, ArrowMatrix};

/// `K q` compensated only where a plain product's rounding would decide Newton's iterations.
///
/// A plain product leaves about `eps sum_j |K_ij q_j|` of rounding in row `i`. On a fine mesh
/// its terms cancel by ten orders of magnitude to the load (1024 elements: `|K| |q|` = 1e10 N
/// against 5e-3 N), and that noise, through Newton's matrix `J = M + c_q K + ..`, moves the
/// displacements by more than the tolerance: the iterations stall and the steps collapse
/// (docs/mesh.md, "Newton at 1024 elements"). On a coarse mesh the same noise moves them by
/// far less, and the compensated product (about four times the work) buys nothing.
///
/// So, at each Newton matrix and once Newton's tolerances are known
/// ([`AssembledMesh::set_newton_tolerance`]), the plain product's rounding at that matrix's
/// state, `d = fl(K q) - K q` (the compensated product as the exact one), is taken through
/// the matrix to the increment it causes, `z = J^-1 d`, and as the displacement `c_q z` (with
/// the largest `c_q` met: an acceleration converged on a short step is handed on to a longer
/// one) compared with the tolerance `atol + rtol |q_i|` row by row. The plain product is
/// taken while every row stays within [`ROUNDING_MARGIN`] of it; the compensated one
/// otherwise, and always before the first Newton matrix or without tolerances. The rounding
/// measured, not its bound `eps |K| |q|`: the bound, whose rows' errors all pull one way,
/// lies three orders of magnitude above it through `J^-1` (64 elements: 291 against 0.12
/// tolerances, in the hub angle's row). Each increment grows as `N^4` (`|K|` as `N^3`, the
/// element mass as `1 / N`): on the default slew's sag, 6.5e-4 tolerances at 8 elements, 0.12
/// at 64, 9.3 at 128 and 5.5e4 at 1024, so it compensates from about 128 elements on. The test costs two products and one arrow
/// `L U` per Newton matrix, which the element Jacobians' assembly outweighs.
#[derive(Clone, Debug)]
pub(super) struct ProductChoice {
    /// Newton's `(atol, rtol)` on the displacements.
    pub(super) tolerance: Option<(f64, f64)>,
    pub(super) compensated: bool,
    /// The largest `c_q` of a Newton matrix since the parameters were set.
    pub(super) c_q: f64,
    /// A copy of the last Newton matrix, factored for the test (made on first use).
    pub(super) lu: Option<ArrowLu>,
    /// The plain product's rounding, then the increment it causes.
    pub(super) noise: Vec<f64>,
    /// The compensated product.
    pub(super) exact: Vec<f64>,
    /// The last test's largest increment in units of the tolerance.
    pub(super) margin: f64,
}

/// How far below Newton's tolerance the increment of a plain product's rounding must stay
/// ([`ProductChoice`]): within it, the rounding moves the iterate by less than the iterations
/// are asked to resolve. (On the 64-element slew it measures 0.09 to 11 tolerances over the
/// run's 184 Newton matrices, 7 of them above 1; a margin of 4 would compensate 105 of 182.)
const ROUNDING_MARGIN: f64 = 1.0;

impl ProductChoice {
    /// Compensated until a Newton matrix and tolerances allow the test.
    pub(super) fn new(dimension: usize) -> Self {
        ProductChoice {
            tolerance: None,
            compensated: true,
            c_q: 0.0,
            lu: None,
            noise: vec![0.0; dimension],
            exact: vec![0.0; dimension],
            margin: f64::NAN,
        }
    }

    /// Chooses the product of `K q` for the iterations on the Newton matrix `j` just built at
    /// `q` with `c_q` ([`ProductChoice`]).
    pub(super) fn choose(
        &mut self,
        stiffness: Option<&ArrowMatrix>,
        q: &[f64],
        c_q: f64,
        j: &ArrowLu,
    ) {
        let product = self;
        let (Some((atol, rtol)), Some(k)) = (product.tolerance, stiffness) else {
            return;
        };
        product.c_q = product.c_q.max(c_q);
        let lu = product.lu.get_or_insert_with(|| ArrowLu::new(j.shape()));
        lu.combine(0.0, j, 1.0);
        let factored = j.norm().and_then(|norm| lu.factor(norm));
        if factored.is_err() {
            product.compensated = true;
            return;
        }
        // The rounding the plain product leaves at this state: what the compensated one keeps.
        let (noise, exact) = (&mut product.noise, &mut product.exact);
        noise.fill(0.0);
        exact.fill(0.0);
        k.mul_sub(q, noise);
        k.mul_sub_compensated(q, exact);
        noise
            .iter_mut()
            .zip(exact.iter())
            .for_each(|(d, e)| *d -= e);
        lu.solve_in_place(noise);
        let c_q = product.c_q;
        // A NaN counts as too large.
        let worst = noise
            .iter()
            .zip(q)
            .map(|(z, qi)| c_q * z.abs() / (atol + rtol * qi.abs()))
            .fold(
                0.0,
                |m: f64, v| if v.is_nan() { f64::INFINITY } else { m.max(v) },
            );
        product.margin = worst;
        product.compensated = ROUNDING_MARGIN * worst > 1.0;
    }
}

#[cfg(test)]
mod tests {
    use super::super::StiffnessProduct;
    use crate::kernels::BeamParticle8Mesh;
    use crate::linalg::ArrowLu;
    use flexlink_kernels::beam_particle_8 as k;

    /// The static sag of the cantilever under its own weight `rho_a g` (exact at the nodes),
    /// the particle at `u = 0.2`, the hub at rest.
    fn sag(elements: usize, (load, ei): (f64, f64)) -> Vec<f64> {
        let mut q = vec![0.0; 2 * elements + 2];
        for n in 1..=elements {
            let x = n as f64 / elements as f64;
            q[2 * n - 2] = -load * x * x * (6.0 - 4.0 * x + x * x) / (24.0 * ei);
            q[2 * n - 1] = -load * x * (3.0 - 3.0 * x + x * x) / (6.0 * ei);
        }
        q[2 * elements] = 0.2;
        q
    }

    /// The default slew's Newton matrix (HHT-alpha, `alpha = -0.1`, `h = 1e-3`, Newton's
    /// default tolerances) on the sag: the plain `K q` on 8 and 64 elements, the compensated
    /// one on 1024, whose rows cancel by eleven orders of magnitude
    /// (`the_compensated_product_keeps_what_the_stiffness_rows_cancel_to`); the residual is
    /// then bit for bit the one of the product chosen.
    #[test]
    fn k_q_is_compensated_where_a_plain_products_rounding_would_exceed_newtons_tolerance() {
        let params = [0.5, 20.0, 1.0, 0.1, 9.81];
        let (alpha, h) = (-0.1, 1e-3);
        let (beta, gamma) = ((1.0 - alpha) * (1.0 - alpha) / 4.0, 0.5 - alpha);
        for (elements, want) in [
            (8, StiffnessProduct::Plain),
            (64, StiffnessProduct::Plain),
            (128, StiffnessProduct::Compensated),
            (1024, StiffnessProduct::Compensated),
        ] {
            let model =
                BeamParticle8Mesh::with_elements(elements, k::Params::from_array(params)).unwrap();
            let mesh = model.mesh();
            let n = 2 * elements + 2;
            let q = sag(elements, (params[0] * params[4], params[1]));
            let (qd, x, inputs) = (vec![0.0; n], vec![0.0; n], [0.0; 2]);
            let mut lu = ArrowLu::new(&mesh.shape());
            mesh.newton_matrix(&q, &qd, &inputs, &x, (beta * h * h, gamma * h), &mut lu)
                .unwrap();
            assert_eq!(
                mesh.stiffness_product(),
                StiffnessProduct::Compensated,
                "without tolerances"
            );
            mesh.set_newton_tolerance(1e-12, 1e-10);
            mesh.newton_matrix(&q, &qd, &inputs, &x, (beta * h * h, gamma * h), &mut lu)
                .unwrap();
            let margin = mesh.work.borrow().product.margin;
            assert_eq!(mesh.stiffness_product(), want, "{elements}: {margin}");
            let mut residual = vec![0.0; n];
            mesh.residual(&q, &qd, &inputs, &x, &mut residual).unwrap();
            let mut guard = mesh.work.borrow_mut();
            let w = &mut *guard;
            mesh.assemble(w, &q, &qd, &inputs).unwrap();
            let stiffness = w.stiffness.as_ref().unwrap();
            let (mut plain, mut compensated) = (w.force.clone(), w.force.clone());
            stiffness.mul_sub(&q, &mut plain);
            stiffness.mul_sub_compensated(&q, &mut compensated);
            let chosen = match want {
                StiffnessProduct::Plain => &plain,
                StiffnessProduct::Compensated => &compensated,
            };
            assert!(residual.iter().zip(chosen).all(|(a, b)| *a == -b));
            assert_ne!(plain, compensated, "{elements} elements");
        }
    }
}
