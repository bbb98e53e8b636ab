//! The `ladder` command-line tool: parse, validate, call the library, exit code.

mod cli;

use crate::cli::{
    BenchAction, BenchArgs, Cli, Command, RenderArgs, ReproduceArgs, RunArgs, ScenariosArgs,
};
use anyhow::Context;
use clap::Parser;
use std::io::IsTerminal;
use std::process::ExitCode;

/// Bad input: a flag, a file or a parameter.
const EXIT_BAD_INPUT: u8 = 2;
/// The command ran, but what it checked does not hold.
const EXIT_FAILED: u8 = 1;

/// Writes to standard output. A closed pipe (`ladder run fig8 | head -1`)
/// ends the program quietly with exit 0, as Unix filters do, instead of
/// the panic of `print!`; any other write error is reported with exit 2.
fn emit(args: std::fmt::Arguments<'_>) {
    use std::io::Write;
    if let Err(e) = std::io::stdout().lock().write_fmt(args) {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("error: writing to standard output: {e}");
        std::process::exit(i32::from(EXIT_BAD_INPUT));
    }
}

/// `print!` through [`emit`].
macro_rules! out {
    ($($t:tt)*) => { emit(format_args!($($t)*)) };
}

/// `println!` through [`emit`].
macro_rules! outln {
    () => { emit(format_args!("\n")) };
    ($($t:tt)*) => { emit(format_args!("{}\n", format_args!($($t)*))) };
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Reproduce(args) => reproduce(args),
        Command::Run(args) => run(args),
        Command::Bench(args) => bench(args),
        Command::Render(args) => render(args),
        Command::Scenarios(args) => scenarios(args),
        Command::Grid(args) => grid(args),
        Command::Validate(args) => validate(args),
        Command::Completions(args) => completions(args.shell),
        Command::Man(args) => man(args.command.as_deref()),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(EXIT_BAD_INPUT)
        }
    }
}

/// `ladder completions SHELL`: the script clap_complete generates from the
/// command tree, so it follows every flag without being kept by hand.
fn completions(shell: clap_complete::Shell) -> anyhow::Result<ExitCode> {
    use clap::CommandFactory;
    let mut buf = Vec::new();
    clap_complete::generate(shell, &mut Cli::command(), "ladder", &mut buf);
    out!("{}", String::from_utf8(buf)?.trim_end());
    Ok(ExitCode::SUCCESS)
}

/// `ladder man [COMMAND]`: the roff manual page clap_mangen renders from
/// the command tree (the text of `--help`): `ladder`'s own, which lists the
/// commands, or with a command's name the page `ladder-COMMAND(1)`.
fn man(command: Option<&str>) -> anyhow::Result<ExitCode> {
    use clap::CommandFactory;
    let root = Cli::command();
    let page = match command {
        None => root,
        Some(name) => {
            let Some(sub) = root.find_subcommand(name) else {
                let names: Vec<&str> = root.get_subcommands().map(|c| c.get_name()).collect();
                anyhow::bail!(
                    "man: unknown command `{name}`; commands: {}",
                    names.join(", ")
                );
            };
            let full = format!("ladder-{name}");
            sub.clone()
                .name(full.clone())
                .bin_name(full)
                .version(env!("CARGO_PKG_VERSION"))
        }
    };
    let mut buf = Vec::new();
    clap_mangen::Man::new(page).render(&mut buf)?;
    out!("{}", String::from_utf8(buf)?.trim_end());
    Ok(ExitCode::SUCCESS)
}

/// Fails unless `dir` is a directory or can be made one, naming it and
/// the reason; leaves nothing behind (a directory made for the probe is
/// removed again).
fn probe_out_dir(dir: &std::path::Path) -> anyhow::Result<()> {
    if dir.is_dir() {
        return Ok(());
    }
    if dir.exists() {
        anyhow::bail!(
            "{}: exists and is not a directory; expected a directory for the tables and figures",
            dir.display()
        );
    }
    // The outermost missing directory of the path, removed after the probe.
    let mut first_missing = dir;
    while let Some(parent) = first_missing.parent() {
        if parent.as_os_str().is_empty() || parent.exists() {
            break;
        }
        first_missing = parent;
    }
    std::fs::create_dir_all(dir)
        .map_err(|e| anyhow::anyhow!("{}: cannot create the directory: {e}", dir.display()))?;
    let _ = std::fs::remove_dir_all(first_missing);
    Ok(())
}

