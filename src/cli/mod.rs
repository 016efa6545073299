//! One module per `raytri` subcommand.
pub mod verilog;
pub mod synth;
