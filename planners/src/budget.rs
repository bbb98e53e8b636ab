//! Budgets: when a search must stop, as values (OMPL's termination conditions).

use std::time::{Duration, Instant};

/// What a search has done so far in one call.
///
/// # Example
///
/// ```
/// use planners::SearchStats;
/// let mut a = SearchStats { expanded: 2, ..SearchStats::default() };
/// a.add(&SearchStats { expanded: 3, generated: 9, ..SearchStats::default() });
/// assert_eq!((a.expanded, a.generated), (5, 9));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SearchStats {
    /// States expanded (successors generated), re-expansions included.
    pub expanded: u64,
    /// Successors generated.
    pub generated: u64,
    /// Learned heuristic values that were raised.
    pub heuristic_updates: u64,
    /// Sum of the increases of the learned values (finite increases only; a
    /// state proven dead, learned as infinite, counts as an update but adds
    /// nothing here).
    pub learned: f64,
}

impl SearchStats {
    /// Adds `other` to `self`, field by field.
    ///
    /// # Example
    ///
    /// ```
    /// use planners::SearchStats;
    /// let mut a = SearchStats::default();
    /// a.add(&SearchStats { learned: 1.5, ..SearchStats::default() });
    /// assert_eq!(a.learned, 1.5);
    /// ```
    pub fn add(&mut self, other: &SearchStats) {
        self.expanded += other.expanded;
        self.generated += other.generated;
        self.heuristic_updates += other.heuristic_updates;
        self.learned += other.learned;
    }
}

/// When a search must stop. Checked before every expansion with the
/// statistics of the current call; running out of budget is a
/// [`Status`](crate::Status), never an error.
///
/// # Example
///
/// ```
/// use planners::{Budget, Expansions, SearchStats};
/// let mut b = Expansions(2);
/// assert!(!b.exhausted(&SearchStats { expanded: 1, ..SearchStats::default() }));
/// assert!(b.exhausted(&SearchStats { expanded: 2, ..SearchStats::default() }));
/// ```
pub trait Budget {
    /// Whether the search must stop now (before expanding one more state).
    fn exhausted(&mut self, stats: &SearchStats) -> bool;
}

/// At most this many expansions per call (deterministic: use it in tests).
///
/// # Example
///
/// ```
/// use planners::{Budget, Expansions, SearchStats};
/// assert!(Expansions(0).exhausted(&SearchStats::default()));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Expansions(pub u64);

impl Budget for Expansions {
    fn exhausted(&mut self, stats: &SearchStats) -> bool {
        stats.expanded >= self.0
    }
}

/// No limit at all.
///
/// # Example
///
/// ```
/// use planners::{Budget, SearchStats, Unlimited};
/// let stats = SearchStats { expanded: u64::MAX, ..SearchStats::default() };
/// assert!(!Unlimited.exhausted(&stats));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Unlimited;

impl Budget for Unlimited {
    fn exhausted(&mut self, _stats: &SearchStats) -> bool {
        false
    }
}

/// A wall-clock deadline (for interactive use; not deterministic).
///
/// # Example
///
/// ```
/// use planners::{Budget, Deadline, SearchStats};
/// use std::time::Duration;
/// let mut b = Deadline::after(Duration::ZERO);
/// assert!(b.exhausted(&SearchStats::default()));
/// let mut b = Deadline::after(Duration::from_secs(3600));
/// assert!(!b.exhausted(&SearchStats::default()));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Deadline {
    /// The instant at which the budget is exhausted.
    pub at: Instant,
}

impl Deadline {
    /// A deadline `d` from now.
    ///
    /// # Example
    ///
    /// ```
    /// use planners::Deadline;
    /// use std::time::Duration;
    /// let d = Deadline::after(Duration::from_millis(5));
    /// assert!(d.at > std::time::Instant::now() - Duration::from_millis(1));
    /// ```
    pub fn after(d: Duration) -> Self {
        Deadline {
            at: Instant::now() + d,
        }
    }
}

impl Budget for Deadline {
    fn exhausted(&mut self, _stats: &SearchStats) -> bool {
        Instant::now() >= self.at
    }
}

/// Exhausted as soon as either budget is (OMPL's "or" combinator).
///
/// # Example
///
/// ```
/// use planners::{Budget, Either, Expansions, Unlimited, SearchStats};
/// let mut b = Either(Unlimited, Expansions(1));
/// assert!(b.exhausted(&SearchStats { expanded: 1, ..SearchStats::default() }));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Either<A, B>(pub A, pub B);

impl<A: Budget, B: Budget> Budget for Either<A, B> {
    fn exhausted(&mut self, stats: &SearchStats) -> bool {
        // Both are asked, so stateful budgets see every check.
        let a = self.0.exhausted(stats);
        let b = self.1.exhausted(stats);
        a || b
    }
}

impl<B: Budget + ?Sized> Budget for &mut B {
    fn exhausted(&mut self, stats: &SearchStats) -> bool {
        (**self).exhausted(stats)
    }
}
