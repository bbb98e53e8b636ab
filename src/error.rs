//! The one error of every file the library reads (scenario files, Moving
//! AI maps and scenarios, saved traces, result directories): the file,
//! where in it, and what is wrong and what was expected.
//!
//! ```
//! use ladder::error::{FileError, Location};
//! let e = FileError::line("maps/x.map", 2, "expected `height N`");
//! assert_eq!(e.to_string(), "maps/x.map:2: expected `height N`");
//! assert_eq!(e.at, Location::Line(2));
//! let e = FileError::field("fig8.toml", "start.a", "expected [x, y]");
//! assert_eq!(e.to_string(), "fig8.toml: start.a: expected [x, y]");
//! ```

use std::fmt;
use std::path::PathBuf;

/// Where in a file an error is.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Location {
    /// The file as a whole (it cannot be read, or something spans it).
    File,
    /// A 1-based line.
    Line(usize),
    /// A named field, e.g. `start.a` or `workspace.obstacles[2].circle.radius`.
    Field(String),
}

/// An error in a file: the file, where in it, and what is wrong.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub struct FileError {
    /// The file (or, for a built-in scenario, its name).
    pub file: PathBuf,
    /// Where in the file.
    pub at: Location,
    /// What is wrong and what was expected.
    pub message: String,
}

impl fmt::Display for FileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let file = self.file.display();
        match &self.at {
            Location::File => write!(f, "{file}: {}", self.message),
            Location::Line(line) => write!(f, "{file}:{line}: {}", self.message),
            Location::Field(field) => write!(f, "{file}: {field}: {}", self.message),
        }
    }
}

impl FileError {
    /// An error about the whole file.
    pub fn file(file: impl Into<PathBuf>, message: impl Into<String>) -> FileError {
        FileError {
            file: file.into(),
            at: Location::File,
            message: message.into(),
        }
    }

    /// The file cannot be read: `cannot read the file: ` and the system's message.
    ///
    /// ```
    /// let e = ladder::error::FileError::unreadable("gone.toml", "No such file or directory");
    /// assert_eq!(e.to_string(), "gone.toml: cannot read the file: No such file or directory");
    /// ```
    pub fn unreadable(file: impl Into<PathBuf>, why: impl fmt::Display) -> FileError {
        FileError::file(file, format!("cannot read the file: {why}"))
    }

    /// An error on a 1-based line.
    pub fn line(file: impl Into<PathBuf>, line: usize, message: impl Into<String>) -> FileError {
        FileError {
            file: file.into(),
            at: Location::Line(line),
            message: message.into(),
        }
    }

    /// An error in a named field.
    pub fn field(
        file: impl Into<PathBuf>,
        field: impl Into<String>,
        message: impl Into<String>,
    ) -> FileError {
        FileError {
            file: file.into(),
            at: Location::Field(field.into()),
            message: message.into(),
        }
    }

    /// The line, if the error has one.
    pub fn line_number(&self) -> Option<usize> {
        match self.at {
            Location::Line(l) => Some(l),
            _ => None,
        }
    }
}
