//! The `ladder` command line: thin wiring, all logic lives in the library.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Real-time heuristic search for two robots carrying a ladder.
#[derive(Parser)]
#[command(name = "ladder", version)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a planner on every row of a Moving AI scenario file.
    Grid(ladder::grid::GridArgs),
}

fn main() -> ExitCode {
    match Cli::parse().command {
        Command::Grid(args) => match ladder::grid::run_grid(&args) {
            Ok(summary) if args.json => {
                println!("{}", summary.to_json());
                ExitCode::SUCCESS
            }
            Ok(summary) => {
                print!("{summary}");
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("error: {e}");
                ExitCode::from(2)
            }
        },
    }
}
