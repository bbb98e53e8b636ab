//! What a run leaves behind: pictures, animations, saved traces, and the
//! independent check of a trace.
//!
//! | module | what |
//! |---|---|
//! | [`render`] | SVG pictures of a motion (as the paper's figures) and line charts |
//! | [`animate`] | a self-contained HTML animation of a run |
//! | [`trace`] | saved runs: the CSV trace with the instance in its header |
//! | [`validate`] | replays a trace under the simulator's rules (`ladder validate`) |
//!
//! ```
//! use ladder::output::trace::MAGIC;
//! assert!(MAGIC.starts_with("# ladder trace"));
//! ```

pub mod animate;
pub mod render;
pub mod trace;
pub mod validate;
