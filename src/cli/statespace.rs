//! `flexlink statespace`: A, B, C, D of the n-mode link with poles, zeros of every output,
//! minimum-phase flags and the passivity (interlacing) test of the reflected tip.

use nalgebra::{Complex, DMatrix};
use serde_json::{json, Value};

use flexlink::link::{
    hub_modes, interlacing_modes, passivity_thresholds, position_output_zeros, AssumedModes,
    ClampedFreeMode, Link, LinkStateSpace, Output,
};

/// State space of the motor-driven flexible link.
#[derive(Debug, clap::Args)]
#[command(allow_negative_numbers = true)]
pub(super) struct Args {
    /// Link length l, m.
    #[arg(long)]
    pub length: f64,
    /// Flexural rigidity EI, N m^2.
    #[arg(long)]
    pub ei: f64,
    /// Mass per unit length rho A, kg/m.
    #[arg(long = "rho-a")]
    pub rho_a: f64,
    /// Hub inertia I_h, kg m^2.
    #[arg(long = "hub-inertia")]
    pub hub_inertia: f64,
    /// Number of flexible (clamped-free) modes n; the state has 2(n+1) entries.
    #[arg(long)]
    pub modes: usize,
    /// Strain gauge distance a from the clamp, m.
    #[arg(long)]
    pub gauge: f64,
    /// Distance c from the neutral axis to the gauged surface, m.
    #[arg(long)]
    pub c: f64,
    /// Print one JSON object instead of a readable summary.
    #[arg(long)]
    pub json: bool,
}

fn matrix(m: &DMatrix<f64>) -> Value {
    Value::from(
        (0..m.nrows())
            .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect::<Vec<_>>())
            .collect::<Vec<_>>(),
    )
}

fn complex_list(v: &[Complex<f64>]) -> Value {
    Value::from(
        v.iter()
            .map(|c| json!({"re": c.re, "im": c.im}))
            .collect::<Vec<_>>(),
    )
}

fn fmt_complex(c: &Complex<f64>) -> String {
    if c.im == 0.0 {
        format!("{:.6}", c.re)
    } else if c.re == 0.0 {
        format!("{:+.6}i", c.im)
    } else {
        format!("{:.6}{:+.6}i", c.re, c.im)
    }
}

/// Everything the subcommand reports, computed once for both printers.
struct Report {
    link: Link,
    model: AssumedModes,
    ss: LinkStateSpace,
    state: Vec<String>,
    zeros: Vec<(Output, flexlink::link::ZeroSet)>,
    frequencies: Vec<f64>,
    interlacing: usize,
    thresholds: Vec<Option<f64>>,
    hub_freq: Vec<f64>,
    strain_to_tip: f64,
    high_freq_gain_yr: f64,
}

/// Runs the subcommand.
pub(super) fn run(args: Args) -> Result<(), String> {
    let report = analyse(&args)?;
    if args.json {
        print_json(&args, &report);
    } else {
        print_text(&args, &report);
    }
    Ok(())
}

fn analyse(args: &Args) -> Result<Report, String> {
    let err = |e: flexlink::link::LinkError| e.to_string();
    let link = Link::new(args.length, args.ei, args.rho_a).map_err(err)?;
    let model = AssumedModes::new(&link, args.hub_inertia, args.modes).map_err(err)?;
    let ss = LinkStateSpace::new(model.clone(), args.gauge, args.c).map_err(err)?;
    let n = model.mode_count() + 1;
    let mut state = Vec::with_capacity(2 * n);
    for i in 1..=n {
        state.push(format!("q{i}"));
        state.push(format!("q{i}_dot"));
    }
    let mut zeros = Vec::new();
    for out in Output::ALL {
        let z = position_output_zeros(&model, &ss.output_vector(out)).map_err(|e| match e {
            flexlink::link::LinkError::ZeroTransfer { .. } => {
                flexlink::link::LinkError::ZeroTransfer { output: out.name() }.to_string()
            }
            other => other.to_string(),
        })?;
        zeros.push((out, z));
    }
    let frequencies = model.natural_frequencies();
    let yr_vector = ss.output_vector(Output::ReflectedTip);
    let interlacing = interlacing_modes(&zeros[3].1, &frequencies);
    let thresholds = passivity_thresholds(&model, &yr_vector).map_err(err)?;
    let hub = hub_modes(&link, args.hub_inertia, args.modes).map_err(err)?;
    let hub_freq: Vec<f64> = hub.iter().map(|m| m.omega(&link)).collect();
    let first = ClampedFreeMode::new(1, link.length);
    let strain_to_tip = first.phi(link.length) / (args.c * first.derivative(args.gauge, 2));
    let high_freq_gain_yr = yr_vector.dot(&model.input_direction());

    Ok(Report {
        link,
        model,
        ss,
        state,
        zeros,
        frequencies,
        interlacing,
        thresholds,
        hub_freq,
        strain_to_tip,
        high_freq_gain_yr,
    })
}

