//! The golden models: independent references the RTL is checked against.
pub mod fpu_ref;
