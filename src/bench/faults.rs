//! The fault study's cases (`ladder bench faults`, docs/faults.md): a fault
//! kind and a level, turned into the simulator's [`Faults`] for a run's
//! seed. The fault model itself, and what the paper leaves open in it, is
//! documented in [`crate::sim::Faults`].

use crate::sim::Faults;

/// A kind of fault the study applies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum FaultKind {
    /// No fault: the baseline, level 0 of every kind.
    None,
    /// Gaussian sensing noise, sigma = the level, on the sensed offset
    /// vector and on the observed partner position.
    Sensing,
    /// Actuation slip: the executed velocity times `1 + e`, `|e| <=` the level.
    Slip,
    /// One robot stalls for the level's number of steps.
    Stall,
    /// One robot's true maximum speed is the level times the believed one.
    SlowPartner,
}

impl FaultKind {
    /// The kinds with a level, in the study's order.
    pub const ALL: [FaultKind; 4] = [
        FaultKind::Sensing,
        FaultKind::Slip,
        FaultKind::Stall,
        FaultKind::SlowPartner,
    ];

    /// The record's name of the kind.
    pub fn name(self) -> &'static str {
        match self {
            FaultKind::None => "none",
            FaultKind::Sensing => "sensing",
            FaultKind::Slip => "slip",
            FaultKind::Stall => "stall",
            FaultKind::SlowPartner => "slow-partner",
        }
    }

    /// The kind of a record's name.
    pub fn parse(name: &str) -> Option<FaultKind> {
        [FaultKind::None]
            .into_iter()
            .chain(FaultKind::ALL)
            .find(|k| k.name() == name)
    }

    /// What the level measures, for tables and plots.
    pub fn level_label(self) -> &'static str {
        match self {
            FaultKind::None => "level",
            FaultKind::Sensing => "sigma (length units)",
            FaultKind::Slip => "largest |e|",
            FaultKind::Stall => "stall (steps)",
            FaultKind::SlowPartner => "true / believed speed",
        }
    }

    /// The level at which the kind is no fault.
    pub fn baseline(self) -> f64 {
        match self {
            FaultKind::SlowPartner => 1.0,
            _ => 0.0,
        }
    }

    /// The study's levels (the baseline aside): sigma 0.25 to 2, |e| 5 to
    /// 20 %, stalls of 1 to 20 steps, speed ratios 0.9 to 0.5.
    pub fn study_levels(self) -> &'static [f64] {
        match self {
            FaultKind::None => &[],
            FaultKind::Sensing => &[0.25, 0.5, 1.0, 2.0],
            FaultKind::Slip => &[0.05, 0.1, 0.15, 0.2],
            FaultKind::Stall => &[1.0, 5.0, 10.0, 20.0],
            FaultKind::SlowPartner => &[0.9, 0.75, 0.6, 0.5],
        }
    }
}

/// One case of a fault study: a kind at a level.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FaultCase {
    /// The kind.
    pub kind: FaultKind,
    /// Its level.
    pub level: f64,
}

impl FaultCase {
    /// The study's cases: the baseline, then each kind at each of its levels.
    ///
    /// ```
    /// use ladder::bench::faults::{FaultCase, FaultKind};
    /// let cases = FaultCase::study();
    /// assert_eq!(cases[0].kind, FaultKind::None);
    /// assert_eq!(cases.len(), 17);
    /// ```
    pub fn study() -> Vec<FaultCase> {
        let mut out = vec![FaultCase {
            kind: FaultKind::None,
            level: 0.0,
        }];
        for kind in FaultKind::ALL {
            for &level in kind.study_levels() {
                out.push(FaultCase { kind, level });
            }
        }
        out
    }

    /// The simulator's faults of this case for the run's `seed`.
    ///
    /// ```
    /// use ladder::bench::faults::{FaultCase, FaultKind};
    /// let f = FaultCase { kind: FaultKind::Stall, level: 5.0 }.faults(3);
    /// assert_eq!((f.stall_steps, f.seed), (5, 3));
    /// assert!(!FaultCase { kind: FaultKind::None, level: 0.0 }.faults(3).is_active());
    /// ```
    pub fn faults(&self, seed: u64) -> Faults {
        let base = Faults {
            seed,
            ..Faults::default()
        };
        match self.kind {
            FaultKind::None => base,
            FaultKind::Sensing => Faults {
                offset_sigma: self.level,
                partner_sigma: self.level,
                ..base
            },
            FaultKind::Slip => Faults {
                slip: self.level,
                ..base
            },
            FaultKind::Stall => Faults {
                stall_steps: self.level as u64,
                ..base
            },
            FaultKind::SlowPartner => Faults {
                speed_ratio: self.level,
                ..base
            },
        }
    }
}
