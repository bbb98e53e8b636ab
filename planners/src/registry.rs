//! The planner registry: one table row per planner, read by everything that
//! offers a choice of planner (`ladder grid`, the search robots of the
//! ladder pair, the command line, the benches, the conformance suite).
//!
//! A row says what the planner is called (its [`name`](PlannerEntry::name)
//! in reports and its [`cli_name`](PlannerEntry::cli_name) on command
//! lines), what its lookahead counts ([`Lookahead`]), what it guarantees
//! ([`Capabilities`], in the manner of OMPL's `PlannerSpecs`) and how to
//! build it for any [`Domain`] ([`PlannerId::build`]).
//!
//! **Adding a planner** is one file and one row: implement
//! [`RealTimePlanner`] in a new module (usually on a [`Learner`](crate::Learner),
//! or as a [`LocalSearch`](crate::LocalSearch) with a new
//! [`LearningRule`](crate::LearningRule)), then add its row to the
//! `planners!` invocation below. The conformance suite
//! (`tests/conformance.rs`) then runs every check its capabilities promise.
//!
//! # Example
//!
//! ```
//! use planners::{Lookahead, PlannerConfig, PlannerId, RealTimePlanner, PLANNERS};
//! # use planners::{Domain, Successor};
//! # struct Line;
//! # impl Domain for Line {
//! #     type State = i64; type Key = i64; type Action = i64;
//! #     fn key(&self, s: &i64) -> i64 { *s }
//! #     fn successors(&self, _: &i64, _: &mut Vec<Successor<i64, i64>>) {}
//! #     fn is_goal(&self, s: &i64) -> bool { *s == 3 }
//! # }
//! let lss = PlannerId::parse("lss-lrta").unwrap();
//! assert_eq!((lss.entry().name, lss.entry().lookahead), ("LSS-LRTA*", Lookahead::Expansions));
//! let p = lss.build::<Line>(&PlannerConfig { lookahead: 16, ..PlannerConfig::default() });
//! assert_eq!(p.name(), "LSS-LRTA*(lookahead=16)");
//! assert!(PLANNERS.iter().any(|e| e.cli_name == "astar" && !e.capabilities.real_time));
//! ```

use crate::{Domain, Lrta, LssLrta, Offline, RealTimePlanner, Rta, Rtaa, Tba};

/// What a planner's lookahead counts.
///
/// # Example
///
/// ```
/// use planners::{Lookahead, PlannerId};
/// assert_eq!(PlannerId::Lrta.entry().lookahead, Lookahead::Depth);
/// assert_eq!(PlannerId::AStar.entry().lookahead, Lookahead::None);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Lookahead {
    /// A depth: the planner looks this many actions ahead (LRTA*, RTA*).
    Depth,
    /// Expansions per planning call (LSS-LRTA*, RTAA*).
    Expansions,
    /// No lookahead: an offline planner plans to the goal in one call.
    None,
}

/// What a planner guarantees, in the manner of OMPL's `PlannerSpecs`: the
/// conformance suite runs the checks these flags promise.
///
/// # Example
///
/// ```
/// use planners::PlannerId;
/// let rta = PlannerId::Rta.entry().capabilities;
/// assert!(rta.real_time && rta.learns && !rta.converges);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Capabilities {
    /// It moves an agent call by call within a per-call lookahead (else it
    /// plans to the goal in one call and the agent follows the plan).
    pub real_time: bool,
    /// With an unbounded lookahead (or none) its first plan is optimal and
    /// reaches the goal, for an admissible heuristic.
    pub optimal_when_unbounded: bool,
    /// It raises heuristic values as it moves (LRTA*, RTA*, LSS-LRTA*,
    /// RTAA*), so what it does depends on what it learned until
    /// [`reset`](RealTimePlanner::reset).
    pub learns: bool,
    /// Repeated trials from the same start, keeping what the planner kept
    /// (learned values, or a search), reach the optimal cost and stay there,
    /// for an admissible, consistent heuristic (real-time planners only;
    /// RTA* learns inadmissible values and is only complete).
    pub converges: bool,
}

/// How to build a planner of the registry.
///
/// # Example
///
/// ```
/// use planners::PlannerConfig;
/// let c = PlannerConfig::default();
/// assert_eq!((c.lookahead, c.weight, c.keep_first_path), (16, 1.0, false));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlannerConfig {
    /// The lookahead, in the unit of the entry's [`Lookahead`]: a depth (at
    /// least 1; saturated to `u32::MAX`) or expansions per call (`u64::MAX`:
    /// unbounded); ignored by offline planners (default: `16`).
    pub lookahead: u64,
    /// The heuristic weight of weighted A* (`>= 1`); ignored by the others
    /// (default: `1`).
    pub weight: f64,
    /// Offline planners: keep every node's first path
    /// ([`AStar::set_keep_first_path`](crate::AStar::set_keep_first_path)),
    /// for domains whose keys merge distinct states (default: `false`).
    pub keep_first_path: bool,
}

