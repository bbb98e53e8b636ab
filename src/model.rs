//! The ladder pair of paper Sec. 2: two disk robots holding the ends of a ladder.
//!
//! Each robot is a disk with a maximum speed. The ladder lies on the line
//! through both robot centres and is centred at their midpoint; each end of it
//! is held by a force sensor modelled as an ideal spring at the robot's centre.
//! The vector from a robot's centre to the ladder tip at its sensor is the
//! robot's *offset vector*, and its length `|(D - l) / 2|` (D the distance of
//! the centres, l the ladder length) is the *offset*. A motion fails when the
//! offset exceeds the robot's radius.

use nalgebra::{Point2, Vector2};
use serde::{Deserialize, Serialize};

/// A 2-D point in the paper's length units.
pub type Point = Point2<f64>;
/// A 2-D vector (a velocity is a displacement per unit time).
pub type Vector = Vector2<f64>;

/// Which of the two robots (the paper's A and B).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Side {
    /// Robot A.
    A,
    /// Robot B.
    B,
}

impl Side {
    /// The other robot.
    ///
    /// ```
    /// use ladder::model::Side;
    /// assert_eq!(Side::A.partner(), Side::B);
    /// ```
    pub fn partner(self) -> Side {
        match self {
            Side::A => Side::B,
            Side::B => Side::A,
        }
    }

    /// Index 0 for A, 1 for B (for arrays of two).
    ///
    /// ```
    /// use ladder::model::Side;
    /// assert_eq!(Side::B.index(), 1);
    /// ```
    pub fn index(self) -> usize {
        match self {
            Side::A => 0,
            Side::B => 1,
        }
    }

    /// Both sides, A first.
    pub const BOTH: [Side; 2] = [Side::A, Side::B];
}

/// Errors in the description of a robot or a pair.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// A parameter is NaN, infinite, or outside its range.
    #[error("{field}: expected {expected}, got {value}")]
    Invalid {
        /// Name of the offending field, e.g. `robot A max_speed`.
        field: String,
        /// What was expected, e.g. `a finite number > 0`.
        expected: &'static str,
        /// The value given.
        value: f64,
    },
}

/// Checks that `value` is finite and strictly positive.
///
/// ```
/// use ladder::model::require_positive;
/// assert!(require_positive("speed", 1.0).is_ok());
/// assert!(require_positive("speed", -1.0).is_err());
/// assert!(require_positive("speed", f64::NAN).is_err());
/// ```
pub fn require_positive(field: &str, value: f64) -> Result<f64, ModelError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ModelError::Invalid {
            field: field.to_string(),
            expected: "a finite number > 0",
            value,
        })
    }
}

/// Checks that `value` is finite and not negative.
///
/// ```
/// use ladder::model::require_non_negative;
/// assert!(require_non_negative("noise", 0.0).is_ok());
/// assert!(require_non_negative("noise", -0.5).is_err());
/// ```
pub fn require_non_negative(field: &str, value: f64) -> Result<f64, ModelError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(ModelError::Invalid {
            field: field.to_string(),
            expected: "a finite number >= 0",
            value,
        })
    }
}

/// Checks that `value` is finite.
///
/// ```
/// use ladder::model::require_finite;
/// assert!(require_finite("x", -3.0).is_ok());
/// assert!(require_finite("x", f64::INFINITY).is_err());
/// ```
pub fn require_finite(field: &str, value: f64) -> Result<f64, ModelError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ModelError::Invalid {
            field: field.to_string(),
            expected: "a finite number",
            value,
        })
    }
}

/// One disk robot (paper Sec. 2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Robot {
    /// Radius of the disk; also the largest offset the force sensor allows
    /// (default: `10`, paper Sec. 3.2).
    pub radius: f64,
    /// Maximum speed V: no commanded velocity may be longer (default: `1`,
    /// paper Sec. 3.2 uses v_A = 1).
    pub max_speed: f64,
}

impl Default for Robot {
    fn default() -> Self {
        Robot {
            radius: 10.0,
            max_speed: 1.0,
        }
    }
}

impl Robot {
    /// A robot with the default radius 10 and the given maximum speed.
    ///
    /// ```
    /// use ladder::model::Robot;
    /// let r = Robot::with_speed(3.0).unwrap();
    /// assert_eq!((r.radius, r.max_speed), (10.0, 3.0));
    /// assert!(Robot::with_speed(-1.0).is_err());
    /// ```
    pub fn with_speed(max_speed: f64) -> Result<Robot, ModelError> {
        let r = Robot {
            max_speed,
            ..Robot::default()
        };
        r.validate("robot")?;
        Ok(r)
    }

    /// Checks radius and speed; `name` prefixes the field in the error.
    ///
    /// ```
    /// use ladder::model::Robot;
    /// let bad = Robot { radius: 0.0, max_speed: 1.0 };
    /// let err = bad.validate("robot A").unwrap_err();
    /// assert!(err.to_string().contains("robot A radius"));
    /// ```
    pub fn validate(&self, name: &str) -> Result<(), ModelError> {
        require_positive(&format!("{name} radius"), self.radius)?;
        require_positive(&format!("{name} max_speed"), self.max_speed)?;
        Ok(())
    }
}

