//! `flexlink simulate`: run a scenario (or the built-in default), write CSV and SVG, print a
//! summary or one JSON object.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressStyle};

use flexlink::simulate::{self, Report};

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

/// Runs the subcommand; a failed run still writes its rows, then exits with code 1.
pub(super) fn run(args: Args) -> Result<(), String> {
    let scenario = simulate::read_scenario(args.scenario.as_deref()).map_err(|e| e.to_string())?;
    let mut progress = Progress::new();
    let result = simulate::run(&scenario, &simulate::load_model, &mut |f| {
        progress.update(f)
    });
    progress.finish();
    let report: Report = result.map_err(|e| e.to_string())?;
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
    let svg = args.out.join(format!("{stem}.svg"));
    simulate::write_csv(&report, &csv)
        .map_err(|e| format!("cannot write `{}`: {e}", csv.display()))?;
    let svg_result = simulate::write_svg(&report, &svg);
    if args.json {
        let mut value = simulate::json(&report);
        value["csv"] = csv.display().to_string().into();
        value["svg"] = svg.display().to_string().into();
        println!("{value}");
    } else {
        print!("{}", simulate::summary(&report));
        println!("csv          {}", csv.display());
        if svg_result.is_ok() {
            println!("svg          {}", svg.display());
        }
    }
    svg_result?;
    match report.error {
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
    }
}
