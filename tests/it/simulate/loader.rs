//! Which evaluation runs a scenario's model: the generated kernel when the model file is the
//! one compiled in, the interpreter for any other text; both, and the term-by-term reference
//! evaluation of the derivation, give the same trajectory.

use std::path::Path;

use flexlink::model::Const;
use flexlink::simulate::{self, AnyModel, LoadError, LoadedModel, Report, Scenario};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn default_scenario() -> Scenario {
    let mut s = simulate::read_scenario(None).unwrap();
    s.t_end = 1.0;
    s
}

fn run_with(loader: &simulate::ModelLoader) -> Report {
    let r = simulate::run(&default_scenario(), loader, &mut |_| {}).unwrap();
    assert!(r.error.is_none(), "{:?}", r.error);
    r
}

#[test]
fn the_compiled_model_runs_on_its_kernel_and_an_edited_one_is_compiled_at_run_time() {
    let path = root().join("model/beam_particle.flex");
    let text = std::fs::read_to_string(&path).unwrap();
    let kernel = simulate::load_model(&path, &text).unwrap();
    assert!(
        kernel.evaluator.contains("generated kernel"),
        "{}",
        kernel.evaluator
    );
    assert_eq!(kernel.model.dimension(), 4);
    let edited = text.replace("model beam_particle;", "model beam_particle_copy;");
    let jit = simulate::load_model(&path, &edited).unwrap();
    assert!(
        jit.evaluator.contains("compiled at run time") && jit.fallback.is_none(),
        "{}",
        jit.evaluator
    );
    let link = root().join("model/flexible_link.flex");
    let loaded = simulate::load_model(&link, &std::fs::read_to_string(&link).unwrap()).unwrap();
    assert!(
        loaded.evaluator.contains("flexible_link"),
        "{}",
        loaded.evaluator
    );
    let err = simulate::load_model(&path, "model broken; coord q1;;")
        .err()
        .unwrap()
        .to_string();
    assert!(err.contains("beam_particle.flex:1:"), "{err}");
}

#[test]
fn kernel_interpreter_and_reference_evaluation_agree_along_the_default_run() {
    let kernel = run_with(&simulate::load_model);
    let interpreted = run_with(&|p: &Path, text: &str| {
        simulate::load_model_with(
            p,
            &text.replace("model beam_particle;", "model beam_particle_copy;"),
            flexlink::Evaluator::Interpreter,
        )
    });
    let jit = run_with(&|p: &Path, text: &str| {
        simulate::load_model(
            p,
            &text.replace("model beam_particle;", "model beam_particle_copy;"),
        )
    });
    let reference = run_with(&|p: &Path, text: &str| {
        let eom = flexlink::codegen::EquationsOfMotion::from_source(text)
            .map_err(|d| LoadError::derive(p, text, d))?;
        let m = simulate::DerivedModel::<Const<4>>::new(eom)?;
        Ok(LoadedModel {
            evaluator: "reference".into(),
            model: AnyModel::new(m),
            kind: flexlink::Evaluator::Interpreter,
            fallback: None,
        })
    });
    assert!(kernel.evaluator.contains("kernel") && interpreted.evaluator.contains("interpreted"));
    assert!(jit.evaluator.contains("compiled at run time"));
    // The kernels compiled at run time run the kernel's operations in its order.
    assert_eq!(kernel.rows, jit.rows);
    for other in [&interpreted, &reference] {
        assert_eq!(kernel.rows.len(), other.rows.len());
        let worst = kernel
            .rows
            .iter()
            .zip(&other.rows)
            .flat_map(|(a, b)| a[1..9].iter().zip(&b[1..9]).map(|(x, y)| (x - y).abs()))
            .fold(0.0_f64, f64::max);
        assert!(
            worst < 1e-9,
            "{}: worst difference {worst:e}",
            other.evaluator
        );
        let de = (kernel.energy_final - other.energy_final).abs();
        assert!(de < 1e-10, "{}: energy differs by {de:e}", other.evaluator);
    }
}

