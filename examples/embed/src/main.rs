//! A crate of its own embeds flexlink: `model!` expands `model/arm.flex` into kernels at
//! compile time, `flexlink::Compiled` turns them into a runtime model, and Dormand-Prince
//! integrates a hub slew under a PD torque. The energy balance closes: the change of `T + V`
//! equals the work of the motor plus the (negative) work of the bearing's damper.

use flexlink::dynamics::Dynamics;
use flexlink::integrate::{Dopri5, State, Stepper};
use flexlink::model::{Const, Vector};

mod arm {
    flexlink_macros::model!("model/arm.flex");
}

type Dim = Const<{ arm::N }>;
type V = Vector<Dim>;

/// The motor's PD law, slewing the hub to 1 rad.
fn torque(q: &V, qd: &V) -> f64 {
    4.0 * (1.0 - q[arm::THETA]) - 0.8 * qd[arm::THETA]
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let p = arm::Params {
        i_h: 0.05,
        c: 0.1,
        rho_a: 0.5,
        ei: 8.0,
        l: 1.0,
        m_tip: 0.2,
    };
    let model = flexlink::Compiled::from_kernel(arm::Kernel, p);
    let mut sys = Dynamics::new(&model, |_t, q: &V, qd: &V, u: &mut [f64]| {
        u[arm::IN_TAU] = torque(q, qd)
    });
    let start = State::zeros(Const); // at rest, undeformed
    let e0 = sys.evaluate(start.t, &start.q, &start.qd)?.0.energy();
    let mut dopri = Dopri5::new(start, 1e-10, 1e-12, None)?;

    // Power of the motor and of the damper; their work by Simpson's rule on the dense output.
    let power = |s: &State<Dim>| {
        let w = s.qd[arm::THETA];
        [torque(&s.q, &s.qd) * w, -p.c * w * w]
    };
    let (mut motor, mut damper) = (0.0, 0.0);
    let t_end = 5.0;
    while dopri.state().t < t_end {
        dopri.step(&mut sys, t_end)?;
        let (a, b) = (dopri.previous_time(), dopri.state().t);
        let [p0, pm, p1] = [a, 0.5 * (a + b), b].map(|t| power(&dopri.interpolate(t)));
        motor += (b - a) / 6.0 * (p0[0] + 4.0 * pm[0] + p1[0]);
        damper += (b - a) / 6.0 * (p0[1] + 4.0 * pm[1] + p1[1]);
    }

    let s = *dopri.state();
    let change = sys.evaluate(s.t, &s.q, &s.qd)?.0.energy() - e0;
    println!("state at t = {}:", s.t);
    for (i, name) in arm::COORDINATES.iter().enumerate() {
        println!("  {name} = {:.6}, {name}_dot = {:.6}", s.q[i], s.qd[i]);
    }
    println!("energy change {change:.9} J = motor {motor:.9} J + damper {damper:.9} J");
    println!(
        "balance error {:.1e} J ({} steps)",
        change - motor - damper,
        dopri.stats().accepted
    );
    Ok(())
}
