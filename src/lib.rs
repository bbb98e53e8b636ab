//! ladder: real-time heuristic search and motion generation for two robots
//! carrying a ladder.
//!
//! This branch holds the Moving AI grid benchmark support: the
//! [`movingai`] parsers and the [`grid`] command.

pub mod grid;
pub mod movingai;
