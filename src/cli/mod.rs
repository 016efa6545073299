//! One module per `raytri` subcommand.
pub mod fpu_soak;
pub mod info;
pub mod verilog;
