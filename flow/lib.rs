//! The open tool flow around the RTL: synthesis and its reports (`synth/`:
//! Yosys to a NAND2-calibrated cell library and to iCE40, nextpnr, the
//! bars), formal proofs (`formal/`: Yosys, ABC) and the board's bitstream
//! (`bitstream.rs`: nextpnr, icepack, icetime). External tools come from
//! `raytri_tools`.
pub mod bitstream;
pub mod formal;
pub mod synth;
