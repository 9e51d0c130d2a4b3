//! The fixed part of a mesh's mass matrix factored once ([`WindowLdl`]): in the rotating frame
//! most of M does not change with the state, so each evaluation factors only the separator
//! of the particle's element and the border.

use flexlink_codegen::ir::Slot;

use super::super::source::{ElementSource, ElementState, RestState, Terms};
use super::{AssembledMesh, Particle, Window, Work};
use crate::linalg::{ArrowMatrix, WindowLdl};
use crate::model::EvalError;

impl<S: ElementSource> AssembledMesh<S> {
    /// The fixed part of M (every element's mass without its changing entries and without
    /// the border's corner) factored once per parameter set, when the source has kernels of
    /// the changing part and the changing entries lie in the border's corner.
    pub(super) fn ensure_window(&self, w: &mut Work) -> Result<(), EvalError> {
        if w.window.is_some() {
            return Ok(());
        }
        w.window = Some(None);
        let Some(changing) = self.source.mass_changing() else {
            return Ok(());
        };
        let field = crate::assembly::LOCAL;
        if changing.iter().any(|&(i, j)| i < field || j < field) || self.selecting.is_none() {
            return Ok(());
        }
        let mesh = &self.layout;
        let mut fixed = ArrowMatrix::new(&mesh.shape());
        let mut corner: Vec<(usize, usize, f64)> = Vec::new();
        let zeros = std::mem::take(&mut w.zeros);
        let z = &zeros[..mesh.dimension];
        let mut rhs = vec![0.0; mesh.dimension];
        let result = self.each_element(
            w,
            (Terms::MassRhs, Particle::Off),
            (z, z, None),
            &mut |w, e| {
                let ne = w.local.rhs.len();
                for i in field..ne {
                    for j in field..ne {
                        let v = std::mem::take(&mut w.local.mass[i * ne + j]);
                        let changes = changing.contains(&(i.min(j), i.max(j)));
                        if j > i || changes || v == 0.0 {
                            continue;
                        }
                        if let (Some(gi), Some(gj)) = (mesh.dof(e, i), mesh.dof(e, j)) {
                            match corner.iter_mut().find(|c| (c.0, c.1) == (gi, gj)) {
                                Some(c) => c.2 += v,
                                None => corner.push((gi, gj, v)),
                            }
                        }
                    }
                }
                for &(i, j) in changing {
                    w.local.mass[i * ne + j] = 0.0;
                    w.local.mass[j * ne + i] = 0.0;
                }
                mesh.scatter(e, &w.local.mass, &w.local.rhs, &mut fixed, &mut rhs);
            },
        );
        w.zeros = zeros;
        result?;
        let Ok(ldl) = WindowLdl::new(&fixed, 4) else {
            return Ok(());
        };
        let changing_model: Vec<(usize, usize)> = changing
            .iter()
            .filter_map(|&(i, j)| Some((mesh.dof(0, j)?, mesh.dof(0, i)?)))
            .collect();
        w.window = Some(Some(Window {
            ldl,
            corner,
            sums: vec![0.0; changing_model.len()],
            changing: changing_model,
            changes: vec![0.0; changing.len()],
            border_rhs: vec![0.0; mesh.others.len()],
            shared: vec![0.0; self.source.shared_len()],
        }));
        Ok(())
    }

    /// The accelerations by the factors of the fixed part of M: only the particle's element
    /// and the border change, so each call factors their separator. `Ok(false)` when an
    /// entry lies outside the window (a term outside the elements on the field), and the
    /// caller assembles M whole.
    pub(super) fn window_accelerations(
        &self,
        w: &mut Work,
        (q, qd, inputs): (&[f64], &[f64], &[f64]),
        out: &mut [f64],
    ) -> Result<bool, EvalError> {
        let Some(holder) = self.holder(q)? else {
            return Ok(false);
        };
        let mesh = &self.layout;
        let Work {
            local,
            qe,
            qde,
            qdde,
            window: Some(Some(win)),
            ..
        } = &mut *w
        else {
            return Ok(false);
        };
        let h = holder.element;
        // Element `h`'s field coordinates are band rows `2 h - 2 .. 2 h + 2`.
        if win.ldl.begin((2 * h).saturating_sub(2)..2 * h + 2).is_err() {
            return Ok(false);
        }
        out.fill(0.0);
        let ldl = &mut win.ldl;
        self.source.rest(
            Terms::MassRhs,
            RestState {
                q,
                qd,
                inputs,
                qdd: q,
            },
            &mut |slot, v| match slot {
                Slot::Mass(i, j) => ldl.add_symmetric(i, j, v),
                Slot::Rhs(i) => out[i] += v,
                _ => {}
            },
        )?;
        // What every element shares (the hub angle's sine and cosine, ...), once.
        mesh.gather_slice(q, 0, qe);
        mesh.gather_slice(qd, 0, qde);
        let first = ElementState {
            x_e: mesh.node(0),
            h_e: mesh.step,
            q: qe,
            qd: qde,
            qdd: qdde,
        };
        self.source.shared(&first, &mut win.shared);
        win.sums.fill(0.0);
        win.border_rhs.fill(0.0);
        let ne = local.rhs.len();
        let field = crate::assembly::LOCAL;
        for e in 0..mesh.elements {
            mesh.gather_slice(q, e, qe);
            mesh.gather_slice(qd, e, qde);
            let at = ElementState {
                x_e: mesh.node(e),
                h_e: mesh.step,
                q: qe,
                qd: qde,
                qdd: qdde,
            };
            self.source
                .changing(&at, &win.shared, &mut local.rhs, &mut win.changes);
            // Local field coordinate `i` is model coordinate `field_start + 2 e + i - 2`
            // (none at the clamped node); the border's terms are summed apart, added once.
            let lo = if e == 0 { 2 } else { 0 };
            let first = mesh.field_start + 2 * e;
            for (o, r) in out[first + lo - 2..first + 2]
                .iter_mut()
                .zip(&local.rhs[lo..field])
            {
                *o += r;
            }
            for (b, r) in win.border_rhs.iter_mut().zip(&local.rhs[field..]) {
                *b += r;
            }
            for (s, c) in win.sums.iter_mut().zip(&win.changes) {
                *s += c;
            }
            if e == h {
                local.clear(Terms::MassRhs);
                self.source.particle(Terms::MassRhs, &at, local)?;
                for i in 0..ne {
                    let Some(g) = mesh.dof(e, i) else { continue };
                    out[g] += local.rhs[i];
                    for j in 0..=i {
                        if let Some(k) = mesh.dof(e, j) {
                            win.ldl.add_symmetric(g, k, local.mass[i * ne + j]);
                        }
                    }
                }
            }
        }
        for (&g, v) in mesh.others.iter().zip(&win.border_rhs) {
            out[g] += v;
        }
        for (&(i, j), v) in win.changing.iter().zip(&win.sums) {
            win.ldl.add_symmetric(i, j, *v);
        }
        for &(i, j, v) in &win.corner {
            win.ldl.add_symmetric(i, j, v);
        }
        if win.ldl.has_outside() {
            return Ok(false);
        }
        if let Some(k) = &w.stiffness {
            k.mul_sub(q, out);
        }
        let Some(Some(win)) = &mut w.window else {
            return Ok(false);
        };
        if !win.ldl.factor() {
            return Err(EvalError::NotPositiveDefinite {
                pivot: 0,
                value: f64::NAN,
            });
        }
        win.ldl.solve_in_place(out);
        Ok(true)
    }
}
