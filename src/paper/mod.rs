//! The paper's experiments, their claims and `ladder reproduce`.
//!
//! | module | what |
//! |---|---|
//! | [`sec3`] | Sec. 3: ALG1 and ALG2 on Fig. 2's instances, Fig. 3 to 6; the [`Claim`](sec3::Claim) type |
//! | [`sec4`] | Sec. 4: the ALG3 study of 36 robot types through the corridor's corner, Fig. 7 |
//! | [`sec5`] | Sec. 5's outlook: real-time search against the vector algorithms (Fig. 8 and beyond) |
//! | [`reproduce`] | every section run, its claims collected and checked; tables, JSON, CSV and figures |
//!
//! ```
//! use ladder::paper::sec3::{Bar, Claim};
//! let c = Claim::new("doc.example", "largest ladder", None, 520.0, Bar::AtLeast(500.0));
//! assert!(c.holds);
//! ```

pub mod reproduce;
pub mod sec3;
pub mod sec4;
pub mod sec5;
