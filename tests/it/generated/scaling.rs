//! How the cost of a multi-element beam grows with the number of elements `N`: derivation, CSE
//! and emission time, operation counts of the element kernels and of the terms outside the
//! elements, and what rustc needs for the emitted file. The report is ignored in normal runs (it derives up to 64
//! elements); run it with
//! `cargo test --release --test it generated::scaling -- --ignored --nocapture`.
//! The small cases are checked in every run: the operations of one evaluation must grow at
//! most linearly in `N`.

use std::time::Instant;

use flexlink_codegen::{ir::Kernel, ir::Kernels, kernel_file_from_source, EquationsOfMotion};

/// The rotating beam of `n` Hermite elements with a sliding particle, exact kinematics.
fn beam_particle(n: usize) -> String {
    format!(
        "model mesh; param rho_a; param ei; param l; param m; param g;
         space x in 0..l elements {n};
         field w = hermite(x, q);
         coord u; coord theta; input tau -> theta; input f -> u;
         let p = rot(theta) * [x, w];
         let v = dt(p);
         let particle = at(p, x, u);
         let vp = dt(particle);
         kinetic = integral(1/2*rho_a*dot(v, v)) + 1/2*m*dot(vp, vp);
         potential = integral(1/2*ei*d(w, x, 2)^2 + rho_a*g*p[1]) + m*g*particle[1];
         output tip = at(w, x, l);"
    )
}

fn derive(n: usize) -> EquationsOfMotion {
    let text = beam_particle(n);
    EquationsOfMotion::from_source(&text).unwrap_or_else(|d| panic!("{}", d.render("mesh", &text)))
}

/// Operations of the shared terms and the most of any element.
fn operations(kernel: &Kernel) -> (usize, usize) {
    let base = kernel.dag.op_count().total();
    let element = kernel.elements.as_ref().map_or(0, |el| {
        el.pieces
            .iter()
            .map(|d| d.op_count().total())
            .max()
            .unwrap_or(0)
    });
    (base, element)
}

/// One evaluation (shared terms plus one element) must not cost more than linear growth from
/// two to eight elements allows: the beam's matrices are banded except for the hub row, and
/// an element's terms touch only its own nodes, the particle and the hub.
#[test]
fn operations_per_evaluation_grow_at_most_linearly() {
    let per_eval = |n: usize| {
        let kernel = Kernel::mass_rhs(&derive(n)).expect("kernel builds");
        let (base, element) = operations(&kernel);
        (base, element)
    };
    let (b2, e2) = per_eval(2);
    let (b8, e8) = per_eval(8);
    // Linear growth: quadrupling N at most quadruples the shared part, and the element part
    // does not grow (each element has the same four node coordinates).
    assert!(b8 <= 4 * b2, "shared terms: {b2} at N = 2, {b8} at N = 8");
    assert!(
        e8 <= e2 + e2 / 10,
        "one element: {e2} at N = 2, {e8} at N = 8"
    );
}

/// The element kernels' operations of `mass_and_rhs`: beam element, particle on its element,
/// terms outside the elements.
fn element_operations(kernels: &Kernels) -> [usize; 3] {
    let mesh = kernels.mesh.as_ref().expect("element kernels");
    [
        mesh.element.mass_rhs.dag.op_count().total(),
        mesh.particle
            .as_ref()
            .map_or(0, |p| p.mass_rhs.dag.op_count().total()),
        kernels.mass_rhs.dag.op_count().total(),
    ]
}

/// The emitted module does not grow with the mesh: the element kernels are the same, and the
/// file differs by the names of the coordinates.
#[test]
fn the_emitted_module_does_not_grow_with_the_number_of_elements() {
    let emitted = |n: usize| {
        let eom = derive(n);
        let kernels = Kernels::new(&eom).expect("kernels build");
        let file = kernels.file(&eom, "model/mesh.flex").expect("emits");
        (element_operations(&kernels), file.lines().count())
    };
    let (ops2, lines2) = emitted(2);
    let (ops8, lines8) = emitted(8);
    assert_eq!(ops2[..2], ops8[..2], "element kernels at N = 2 and 8");
    assert!(
        10 * lines8 <= 11 * lines2,
        "{lines2} lines at N = 2, {lines8} at N = 8"
    );
}