impl Default for PlannerConfig {
    fn default() -> Self {
        PlannerConfig {
            lookahead: 16,
            weight: 1.0,
            keep_first_path: false,
        }
    }
}

impl PlannerConfig {
    /// The lookahead as a depth (`u32`, saturating).
    fn depth(&self) -> u32 {
        u32::try_from(self.lookahead).unwrap_or(u32::MAX)
    }
}

/// One row of the registry.
///
/// # Example
///
/// ```
/// let e = planners::PlannerId::Rtaa.entry();
/// assert_eq!((e.name, e.cli_name), ("RTAA*", "rtaa"));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PlannerEntry {
    /// The planner.
    pub id: PlannerId,
    /// Its name in reports, e.g. `LSS-LRTA*`.
    pub name: &'static str,
    /// Its name on command lines, e.g. `lss-lrta`.
    pub cli_name: &'static str,
    /// What its lookahead counts.
    pub lookahead: Lookahead,
    /// What it guarantees.
    pub capabilities: Capabilities,
    /// One line: what it is and where it comes from.
    pub about: &'static str,
}

macro_rules! planners {
    ($($id:ident {
        name: $name:literal,
        cli: $cli:literal,
        lookahead: $look:ident,
        real_time: $rt:literal,
        optimal_when_unbounded: $opt:literal,
        learns: $learns:literal,
        converges: $conv:literal,
        about: $about:literal,
        build: |$c:ident| $build:expr $(,)?
    })*) => {
        /// A planner of the registry (one variant per row of [`PLANNERS`]).
        ///
        /// # Example
        ///
        /// ```
        /// use planners::PlannerId;
        /// assert_eq!(PlannerId::parse("rta"), Some(PlannerId::Rta));
        /// assert_eq!(PlannerId::Rta.cli_name(), "rta");
        /// ```
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum PlannerId {
            $(
                #[doc = $about]
                $id,
            )*
        }

        /// The registry: every planner of the crate, one row each.
        ///
        /// # Example
        ///
        /// ```
        /// let names: Vec<&str> = planners::PLANNERS.iter().map(|e| e.cli_name).collect();
        /// assert_eq!(names, ["astar", "wastar", "lrta", "rta", "lss-lrta", "rtaa", "tba"]);
        /// ```
        pub const PLANNERS: &[PlannerEntry] = &[$(
            PlannerEntry {
                id: PlannerId::$id,
                name: $name,
                cli_name: $cli,
                lookahead: Lookahead::$look,
                capabilities: Capabilities {
                    real_time: $rt,
                    optimal_when_unbounded: $opt,
                    learns: $learns,
                    converges: $conv,
                },
                about: $about,
            },
        )*];

        impl PlannerId {
            /// A fresh planner of this kind for domain `D`.
            ///
            /// # Example
            ///
            /// ```
            /// use planners::{PlannerConfig, PlannerId, RealTimePlanner};
            /// # use planners::{Domain, Successor};
            /// # struct Line;
            /// # impl Domain for Line {
            /// #     type State = i64; type Key = i64; type Action = i64;
            /// #     fn key(&self, s: &i64) -> i64 { *s }
            /// #     fn successors(&self, _: &i64, _: &mut Vec<Successor<i64, i64>>) {}
            /// #     fn is_goal(&self, s: &i64) -> bool { *s == 3 }
            /// # }
            /// let c = PlannerConfig { lookahead: 4, weight: 1.5, ..PlannerConfig::default() };
            /// assert_eq!(PlannerId::Lrta.build::<Line>(&c).name(), "LRTA*(depth=4)");
            /// assert_eq!(PlannerId::WeightedAStar.build::<Line>(&c).name(), "wA*(weight=1.5)");
            /// ```
            pub fn build<D>(self, config: &PlannerConfig) -> Box<dyn RealTimePlanner<D> + Send>
            where
                D: Domain + 'static,
                D::State: Send,
                D::Key: Send,
                D::Action: Send,
            {
                match self {
                    $(PlannerId::$id => {
                        let $c = config;
                        Box::new($build)
                    })*
                }
            }
        }
    };
}

