//! The acceleration `q'' = M^-1 (r - K q)` the integrators see, for the derived beam with a
//! moving particle, against the independent SymPy/mpmath reference values in `tests/data/`.

use flexlink::dynamics::{Dynamics, SecondOrderSystem};
use flexlink::model::{Const, Model};
use flexlink::simulate::DerivedModel;
use nalgebra::SVector;
use serde_json::Value;

fn check(model_file: &str, data_file: &str) {
    let root = env!("CARGO_MANIFEST_DIR");
    let text = std::fs::read_to_string(format!("{root}/{model_file}")).unwrap();
    let eom = flexlink::codegen::EquationsOfMotion::from_source(&text).unwrap();
    let mut model = DerivedModel::<Const<4>>::new(eom).unwrap();
    let cases: Vec<Value> =
        serde_json::from_str(&std::fs::read_to_string(format!("{root}/{data_file}")).unwrap())
            .unwrap();
    assert!(cases.len() >= 8);
    let pick = |obj: &Value, names: &[String]| -> Vec<f64> {
        names
            .iter()
            .map(|n| obj[n.as_str()].as_f64().unwrap())
            .collect()
    };
    let mut worst: f64 = 0.0;
    for case in &cases {
        model
            .set_parameters(&pick(&case["param"], model.parameters()))
            .unwrap();
        let coords = model.coordinates().to_vec();
        let q = SVector::<f64, 4>::from_vec(pick(&case["q"], &coords));
        let qd = SVector::<f64, 4>::from_vec(pick(&case["qd"], &coords));
        let inputs = pick(&case["input"], model.inputs());
        let law = move |_: f64, _: &SVector<f64, 4>, _: &SVector<f64, 4>, out: &mut [f64]| {
            out.copy_from_slice(&inputs)
        };
        let mut sys = Dynamics::new(&model, law);
        let mut qdd = SVector::<f64, 4>::zeros();
        sys.acceleration(0.0, &q, &qd, &mut qdd).unwrap();
        let expected: Vec<f64> = case["qdd"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        let scale = expected.iter().fold(1.0_f64, |a, x| a.max(x.abs()));
        for i in 0..4 {
            let err = (qdd[i] - expected[i]).abs() / scale;
            worst = worst.max(err);
            assert!(
                err < 1e-10,
                "{}: qdd[{i}] = {} vs {}",
                case["name"],
                qdd[i],
                expected[i]
            );
        }
    }
    assert!(worst.is_finite());
}

#[test]
fn accelerations_match_the_independent_reference() {
    check(
        "model/beam_particle.flex",
        "tests/data/beam_particle_reference.json",
    );
}

#[test]
fn accelerations_match_the_independent_reference_seed_kinematics() {
    check(
        "model/beam_particle_seed.flex",
        "tests/data/beam_particle_seed_reference.json",
    );
}
