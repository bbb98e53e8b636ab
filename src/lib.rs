//! # ladder
//!
//! Distributed motion generation for two omni-directional robots carrying a
//! ladder (Asahiro, Chang, Mali, Nagafuji, Suzuki and Yamashita), and a
//! framework for comparing the paper's vector algorithms with real-time
//! heuristic search on the same simulated robots.
//!
//! ```
//! use ladder::policy::Alg1;
//! use ladder::scenario::Fig2;
//! use ladder::sim::{run, NoObserver, SimConfig};
//!
//! // Fig. 3 (left) of the paper: k = 1, alpha = 30 degrees, L = 200.
//! let inst = Fig2::paper(30.0, 200.0, 1.0).instance().unwrap();
//! let mut a = Alg1::new(Default::default(), 1.0);
//! let mut b = Alg1::new(Default::default(), 1.0);
//! let sum = run(&inst, &SimConfig::default(), [&mut a, &mut b], &mut NoObserver).unwrap();
//! let t = sum.outcome.finish_time().unwrap();
//! assert!((t as f64 - 205.0).abs() <= 0.02 * 205.0); // the paper reports 205
//! ```

pub mod bench;
pub mod error;
pub mod model;
pub mod output;
pub mod paper;
pub mod policy;
pub mod scenario;
pub mod search;
pub mod sim;
pub mod world;

/// The README's code blocks, compiled and run as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