fn reproduce(args: &ReproduceArgs) -> anyhow::Result<ExitCode> {
    let sections = match &args.sections {
        Some(list) => ladder::paper::reproduce::Sections::parse(list)
            .map_err(|e| anyhow::anyhow!("--sections: {e}"))?,
        None => ladder::paper::reproduce::Sections::ALL,
    };
    // Where the tables go is checked before the experiments run.
    if let Some(dir) = &args.out {
        probe_out_dir(dir)?;
    }
    let report = match ladder::paper::reproduce::reproduce_sections(sections) {
        Ok(r) => r,
        // A run the independent check rejects fails the reproduction (exit 1).
        Err(e) if e.is_invalid_run() => {
            eprintln!("error: {e}");
            return Ok(ExitCode::from(EXIT_FAILED));
        }
        Err(e) => return Err(e.into()),
    };
    if let Some(dir) = &args.out {
        let files = report.write_out(dir)?;
        eprintln!("wrote {} files into {}", files.len(), dir.display());
    }
    if args.json {
        outln!("{}", report.json());
    } else {
        out!("{}", report.table());
    }
    // 1 when a claim expected to hold does not, or a known deviation holds.
    Ok(match report.exit_code() {
        0 => ExitCode::SUCCESS,
        _ => ExitCode::from(EXIT_FAILED),
    })
}

fn grid(args: &ladder::bench::grid::GridArgs) -> anyhow::Result<ExitCode> {
    let summary = ladder::bench::grid::run_grid(args)?;
    if args.json {
        outln!("{}", summary.to_json());
    } else {
        out!("{summary}");
    }
    Ok(ExitCode::SUCCESS)
}

fn write(path: &std::path::Path, text: &str) -> anyhow::Result<()> {
    std::fs::write(path, text).with_context(|| format!("{}: cannot write the file", path.display()))
}

fn run(args: &RunArgs) -> anyhow::Result<ExitCode> {
    let config = args.validate()?;
    let (report, trace, corner) = config.execute()?;
    if let Some(path) = &args.svg {
        write(path, &config.svg(&report, &trace, corner.as_ref()))?;
    }
    if let Some(path) = &args.html {
        let html = ladder::output::animate::motion_html(
            &config.title(&report),
            &config.scenario.instance,
            &trace,
        );
        write(path, &html)?;
    }
    if let Some(path) = &args.trace {
        write(path, &config.saved(&report, &trace).to_csv())?;
    }
    if args.json {
        outln!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        outln!("scenario: {}", report.scenario);
        outln!("policies: {} | {}", report.policies[0], report.policies[1]);
        outln!("outcome: {}", report.detail);
        let bound = report
            .lower_bound
            .map_or(String::new(), |b| format!(", lower bound: {b:.3}"));
        outln!(
            "steps: {}, max offset: {:.3}{bound}, clamps: {:?}",
            report.steps,
            report.max_offset,
            report.clamps
        );
        if let (Some(b), Some(r)) = (report.pair_bound, report.ratio) {
            outln!("pair bound: {b:.3}, finish time / bound: {r:.4}");
        }
        for (side, p) in ["A", "B"].iter().zip(&report.planning) {
            if let Some(p) = p {
                outln!(
                    "planning {side}: {} moves, {:.1} expansions/move (max {}), median {:.3} ms, p99 {:.3} ms, max {:.3} ms",
                    p.moves,
                    p.mean_expansions,
                    p.max_expansions,
                    p.median_ms,
                    p.p99_ms,
                    p.max_ms
                );
            }
        }
    }
    Ok(if args.fail_on_failure && report.finish_time.is_none() {
        ExitCode::from(EXIT_FAILED)
    } else {
        ExitCode::SUCCESS
    })
}

fn bench(args: &BenchArgs) -> anyhow::Result<ExitCode> {
    use ladder::bench::Results;
    if let Some(BenchAction::Merge(m)) = &args.action {
        m.check_out()?;
        let mut parts = Vec::new();
        for d in &m.dirs {
            parts.push((d.clone(), Results::read(d)?));
        }
        let merged = if m.combine {
            Results::combine(parts)?
        } else {
            Results::merge(parts)?
        };
        ladder::bench::Staging::new(&m.out)?.commit_with(&merged, m.format.extra(&merged))?;
        eprintln!(
            "merged {} runs from {} directories into {}",
            merged.records.len(),
            m.dirs.len(),
            m.out.display()
        );
        return Ok(ExitCode::SUCCESS);
    }
    let sweep = args.sweep()?;
    let shard = args.shard(|k| std::env::var(k).ok())?;
    // Where the results go is checked (and staged) before the sweep runs.
    let staging = ladder::bench::Staging::new(&args.out)?;
    let threads = args.threads.unwrap_or_else(|| {
        std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
    });
    let n = sweep.shard_len(shard) as u64;
    let bar = if std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(n)
    } else {
        indicatif::ProgressBar::hidden()
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} runs, {elapsed} elapsed, eta {eta}",
        )
        .expect("a valid template"),
    );
    let t0 = std::time::Instant::now();
    let results = sweep.run(shard, threads, &|| bar.inc(1))?;
    bar.finish_and_clear();
    let secs = t0.elapsed().as_secs_f64();
    let files = staging.commit_with(&results, args.format.extra(&results))?;
    if args.json {
        out!("{}", results.records_jsonl());
    } else {
        out!("{}", results.summary_md());
    }
    let of_shard = if shard.count > 1 {
        format!(" (shard {}/{})", shard.index, shard.count)
    } else {
        String::new()
    };
    eprintln!(
        "{} runs{of_shard} in {secs:.2} s on {threads} threads ({:.1} runs/s); wrote {} files into {}",
        results.records.len(),
        results.records.len() as f64 / secs.max(1e-9),
        files.len(),
        args.out.display()
    );
    Ok(ExitCode::SUCCESS)
}

