//! `flexlink simulate`: run a scenario (or the built-in default), write CSV and SVG, print a
//! summary or one JSON object.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressStyle};

use flexlink::simulate::{self, Report, SimulateError};

use super::Failure;

/// Simulate a scenario: integrate the model, write `<name>.csv` and `<name>.svg`, and summarise.
#[derive(Debug, clap::Args)]
pub(super) struct Args {
    /// The scenario file (TOML); without it the built-in default runs (a hub slew of the
    /// flexible beam while a spring pushes the particle outward).
    pub scenario: Option<PathBuf>,
    /// Directory for the CSV and SVG files (created if missing).
    #[arg(long, default_value = "out")]
    pub out: PathBuf,
    /// Print one JSON object instead of the summary.
    #[arg(long)]
    pub json: bool,
    /// Also write PNG images next to the SVG files (`<name>.png`, `<name>-arm.png`).
    #[arg(long)]
    pub png: bool,
    /// Also write `<name>-arm-animated.svg`, the arm moving in real time (a self-contained
    /// SVG that any browser plays offline).
    #[arg(long)]
    pub animate: bool,
    /// How the model's kernels run: `jit` (compiled at run time), `interpreter` (the
    /// reference) or `compiled` (the kernel built into the binary). By default a model file
    /// built into the binary runs on its kernel and any other is compiled at run time; when
    /// the run-time compiler refuses a model, the interpreter runs it and one line says why.
    #[arg(long)]
    pub evaluator: Option<flexlink::Evaluator>,
}

/// A progress bar that appears only on a terminal and only once a run has lasted a moment.
struct Progress {
    bar: Option<ProgressBar>,
    started: Instant,
    enabled: bool,
}

impl Progress {
    fn new() -> Self {
        Progress {
            bar: None,
            started: Instant::now(),
            enabled: std::io::stdout().is_terminal(),
        }
    }

    fn update(&mut self, fraction: f64) {
        if !self.enabled {
            return;
        }
        if self.bar.is_none()
            && self.started.elapsed() > Duration::from_millis(300)
            && fraction < 1.0
        {
            let bar = ProgressBar::new(1000);
            if let Ok(style) = ProgressStyle::with_template(
                "{bar:40} {percent:>3}% of t_end, {elapsed} elapsed, eta {eta}",
            ) {
                bar.set_style(style);
            }
            self.bar = Some(bar);
        }
        if let Some(bar) = &self.bar {
            bar.set_position((fraction.clamp(0.0, 1.0) * 1000.0) as u64);
        }
    }

    fn finish(&mut self) {
        if let Some(bar) = self.bar.take() {
            bar.finish_and_clear();
        }
    }
}

/// Writes the time plots and the pictures of the arm the flags ask for; returns what was
/// written, keyed as in the JSON (`svg`, `arm_svg`, ...).
fn write_pictures(
    report: &Report,
    args: &Args,
    stem: &str,
) -> Result<Vec<(&'static str, PathBuf)>, simulate::FigureError> {
    let mut written = Vec::new();
    let path = |suffix: &str| args.out.join(format!("{stem}{suffix}"));
    let svg = path(".svg");
    simulate::write_svg(report, &svg)?;
    written.push(("svg", svg));
    let arm = path("-arm.svg");
    if simulate::write_arm_svg(report, &arm)? {
        written.push(("arm_svg", arm));
    }
    if args.png {
        let png = path(".png");
        simulate::write_png_plot(report, &png)?;
        written.push(("png", png));
        let arm = path("-arm.png");
        if simulate::write_arm_png(report, &arm)? {
            written.push(("arm_png", arm));
        }
    }
    if args.animate {
        let animated = path("-arm-animated.svg");
        if simulate::write_arm_animation(report, &animated)? {
            written.push(("arm_animated", animated));
        }
    }
    Ok(written)
}

/// A scenario or model that cannot be used is bad input (exit code 2); a file that cannot be
/// written is a failure of the run (1).
fn failure(e: SimulateError) -> Failure {
    match e {
        SimulateError::Io {
            action: "write", ..
        } => Failure::runtime(e.to_string()),
        _ => Failure::usage(e.to_string()),
    }
}

/// Runs the subcommand; a failed run still writes its rows, then exits with code 1.
pub(super) fn run(args: Args) -> Result<(), Failure> {
    let scenario = simulate::read_scenario(args.scenario.as_deref()).map_err(failure)?;
    let mut progress = Progress::new();
    let evaluator = args.evaluator;
    let loader = move |path: &std::path::Path, text: &str| match evaluator {
        Some(e) => simulate::load_model_with(path, text, e),
        None => simulate::load_model(path, text),
    };
    let result = simulate::run(&scenario, &loader, &mut |f| progress.update(f));
    progress.finish();
    let report: Report = result.map_err(failure)?;
    if let (Some(note), false) = (&report.fallback, args.json) {
        eprintln!("note: {note}");
    }
    let stem = args
        .scenario
        .as_deref()
        .and_then(|p| p.file_stem())
        .map_or_else(
            || "default".to_string(),
            |s| s.to_string_lossy().into_owned(),
        );
    std::fs::create_dir_all(&args.out)
        .map_err(|e| format!("cannot create `{}`: {e}", args.out.display()))?;
    let csv = args.out.join(format!("{stem}.csv"));
    simulate::write_csv(&report, &csv)
        .map_err(|e| format!("cannot write `{}`: {e}", csv.display()))?;
    let pictures = write_pictures(&report, &args, &stem);
    let written = pictures.as_ref().map_or(&[][..], |w| w.as_slice());
    if args.json {
        let mut value = simulate::json(&report);
        value["csv"] = csv.display().to_string().into();
        for (key, path) in written {
            value[*key] = path.display().to_string().into();
        }
        println!("{value}");
    } else {
        print!("{}", simulate::summary(&report));
        println!("csv          {}", csv.display());
        for (key, path) in written {
            println!("{key:<13}{}", path.display());
        }
        if let Some(e) = &report.arm.error {
            println!("arm          not drawn: {e}");
        }
    }
    // A figure that cannot be written is a failure of the run; its rows are kept.
    pictures.map_err(|e| Failure::runtime(e.to_string()))?;
    let stopped = match report.error {
        // Errors that name their own time (a state outside the model's domain).
        Some(e) if e.starts_with("t = ") => Err(format!(
            "simulation stopped: {e} (rows so far written to `{}`)",
            csv.display()
        )),
        Some(e) => Err(format!(
            "simulation stopped at t = {}: {e} (rows so far written to `{}`)",
            report.t_final,
            csv.display()
        )),
        None => Ok(()),
    };
    stopped.map_err(Failure::runtime)
}
