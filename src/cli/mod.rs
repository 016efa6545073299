//! One module per `raytri` subcommand.
pub mod verilog;
pub mod golden;
pub mod render;
pub mod scenes;
pub mod synth;
