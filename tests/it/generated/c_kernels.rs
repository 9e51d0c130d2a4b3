//! The C kernels against the Rust kernels: for every shipped model (and a mesh of piecewise
//! terms and one of element kernels), `NAME.h` and `NAME.c` are compiled by the system C
//! compiler with warnings as errors, a driver evaluates every kernel at random states, and each
//! value must agree with the Rust kernel's to 1e-14 relative.
//!
//! Both print the same programs; C99 in ISO mode contracts no multiply-add and both call the
//! platform's `sin`/`cos`, so the values are expected to agree to the last bit; 1e-14 leaves room
//! for a libm that rounds differently in the last place, nothing more.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use flexlink_codegen::c_files_from_source;

const TOL: f64 = 1e-14;
const STATES: usize = 25;

/// The warnings-as-errors flags every C file must pass.
pub(crate) const CFLAGS: [&str; 5] = ["-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror"];

#[allow(unexpected_cfgs)]
mod piecewise_mesh {
    flexlink_macros::model!("tests/data/piecewise_mesh.flex");
}

#[allow(unexpected_cfgs)]
mod mesh_model {
    flexlink_macros::model!("tests/ui/mesh_model.flex");
}

/// The system C compiler (`$CC`, else `cc`), or `None` with a message when there is none.
/// Under `CI=true` (as `.ci/run` sets it) a missing compiler fails the test instead: CI must
/// not pass by skipping the C checks.
pub(crate) fn c_compiler() -> Option<String> {
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let found = Command::new(&cc)
        .arg("--version")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if !found {
        assert!(
            std::env::var("CI").as_deref() != Ok("true"),
            "no C compiler `{cc}` on this machine, and CI=true (set CC to use another)"
        );
        eprintln!("skipping: no C compiler `{cc}` on this machine (set CC to use another)");
    }
    found.then_some(cc)
}

