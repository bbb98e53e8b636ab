//! ladder: real-time heuristic search and motion generation for two robots
//! carrying a ladder.
//!
//! - [`movingai`]: parsers for the Moving AI `.map` and `.scen` formats and
//!   the location of the shared benchmark data;
//! - [`grid`]: the `ladder grid` command (an 8-connected grid domain for
//!   the `planners` crate, run over every row of a scenario file).

pub mod grid;
pub mod movingai;
