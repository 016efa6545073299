//! One module per `raytri` subcommand.
pub mod bench;
pub mod bitstream;
pub mod demo;
pub mod explore;
pub mod formal;
pub mod fpga;
pub mod fpu_soak;
pub mod info;
pub mod verilog;
pub mod golden;
pub mod render;
pub mod report;
pub mod scenes;
pub mod sim;
pub mod soak;
pub mod synth;
pub mod throughput;
