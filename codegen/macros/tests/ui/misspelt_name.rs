//! One misspelt name in the model: one error, at the name, and the code using the module
//! type-checks against stubs with the model's real declarations.
mod arm {
    flexlink_macros::model!("tests/ui/arm_misspelt.flex");
}

fn main() {
    let p = arm::Params {
        rho_a: 0.5,
        ei: 20.0,
        ..arm::Params::default()
    };
    let q = [0.0; 2];
    let mut out = arm::Output::ZERO;
    arm::eval(&p, &q, &q, &[0.0; arm::NU], &mut out);
    let _ = out.mass[arm::THETA][arm::Q] + out.outputs[arm::OUT_TIP_DEFLECTION];
    let _ = (arm::N, arm::IN_TAU, arm::PARAMETERS);
}
