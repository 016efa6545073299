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
            ("fpu_ref/softfloat.rs", include_str!("fpu_ref/softfloat.rs")),
        ];
        // Any identifier `rtl`, `sim` or `rust_hdl` outside comments (a path
        // segment in any form: `crate::rtl`, `super::super::sim`, `{rtl::…}`).
        let forbidden = ["rtl", "sim", "rust_hdl"];
        for (name, text) in sources {
            for line in text.lines() {
                let code = line.split("//").next().unwrap_or("");
                for tok in code.split(|c: char| !(c.is_alphanumeric() || c == '_')) {
                    if forbidden.contains(&tok) && !code.contains("let forbidden") {
                        panic!("src/golden/{name} names `{tok}`: {line}");
                    }
                }
            }
        }
    }
}
