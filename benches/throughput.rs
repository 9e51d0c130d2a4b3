//! Throughput of the runtime: right-hand-side evaluations (the input law, then the fused
//! `accelerations` kernel where the model has one, else model evaluation, `r - K q` and the
//! `L D L^T` solve) and RK4 steps per second on the rotating beam with a moving particle.
//!
//! The same model evaluated five ways, side by side: the generated kernel (what `simulate` runs
//! for the model compiled in), the hand-written kernel of `benches/sympy_baseline/`, the
//! run-time compiler and the DAG interpreter as `simulate` loads any other model file (derived
//! for kernels, boxed at `Dyn`), and the term-by-term reference evaluation of the derivation;
//! beams of ten and 64 elements with the particle (22 and 130 coordinates) loaded the same
//! way, beside the compiled element kernels assembled over as many elements; the
//! two-link flexible arm's compiled kernel (10 coordinates); and, for scale, a hand-written
//! two-degree-of-freedom bead on a rigid bar.
//! Run: `cargo bench --bench throughput`.
#![allow(missing_docs, unreachable_pub)] // test and bench support code, not an API

#[path = "sympy_baseline/handwritten_beam_particle.rs"]
mod handwritten;
#[path = "../tests/it/simulate/models.rs"]
mod models;

use std::hint::black_box;
use std::time::Duration;

use criterion::measurement::WallTime;
use criterion::{criterion_group, criterion_main, BenchmarkGroup, Criterion, Throughput};
use flexlink::dynamics::{Dynamics, SecondOrderSystem};
use flexlink::evaluator::{dynamic_model, Evaluator};
use flexlink::integrate::{Rk4, State, Stepper};
use flexlink::model::{
    Allocator, Const, DefaultAllocator, Dim, Dyn, EvalError, Evaluation, Model, ModelError, Vector,
};
use flexlink::simulate::DerivedModel;
use nalgebra::{DVector, SMatrix, SVector, Vector4};

/// The hand-written beam-particle kernel as a [`Model`]: `K` is the constant element stiffness,
/// `T = qd^T M qd / 2` (no explicit time dependence), `V` elastic plus gravity.
struct HandBeam {
    names: [Vec<String>; 3],
    p: [f64; 5],
}

impl HandBeam {
    fn new() -> Self {
        let s = |l: &[&str]| l.iter().map(|x| x.to_string()).collect();
        HandBeam {
            names: [
                s(&["q1", "q2", "u", "theta"]),
                s(&["rho_a", "ei", "l", "m", "g"]),
                s(&["tau", "f"]),
            ],
            p: [0.5, 20.0, 1.0, 0.1, 9.81],
        }
    }
}

impl Model<Const<4>> for HandBeam {
    fn name(&self) -> &str {
        "beam_particle (hand-written)"
    }
    fn coordinates(&self) -> &[String] {
        &self.names[0]
    }
    fn parameters(&self) -> &[String] {
        &self.names[1]
    }
    fn inputs(&self) -> &[String] {
        &self.names[2]
    }
    fn set_parameters(&mut self, values: &[f64]) -> Result<(), ModelError> {
        self.p.copy_from_slice(values);
        Ok(())
    }
    fn eval_dynamics(
        &self,
        q: &SVector<f64, 4>,
        qd: &SVector<f64, 4>,
        inputs: &[f64],
        out: &mut Evaluation<Const<4>>,
    ) -> Result<(), EvalError> {
        let (mut m, mut r) = ([[0.0; 4]; 4], [0.0; 4]);
        let qa = [q[0], q[1], q[2], q[3]];
        let qda = [qd[0], qd[1], qd[2], qd[3]];
        handwritten::mass_and_rhs(&self.p, &qa, &qda, &[inputs[0], inputs[1]], &mut m, &mut r);
        let [_, ei, l, _, _] = self.p;
        out.mass = SMatrix::from_fn(|i, j| m[i][j]);
        let k = ei / (l * l * l);
        out.stiffness = SMatrix::zeros();
        out.stiffness[(0, 0)] = 12.0 * k;
        out.stiffness[(0, 1)] = -6.0 * l * k;
        out.stiffness[(1, 0)] = -6.0 * l * k;
        out.stiffness[(1, 1)] = 4.0 * l * l * k;
        out.rhs = SVector::from(r);
        Ok(())
    }
    fn eval(
        &self,
        q: &SVector<f64, 4>,
        qd: &SVector<f64, 4>,
        inputs: &[f64],
        out: &mut Evaluation<Const<4>>,
    ) -> Result<(), EvalError> {
        self.eval_dynamics(q, qd, inputs, out).unwrap();
        let [rho_a, _, l, mass, g] = self.p;
        out.kinetic = 0.5 * (qd.transpose() * out.mass * qd)[0];
        let (s, c) = q[3].sin_cos();
        let xi = q[2] / l;
        let w_u = (3.0 * xi * xi - 2.0 * xi * xi * xi) * q[0] + l * (xi * xi * xi - xi * xi) * q[1];
        let int_w = 0.5 * l * q[0] - l * l / 12.0 * q[1];
        let elastic = 0.5 * (q.transpose() * out.stiffness * q)[0];
        out.potential =
            elastic + rho_a * g * (0.5 * l * l * s + c * int_w) + mass * g * (q[2] * s + w_u * c);
        Ok(())
    }
    fn generalized_forces(
        &self,
        _: &SVector<f64, 4>,
        _: &SVector<f64, 4>,
        x: &[f64],
        out: &mut SVector<f64, 4>,
    ) -> Result<(), EvalError> {
        *out = Vector4::new(0.0, 0.0, x[1], x[0]);
        Ok(())
    }
}