fn render(args: &RenderArgs) -> anyhow::Result<ExitCode> {
    let saved = ladder::output::trace::SavedRun::load(&args.trace)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| args.trace.with_extension("svg"));
    if out == args.trace {
        anyhow::bail!(
            "--out: the picture would overwrite the trace {}; give --out another file",
            args.trace.display()
        );
    }
    let title = format!("{}: {}: {}", saved.scenario, saved.policies, saved.outcome);
    let ext = out
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    let is_html = matches!(ext.as_deref(), Some("html" | "htm"));
    if !is_html && ext.as_deref() != Some("svg") {
        anyhow::bail!(
            "--out: {}: expected a file ending in .svg (a picture) or .html (an animation)",
            out.display()
        );
    }
    let text = if is_html {
        ladder::output::animate::motion_html(&title, &saved.instance, &saved.trace)
    } else {
        crate::cli::motion_picture(&title, &saved.instance, &saved.trace)
    };
    write(&out, &text)?;
    eprintln!("wrote {}", out.display());
    Ok(ExitCode::SUCCESS)
}

fn validate(args: &ladder::output::validate::ValidateArgs) -> anyhow::Result<ExitCode> {
    let report = args.execute()?;
    if args.json {
        outln!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        out!("{report}");
    }
    Ok(if report.verdict.valid {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(EXIT_FAILED)
    })
}

fn scenarios(args: &ScenariosArgs) -> anyhow::Result<ExitCode> {
    if let Some(name) = &args.instance {
        let s = ladder::scenario::file::resolve(name)?;
        let v = serde_json::json!({
            "name": s.name,
            "instance": s.instance,
            "finish_region": s.finish_region,
        });
        outln!("{}", serde_json::to_string(&v)?);
        return Ok(ExitCode::SUCCESS);
    }
    // List every scenario that loads; report each one that does not on its
    // own line (stderr) and exit 2 at the end, so one broken file does not
    // hide the others.
    let mut list = Vec::new();
    let mut broken = Vec::new();
    for (name, _) in ladder::scenario::file::BUILTIN {
        match ladder::scenario::file::builtin(name) {
            Some(Ok(s)) => list.push(s),
            Some(Err(e)) => broken.push(format!("{name}: {e}")),
            None => broken.push(format!("{name}: listed but not built in")),
        }
    }
    let status = if broken.is_empty() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(EXIT_BAD_INPUT)
    };
    if args.json {
        let v: Vec<serde_json::Value> = list
            .iter()
            .map(|s| {
                serde_json::json!({
                    "name": s.name,
                    "description": s.description,
                    "ladder": s.instance.pair.ladder_length,
                    "obstacles": s.instance.world.obstacles.len(),
                    "policy": s.run.policy,
                })
            })
            .collect();
        let suites: Vec<serde_json::Value> = ladder::bench::SUITES
            .iter()
            .map(|s| serde_json::json!({"name": s.name, "about": s.about, "scenarios": s.scenarios, "policies": s.policies, "budgets": s.budgets, "seeds": s.seeds}))
            .collect();
        outln!(
            "{}",
            serde_json::to_string_pretty(
                &serde_json::json!({"scenarios": v, "suites": suites, "errors": broken})
            )?
        );
        for b in &broken {
            eprintln!("error: {b}");
        }
        return Ok(status);
    }
    outln!("scenarios (use the name, or scenarios/NAME.toml):");
    for s in &list {
        let desc = s.description.as_deref().unwrap_or_default();
        outln!(
            "  {:<16} l = {:<5} {:>3} obstacles  {desc}",
            s.name,
            s.instance.pair.ladder_length,
            s.instance.world.obstacles.len()
        );
    }
    outln!("suites (for ladder bench):");
    for s in ladder::bench::SUITES {
        outln!("  {:<16} {}", s.name, s.about);
    }
    for b in &broken {
        eprintln!("error: {b}");
    }
    Ok(status)
}
