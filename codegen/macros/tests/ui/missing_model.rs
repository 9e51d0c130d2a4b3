//! A model file that does not exist: one error, at the path. Nothing is known about the model,
//! so the stubs declare nothing (`N = 0`); code that sizes its arrays by the module's constants
//! still type-checks.
mod arm {
    flexlink_macros::model!("model/no_such_model.flex");
}

fn main() {
    let p = arm::Params::default();
    let q = [0.0; arm::N];
    let mut out = arm::Output::ZERO;
    arm::eval(&p, &q, &q, &[0.0; arm::NU], &mut out);
    let _ = (out.kinetic, arm::PARAMETERS);
}
