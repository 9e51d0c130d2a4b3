//! A syntax error in an energy of the model: one error, at the dangling `+`. The declarations
//! still read, so the code using the module type-checks against stubs with the real ones.
mod arm {
    flexlink_macros::model!("tests/ui/arm_syntax.flex");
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
