//! A mesh-size-generic assembly of element kernels: any number of elements from one element
//! kernel, into the runtime's arrow storage ([`crate::linalg`]).
//!
//! The emitted element kernels (`mass_and_rhs_element`, `mass_and_rhs_particle`, ...) take the
//! element's position `x_e` and length `h_e` as arguments and do not depend on the number of
//! elements, so the kernel of the eight-element model assembles a beam of 64 or 256 elements
//! just as well: this module holds the part that depends on `N` (which model coordinate each
//! element coordinate is, where the nodes are, which element holds the particle).

use crate::linalg::{ArrowMatrix, ArrowShape};

mod assembled;
mod compiled;
mod source;

pub use assembled::{AssembledMesh, StiffnessProduct};
pub use compiled::CompiledMesh;
pub use source::{ElementSource, ElementState, LocalTerms, RestState, Terms};

/// The field coordinates of a cubic Hermite element (two nodes, deflection and slope), as the
/// generated kernels lay them out.
pub(crate) const LOCAL: usize = flexlink_kernel_api::MeshLayout::FIELD_PER_ELEMENT;
/// The most element coordinates the fast scatter takes (the field's four and the border's).
const MAX_LOCAL: usize = 16;

/// A uniform mesh of cubic Hermite elements and where the element coordinates go.
#[derive(Clone, Debug, PartialEq)]
pub struct HermiteMesh {
    /// The number of elements.
    pub elements: usize,
    /// The mesh's first node.
    pub lower: f64,
    /// The element length.
    pub step: f64,
    /// The model index of the field's first coordinate.
    pub field_start: usize,
    /// The model indices of the element coordinates after the four of the field.
    pub others: Vec<usize>,
    /// The number of model coordinates.
    pub dimension: usize,
}

impl HermiteMesh {
    /// A mesh of `elements` elements over `lower..lower + span` whose field coordinates come
    /// first and whose other coordinates (`others` of them) follow: `2 elements + others`
    /// coordinates.
    pub fn field_first(elements: usize, lower: f64, span: f64, others: usize) -> HermiteMesh {
        HermiteMesh {
            elements,
            lower,
            step: span / elements as f64,
            field_start: 0,
            others: (2 * elements..2 * elements + others).collect(),
            dimension: 2 * elements + others,
        }
    }

    /// The arrow pattern of the assembled matrices.
    pub fn shape(&self) -> ArrowShape {
        ArrowShape::hermite(self.dimension, self.field_start, self.elements)
    }

    /// The model coordinate of element `e`'s coordinate `i`; `None` at the clamped node 0.
    #[inline]
    pub fn dof(&self, e: usize, i: usize) -> Option<usize> {
        if i < LOCAL {
            let node = e + i / 2;
            (node > 0).then(|| self.field_start + 2 * (node - 1) + i % 2)
        } else {
            self.others.get(i - LOCAL).copied()
        }
    }

    /// The start `x_e` of element `e`.
    #[inline]
    pub fn node(&self, e: usize) -> f64 {
        self.lower + e as f64 * self.step
    }

    /// The element holding `x`: the lower one at a shared node, the end ones outside the mesh
    /// (the rule of the emitted `element_of`).
    pub fn locate(&self, x: f64) -> usize {
        // The count of nodes `k` in `1..elements` below `x`, found from the nearest guess
        // rather than by a scan of the mesh: O(1) at any number of elements.
        let last = self.elements.saturating_sub(1);
        let guess = ((x - self.lower) / self.step).ceil() - 1.0;
        let mut e = if guess > 0.0 {
            (guess.min(last as f64)) as usize
        } else {
            0
        };
        // (A NaN `x` starts and stays at 0.)
        while e > 0 && x <= self.node(e) {
            e -= 1;
        }
        while e < last && x > self.node(e + 1) {
            e += 1;
        }
        e
    }

    /// Element `e`'s coordinates and velocities (zero at the clamped node) into `qe` and
    /// `qde`, which the element kernel then reads in place: built elsewhere and copied, arrays
    /// written entry by entry are read back as wider loads that wait for the stores.
    #[inline]
    pub fn gather<const NE: usize>(
        &self,
        (q, qd): (&[f64], &[f64]),
        e: usize,
        qe: &mut [f64; NE],
        qde: &mut [f64; NE],
    ) {
        // Local coordinate `i < 4` is model coordinate `field_start + 2 e + i - 2`.
        let lo = if e == 0 { 2 } else { 0 };
        let first = self.field_start + 2 * e;
        let field = LOCAL.min(NE);
        for (v, out) in [(q, qe), (qd, qde)] {
            out[..lo].fill(0.0);
            out[lo..field].copy_from_slice(&v[first + lo - 2..first + field - 2]);
            for (x, &g) in out[field..].iter_mut().zip(&self.others) {
                *x = v[g];
            }
        }
    }