/// Wall time and peak memory of `/usr/bin/time -v rustc` on one file, if both are available.
fn rustc_cost(path: &std::path::Path, out_dir: &std::path::Path) -> Option<(f64, f64)> {
    let start = Instant::now();
    let output = std::process::Command::new("/usr/bin/time")
        .arg("-v")
        .args(["rustc", "--edition", "2021", "--crate-type", "lib"])
        .args(["-C", "opt-level=3", "--extern"])
        .arg(format!(
            "flexlink_kernel_api={}",
            out_dir.join("libflexlink_kernel_api.rlib").display()
        ))
        .arg("--out-dir")
        .arg(out_dir)
        .arg(path)
        .output()
        .ok()?;
    let seconds = start.elapsed().as_secs_f64();
    if !output.status.success() {
        println!("rustc failed: {}", String::from_utf8_lossy(&output.stderr));
        return None;
    }
    let report = String::from_utf8_lossy(&output.stderr);
    let kib: f64 = report
        .lines()
        .find_map(|l| {
            l.trim()
                .strip_prefix("Maximum resident set size (kbytes): ")
        })?
        .trim()
        .parse()
        .ok()?;
    Some((seconds, kib / 1024.0))
}

#[test]
#[ignore = "timing report: cargo test --release --test it generated::scaling -- --ignored --nocapture"]
fn scaling_report() {
    let dir = std::env::temp_dir().join("flexlink_scaling");
    std::fs::create_dir_all(&dir).expect("temporary directory");
    // The kernels implement the API crate's trait: build it once for every file to link to.
    let api = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("generated/api/src/lib.rs");
    let built = std::process::Command::new("rustc")
        .args(["--edition", "2021", "--crate-type", "lib"])
        .args([
            "--crate-name",
            "flexlink_kernel_api",
            "-C",
            "opt-level=3",
            "--out-dir",
        ])
        .arg(&dir)
        .arg(&api)
        .status();
    assert!(
        built.is_ok_and(|s| s.success()),
        "cannot build {}",
        api.display()
    );
    println!(
        "| N | coords | derive ms | CSE ms | emit ms | generate ms | mass_and_rhs ops: element + \
         particle + outside | lines | rustc -O3 s | rustc peak MiB |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    // `FLEXLINK_SCALING_N=8,16` runs only those sizes.
    let sizes: Vec<usize> = match std::env::var("FLEXLINK_SCALING_N") {
        Ok(list) => list
            .split(',')
            .filter_map(|s| s.trim().parse().ok())
            .collect(),
        Err(_) => vec![1, 2, 4, 8, 16, 32, 64, 128, 256],
    };
    for n in sizes {
        let text = beam_particle(n);
        let start = Instant::now();
        let eom = EquationsOfMotion::from_source(&text).expect("derives");
        let derive_ms = start.elapsed().as_secs_f64() * 1e3;
        let start = Instant::now();
        let kernels = Kernels::new(&eom).expect("kernels build");
        let cse_ms = start.elapsed().as_secs_f64() * 1e3;
        let start = Instant::now();
        let file = kernels.file(&eom, "model/mesh.flex").expect("emits");
        let emit_ms = start.elapsed().as_secs_f64() * 1e3;
        // What `flexlink generate` and `model!` run: the same file, the particle's terms on
        // each element left to the element kernels.
        let start = Instant::now();
        let generated = kernel_file_from_source("model/mesh.flex", &text).expect("generates");
        let generate_ms = start.elapsed().as_secs_f64() * 1e3;
        assert_eq!(generated.lines().count(), file.lines().count());
        let [element, particle, outside] = element_operations(&kernels);
        let path = dir.join(format!("beam_particle_{n}.rs"));
        std::fs::write(&path, &file).expect("file written");
        let (rustc_s, rustc_mib) = rustc_cost(&path, &dir).unwrap_or((f64::NAN, f64::NAN));
        println!(
            "| {n} | {} | {derive_ms:.1} | {cse_ms:.1} | {emit_ms:.1} | {generate_ms:.1} | \
             {element} + {particle} + {outside} | {} | {rustc_s:.1} | {rustc_mib:.0} |",
            eom.coordinates.len(),
            file.lines().count()
        );
    }
}
