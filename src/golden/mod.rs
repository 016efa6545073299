//! The golden models: independent references the RTL is checked against.
//! `model` is the arithmetic contract of the accelerator (SPEC §2), `cycle`
//! its latency per exit, `fpu_ref` the FPU's oracles (SoftFloat and the CPU).
//! Nothing here uses `crate::rtl` or `crate::sim`.
pub mod cycle;
pub mod fpu_ref;
pub mod model;

#[cfg(test)]
mod tests {
    /// The golden models must stay independent of the design under test:
    /// none of their sources names the RTL or the simulation harness.
    #[test]
    fn golden_sources_do_not_use_the_rtl() {
        let sources = [
            ("mod.rs", include_str!("mod.rs")),
            ("model.rs", include_str!("model.rs")),
            ("cycle.rs", include_str!("cycle.rs")),
            ("fpu_ref.rs", include_str!("fpu_ref.rs")),
        ];
        let forbidden = ["crate::rtl", "crate::sim", "raytri::rtl", "raytri::sim", "rust_hdl"];
        for (name, text) in sources {
            for line in text.lines().filter(|l| !l.trim_start().starts_with("//")) {
                for f in forbidden {
                    // This test's own list is the one allowed mention.
                    if line.contains(f) && !line.contains("let forbidden") {
                        panic!("src/golden/{name} uses `{f}`: {line}");
                    }
                }
            }
        }
    }
}
