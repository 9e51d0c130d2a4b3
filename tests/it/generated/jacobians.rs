//! The emitted `jacobians` kernel and the interpreter's Jacobians against central differences
//! of `mass_and_rhs` at random states, and the compiled against the interpreted.

use flexlink::kernels::{BeamParticle, InterpretedModel};
use flexlink::model::{Const, Evaluation, Jacobians, Model, Vector};
use flexlink_codegen::EquationsOfMotion;

type V4 = Vector<Const<4>>;

/// A small deterministic generator (xorshift), so failures reproduce.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    }
}

/// `M(q) qdd` and `r` at one state.
fn mr(model: &dyn Model<Const<4>>, q: &V4, qd: &V4, u: &[f64], qdd: &V4) -> (V4, V4) {
    let mut e = Evaluation::<Const<4>>::zeros();
    model.eval_dynamics(q, qd, u, &mut e).expect("evaluates");
    (e.mass * qdd, e.rhs)
}

fn check(model: &dyn Model<Const<4>>, rng: &mut Rng) {
    for _ in 0..20 {
        let q = V4::from_fn(|i, _| {
            if i == 2 {
                0.5 + 0.4 * rng.next()
            } else {
                rng.next()
            }
        });
        let qd = V4::from_fn(|_, _| 2.0 * rng.next());
        let qdd = V4::from_fn(|_, _| 5.0 * rng.next());
        let u = [rng.next(), rng.next()];
        let mut j = Jacobians::with_dimension(Const::<4>, 2);
        assert!(model
            .eval_jacobians(&q, &qd, &u, &qdd, &mut j)
            .expect("evaluates"));
        let h = 1e-6;
        for c in 0..4 {
            let (mut qp, mut qm) = (q, q);
            qp[c] += h;
            qm[c] -= h;
            let (mp, rp) = mr(model, &qp, &qd, &u, &qdd);
            let (mm, rm) = mr(model, &qm, &qd, &u, &qdd);
            let (mut vp, mut vm) = (qd, qd);
            vp[c] += h;
            vm[c] -= h;
            let (_, sp) = mr(model, &q, &vp, &u, &qdd);
            let (_, sm) = mr(model, &q, &vm, &u, &qdd);
            for i in 0..4 {
                let close = |got: f64, want: f64, what: &str| {
                    assert!(
                        (got - want).abs() <= 1e-6 * (1.0 + want.abs()),
                        "{what}[{i}][{c}]: {got} vs {want}"
                    );
                };
                close(j.rhs_position[(i, c)], (rp[i] - rm[i]) / (2.0 * h), "dr/dq");
                close(
                    j.mass_position[(i, c)],
                    (mp[i] - mm[i]) / (2.0 * h),
                    "dM/dq qdd",
                );
                close(
                    j.rhs_velocity[(i, c)],
                    (sp[i] - sm[i]) / (2.0 * h),
                    "dr/dq'",
                );
            }
        }
        for k in 0..2 {
            let (mut up, mut um) = (u, u);
            up[k] += h;
            um[k] -= h;
            let (_, rp) = mr(model, &q, &qd, &up, &qdd);
            let (_, rm) = mr(model, &q, &qd, &um, &qdd);
            for i in 0..4 {
                let want = (rp[i] - rm[i]) / (2.0 * h);
                let got = j.rhs_input[k * 4 + i];
                assert!(
                    (got - want).abs() <= 1e-6 * (1.0 + want.abs()),
                    "dr/du[{i}][{k}]"
                );
            }
        }
    }
}

fn params() -> [f64; 5] {
    [0.5, 20.0, 1.0, 0.1, 9.81]
}

#[test]
fn emitted_jacobians_agree_with_central_differences() {
    let mut model = BeamParticle::new(Default::default());
    model.set_parameters(&params()).expect("parameters");
    check(&model, &mut Rng(0x9e37_79b9_7f4a_7c15));
}

#[test]
fn interpreted_jacobians_agree_with_central_differences_and_the_kernel() {
    let eom = EquationsOfMotion::from_source(include_str!("../../../model/beam_particle.flex"))
        .expect("derives");
    let mut interpreted = InterpretedModel::<Const<4>>::new(&eom).expect("lowers");
    interpreted.set_parameters(&params()).expect("parameters");
    check(&interpreted, &mut Rng(0x2545_f491_4f6c_dd1d));
    let mut compiled = BeamParticle::new(Default::default());
    compiled.set_parameters(&params()).expect("parameters");
    let q = V4::new(0.01, -0.02, 0.6, 0.3);
    let qd = V4::new(0.1, 0.2, -0.3, 1.0);
    let qdd = V4::new(1.0, -2.0, 0.5, 3.0);
    let u = [0.2, -0.1];
    let mut a = Jacobians::with_dimension(Const::<4>, 2);
    let mut b = a.clone();
    assert!(compiled
        .eval_jacobians(&q, &qd, &u, &qdd, &mut a)
        .expect("evaluates"));
    assert!(interpreted
        .eval_jacobians(&q, &qd, &u, &qdd, &mut b)
        .expect("evaluates"));
    let scale = 1.0 + a.rhs_position.amax();
    assert!((a.rhs_position - b.rhs_position).amax() <= 1e-12 * scale);
    assert!((a.mass_position - b.mass_position).amax() <= 1e-12 * scale);
    assert!((a.rhs_velocity - b.rhs_velocity).amax() <= 1e-12 * scale);
}
