//! The golden model: an independent reference for the accelerator.
//! `model` is the arithmetic contract (SPEC §2), `cycle` the latency per exit.
pub mod cycle;
pub mod model;
