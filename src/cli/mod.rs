//! One module per `raytri` subcommand.
pub mod verilog;