/// A PD law on the hub and a spring on the particle, at any dimension: `beam_particle`'s
/// coordinates are `q1, q2, u, theta`, at `Const<4>` as compiled and at `Dyn` as loaded.
fn law<D: Dim>(t: f64, q: &Vector<D>, qd: &Vector<D>, out: &mut [f64])
where
    DefaultAllocator: Allocator<D>,
{
    out[0] = 0.8 * (0.8 - q[3]) - 0.6 * qd[3] + 0.1 * t.sin();
    out[1] = -3.0 * (q[2] - 0.6) - 0.5 * qd[2];
}

fn start() -> State<Const<4>> {
    State::new(
        0.0,
        Vector4::new(-0.03, -0.04, 0.3, 0.1),
        Vector4::new(0.01, 0.0, 0.2, 0.5),
    )
}

/// [`start`] at the dimension chosen at run time.
fn start_dyn() -> State<Dyn> {
    let s = start();
    State::new(
        0.0,
        DVector::from_column_slice(s.q.as_slice()),
        DVector::from_column_slice(s.qd.as_slice()),
    )
}

/// The model `flexlink simulate`, `eval` and the Python package run for a model file that is
/// not compiled in: derived for kernels and built by `evaluator` at `Dyn`, boxed. `None` when
/// the evaluator that runs is not the one asked for (the run-time compiler refused the
/// model), so that no row is timed under a name it does not run.
fn loaded(text: &str, evaluator: Evaluator, params: &[f64]) -> Option<Box<dyn Model<Dyn> + Send>> {
    let eom = match flexlink::codegen::EquationsOfMotion::from_source_for_kernels(text) {
        Ok(eom) => eom,
        Err(d) => panic!("{}", d.render("bench model", text)),
    };
    let mut built = match dynamic_model(&eom, evaluator) {
        Ok(built) => built,
        Err(e) => panic!("{e}"),
    };
    if built.evaluator != evaluator {
        return None;
    }
    if let Err(e) = built.model.set_parameters(params) {
        panic!("{e}");
    }
    Some(built.model)
}

/// `steps` RK4 steps of `h` from `start`; the first coordinate at the end. A failed step
/// panics: a run that stopped early would be timed as a fast one.
fn rk4_steps<D: Dim, S: SecondOrderSystem<D>>(
    sys: &mut S,
    start: State<D>,
    h: f64,
    steps: u64,
) -> f64
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    let mut rk = Rk4::new(start, h).unwrap_or_else(|e| panic!("RK4 start: {e}"));
    for _ in 0..steps {
        if let Err(e) = rk.step(sys, f64::INFINITY) {
            panic!("RK4 step failed: {e}");
        }
    }
    rk.state().q[0]
}

