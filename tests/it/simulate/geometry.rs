//! The arm's geometry (`shape` items) against the model's own outputs: the far end of each
//! beam curve is the tip deflection rotated into the inertial plane, the payload sits where the
//! outputs put it, and compiled kernels and the interpreter draw the same arm.

use flexlink::kernels::{
    BeamParticle, BeamParticle8, BeamParticleSeed, FlexibleLink, InterpretedModel, TwoLinkFlexible,
};
use flexlink::model::{Dyn, Model, ShapeInfo, Vector};
use flexlink_codegen::EquationsOfMotion;
use nalgebra::DVector;

/// A small deterministic generator (xorshift), so failures reproduce.
struct Rng(u64);
impl Rng {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        lo + (hi - lo) * (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn interpreted(path: &str) -> InterpretedModel<Dyn> {
    let path = format!("{}/{path}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    let eom = EquationsOfMotion::from_source(&text).unwrap_or_else(|d| panic!("{d:?}"));
    InterpretedModel::new(&eom).unwrap()
}

/// The shapes at `q`, one list of positions per shape, and the outputs.
fn evaluate<D, M>(model: &M, q: &Vector<D>) -> (Vec<Vec<[f64; 2]>>, Vec<f64>)
where
    D: flexlink::model::Dim,
    M: Model<D>,
    flexlink::model::DefaultAllocator:
        flexlink::model::Allocator<D> + flexlink::model::Allocator<D, D>,
{
    let shapes: &[ShapeInfo] = model.shapes();
    let total: usize = shapes.iter().map(|s| 2 * s.points).sum();
    let mut values = vec![0.0; total];
    model.eval_shapes(q, &mut values).unwrap();
    let mut at = values.chunks_exact(2).map(|c| [c[0], c[1]]);
    let positions = shapes
        .iter()
        .map(|s| at.by_ref().take(s.points).collect())
        .collect();
    let mut outputs = vec![0.0; model.outputs().len()];
    model.eval_outputs(q, &q.clone(), &mut outputs).unwrap();
    (positions, outputs)
}

fn rotated(angle: f64, v: [f64; 2]) -> [f64; 2] {
    let (s, c) = angle.sin_cos();
    [c * v[0] - s * v[1], s * v[0] + c * v[1]]
}

fn assert_close(a: [f64; 2], b: [f64; 2], what: &str) {
    let scale = 1.0 + b[0].abs().max(b[1].abs());
    assert!(
        (a[0] - b[0]).abs() < 1e-12 * scale && (a[1] - b[1]).abs() < 1e-12 * scale,
        "{what}: {a:?} != {b:?}"
    );
}

fn index(model: &dyn Fn(&str) -> Option<usize>, name: &str) -> usize {
    model(name).unwrap_or_else(|| panic!("no `{name}`"))
}

/// The beam-with-particle models: `beam` runs from the hub to `R(theta) [l, tip_deflection]`,
/// and the payload sits at `R(theta) [u, particle_deflection]` where the model has that output.
fn check_beam_particle<D, M>(model: &mut M, what: &str, rng: &mut Rng)
where
    D: flexlink::model::Dim,
    M: Model<D>,
    flexlink::model::DefaultAllocator:
        flexlink::model::Allocator<D> + flexlink::model::Allocator<D, D>,
{
    let names: Vec<String> = model.shapes().iter().map(|s| s.name.clone()).collect();
    assert_eq!(names, ["beam", "payload"], "{what}");
    assert!(model.shapes()[0].curve && !model.shapes()[1].curve);
    assert_eq!(model.shapes()[0].unit, "m");
    for _ in 0..20 {
        let l = rng.uniform(0.5, 2.0);
        let params: Vec<f64> = model
            .parameters()
            .iter()
            .map(|p| if p == "l" { l } else { rng.uniform(0.1, 2.0) })
            .collect();
        model.set_parameters(&params).unwrap();
        let coords = model.coordinates().to_vec();
        let at = |n: &str| coords.iter().position(|c| c == n);
        let u = index(&at, "u");
        let theta = index(&at, "theta");
        let q = Vector::<D>::from_iterator_generic(
            model.dimension(),
            nalgebra::Const::<1>,
            coords.iter().enumerate().map(|(i, _)| match i {
                i if i == u => rng.uniform(0.05, 0.95) * l,
                i if i == theta => rng.uniform(-3.0, 3.0),
                _ => rng.uniform(-0.1, 0.1),
            }),
        );
        let (shapes, outputs) = evaluate(model, &q);
        let outs = model.outputs().to_vec();
        let out = |n: &str| outs.iter().position(|o| o == n).map(|i| outputs[i]);
        let beam = &shapes[0];
        assert_close(beam[0], [0.0, 0.0], &format!("{what}: the hub"));
        let tip = out("tip_deflection").unwrap();
        assert_close(
            *beam.last().unwrap(),
            rotated(q[theta], [l, tip]),
            &format!("{what}: the tip"),
        );
        if let Some(w) = out("particle_deflection") {
            assert_close(
                shapes[1][0],
                rotated(q[theta], [q[u], w]),
                &format!("{what}: the payload"),
            );
        }
    }
}

#[test]
fn the_beam_tip_is_the_tip_deflection_rotated_into_the_plane() {
    let mut rng = Rng(0x5eed_1234_abcd_0001);
    check_beam_particle(
        &mut BeamParticle::new(Default::default()),
        "beam_particle (compiled)",
        &mut rng,
    );
    check_beam_particle(
        &mut BeamParticleSeed::new(Default::default()),
        "beam_particle_seed (compiled)",
        &mut rng,
    );
    check_beam_particle(
        &mut interpreted("model/beam_particle.flex"),
        "beam_particle (interpreted)",
        &mut rng,
    );
    check_beam_particle(
        &mut BeamParticle8::new(Default::default()),
        "beam_particle_8 (compiled)",
        &mut rng,
    );
    check_beam_particle(
        &mut interpreted("model/beam_particle_8.flex"),
        "beam_particle_8 (interpreted)",
        &mut rng,
    );
}

/// On the eight-element beam the payload's position depends on the element holding `u`: it
/// lies on the drawn beam at the nodes (where the curve has a sample), and the compiled kernel
/// and the interpreter agree everywhere.
#[test]
fn the_payload_on_a_mesh_lies_on_the_beam_and_both_evaluators_agree() {
    let mut compiled = BeamParticle8::new(Default::default());
    let mut derived = interpreted("model/beam_particle_8.flex");
    let params = [0.5, 20.0, 1.2, 0.1, 9.81];
    compiled.set_parameters(&params).unwrap();
    derived.set_parameters(&params).unwrap();
    let mut rng = Rng(0x5eed_1234_abcd_0002);
    for k in 0..40 {
        let mut q: Vec<f64> = (0..18).map(|_| rng.uniform(-0.05, 0.05)).collect();
        q[17] = rng.uniform(-3.0, 3.0);
        // Every fifth state puts the particle on a node (k / 8 of the length).
        q[16] = if k % 5 == 0 {
            1.2 * (k % 9) as f64 / 8.0
        } else {
            rng.uniform(0.0, 1.2)
        };
        let qs = nalgebra::SVector::<f64, 18>::from_column_slice(&q);
        let qd = DVector::from_column_slice(&q);
        let (a, _) = evaluate(&compiled, &qs);
        let (b, _) = evaluate(&derived, &qd);
        for (sa, sb) in a.iter().zip(&b) {
            for (pa, pb) in sa.iter().zip(sb) {
                assert_close(*pa, *pb, "compiled against interpreted");
            }
        }
        if k % 5 == 0 {
            // Two curve samples per element: the node of `u` is sample 2 (k % 9).
            let node = a[0][2 * (k % 9)];
            assert_close(a[1][0], node, &format!("payload at node {}", k % 9));
        }
    }
}

/// The flexible link: `link` ends at `R(q1) [l, tip_deflection]`.
#[test]
fn the_flexible_link_ends_at_its_tip_deflection() {
    let mut model = FlexibleLink::new(Default::default());
    let mut rng = Rng(0x5eed_1234_abcd_0003);
    for _ in 0..20 {
        let params: Vec<f64> = model
            .parameters()
            .iter()
            .map(|_| rng.uniform(0.2, 3.0))
            .collect();
        let l = params[model.parameters().iter().position(|p| p == "l").unwrap()];
        model.set_parameters(&params).unwrap();
        let q = nalgebra::SVector::<f64, 3>::new(
            rng.uniform(-3.0, 3.0),
            rng.uniform(-0.1, 0.1),
            rng.uniform(-0.1, 0.1),
        );
        let (shapes, outputs) = evaluate(&model, &q);
        assert_eq!(model.outputs()[0], "tip_deflection");
        assert_close(shapes[0][0], [0.0, 0.0], "the hub");
        assert_close(
            *shapes[0].last().unwrap(),
            rotated(q[0], [l, outputs[0]]),
            "the tip",
        );
    }
}

/// The two-link arm: link 1 ends at `R(theta1) [l1, tip_deflection1]` where the motor sits and
/// link 2 begins; link 2 ends at the payload, which is `(payload_x, payload_y)`.
#[test]
fn the_two_link_arm_is_joined_and_ends_at_the_payload_outputs() {
    let mut model = TwoLinkFlexible::new(Default::default());
    let names: Vec<&str> = model.shapes().iter().map(|s| s.name.as_str()).collect();
    assert_eq!(names, ["link1", "link2", "motor", "payload"]);
    let mut rng = Rng(0x5eed_1234_abcd_0004);
    let params = model.parameters().to_vec();
    let coords = model.coordinates().to_vec();
    let outs = model.outputs().to_vec();
    let theta1 = coords.iter().position(|c| c == "theta1").unwrap();
    for _ in 0..20 {
        let values: Vec<f64> = params.iter().map(|_| rng.uniform(0.2, 2.0)).collect();
        model.set_parameters(&values).unwrap();
        let l1 = values[params.iter().position(|p| p == "l1").unwrap()];
        let q = nalgebra::SVector::<f64, 10>::from_fn(|i, _| {
            if coords[i].starts_with("theta") {
                rng.uniform(-3.0, 3.0)
            } else {
                rng.uniform(-0.1, 0.1)
            }
        });
        let (s, outputs) = evaluate(&model, &q);
        let out = |n: &str| outputs[outs.iter().position(|o| o == n).unwrap()];
        let end1 = *s[0].last().unwrap();
        assert_close(
            end1,
            rotated(q[theta1], [l1, out("tip_deflection1")]),
            "link 1's tip",
        );
        assert_close(s[1][0], end1, "link 2 starts at link 1's tip");
        assert_close(s[2][0], end1, "the motor");
        assert_close(
            *s[1].last().unwrap(),
            [out("payload_x"), out("payload_y")],
            "link 2's tip",
        );
        assert_close(s[3][0], [out("payload_x"), out("payload_y")], "the payload");
    }
}

/// The spatial arm's shapes are in space: the link ends where the outputs put the payload,
/// `[tip_x, tip_y, tip_z]`, its first point is the joints' origin, and the compiled kernel and
/// the interpreter draw the same arm.
#[test]
fn the_spatial_arm_is_drawn_in_space_and_ends_at_the_payload() {
    use flexlink::kernels::SpatialArm;
    let interpreter = interpreted("model/spatial_arm.flex");
    let params = [
        1.1, 0.003, 40.0, 25.0, 9.0, 0.8, 0.1, 0.05, 0.4, 0.001, 0.002, 9.81,
    ];
    let mut compiled = SpatialArm::new(Default::default());
    compiled.set_parameters(&params).unwrap();
    let mut interpreter = interpreter;
    interpreter.set_parameters(&params).unwrap();
    let shapes = compiled.shapes().to_vec();
    assert_eq!(shapes, interpreter.shapes());
    assert!(shapes.iter().all(|s| s.dimension == 3), "{shapes:?}");
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for _ in 0..16 {
        let q: Vec<f64> = (0..12)
            .map(|i| match i {
                0 => rng.uniform(-3.0, 3.0),
                1 => rng.uniform(-1.5, 1.5),
                _ => rng.uniform(-0.05, 0.05),
            })
            .collect();
        let total: usize = shapes.iter().map(|s| s.dimension * s.points).sum();
        let (mut a, mut b) = (vec![0.0; total], vec![0.0; total]);
        compiled
            .eval_shapes(&nalgebra::SVector::from_column_slice(&q), &mut a)
            .unwrap();
        interpreter
            .eval_shapes(&DVector::from_column_slice(&q), &mut b)
            .unwrap();
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y).abs() < 1e-12, "{x} against {y}");
        }
        let mut outputs = vec![0.0; 6];
        let qv = nalgebra::SVector::<f64, 12>::from_column_slice(&q);
        compiled.eval_outputs(&qv, &qv, &mut outputs).unwrap();
        let link = shapes[0].points;
        assert_eq!(&a[..3], &[0.0; 3]);
        for k in 0..3 {
            let (end, payload) = (a[3 * (link - 1) + k], a[3 * link + k]);
            assert!(
                (end - outputs[k]).abs() < 1e-12,
                "{end} against {}",
                outputs[k]
            );
            assert!((payload - outputs[k]).abs() < 1e-12, "{payload}");
        }
    }
}
