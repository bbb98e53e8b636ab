//! The `ladder` command-line tool: parse, validate, call the library, exit code.

use anyhow::Context;
use clap::Parser;
use ladder::cli::{Cli, Command, ReproduceArgs, RunArgs};
use std::process::ExitCode;

/// Bad input: a flag, a file or a parameter.
const EXIT_BAD_INPUT: u8 = 2;
/// The command ran, but what it checked does not hold.
const EXIT_FAILED: u8 = 1;

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Reproduce(args) => reproduce(args),
        Command::Run(args) => run(args),
        Command::Grid(args) => grid(args),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(EXIT_BAD_INPUT)
        }
    }
}

fn reproduce(args: &ReproduceArgs) -> anyhow::Result<ExitCode> {
    let sections = match &args.sections {
        Some(list) => ladder::reproduce::Sections::parse(list)
            .map_err(|e| anyhow::anyhow!("--sections: {e}"))?,
        None => ladder::reproduce::Sections::ALL,
    };
    let report = ladder::reproduce::reproduce_sections(sections)?;
    if let Some(dir) = &args.out {
        let files = report.write_out(dir)?;
        eprintln!("wrote {} files into {}", files.len(), dir.display());
    }
    if args.json {
        println!("{}", report.json());
    } else {
        print!("{}", report.table());
    }
    Ok(if report.all_hold() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(EXIT_FAILED)
    })
}

fn grid(args: &ladder::grid::GridArgs) -> anyhow::Result<ExitCode> {
    let summary = ladder::grid::run_grid(args)?;
    if args.json {
        println!("{}", summary.to_json());
    } else {
        print!("{summary}");
    }
    Ok(ExitCode::SUCCESS)
}

fn run(args: &RunArgs) -> anyhow::Result<ExitCode> {
    let config = args.validate()?;
    let (report, trace) = config.execute()?;
    if let Some(path) = &args.svg {
        let svg = config.svg(&report, &trace)?;
        std::fs::write(path, svg).with_context(|| format!("{}", path.display()))?;
    }
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        println!("policies: {} | {}", report.policies[0], report.policies[1]);
        println!("outcome: {}", report.detail);
        let bound = report
            .lower_bound
            .map_or(String::new(), |b| format!(", lower bound: {b:.3}"));
        println!(
            "steps: {}, max offset: {:.3}{bound}, clamps: {:?}",
            report.steps, report.max_offset, report.clamps
        );
    }
    Ok(ExitCode::SUCCESS)
}