fn bench_model<D: Dim, M: Model<D> + ?Sized>(
    c: &mut Criterion,
    label: &str,
    model: &M,
    s: State<D>,
    steps: u64,
) where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    let mut sys = Dynamics::new(model, law::<D>);
    let mut g = c.benchmark_group(label);
    g.throughput(Throughput::Elements(1));
    // The model alone, to see what the input law, `r - K q` and the Cholesky solve add.
    let mut e = Evaluation::with_dimension(model.dimension());
    g.bench_function("model_eval_dynamics", |b| {
        b.iter(|| {
            model
                .eval_dynamics(
                    black_box(&s.q),
                    black_box(&s.qd),
                    black_box(&[0.3, -0.2]),
                    &mut e,
                )
                .unwrap();
            e.rhs[0]
        })
    });
    let mut qdd = s.q.clone();
    // An evaluation that failed would be timed as a fast one.
    if let Err(e) = sys.acceleration(0.1, &s.q, &s.qd, &mut qdd) {
        panic!("the bench's state does not evaluate: {e}");
    }
    g.bench_function("rhs_evaluation", |b| {
        b.iter(|| {
            sys.acceleration(black_box(0.1), black_box(&s.q), black_box(&s.qd), &mut qdd)
                .ok()
        })
    });
    g.throughput(Throughput::Elements(steps));
    g.bench_function(format!("rk4_{steps}_steps"), |b| {
        b.iter(|| rk4_steps(&mut sys, black_box(s.clone()), 1e-4, steps))
    });
    g.finish();
}

fn throughput(c: &mut Criterion) {
    let params = [0.5, 20.0, 1.0, 0.1, 9.81];
    let mut kernel = flexlink::kernels::BeamParticle::new(Default::default());
    if kernel.set_parameters(&params).is_ok() {
        bench_model(c, "beam_particle/generated", &kernel, start(), 1000);
    }
    // The hand-written kernel must be the same model before its speed means anything.
    let hand = HandBeam::new();
    let (mut a, mut b) = (Evaluation::zeros(), Evaluation::zeros());
    let s = start();
    kernel.eval(&s.q, &s.qd, &[0.3, -0.2], &mut a).unwrap();
    hand.eval(&s.q, &s.qd, &[0.3, -0.2], &mut b).unwrap();
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * (1.0 + x.abs());
    assert!(
        a.mass.iter().zip(b.mass.iter()).all(|(x, y)| close(*x, *y))
            && a.rhs.iter().zip(b.rhs.iter()).all(|(x, y)| close(*x, *y))
            && close(a.kinetic, b.kinetic)
            && close(a.potential, b.potential),
        "hand-written and generated kernels disagree: {a:?} vs {b:?}"
    );
    bench_model(c, "beam_particle/handwritten", &hand, start(), 1000);
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/model/beam_particle.flex"
    ));
    let text = match text {
        Ok(text) => text,
        Err(e) => panic!("model/beam_particle.flex: {e}"),
    };
    // What runs for the same text loaded as a file the binary was not built from.
    if let Some(jit) = loaded(&text, Evaluator::Jit, &params) {
        bench_model(c, "beam_particle/jit", jit.as_ref(), start_dyn(), 1000);
    }
    if let Some(interpreted) = loaded(&text, Evaluator::Interpreter, &params) {
        bench_model(
            c,
            "beam_particle/interpreted",
            interpreted.as_ref(),
            start_dyn(),
            200,
        );
    }
    if let Ok(eom) = flexlink::codegen::EquationsOfMotion::from_source(&text) {
        if let Ok(mut derived) = DerivedModel::<Const<4>>::new(eom) {
            if derived.set_parameters(&params).is_ok() {
                bench_model(
                    c,
                    "beam_particle/reference_evaluation",
                    &derived,
                    start(),
                    20,
                );
            }
        }
    }
    beam_of_ten_elements(c);
    beam_of_64_elements(c);
    two_link_arm(c);
    let bar = models::BeadBar::new(0.05, 0.2);
    let bar_law = |_: f64, q: &SVector<f64, 2>, _: &SVector<f64, 2>, out: &mut [f64]| {
        out[0] = 0.1;
        out[1] = -(q[0] - 0.5);
    };
    let mut sys = Dynamics::new(&bar, bar_law);
    let s = State::new(
        0.0,
        nalgebra::Vector2::new(0.3, 0.0),
        nalgebra::Vector2::new(0.0, 1.0),
    );
    let mut g = c.benchmark_group("bead_bar/handwritten");
    g.throughput(Throughput::Elements(1));
    let mut qdd = s.q;
    // An evaluation that failed would be timed as a fast one.
    if let Err(e) = sys.acceleration(0.1, &s.q, &s.qd, &mut qdd) {
        panic!("the bench's state does not evaluate: {e}");
    }
    g.bench_function("rhs_evaluation", |b| {
        b.iter(|| {
            sys.acceleration(black_box(0.1), black_box(&s.q), black_box(&s.qd), &mut qdd)
                .ok()
        })
    });
    g.finish();
}

