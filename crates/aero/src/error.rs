//! The aerodynamics discipline's error type.

use thiserror::Error;

/// Why an aerodynamic prediction was refused.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum AeroError {
    /// A body outline is not a valid axisymmetric body (zero or negative
    /// lengths or diameters, NaN, gaps between sections, no nose).
    #[error("outline of `{configuration}`: `{field}` = {value} is not valid ({why})")]
    InvalidOutline {
        /// Configuration name.
        configuration: String,
        /// The offending field.
        field: &'static str,
        /// Its value.
        value: f64,
        /// Why it is rejected.
        why: &'static str,
    },
    /// A nose's shape parameter (a secant ogive's arc radius, a power-law
    /// exponent) is outside its range
    /// ([`crate::body::check_nose_shape`]).
    #[error("outline of `{configuration}`: {why}")]
    InvalidNose {
        /// Configuration name.
        configuration: String,
        /// The offending parameter (`ogive_radius_m`, `exponent`, or a
        /// tangent ogive's `length_m`).
        field: &'static str,
        /// Its value.
        value: f64,
        /// Why it is rejected: a sentence naming the field and its range.
        why: String,
    },
    /// A flight condition or configuration input is out of range.
    #[error("`{field}` = {value} is not valid ({why})")]
    InvalidInput {
        /// The offending input.
        field: &'static str,
        /// Its value.
        value: f64,
        /// Why it is rejected.
        why: &'static str,
    },
    /// The embedded or user-supplied correlation data is malformed.
    #[error("aero data: `{field}`: {why}")]
    InvalidData {
        /// The offending field of the TOML data.
        field: String,
        /// What is wrong with it.
        why: String,
    },
    /// A coefficient came out non-finite (a defect or an extreme geometry).
    #[error("`{configuration}`: non-finite {coefficient} at Mach {mach}, alpha_t {alpha_total_rad} rad")]
    NonFinite {
        /// Configuration name.
        configuration: String,
        /// Which coefficient.
        coefficient: &'static str,
        /// Mach number of the node.
        mach: f64,
        /// Total angle of attack of the node, rad.
        alpha_total_rad: f64,
    },
    /// A body file is malformed: the message names the file, the segment
    /// and its line.
    #[error("{0}")]
    BodyFile(String),
    /// The assembled table failed the bus consistency check.
    #[error("aero table: {0}")]
    Record(#[from] lvmdo_bus::RecordError),
}

/// Result alias of the crate.
pub type AeroResult<T> = Result<T, AeroError>;