    /// Element `e`'s values of the model vector `v` (zero at the clamped node) into `out`,
    /// one per element coordinate.
    #[inline]
    pub fn gather_slice(&self, v: &[f64], e: usize, out: &mut [f64]) {
        let lo = if e == 0 { 2 } else { 0 };
        let first = self.field_start + 2 * e;
        let field = LOCAL.min(out.len());
        out[..lo].fill(0.0);
        out[lo..field].copy_from_slice(&v[first + lo - 2..first + field - 2]);
        for (x, &g) in out[field..].iter_mut().zip(&self.others) {
            *x = v[g];
        }
    }

    /// Adds an element's symmetric matrix (read in its lower triangle) and vector to the
    /// model's, straight into the band, border rows and corner of `out_mass` when it has this
    /// mesh's pattern, entry by entry through [`ArrowMatrix::add_symmetric`] otherwise.
    #[inline]
    /// `mass` is row-major, `rhs.len()` by `rhs.len()` (an element matrix flattened).
    pub fn scatter(
        &self,
        e: usize,
        mass: &[f64],
        rhs: &[f64],
        out_mass: &mut ArrowMatrix,
        out_rhs: &mut [f64],
    ) {
        let ne = rhs.len();
        let shape = out_mass.shape();
        let bw = shape.bandwidth;
        let (nb, nr) = (shape.band_len, shape.dimension - shape.band_len);
        let fits = shape.band_start == self.field_start
            && nb == 2 * self.elements
            && bw >= LOCAL - 1
            && ne == LOCAL + self.others.len()
            && ne <= MAX_LOCAL;
        if !fits {
            return self.scatter_entries(e, mass, rhs, out_mass, out_rhs);
        }
        // Where each coordinate after the field sits in the border (`fits`: at most `ne`).
        let mut border = [0usize; MAX_LOCAL];
        for (r, &g) in self.others.iter().enumerate() {
            match out_mass.border_position(g) {
                Some(p) => border[r] = p,
                None => return self.scatter_entries(e, mass, rhs, out_mass, out_rhs),
            }
        }
        let lo = if e == 0 { 2 } else { 0 };
        // Local field coordinate `i` is band index `2 e + i - 2`.
        let first = 2 * e;
        let (band, cross, corner) = out_mass.parts_mut();
        for i in lo..LOCAL {
            let a = first + i - 2;
            out_rhs[self.field_start + a] += rhs[i];
            for j in lo..=i {
                band[a * (bw + 1) + (i - j)] += mass[i * ne + j];
            }
        }
        for (r, &g) in self.others.iter().enumerate() {
            let (row, p) = (LOCAL + r, border[r]);
            out_rhs[g] += rhs[row];
            let cross_row = &mut cross[p * nb..][..nb];
            for j in lo..LOCAL {
                cross_row[first + j - 2] += mass[row * ne + j];
            }
            for (c, &pc) in border[..=r].iter().enumerate() {
                corner[p.max(pc) * nr + p.min(pc)] += mass[row * ne + LOCAL + c];
            }
        }
    }

    /// [`HermiteMesh::scatter`] entry by entry, for any pattern.
    fn scatter_entries(
        &self,
        e: usize,
        mass: &[f64],
        rhs: &[f64],
        out_mass: &mut ArrowMatrix,
        out_rhs: &mut [f64],
    ) {
        let ne = rhs.len();
        for i in 0..ne {
            let Some(gi) = self.dof(e, i) else { continue };
            out_rhs[gi] += rhs[i];
            for j in 0..=i {
                if let Some(gj) = self.dof(e, j) {
                    out_mass.add_symmetric(gi, gj, mass[i * ne + j]);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::HermiteMesh;

    #[test]
    fn locate_follows_the_rule_of_the_emitted_element_of_at_every_node() {
        for (elements, lower, span) in
            [(1, 0.0, 1.0), (3, 0.0, 1.0), (7, -0.3, 2.1), (64, 0.1, 1.0)]
        {
            let mesh = HermiteMesh::field_first(elements, lower, span, 2);
            let scan = |x: f64| (1..elements).take_while(|&k| x > mesh.node(k)).count();
            let mut xs = vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY, lower - 1.0];
            for k in 0..=elements {
                let x = mesh.node(k);
                xs.extend([x, x.next_up(), x.next_down(), x + 0.37 * mesh.step]);
            }
            for x in xs {
                assert_eq!(mesh.locate(x), scan(x), "x = {x} on {elements} elements");
            }
        }
    }
}