/// A slewing beam of ten cubic Hermite elements carrying a sliding particle: 22 coordinates,
/// `u`, `theta` and the twenty node deflections and slopes.
const BEAM_10: &str = "
model beam_10;
param rho_a: \"kg/m\";
param ei: \"N m^2\";
param l: \"m\";
param m: \"kg\";
param g: \"m/s^2\";
coord u: \"m\";
coord theta: \"rad\";
input tau: \"N m\" -> theta;
input f: \"N\" -> u;
space x in 0..l elements 10;
field w = hermite(x, q);
let p = rot(theta) * [x, w];
let particle = at(p, x, u);
kinetic = integral(1/2*rho_a*dot(dt(p), dt(p))) + 1/2*m*dot(dt(particle), dt(particle));
potential = integral(1/2*ei*d(w, x, 2)^2 + rho_a*g*p[1]) + m*g*particle[1];
output tip_deflection: \"m\" = at(w, x, l);
";

/// The RK4 step of the ten-element beam: its stiffest mode (about 37 900 rad/s at the bench's
/// parameters, `flexlink eigen` with `u` and `theta` frozen) times the step must stay inside
/// RK4's stability limit of 2.83 on the imaginary axis; 1e-4 s (3.8) diverges in four steps.
const STABLE_STEP: f64 = 5e-5;

/// The same right-hand-side and RK4 measurements on a model of 22 coordinates that is not
/// compiled in, derived from its text here, at set-up, as `simulate` loads it: by the
/// interpreter (the element programs assembled) and by the run-time compiler (the element
/// programs compiled at run time, the default); against them, a compiled kernel of the same
/// size, the element kernels of `beam_particle_8` (the same energies) assembled over ten
/// elements by the same runtime (`CompiledMesh::with_elements`).
fn beam_of_ten_elements(c: &mut Criterion) {
    let params = [0.5, 20.0, 1.0, 0.1, 9.81];
    for evaluator in [Evaluator::Interpreter, Evaluator::Jit] {
        let Some(model) = loaded(BEAM_10, evaluator, &params) else {
            continue;
        };
        let g = c.benchmark_group(format!("beam_10_particle/{evaluator}"));
        mesh_throughput(g, model.as_ref(), Some(20));
    }
    if let Some(compiled) = compiled_mesh(10, &params) {
        let g = c.benchmark_group("beam_10_particle/compiled");
        mesh_throughput(g, &compiled, Some(20));
    }
}

/// The 64-element beam with a particle (`scenarios/beam_particle_64.flex`, 130 coordinates,
/// the model of the 64-element slew), one right-hand side: run-time compiled (what `simulate`
/// runs for it), interpreted, and the compiled element kernels of `beam_particle_8` assembled
/// over 64 elements.
fn beam_of_64_elements(c: &mut Criterion) {
    let params = [0.5, 20.0, 1.0, 0.1, 9.81];
    let text = include_str!("../scenarios/beam_particle_64.flex");
    for evaluator in [Evaluator::Interpreter, Evaluator::Jit] {
        let Some(model) = loaded(text, evaluator, &params) else {
            continue;
        };
        let g = c.benchmark_group(format!("beam_64_particle/{evaluator}"));
        mesh_throughput(g, model.as_ref(), None);
    }
    if let Some(compiled) = compiled_mesh(64, &params) {
        let g = c.benchmark_group("beam_64_particle/compiled");
        mesh_throughput(g, &compiled, None);
    }
}

/// The compiled element kernels of `beam_particle_8` assembled over `elements` elements.
fn compiled_mesh(elements: usize, params: &[f64]) -> Option<flexlink::kernels::BeamParticle8Mesh> {
    let mut model =
        flexlink::kernels::BeamParticle8Mesh::with_elements(elements, Default::default()).ok()?;
    model.set_parameters(params).ok()?;
    Some(model)
}