/// Two robots and the ladder they carry.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Pair {
    /// Robots A and B, in that order.
    pub robots: [Robot; 2],
    /// Length l of the ladder (default: `100`, paper Sec. 3.2).
    pub ladder_length: f64,
}

impl Default for Pair {
    fn default() -> Self {
        Pair {
            robots: [Robot::default(); 2],
            ladder_length: 100.0,
        }
    }
}

impl Pair {
    /// A pair of default robots (radius 10) with the given speeds and ladder length.
    ///
    /// ```
    /// use ladder::model::Pair;
    /// let p = Pair::new(1.0, 3.0, 100.0).unwrap();
    /// assert_eq!(p.robots[1].max_speed, 3.0);
    /// assert!(Pair::new(1.0, 1.0, 0.0).is_err());
    /// ```
    pub fn new(speed_a: f64, speed_b: f64, ladder_length: f64) -> Result<Pair, ModelError> {
        let p = Pair {
            robots: [
                Robot {
                    max_speed: speed_a,
                    ..Robot::default()
                },
                Robot {
                    max_speed: speed_b,
                    ..Robot::default()
                },
            ],
            ladder_length,
        };
        p.validate()?;
        Ok(p)
    }

    /// Checks both robots and the ladder length.
    ///
    /// ```
    /// use ladder::model::Pair;
    /// let mut p = Pair::default();
    /// p.ladder_length = f64::NAN;
    /// assert!(p.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<(), ModelError> {
        self.robots[0].validate("robot A")?;
        self.robots[1].validate("robot B")?;
        require_positive("ladder_length", self.ladder_length)?;
        Ok(())
    }

    /// The robot on `side`.
    pub fn robot(&self, side: Side) -> &Robot {
        &self.robots[side.index()]
    }
}

/// Positions of both robot centres at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PairState {
    /// Centres of robots A and B, in that order.
    pub pos: [Point; 2],
}

impl PairState {
    /// A state from the two centres.
    pub fn new(a: Point, b: Point) -> PairState {
        PairState { pos: [a, b] }
    }

    /// Distance D between the centres.
    ///
    /// ```
    /// use ladder::model::{PairState, Point};
    /// let s = PairState::new(Point::new(0.0, 0.0), Point::new(3.0, 4.0));
    /// assert_eq!(s.distance(), 5.0);
    /// ```
    pub fn distance(&self) -> f64 {
        (self.pos[1] - self.pos[0]).norm()
    }

    /// The offset `|(D - l) / 2|` (paper Sec. 2).
    ///
    /// ```
    /// use ladder::model::{PairState, Point};
    /// let s = PairState::new(Point::new(0.0, 0.0), Point::new(110.0, 0.0));
    /// assert_eq!(s.offset(100.0), 5.0);
    /// ```
    pub fn offset(&self, ladder_length: f64) -> f64 {
        ((self.distance() - ladder_length) / 2.0).abs()
    }

    /// The offset vector of the robot on `side`: from its centre to the tip of
    /// the ladder at its sensor, `o_A = ((D - l)/2) unit(B - A)` and
    /// `o_B = ((D - l)/2) unit(A - B)`. When D > l the ladder is too short and
    /// the vector points to the partner. Zero when the centres coincide.
    ///
    /// ```
    /// use ladder::model::{PairState, Point, Side};
    /// let s = PairState::new(Point::new(0.0, 0.0), Point::new(110.0, 0.0));
    /// assert_eq!(s.offset_vector(Side::A, 100.0).x, 5.0);
    /// assert_eq!(s.offset_vector(Side::B, 100.0).x, -5.0);
    /// ```
    pub fn offset_vector(&self, side: Side, ladder_length: f64) -> Vector {
        let me = self.pos[side.index()];
        let other = self.pos[side.partner().index()];
        let d = other - me;
        let dist = d.norm();
        if dist == 0.0 {
            return Vector::zeros();
        }
        d * ((dist - ladder_length) / 2.0 / dist)
    }

    /// The two ends of the ladder: it lies on the line through both centres,
    /// centred at their midpoint (A's end first).
    ///
    /// ```
    /// use ladder::model::{PairState, Point};
    /// let s = PairState::new(Point::new(0.0, 0.0), Point::new(110.0, 0.0));
    /// let [ea, eb] = s.ladder_ends(100.0);
    /// assert_eq!((ea.x, eb.x), (5.0, 105.0));
    /// ```
    pub fn ladder_ends(&self, ladder_length: f64) -> [Point; 2] {
        let mid = nalgebra::center(&self.pos[0], &self.pos[1]);
        let d = self.pos[1] - self.pos[0];
        let dist = d.norm();
        let u = if dist == 0.0 { Vector::x() } else { d / dist };
        let half = u * (ladder_length / 2.0);
        [mid - half, mid + half]
    }
}