// The registry. Adding a planner: one row here (and its module).
planners! {
    AStar {
        name: "A*", cli: "astar", lookahead: None,
        real_time: false, optimal_when_unbounded: true, learns: false, converges: false,
        about: "A* (Hart, Nilsson & Raphael 1968): plans to the goal once, optimal for an admissible heuristic",
        build: |c| Offline::new(1.0).keep_first_path(c.keep_first_path),
    }
    WeightedAStar {
        name: "wA*", cli: "wastar", lookahead: None,
        real_time: false, optimal_when_unbounded: false, learns: false, converges: false,
        about: "weighted A* (Pohl 1970): plans to the goal once, within the weight of the optimum",
        build: |c| Offline::new(c.weight).keep_first_path(c.keep_first_path),
    }
    Lrta {
        name: "LRTA*", cli: "lrta", lookahead: Depth,
        real_time: true, optimal_when_unbounded: false, learns: true, converges: true,
        about: "LRTA* with a lookahead depth (Korf 1990)",
        build: |c| Lrta::new(c.depth()),
    }
    Rta {
        name: "RTA*", cli: "rta", lookahead: Depth,
        real_time: true, optimal_when_unbounded: false, learns: true, converges: false,
        about: "RTA* with a lookahead depth (Korf 1990): learns the second-best value",
        build: |c| Rta::new(c.depth()),
    }
    LssLrta {
        name: "LSS-LRTA*", cli: "lss-lrta", lookahead: Expansions,
        real_time: true, optimal_when_unbounded: true, learns: true, converges: true,
        about: "LSS-LRTA* (Koenig & Sun 2009): A* lookahead of N expansions, Dijkstra learning",
        build: |c| LssLrta::new(c.lookahead),
    }
    Rtaa {
        name: "RTAA*", cli: "rtaa", lookahead: Expansions,
        real_time: true, optimal_when_unbounded: true, learns: true, converges: true,
        about: "RTAA* (Koenig & Likhachev 2006): A* lookahead of N expansions, f - g learning",
        build: |c| Rtaa::new(c.lookahead),
    }
    Tba {
        name: "TBA*", cli: "tba", lookahead: Expansions,
        real_time: true, optimal_when_unbounded: true, learns: false, converges: true,
        about: "TBA* (Björnsson, Bulitko & Sturtevant 2009): one A* spread over the moves, N expansions per move",
        build: |c| Tba::new(c.lookahead),
    }
}

impl PlannerId {
    /// The registry row of this planner.
    ///
    /// # Example
    ///
    /// ```
    /// assert_eq!(planners::PlannerId::LssLrta.entry().cli_name, "lss-lrta");
    /// ```
    pub fn entry(self) -> &'static PlannerEntry {
        PLANNERS
            .iter()
            .find(|e| e.id == self)
            .expect("every planner has a row")
    }

    /// The planner with this command-line name.
    ///
    /// # Example
    ///
    /// ```
    /// use planners::PlannerId;
    /// assert_eq!(PlannerId::parse("wastar"), Some(PlannerId::WeightedAStar));
    /// assert_eq!(PlannerId::parse("dijkstra"), None);
    /// ```
    pub fn parse(cli_name: &str) -> Option<PlannerId> {
        PLANNERS
            .iter()
            .find(|e| e.cli_name == cli_name)
            .map(|e| e.id)
    }

    /// The name in reports, e.g. `LSS-LRTA*`.
    ///
    /// # Example
    ///
    /// ```
    /// assert_eq!(planners::PlannerId::Rtaa.name(), "RTAA*");
    /// ```
    pub fn name(self) -> &'static str {
        self.entry().name
    }

    /// The command-line name, e.g. `lss-lrta`.
    ///
    /// # Example
    ///
    /// ```
    /// assert_eq!(planners::PlannerId::Lrta.cli_name(), "lrta");
    /// ```
    pub fn cli_name(self) -> &'static str {
        self.entry().cli_name
    }

    /// The registry's rows that satisfy `pick`.
    ///
    /// # Example
    ///
    /// ```
    /// use planners::PlannerId;
    /// let rt: Vec<PlannerId> = PlannerId::all(|e| e.capabilities.real_time).collect();
    /// assert_eq!(rt.len(), 5);
    /// ```
    pub fn all(pick: impl Fn(&PlannerEntry) -> bool) -> impl Iterator<Item = PlannerId> {
        PLANNERS.iter().filter(move |e| pick(e)).map(|e| e.id)
    }
}

impl std::fmt::Display for PlannerId {
    /// The command-line name.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.cli_name())
    }
}
