//! The checked-in Rust kernel of beam_particle (`generated/src/beam_particle.rs`) behind the C
//! harness's signature, built by `run.sh` as a static library with `rustc -C opt-level=3 -C
//! target-cpu=native`, so the harness times it beside the C kernels in one run. Like the C
//! adapter it packs the upper triangle of M.
#![allow(unsafe_code)]

#[path = "../../generated/src/beam_particle.rs"]
#[allow(dead_code)] // the harness calls one function of the module
mod k;

/// `void beam_particle_rust(const double p[5], const double q[4], const double qd[4],
/// const double in[2], double m_out[10], double r_out[4])`.
#[no_mangle]
pub extern "C" fn beam_particle_rust(
    p: *const [f64; 5],
    q: *const [f64; 4],
    qd: *const [f64; 4],
    inputs: *const [f64; 2],
    m_out: *mut [f64; 10],
    r_out: *mut [f64; 4],
) {
    // SAFETY: the harness passes arrays of these lengths that do not overlap.
    let (p, q, qd, inputs, m_out, r_out) =
        unsafe { (&*p, &*q, &*qd, &*inputs, &mut *m_out, &mut *r_out) };
    let params = k::Params::from_array(*p);
    let mut m = [[0.0; 4]; 4];
    k::mass_and_rhs(&params, q, qd, inputs, &mut m, r_out);
    let mut n = 0;
    for (i, row) in m.iter().enumerate() {
        for v in &row[i..] {
            m_out[n] = *v;
            n += 1;
        }
    }
}