/// A fresh directory under the system's temporary directory.
pub(crate) fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("flexlink-c-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

/// Compiles `sources` in `dir` into `dir/name`, failing with the compiler's messages.
pub(crate) fn compile(cc: &str, dir: &Path, sources: &[&str], name: &str) -> PathBuf {
    let exe = dir.join(name);
    let output = Command::new(cc)
        .args(CFLAGS)
        .arg("-I")
        .arg(dir)
        .args(sources.iter().map(|s| dir.join(s)))
        .arg("-lm")
        .arg("-o")
        .arg(&exe)
        .output()
        .expect("the C compiler runs");
    assert!(
        output.status.success(),
        "{cc} {sources:?} failed:\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    exe
}

/// A driver for any model: reads states, prints every kernel's values, one state a line.
fn driver(name: &str, jacobians: bool, accelerations: bool) -> String {
    let upper = name.to_uppercase();
    let acc = if accelerations {
        "    double acc[M(N)] = {0.0};\n    printf(\"%d \", K(accelerations)(&p, q, qd, u, acc));\n    \
         put(acc, M(N));\n    K(prepared) c;\n    K(prepare)(&p, &c);\n    \
         double prepared[M(N)] = {0.0};\n    \
         printf(\"%d \", K(accelerations_prepared)(&c, q, qd, u, prepared));\n    \
         put(prepared, M(N));\n"
    } else {
        ""
    };
    let jac = if jacobians {
        "    K(derivatives) j;\n    K(jacobians)(&p, q, qd, u, qdd, &j);\n    \
         put(&j.rhs_position[0][0], M(N) * M(N));\n    put(&j.rhs_velocity[0][0], M(N) * M(N));\n    \
         put(&j.rhs_input[0][0], M(N) * M(NU));\n    put(&j.mass_position[0][0], M(N) * M(N));\n"
    } else {
        ""
    };
    format!(
        "#include <stdio.h>\n#include \"{name}.h\"\n#define K(x) {name}_##x\n#define M(x) {upper}_##x\n\
         static void put(const double *v, int n) {{ for (int i = 0; i < n; i++) printf(\"%.17g \", v[i]); }}\n\
         static int get(double *v, int n) {{ for (int i = 0; i < n; i++) if (scanf(\"%lf\", &v[i]) != 1) return 0; return 1; }}\n\
         int main(void) {{\n  for (;;) {{\n    double a[M(NP)], q[M(N)], qd[M(N)], u[M(NU) + 1], qdd[M(N)];\n\
         if (!get(a, M(NP)) || !get(q, M(N)) || !get(qd, M(N)) || !get(u, M(NU)) || !get(qdd, M(N))) return 0;\n\
         K(params) p = K(params_from_array)(a);\n    K(output) o;\n    K(eval)(&p, q, qd, u, &o);\n\
         put(&o.mass[0][0], M(N) * M(N));\n    put(&o.stiffness[0][0], M(N) * M(N));\n    put(o.rhs, M(N));\n\
         put(&o.kinetic, 1);\n    put(&o.potential, 1);\n    put(&o.dissipated_power, 1);\n    put(o.outputs, M(NO));\n\
         double mass[M(N)][M(N)], rhs[M(N)], forces[M(N)], power, nodes[M(ELEMENTS) + 1];\n\
         K(mass_and_rhs)(&p, q, qd, u, mass, rhs);\n    put(&mass[0][0], M(N) * M(N));\n    put(rhs, M(N));\n\
         K(mass_matrix)(&p, q, mass);\n    put(&mass[0][0], M(N) * M(N));\n\
         K(generalized_forces)(&p, q, qd, u, forces);\n    put(forces, M(N));\n\
         K(dissipated_power)(&p, q, qd, &power);\n    put(&power, 1);\n\
         {jac}{acc}    printf(\"%d \", K(element_of)(&p, q));\n\
         K(mesh_nodes)(&p, nodes);\n    put(nodes, M(ELEMENTS) + 1);\n    printf(\"\\n\");\n  }}\n}}\n"
    )
}

/// The Rust kernels' values in the driver's order for one state `(p, q, qd, u, qdd)`.
macro_rules! rust_values {
    ($k:path, [$($jacobians:ident)?], [$($accelerations:ident)?]) => {{
        use $k as k;
        |s: &[Vec<f64>; 5]| -> Vec<f64> {
            let p = k::Params::from_array(s[0].clone().try_into().expect("NP values"));
            let q: [f64; k::N] = s[1].clone().try_into().expect("N values");
            let qd: [f64; k::N] = s[2].clone().try_into().expect("N values");
            let u: [f64; k::NU] = s[3].clone().try_into().expect("NU values");
            let _qdd: [f64; k::N] = s[4].clone().try_into().expect("N values");
            let mut v = Vec::new();
            let mut o = k::Output::ZERO;
            k::eval(&p, &q, &qd, &u, &mut o);
            v.extend(o.mass.iter().flatten());
            v.extend(o.stiffness.iter().flatten());
            v.extend(o.rhs);
            v.extend([o.kinetic, o.potential, o.dissipated_power]);
            v.extend(o.outputs);
            let (mut mass, mut rhs) = ([[0.0; k::N]; k::N], [0.0; k::N]);
            k::mass_and_rhs(&p, &q, &qd, &u, &mut mass, &mut rhs);
            v.extend(mass.iter().flatten());
            v.extend(rhs);
            k::mass_matrix(&p, &q, &mut mass);
            v.extend(mass.iter().flatten());
            k::generalized_forces(&p, &q, &qd, &u, &mut rhs);
            v.extend(rhs);
            let mut power = 0.0;
            k::dissipated_power(&p, &q, &qd, &mut power);
            v.push(power);
            $(
                let mut j = k::Jacobians::ZERO;
                k::$jacobians(&p, &q, &qd, &u, &_qdd, &mut j);
                v.extend(j.rhs_position.iter().flatten());
                v.extend(j.rhs_velocity.iter().flatten());
                v.extend(j.rhs_input.iter().flatten());
                v.extend(j.mass_position.iter().flatten());
            )?
            $(
                let mut a = [0.0; k::N];
                let status = k::$accelerations(&p, &q, &qd, &u, &mut a);
                v.push(status.map_or_else(|e| 1.0 + e.pivot as f64, |()| 0.0));
                v.extend(a);
                // The C and Rust kernels on prepared parameters, in the same order.
                let mut b = [0.0; k::N];
                let status = k::accelerations_prepared(&k::Prepared::new(&p), &q, &qd, &u, &mut b);
                v.push(status.map_or_else(|e| 1.0 + e.pivot as f64, |()| 0.0));
                v.extend(b);
            )?
            v.push(k::element_of(&p, &q).map_or(-1.0, |e| e as f64));
            v.extend(k::mesh_nodes(&p));
            v
        }
    }};
}

/// A small deterministic generator (xorshift), so a failure reproduces.
struct Rng(u64);

impl Rng {
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// Random states for a model of `sizes = [NP, N, NU]`: parameters in [0.5, 2], coordinates in
/// [-0.5, 1.5] (inside and outside a mesh on [0, l]), velocities, inputs and accelerations in
/// [-2, 2].
fn states(sizes: [usize; 3], seed: u64) -> Vec<[Vec<f64>; 5]> {
    let mut rng = Rng(seed);
    let [np, n, nu] = sizes;
    (0..STATES)
        .map(|_| {
            let mut v = |len: usize, lo: f64, hi: f64| -> Vec<f64> {
                (0..len).map(|_| rng.range(lo, hi)).collect()
            };
            [
                v(np, 0.5, 2.0),
                v(n, -0.5, 1.5),
                v(n, -2.0, 2.0),
                v(nu, -2.0, 2.0),
                v(n, -2.0, 2.0),
            ]
        })
        .collect()
}

/// Generates, compiles and runs the C kernels of the model file `path` and compares them with
/// `rust` at random states.
fn check(
    cc: &str,
    path: &str,
    sizes: [usize; 3],
    [jacobians, accelerations]: [bool; 2],
    rust: impl Fn(&[Vec<f64>; 5]) -> Vec<f64>,
) {
    let text = std::fs::read_to_string(path).expect("model file");
    let files = c_files_from_source(path, &text).expect("the model emits C");
    assert_eq!(
        files.header.contains("HAS_JACOBIANS"),
        jacobians,
        "{path}: the C kernels have jacobians exactly where the Rust kernels do"
    );
    assert_eq!(
        files.header.contains("HAS_ACCELERATIONS"),
        accelerations,
        "{path}: the C kernels have the fused accelerations exactly where the Rust kernels do"
    );
    let dir = scratch(&files.name);
    std::fs::write(dir.join(format!("{}.h", files.name)), &files.header).expect("header");
    std::fs::write(dir.join(format!("{}.c", files.name)), &files.source).expect("source");
    std::fs::write(
        dir.join("driver.c"),
        driver(&files.name, jacobians, accelerations),
    )
    .expect("driver");
    let source = format!("{}.c", files.name);
    let exe = compile(cc, &dir, &["driver.c", &source], "driver");
    let states = states(sizes, 0x9e37_79b9_7f4a_7c15 ^ path.len() as u64);
    let mut input = String::new();
    for s in &states {
        for v in s.iter().flatten() {
            input.push_str(&format!("{v:?} "));
        }
        input.push('\n');
    }
    let mut child = Command::new(&exe)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("the driver runs");
    std::io::Write::write_all(&mut child.stdin.take().expect("stdin"), input.as_bytes())
        .expect("states written");
    let output = child.wait_with_output().expect("the driver finishes");
    assert!(output.status.success(), "{path}: the driver failed");
    let text = String::from_utf8(output.stdout).expect("utf-8");
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), states.len(), "{path}: one line per state");
    let mut compared = 0;
    for (s, line) in states.iter().zip(&lines) {
        let c: Vec<f64> = line
            .split_whitespace()
            .map(|x| x.parse().expect("a number"))
            .collect();
        let r = rust(s);
        assert_eq!(
            c.len(),
            r.len(),
            "{path}: as many values from C as from Rust"
        );
        for (k, (c, r)) in c.iter().zip(&r).enumerate() {
            let agree = c == r || (c - r).abs() <= TOL * r.abs();
            assert!(agree, "{path}: value {k} at {s:?}: C {c:e}, Rust {r:e}");
            compared += 1;
        }
    }
    assert!(compared > STATES * 20, "{path}: compared {compared} values");
}

#[test]
fn c_kernels_agree_with_the_rust_kernels_for_every_model() {
    let Some(cc) = c_compiler() else { return };
    use flexlink_kernels as g;
    let size = |np, n, nu| [np, n, nu];
    check(
        &cc,
        "model/beam_particle.flex",
        size(
            g::beam_particle::NP,
            g::beam_particle::N,
            g::beam_particle::NU,
        ),
        [true, true],
        rust_values!(g::beam_particle, [jacobians], [accelerations]),
    );
    check(
        &cc,
        "model/beam_particle_8.flex",
        size(
            g::beam_particle_8::NP,
            g::beam_particle_8::N,
            g::beam_particle_8::NU,
        ),
        [true, false],
        rust_values!(g::beam_particle_8, [jacobians], []),
    );
    check(
        &cc,
        "model/beam_particle_seed.flex",
        size(
            g::beam_particle_seed::NP,
            g::beam_particle_seed::N,
            g::beam_particle_seed::NU,
        ),
        [true, true],
        rust_values!(g::beam_particle_seed, [jacobians], [accelerations]),
    );
    check(
        &cc,
        "model/flexible_link.flex",
        size(
            g::flexible_link::NP,
            g::flexible_link::N,
            g::flexible_link::NU,
        ),
        [true, true],
        rust_values!(g::flexible_link, [jacobians], [accelerations]),
    );
    check(
        &cc,
        "model/spatial_arm.flex",
        size(g::spatial_arm::NP, g::spatial_arm::N, g::spatial_arm::NU),
        [true, true],
        rust_values!(g::spatial_arm, [jacobians], [accelerations]),
    );
    check(
        &cc,
        "model/two_link_flexible.flex",
        size(
            g::two_link_flexible::NP,
            g::two_link_flexible::N,
            g::two_link_flexible::NU,
        ),
        [true, true],
        rust_values!(g::two_link_flexible, [jacobians], [accelerations]),
    );
    check(
        &cc,
        "tests/data/piecewise_mesh.flex",
        size(piecewise_mesh::NP, piecewise_mesh::N, piecewise_mesh::NU),
        [true, false],
        rust_values!(piecewise_mesh, [jacobians], []),
    );
    check(
        &cc,
        "tests/ui/mesh_model.flex",
        size(mesh_model::NP, mesh_model::N, mesh_model::NU),
        [true, false],
        rust_values!(mesh_model, [jacobians], []),
    );
    // Every shipped model is among the ones above.
    let mut shipped: Vec<String> = std::fs::read_dir("model")
        .expect("model/")
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter(|n| n.ends_with(".flex"))
        .collect();
    shipped.sort();
    assert_eq!(
        shipped,
        [
            "beam_particle.flex",
            "beam_particle_8.flex",
            "beam_particle_seed.flex",
            "flexible_link.flex",
            "spatial_arm.flex",
            "two_link_flexible.flex"
        ],
        "a new model needs its line above"
    );
}
