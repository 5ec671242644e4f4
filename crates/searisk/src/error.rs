//! The library's error type: every message names the input field, the value and the allowed range.

/// Errors returned by searisk's library functions.
#[derive(Debug, Clone, PartialEq, thiserror::Error, serde::Serialize)]
#[non_exhaustive]
pub enum Error {
    /// A numeric input is outside its allowed range (or is NaN or infinite).
    #[error("{field} = {value} is out of range: allowed {allowed}")]
    OutOfRange {
        /// The input's name as the user wrote it (`ship.lpp_m`, `--hs`).
        field: String,
        /// The offending value, as text (so NaN and infinities print as such).
        value: String,
        /// The allowed range in words, with the unit.
        allowed: String,
    },
    /// A required input is absent.
    #[error("missing {field}: {hint}")]
    Missing {
        /// The input's name.
        field: String,
        /// What to give instead.
        hint: String,
    },
    /// Two inputs contradict each other.
    #[error("inconsistent input: {0}")]
    Inconsistent(String),
    /// An input file (TOML, CSV) could not be parsed: the message has the line and column, and
    /// for TOML the byte range of the offending text in `span`.
    #[error("{message}")]
    Parse {
        /// What is wrong, and where.
        message: String,
        /// Byte range in the input text, where the parser gives one.
        span: Option<std::ops::Range<usize>>,
    },
    /// A non-numeric input has a value outside its allowed set (a name, a unit, a key).
    #[error("{field} = `{value}` is not allowed: {allowed}")]
    Invalid {
        /// The input's name.
        field: String,
        /// The offending value, escaped.
        value: String,
        /// What is allowed.
        allowed: String,
    },
    /// A computation failed on valid input (an integrator that did not converge, a response
    /// with variance but no period): not the user's input, but no result either.
    #[error("numerical failure: {0}")]
    Numerical(String),
    /// A named point was asked for that the ship does not have.
    #[error("unknown point `{name}`: the ship has {available}")]
    UnknownPoint {
        /// The name asked for.
        name: String,
        /// The names the ship does have, comma separated.
        available: String,
    },
}

/// Shorthand for results with the library's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

/// What an [`Error`] is about, for callers that act on the kind (the CLI's exit code).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum ErrorKind {
    /// Bad input: out of range, missing, invalid, inconsistent or unknown.
    Input,
    /// An input file that could not be parsed.
    Parse,
    /// A numerical failure on valid input.
    Numerical,
}

impl Error {
    /// The kind of the error.
    pub fn kind(&self) -> ErrorKind {
        match self {
            Error::Parse { .. } => ErrorKind::Parse,
            Error::Numerical(_) => ErrorKind::Numerical,
            Error::OutOfRange { .. }
            | Error::Missing { .. }
            | Error::Inconsistent(_)
            | Error::Invalid { .. }
            | Error::UnknownPoint { .. } => ErrorKind::Input,
        }
    }

    /// An [`Error::Parse`] without a span.
    pub fn parse(message: impl Into<String>) -> Self {
        Error::Parse {
            message: message.into(),
            span: None,
        }
    }

    /// An [`Error::Parse`] from a TOML error, with its message (line, column, the key) and span.
    pub fn from_toml(e: &toml::de::Error) -> Self {
        Error::Parse {
            message: e.to_string(),
            span: e.span(),
        }
    }

    /// An [`Error::OutOfRange`] for `field` with the value and the allowed range.
    pub fn out_of_range(field: impl Into<String>, value: f64, allowed: impl Into<String>) -> Self {
        Error::OutOfRange {
            field: field.into(),
            value: format!("{value}"),
            allowed: allowed.into(),
        }
    }
}

/// Checks that `value` is finite and strictly positive.
pub fn require_positive(field: &str, value: f64, unit: &str) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(Error::out_of_range(
            field,
            value,
            format!("a finite value > 0 {unit}"),
        ))
    }
}

/// Checks that `value` is finite and inside `lo..=hi` (or `lo < value` when `open_lo`).
pub fn require_in(
    field: &str,
    value: f64,
    lo: f64,
    hi: f64,
    open_lo: bool,
    unit: &str,
) -> Result<f64> {
    let lo_ok = if open_lo { value > lo } else { value >= lo };
    if value.is_finite() && lo_ok && value <= hi {
        Ok(value)
    } else {
        let open = if open_lo { "(" } else { "[" };
        Err(Error::out_of_range(
            field,
            value,
            format!("{open}{lo}, {hi}] {unit}").trim_end().to_string(),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_field_value_and_range() {
        let e = require_positive("ship.lpp_m", -3.0, "m").unwrap_err();
        assert_eq!(
            e.to_string(),
            "ship.lpp_m = -3 is out of range: allowed a finite value > 0 m"
        );
        let e = require_in("ship.block_coefficient", f64::NAN, 0.3, 1.0, true, "").unwrap_err();
        assert_eq!(
            e.to_string(),
            "ship.block_coefficient = NaN is out of range: allowed (0.3, 1]"
        );
        assert!(require_in("x", 1.0, 0.3, 1.0, true, "").is_ok());
        assert!(require_in("x", 0.3, 0.3, 1.0, true, "").is_err());
        assert!(require_in("x", 0.3, 0.3, 1.0, false, "").is_ok());
    }

    #[test]
    fn errors_have_kinds_and_toml_errors_their_span() {
        let text = "[ship]\nname = \"x\"\nlpp_m = \"long\"\n";
        let e = crate::Ship::from_toml(text).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::Parse);
        let Error::Parse {
            span: Some(span),
            message,
        } = &e
        else {
            panic!("a parse error with a span: {e:?}");
        };
        assert!(text[span.clone()].contains("long"), "{span:?} in {message}");
        assert_eq!(
            Error::out_of_range("x", f64::NAN, "[0, 1]").kind(),
            ErrorKind::Input
        );
        assert_eq!(
            Error::Numerical("diverged".into()).kind(),
            ErrorKind::Numerical
        );
    }
}
