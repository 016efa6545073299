//! The report as Markdown (`report.md`): tools, options, the bars, and per
//! design its area, hierarchy, iCE40 figures and critical path.
use super::{fmt_num, DesignReport, PnrRun, Report};
use crate::synth::target::Family;
use std::fmt::Write as _;

impl Report {
    pub fn to_markdown(&self) -> String {
        let mut s = String::new();
        let o = &self.options;
        let _ = writeln!(s, "# raytri synthesis report\n");
        let _ = writeln!(
            s,
            "Produced by `{}`. Every figure below was read from the tools' own output \
            (files beside this report); `synth/README.md` explains the flow.\n",
            self.invocation
        );
        let _ = writeln!(s, "Configuration: `{}`.\n", self.options.config.label());
        let _ = writeln!(s, "Tools:\n");
        for t in &self.tools {
            let _ = writeln!(s, "- `{}`: {}", t.name, t.version);
        }
        let _ = writeln!(s, "- ABC: the copy built into Yosys (`yosys-abc`)\n");

        let _ = writeln!(s, "## Summary\n");
        let t = o.target;
        let fpga_heads = match t.family() {
            Family::Ice40 => "iCE40 LCs | RAM".to_string(),
            Family::Ecp5 => "LUT4s | FFs | DSPs (MULT18X18D) | block RAMs (DP16KD) | carry cells (CCU2C)".to_string(),
        };
        let n_fpga = fpga_heads.matches('|').count() + 1;
        let _ = writeln!(s, "| design | NAND2 eq. (cells.lib) | NAND2 eq. (CMOS transistors / 4) | Yosys cells | latches | `check -assert` | {fpga_heads} | Fmax {} |", t.short());
        let _ = writeln!(s, "|---|---:|---:|---:|---:|---|{}---:|", "---:|".repeat(n_fpga));
        for d in &self.designs {
            let used = |k: &str| d.used(k).map(|(u, a)| format!("{u} / {a}")).unwrap_or_else(|| "not run".into());
            let fpga = match t.family() {
                Family::Ice40 => format!("{} | {}", used(t.logic_cell()), used("ICESTORM_RAM")),
                Family::Ecp5 => d
                    .resources()
                    .iter()
                    .take(n_fpga)
                    .map(|r| r.figure(" / "))
                    .collect::<Vec<_>>()
                    .join(" | "),
            };
            let f = d
                .fmax_median()
                .map(|r| format!("{:.2} MHz", r.fmax_mhz))
                .unwrap_or_else(|| "not run".into());
            let _ = writeln!(
                s,
                "| `{}` | {:.0} | {:.0}{} | {} | {} | {} | {} | {} |",
                d.name,
                d.nand2,
                d.cmos_nand2(),
                if d.transistors_exact { "" } else { " (lower bound)" },
                d.generic_cells.values().sum::<u64>(),
                d.latches + d.latch_messages,
                if d.check_assert { "clean" } else { "FAILED" },
                fpga,
                f
            );
        }
        let _ = writeln!(s, "\n## Bars\n");
        let _ = writeln!(s, "| design | bar | value | limit | result |");
        let _ = writeln!(s, "|---|---|---:|---:|---|");
        for b in self.bars() {
            let _ = writeln!(
                s,
                "| `{}` | {} | {} | {} | {} |",
                b.design,
                b.what,
                fmt_num(b.value),
                fmt_num(b.limit),
                if b.pass { "pass" } else { "**FAIL**" }
            );
        }
        let _ = writeln!(
            s,
            "\nOverall: {}.\n",
            if self.passed() {
                "all bars met"
            } else {
                "**bars not met**"
            }
        );

        for d in &self.designs {
            self.design_markdown(&mut s, d);
        }

        let _ = writeln!(s, "## Method\n");
        let _ = writeln!(
            s,
            "- Generic synthesis: `synth -flatten`, then `check -assert` (the script stops on any \
            problem: undriven or multiply driven wires, combinational loops). Latches are the latch cells \
            left after synthesis plus every `Latch inferred` message of `proc`."
        );
        let _ = writeln!(
            s,
            "- NAND2 equivalents: the flattened netlist with Rust-HDL's `initial` values dropped, every \
            flip-flop legalized to a plain rising-edge DFF (reset and enable become logic), mapped by \
            `dfflibmap` and `abc -liberty` onto `cells.lib`, summed by `stat -liberty`. Cell areas \
            (NAND2 = 1): {}.",
            self.areas
                .iter()
                .map(|(c, a)| format!("{c} {a}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
        let _ = writeln!(
            s,
            "- Second method: the same netlist mapped by `abc -g cmos` onto Yosys' CMOS gates, \
            `stat -tech cmos` transistor estimate divided by 4 (transistors in a NAND2)."
        );
        let _ = writeln!(
            s,
            "- Per-block breakdown: the `asic` mapping with the hierarchy kept; Rust-HDL emits one module \
            per block instance and one per register, so each register module is counted in the block that \
            holds it. Blocks are not optimized across their boundaries, so its total exceeds the flat figure."
        );
        let (name, pins) = match t.family() {
            Family::Ice40 => ("iCE40", "PCF"),
            Family::Ecp5 => ("ECP5", "LPF"),
        };
        let _ = writeln!(
            s,
            "- {name}: {}`synth_{}`, then `{} --{} --package {} --freq {} \
            --seed N` for seeds {:?}; no {pins}, so nextpnr places every port bit on a package pin of its \
            choice (no wrapper, nothing excluded). Fmax is nextpnr's post-route figure for the \
            register-to-register paths of `clk`; the reported one is the median over the seeds (the lower \
            middle one for an even count), and the critical path shown is that run's. Paths from input \
            pins and to output pins are not part of Fmax.",
            if t.yosys() == "yosys" { String::new() } else { format!("`{}` ", t.yosys()) },
            t.step(),
            t.nextpnr(),
            t.device(),
            t.package(),
            fmt_num(o.freq_mhz),
            o.seeds
        );
        if t.family() == Family::Ecp5 {
            let _ = writeln!(
                s,
                "- ECP5 resources: Yosys' cells of `synth_ecp5` and nextpnr's utilization of the median run. \
                nextpnr's LUT4s (TRELLIS_COMB) are LUT4 sites of the slices: a LUT4, half a CCU2C carry cell \
                or the logic of a distributed RAM each, so they exceed Yosys' LUT4 cells. The products are \
                the design's `*` operators (`$mul` cells after `proc; flatten`, listed in \
                `ecp5_products.txt`); a MULT18X18D block belongs to the product whose Verilog line its \
                `src` attribute names first."
            );
        }
        let _ = writeln!(s, "\n## Commands\n");
        let _ = writeln!(
            s,
            "Run from `{}` in this order (the scripts and inputs are in each design's folder; \
            `cells.lib` is one level up):\n",
            o.out.display()
        );
        let _ = writeln!(s, "```sh");
        for c in &self.commands {
            let _ = writeln!(s, "{}    # {:.1} s", c.shell(), c.seconds);
        }
        let _ = writeln!(s, "```");
        s
    }

    pub(crate) fn design_markdown(&self, s: &mut String, d: &DesignReport) {
        let _ = writeln!(s, "## `{}`\n", d.name);
        let _ = writeln!(s, "### Generic synthesis (`generic.ys`)\n");
        let _ = writeln!(
            s,
            "{} cells; `check -assert` {}; {} latch cells, {} `Latch inferred` messages.\n",
            d.generic_cells.values().sum::<u64>(),
            if d.check_assert { "clean" } else { "FAILED" },
            d.latches,
            d.latch_messages
        );
        let _ = writeln!(s, "| cell | count |\n|---|---:|");
        for (c, n) in &d.generic_cells {
            let _ = writeln!(s, "| `{c}` | {n} |");
        }
        let _ = writeln!(s, "\n### ASIC area (`asic.ys`, `cmos.ys`)\n");
        let _ = writeln!(
            s,
            "**{:.0} NAND2 equivalents** on `cells.lib` (flip-flops {:.0}, logic {:.0}); \
            second method: {} transistors / 4 = {:.0}{}.\n",
            d.nand2,
            d.nand2_flops,
            d.nand2 - d.nand2_flops,
            d.transistors,
            d.cmos_nand2(),
            if d.transistors_exact {
                ""
            } else {
                " (Yosys marks the count as a lower bound)"
            }
        );
        let _ = writeln!(s, "| cell | count | area each | area |\n|---|---:|---:|---:|");
        for (c, n) in &d.asic_cells {
            let a = self.areas.get(c).copied().unwrap_or(f64::NAN);
            let _ = writeln!(s, "| {c} | {n} | {a:.4} | {:.1} |", a * *n as f64);
        }
        let _ = writeln!(s, "\n### Per-block breakdown (`hier.ys`)\n");
        let _ = writeln!(
            s,
            "NAND2 equivalents; hierarchical total {:.0} (flat {:.0}). *registers* are the block's \
            own flip-flops (DFF cells), *logic* its other cells, *subtotal* includes its sub-blocks.\n",
            d.hier_total, d.nand2
        );
        let _ = writeln!(
            s,
            "| block | logic | registers (flip-flops) | subtotal | share |\n|---|---:|---:|---:|---:|"
        );
        for b in &d.blocks {
            let indent = "&nbsp;&nbsp;".repeat(b.depth);
            let _ = writeln!(
                s,
                "| {indent}`{}` | {:.0} | {:.0} ({}) | {:.0} | {:.1} % |",
                b.path,
                b.logic,
                b.regs,
                b.flops,
                b.total,
                100.0 * b.total / d.hier_total.max(1e-9)
            );
        }
        let t = d.target;
        let _ = writeln!(
            s,
            "\n### {} {} (`{}.ys`, {}{})\n",
            t.part(),
            t.package(),
            t.step(),
            if t.yosys() == "yosys" { String::new() } else { format!("{}, ", t.yosys()) },
            t.nextpnr()
        );
        let _ = writeln!(
            s,
            "Yosys `synth_{}` cells: {}. {} port bits, all on package pins placed by nextpnr.\n",
            t.step(),
            d.fpga_cells
                .iter()
                .map(|(c, n)| format!("{c} {n}"))
                .collect::<Vec<_>>()
                .join(", "),
            d.port_bits
        );
        if t.family() == Family::Ecp5 {
            Self::ecp5_markdown(s, d);
        }
        if d.pnr.is_empty() {
            let _ = writeln!(s, "nextpnr was not run (`--seeds 0`).\n");
            return;
        }
        let keys = t.utilization_keys();
        let _ = writeln!(
            s,
            "| seed | Fmax (MHz) | {} | log |\n|---:|---:|{}---|",
            keys.join(" | "),
            "---:|".repeat(keys.len())
        );
        let u = |r: &PnrRun, k: &str| {
            r.utilization
                .get(k)
                .map(|(u, a)| format!("{u} / {a}"))
                .unwrap_or_default()
        };
        for r in &d.pnr {
            let _ = writeln!(
                s,
                "| {} | {:.2} | {} | `{}/{}` |",
                r.seed,
                r.fmax_mhz,
                keys.iter().map(|k| u(r, k)).collect::<Vec<_>>().join(" | "),
                d.name,
                r.log
            );
        }
        if let Some(m) = d.fmax_median() {
            let _ = writeln!(
                s,
                "\nMedian: **{:.2} MHz** (seed {}, constraint {} MHz, clock `{}`).\n",
                m.fmax_mhz,
                m.seed,
                fmt_num(self.options.freq_mhz),
                m.clock
            );
            let _ = writeln!(
                s,
                "Critical path of seed {}: {:.2} ns, from the register output `{}` to \
                the flip-flop input driven by `{}`. One row per signal: consecutive hops (routing + cell) \
                through nets of the same name are grouped, *at* is the arrival time at the end of the \
                group. Names are Yosys' hierarchical ones (`block.signal`); `x…` is a net that Yosys named \
                after `x`, one of the inputs of the LUT or carry that drives it. The full report is in \
                `{}/{}` (\"Critical path report for clock\").\n",
                m.seed, m.path_ns, m.path_from, m.path_to, d.name, m.log
            );
            let _ = writeln!(s, "| at (ns) | signal | hops | kind |\n|---:|---|---:|---|");
            for (t, sig, n, k) in &m.path {
                let _ = writeln!(s, "| {t:.2} | `{sig}` | {n} | {k} |");
            }
            let _ = writeln!(s);
            let period = 1000.0 / self.options.freq_mhz;
            if m.over_constraint.is_empty() {
                let _ = writeln!(
                    s,
                    "Every register-to-register path of seed {} meets the {} MHz constraint ({period:.2} ns).\n",
                    m.seed,
                    fmt_num(self.options.freq_mhz)
                );
            } else {
                let _ = writeln!(
                    s,
                    "Register groups slower than the {} MHz constraint ({period:.2} ns) in seed {}, slowest first: \
                    each endpoint cell condensed to its register (all bits together), with the worst arrival time \
                    of a register-to-register path at its input, from nextpnr's `--detailed-timing-report` (the \
                    cells and stages to cut for that clock; rerun with `--freq MHZ` for another).\n",
                    fmt_num(self.options.freq_mhz),
                    m.seed
                );
                let _ = writeln!(s, "| arrival (ns) | endpoint |\n|---:|---|");
                for (e, ns) in &m.over_constraint {
                    let _ = writeln!(s, "| {ns:.2} | `{e}` |");
                }
                let _ = writeln!(s);
            }
        }
    }

    /// An ECP5 design's resources and products (`DesignReport::resources`,
    /// `products`).
    fn ecp5_markdown(s: &mut String, d: &DesignReport) {
        let _ = writeln!(s, "| resource | Yosys cell | Yosys | nextpnr cell | used / available |\n|---|---|---:|---|---:|");
        for r in d.resources() {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} |",
                r.what,
                r.yosys_cell,
                r.yosys,
                r.nextpnr_cell.as_deref().unwrap_or("(none: two TRELLIS_COMB each)"),
                match (r.used, r.available, &r.nextpnr_cell) {
                    (Some(u), Some(a), _) => format!("{u} / {a}"),
                    (_, _, None) => "(in TRELLIS_COMB)".into(),
                    _ => "not run".into(),
                }
            );
        }
        let _ = writeln!(
            s,
            "\n**{} DSP blocks (MULT18X18D)** for {} product(s) (`*` of the Verilog):\n",
            d.dsp_blocks(),
            d.products.len()
        );
        let _ = writeln!(s, "| block | line | product | MULT18X18D |\n|---|---|---|---:|");
        for p in &d.products {
            let _ = writeln!(
                s,
                "| `{}` | `{}` | `{}` | {} |",
                if p.instance.is_empty() { &d.name } else { &p.instance },
                p.line,
                p.verilog,
                p.dsp_blocks
            );
        }
        if d.dsp_unattributed > 0 {
            let _ = writeln!(s, "| (no product's line) | | | {} |", d.dsp_unattributed);
        }
        let _ = writeln!(s);
    }
}
