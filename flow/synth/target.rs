//! What a run is measured against: the iCE40 device and package nextpnr
//! places on, the area and Fmax bars, and one bar's outcome for a design
//! ([`Bar`]).

/// Area bar: the thesis' 44,389 gate equivalents (SPEC §1).
pub const NAND2_BAR: f64 = raytri_spec::thesis::asic::GATE_EQUIVALENTS;
/// Fmax bar on iCE40 HX8K, post-route, in MHz.
pub const FMAX_BAR_MHZ: f64 = 25.0;
/// The nextpnr device and package.
pub const DEVICE: &str = "hx8k";
pub const PACKAGE: &str = "ct256";

/// One bar and whether it is met.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct Bar {
    pub design: String,
    pub what: String,
    pub value: f64,
    pub limit: f64,
    pub pass: bool,
}