/// One right-hand side of a beam with a particle under the hub's PD law, and `steps` RK4 steps
/// of [`STABLE_STEP`] where given, in the group `g`.
fn mesh_throughput(
    mut g: BenchmarkGroup<'_, WallTime>,
    model: &dyn Model<Dyn>,
    steps: Option<u64>,
) {
    let n = model.coordinates().len();
    let index = |name: &str| model.coordinates().iter().position(|c| c == name);
    let (Some(iu), Some(it)) = (index("u"), index("theta")) else {
        panic!("the beam has `u` and `theta`")
    };
    let law = move |t: f64, q: &DVector<f64>, qd: &DVector<f64>, out: &mut [f64]| {
        out[0] = 0.8 * (0.8 - q[it]) - 0.6 * qd[it] + 0.1 * t.sin();
        out[1] = -3.0 * (q[iu] - 0.6) - 0.5 * qd[iu];
    };
    let mut q = DVector::zeros(n);
    let mut qd = DVector::zeros(n);
    (q[iu], q[it], qd[iu], qd[it]) = (0.3, 0.1, 0.2, 0.5);
    let s = State::new(0.0, q, qd);
    let mut sys = Dynamics::new(model, law);
    g.throughput(Throughput::Elements(1));
    let mut qdd = DVector::zeros(n);
    // An evaluation that failed would be timed as a fast one.
    if let Err(e) = sys.acceleration(0.1, &s.q, &s.qd, &mut qdd) {
        panic!("the bench's state does not evaluate: {e}");
    }
    g.bench_function("rhs_evaluation", |b| {
        b.iter(|| {
            sys.acceleration(black_box(0.1), black_box(&s.q), black_box(&s.qd), &mut qdd)
                .ok()
        })
    });
    if let Some(steps) = steps {
        g.throughput(Throughput::Elements(steps));
        g.bench_function(format!("rk4_{steps}_steps"), |b| {
            b.iter(|| rk4_steps(&mut sys, black_box(s.clone()), STABLE_STEP, steps))
        });
    }
    g.finish();
}

/// The two-link flexible arm (`model/two_link_flexible.flex`, 10 coordinates, its fused kernel
/// compiled in) under a PD law on the joints with a gravity term: one right-hand side and RK4
/// steps of 1e-4 s (its stiffest mode, about 1 600 rad/s with the joints held, is far inside
/// RK4's limit), at the parameters of `scenarios/two_link_slew.toml`.
fn two_link_arm(c: &mut Criterion) {
    let mut model = flexlink::kernels::TwoLinkFlexible::new(Default::default());
    let params = [
        1.0, 20.0, 0.5, 0.5, 5.0, 0.5, 0.05, 0.5, 0.001, 0.2, 0.0005, 9.81,
    ];
    if let Err(e) = model.set_parameters(&params) {
        panic!("{e}");
    }
    let law = |_: f64, q: &SVector<f64, 10>, qd: &SVector<f64, 10>, out: &mut [f64]| {
        out[0] = 12.0 * (0.3 - q[0]) - 2.5 * qd[0] + 6.9 * q[0].cos();
        out[1] = 4.0 * (0.9 - q[1]) - 0.6 * qd[1];
    };
    let mut q = SVector::<f64, 10>::zeros();
    q[0] = -std::f64::consts::FRAC_PI_2;
    let s = State::new(0.0, q, SVector::zeros());
    let mut sys = Dynamics::new(&model, law);
    let mut qdd = s.q;
    let steps = 1000;
    let mut g = c.benchmark_group("two_link_flexible/generated");
    g.throughput(Throughput::Elements(1));
    // An evaluation that failed would be timed as a fast one.
    if let Err(e) = sys.acceleration(0.1, &s.q, &s.qd, &mut qdd) {
        panic!("the bench's state does not evaluate: {e}");
    }
    g.bench_function("rhs_evaluation", |b| {
        b.iter(|| {
            sys.acceleration(black_box(0.1), black_box(&s.q), black_box(&s.qd), &mut qdd)
                .ok()
        })
    });
    g.throughput(Throughput::Elements(steps));
    g.bench_function(format!("rk4_{steps}_steps"), |b| {
        b.iter(|| rk4_steps(&mut sys, black_box(s), 1e-4, steps))
    });
    g.finish();
}

fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .sample_size(20)
}

criterion_group! { name = benches; config = config(); targets = throughput }
criterion_main!(benches);