fn print_json(args: &Args, report: &Report) {
    let Report {
        link,
        model,
        ss,
        state,
        zeros,
        frequencies,
        interlacing,
        thresholds,
        hub_freq,
        strain_to_tip,
        high_freq_gain_yr,
    } = report;
    let mut zero_obj = serde_json::Map::new();
    let mut mp_obj = serde_json::Map::new();
    for (out, z) in zeros {
        zero_obj.insert(out.name().into(), complex_list(&z.s));
        mp_obj.insert(out.name().into(), Value::from(z.minimum_phase()));
    }
    let poles: Vec<Complex<f64>> = ss
        .poles()
        .iter()
        .map(|&(re, im)| Complex::new(re, im))
        .collect();
    let thr: Vec<Value> = thresholds
        .iter()
        .enumerate()
        .map(|(k, t)| {
            json!({
                "modes": k + 1,
                "max_hub_inertia": t.filter(|x| x.is_finite()),
                "unbounded": t.is_some_and(|x| x.is_infinite()),
            })
        })
        .collect();
    let out = json!({
        "parameters": {
            "length": link.length, "ei": link.ei, "rho_a": link.rho_a,
            "hub_inertia": args.hub_inertia, "modes": args.modes,
            "gauge": args.gauge, "c": args.c,
        },
        "state": state,
        "input": "tau",
        "outputs": Output::ALL.iter().map(|o| o.name()).collect::<Vec<_>>(),
        "a": matrix(&ss.a),
        "b": matrix(&ss.b),
        "c": matrix(&ss.c),
        "d": matrix(&ss.d),
        "poles": complex_list(&poles),
        "natural_frequencies": frequencies,
        "zeros": zero_obj,
        "minimum_phase": mp_obj,
        "y_r_interlacing_modes": interlacing,
        "y_r_high_frequency_gain": high_freq_gain_yr,
        "y_r_passivity_hub_inertia": thr,
        "inertia": {
            "beam": link.beam_inertia(),
            "effective": model.effective_inertia(),
            "seed_denominator": args.hub_inertia,
        },
        "seed_closed_form_frequencies": model.seed_frequencies(),
        "hub_mode_frequencies": hub_freq,
        "one_mode_strain_to_tip": strain_to_tip,
    });
    println!("{out}");
}

fn print_text(args: &Args, report: &Report) {
    let Report {
        link,
        model,
        ss,
        state,
        zeros,
        frequencies,
        interlacing,
        thresholds,
        hub_freq,
        strain_to_tip,
        ..
    } = report;

    println!(
        "flexible link: l = {} m, EI = {} N m^2, rho A = {} kg/m, I_h = {} kg m^2, {} modes, gauge at a = {} m, c = {} m",
        link.length, link.ei, link.rho_a, args.hub_inertia, args.modes, args.gauge, args.c
    );
    println!(
        "state x = [{}], input tau, outputs y = [q1, strain, y, y_r]",
        state.join(", ")
    );
    for (name, m) in [("A", &ss.a), ("B", &ss.b), ("C", &ss.c), ("D", &ss.d)] {
        println!("{name} =");
        for i in 0..m.nrows() {
            let row: Vec<String> = (0..m.ncols())
                .map(|j| format!("{:>13.6e}", m[(i, j)]))
                .collect();
            println!("  [{}]", row.join(" "));
        }
    }
    println!(
        "inertia: beam I_b = {:.6e}, exact denominator I_h + I_b - rho A sum gamma^2 = {:.6e} (seed: I_h = {:.6e})",
        link.beam_inertia(),
        model.effective_inertia(),
        args.hub_inertia
    );
    println!(
        "{:>4} {:>16} {:>16} {:>16}",
        "k", "omega exact", "omega seed", "omega hub (cont.)"
    );
    let seed = model.seed_frequencies();
    for (k, w) in frequencies.iter().enumerate() {
        println!(
            "{:>4} {:>16.6} {:>16.6} {:>16.6}",
            k + 1,
            w,
            seed.get(k).copied().unwrap_or(f64::INFINITY),
            hub_freq.get(k).copied().unwrap_or(f64::NAN)
        );
    }
    if seed.is_empty() {
        println!("(the seed's form divides by I_h = 0: no frequencies, shown as inf)");
    }
    println!("poles: 0 (double), +-i omega_k above");
    for (out, z) in zeros {
        let list: Vec<String> = z.s.iter().map(fmt_complex).collect();
        println!(
            "zeros tau -> {:<6} [{}] {}",
            out.name(),
            list.join(", "),
            if z.minimum_phase() {
                "minimum phase"
            } else {
                "non-minimum phase"
            }
        );
    }
    println!(
        "tau -> y_r interlaces over the first {interlacing} of {} modes",
        args.modes
    );
    for (k, t) in thresholds.iter().enumerate() {
        let text = match t {
            None => "never (fails at I_h = 0)".to_string(),
            Some(x) if x.is_infinite() => "for every I_h".to_string(),
            Some(x) => format!(
                "for I_h < {x:.6e} kg m^2 (I_h / I_b < {:.6})",
                x / link.beam_inertia()
            ),
        };
        println!("  first {} mode(s): {text}", k + 1);
    }
    println!("one-mode tip: y = l q1 + {strain_to_tip:.6e} eps(a)");
}
