//! Where a run starts: the instances of the paper and the files that
//! describe workspaces.
//!
//! | module | what |
//! |---|---|
//! | [`fig2`] | the obstacle-free instances of the paper's Fig. 2 (Sec. 3) |
//! | [`corridor`] | the corridor with a 90-degree corner of Sec. 4 |
//! | [`file`](mod@file) | scenario files (TOML or JSON): workspace, pair, start, goal, run defaults |
//! | [`builtin`] | the built-in scenarios and maps (embedded), `corridor-L`, resolving a name or a file (re-exported by `file`) |
//! | [`movingai`] | the Moving AI `.map` and `.scen` formats |
//!
//! ```
//! use ladder::scenario::{Fig2, file};
//! let fig3 = Fig2::paper(30.0, 200.0, 1.0).instance().unwrap();
//! let fig8 = file::builtin("fig8").unwrap().unwrap();
//! assert_eq!(fig3.pair.ladder_length, 100.0);
//! assert_eq!(fig8.name, "fig8");
//! ```

pub mod builtin;
pub mod corridor;
pub mod fig2;
pub mod file;
pub mod movingai;

pub use fig2::Fig2;
