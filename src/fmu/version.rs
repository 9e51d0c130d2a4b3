//! The versions of the FMI standard an export can implement.

/// The version of the standard an FMU implements.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FmiVersion {
    /// FMI 2.0.
    Two,
    /// FMI 3.0.
    Three,
}