#[test]
fn the_derived_beam_conserves_energy_without_inputs_at_tight_tolerances() {
    // The default configuration released with no torque and no axial force: gravity and
    // elasticity are in V, so T + V is conserved.
    let mut s = default_scenario();
    s.inputs.clear();
    s.t_end = 0.6;
    s.integrator.rtol = Some(1e-13);
    s.integrator.atol = Some(1e-15);
    let r = simulate::run(&s, &simulate::load_model, &mut |_| {}).unwrap();
    assert!(r.error.is_none(), "{:?}", r.error);
    assert_eq!(r.input_work, 0.0);
    // The beam swings down under gravity and the particle slides off its end (the event ends
    // the run there): a large exchange of potential and kinetic energy.
    assert_eq!(
        r.events.first().map(|e| e.condition.as_str()),
        Some("u > l")
    );
    let kinetic = r
        .rows
        .iter()
        .map(|row| row[r.columns.iter().position(|c| c == "kinetic").unwrap()]);
    let peak = kinetic.fold(0.0_f64, f64::max);
    assert!(peak > 1.0, "peak kinetic energy {peak}");
    let rel = (r.energy_final - r.energy_initial).abs() / peak;
    assert!(
        rel < 1e-10,
        "energy drift {rel:e} of the peak kinetic energy"
    );
}

#[test]
fn the_default_scenario_runs_without_the_source_tree() {
    let mut s = simulate::read_scenario(None).unwrap();
    s.model = std::path::PathBuf::from("/nonexistent/model/beam_particle.flex");
    s.t_end = 0.05;
    let r = simulate::run(&s, &simulate::load_model, &mut |_| {}).unwrap();
    assert!(
        r.error.is_none() && r.evaluator.contains("generated kernel"),
        "{}",
        r.evaluator
    );
    // Any other scenario naming a missing model file is an error that names it.
    let (dir, mut other) = (std::env::temp_dir(), simulate::read_scenario(None).unwrap());
    other.file = dir.join("x.toml").display().to_string();
    other.model = std::path::PathBuf::from("/nonexistent/model/beam_particle.flex");
    let e = simulate::run(&other, &simulate::load_model, &mut |_| {})
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("cannot load model `/nonexistent/model/beam_particle.flex`"),
        "{e}"
    );
}

#[test]
fn a_mesh_file_is_interpreted_from_the_derivation_without_pieces_bit_for_bit() {
    use flexlink::codegen::EquationsOfMotion;
    use flexlink::kernels::InterpretedModel;
    use flexlink::model::{Dyn, Evaluation, Model};
    use nalgebra::DVector;

    let path = root().join("model/beam_particle_8.flex");
    let text = std::fs::read_to_string(&path)
        .unwrap()
        .replace("model beam_particle_8;", "model beam_particle_8_copy;");
    let loaded = simulate::load_model_with(&path, &text, flexlink::Evaluator::Interpreter).unwrap();
    assert!(
        loaded.evaluator.contains("interpreted"),
        "{}",
        loaded.evaluator
    );
    // What the loader derives holds no dense per-element pieces; the full derivation does.
    let full = EquationsOfMotion::from_source(&text).unwrap();
    let lean = EquationsOfMotion::from_source_for_kernels(&text).unwrap();
    let pieces = |eom: &EquationsOfMotion| eom.regions().map(|r| r.pieces.len());
    assert_eq!((pieces(&full), pieces(&lean)), (Some(8), None));
    assert!(matches!(
        lean.form,
        flexlink::codegen::equations::Form::Elements { .. }
    ));
    assert!(lean.massless_coordinates().is_empty());
    let params = [0.5, 20.0, 1.0, 0.1, 9.81];
    let mut models = [&full, &lean].map(|eom| InterpretedModel::<Dyn>::new(eom).unwrap());
    for m in &mut models {
        m.set_parameters(&params).unwrap();
    }
    let n = full.coordinates.len();
    let iu = full
        .coordinates
        .iter()
        .position(|c| c.name.name == "u")
        .unwrap();
    // The particle on every element, at its nodes too.
    for k in 0..=32 {
        let s = k as f64 / 32.0;
        let q = DVector::from_fn(n, |i, _| {
            if i == iu {
                s
            } else {
                0.01 * ((i + 1) as f64 * (s + 0.3)).sin()
            }
        });
        let qd = DVector::from_fn(n, |i, _| 0.1 * ((i + 2) as f64 * (s + 0.1)).cos());
        let evaluations = models.each_ref().map(|m| {
            let mut out = Evaluation::with_dimension(Dyn(n));
            m.eval(&q, &qd, &[0.3, -0.2], &mut out).unwrap();
            out
        });
        assert_eq!(evaluations[0], evaluations[1], "u = {s}");
    }
}
