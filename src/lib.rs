//! raytri — RTL generator and verification harness for a ray–triangle
//! intersection accelerator. See README.md for the layout.

#[path = "../rtl/mod.rs"]
pub mod rtl;

#[path = "../sim/mod.rs"]
pub mod sim;

pub mod config;
pub mod figures;
pub mod formal;
pub mod golden;
pub mod host;
pub mod render;
pub mod spec;
pub mod vectors;
pub mod synth;
pub mod tools;
pub mod bitstream;
