//! The thesis' published figures, the one home of every figure cited from
//! "Acelerador gráfico para ray tracing" (Tables 4, 5, 7, 8 and 11, chapters
//! 4.4 and 5.1; SPEC §1), as printed there, for comparison with ours. These
//! are citations, not measurements of this project.
//!
//! Scene order everywhere: default ("Cena Padrão"), teapot, bunny, cube.
//! Two cells of Table 8 are garbled in the text extraction of the thesis
//! ("490" and "1E-8" in the MaxDesempenho row); the values below are the ones
//! Table 5's times give (1000 / 204 ms = 4.90 FPS, 1000 / 951216 ms =
//! 1.05E-3 FPS), marked in [`GARBLED`].

/// Scene names in the order of the thesis' columns.
pub const SCENES: [&str; 4] = ["default", "teapot", "bunny", "cube"];

/// Table 4: triangles of the thesis' scenes (its teapot and bunny are finer
/// meshes than the shared ones).
pub const TRIANGLES: [u64; 4] = [1, 15_704, 144_046, 12];

/// One processor's row.
#[derive(Clone, Copy, Debug)]
pub struct Row {
    pub processor: &'static str,
    /// Clock of the processor, MHz (Table 3 for the Xtensa configurations).
    pub mhz: f64,
    /// Table 5: time per frame, ms.
    pub ms: [f64; 4],
    /// Table 7: average rays/s.
    pub rays_per_s: [f64; 4],
    /// Table 8: frames/s.
    pub fps: [f64; 4],
}

/// Tables 5, 7, 8. The Xtensa configurations (28 nm HPM, Table 3) ran in the
/// Xtensa Xplorer instruction-set simulator; the i7 is an Intel Core
/// i7-9750H at 2.6 GHz running the same C code compiled with `gcc -O`.
pub const ROWS: [Row; 5] = [
    Row {
        processor: "Xtensa Controle (no FPU)",
        mhz: 875.0,
        ms: [1282.0, 341_054.0, 3_185_672.0, 264.0],
        rays_per_s: [38e3, 30.0, 3.0, 37e3],
        fps: [0.78, 2.9e-3, 3.1e-4, 3.79],
    },
    Row {
        processor: "Xtensa Controle_FPU",
        mhz: 874.0,
        ms: [340.0, 127_440.0, 1_824_644.0, 88.0],
        rays_per_s: [143e3, 79.0, 6.0, 114e3],
        fps: [2.94, 7.9e-3, 5.5e-4, 11.41],
    },
    Row {
        processor: "Xtensa Equilibrado",
        mhz: 1091.0,
        ms: [217.0, 71_319.0, 1_015_735.0, 55.0],
        rays_per_s: [224e3, 141.0, 10.0, 181e3],
        fps: [4.61, 1.4e-2, 9.9e-4, 18.15],
    },
    Row {
        processor: "Xtensa MaxDesempenho",
        mhz: 1165.0,
        ms: [204.0, 66_835.0, 951_216.0, 52.0],
        rays_per_s: [239e3, 151.0, 11.0, 193e3],
        fps: [4.90, 1.5e-2, 1.05e-3, 19.30],
    },
    Row {
        processor: "Intel Core i7-9750H",
        mhz: 2600.0,
        ms: [47.0, 12_781.0, 232_844.0, 16.0],
        rays_per_s: [1e6, 788.0, 43.0, 640e3],
        fps: [21.3, 7.82e-2, 4.3e-3, 64.0],
    },
];

/// Cells of [`ROWS`]`[..].fps` restored from Table 5: `(row, scene)`.
pub const GARBLED: [(usize, usize); 2] = [(3, 0), (3, 2)];

/// Column of a scene in the thesis' tables.
pub fn column(scene: &str) -> Option<usize> {
    SCENES.iter().position(|s| *s == scene)
}

/// The thesis' accelerator (SPEC §1): 250 MHz in 180 nm, 796 cycles per
/// intersection in the worst case (hit), about 465 in the best (early miss).
pub const ASIC_MHZ: f64 = 250.0;
pub const ASIC_WORST_CYCLES: u64 = 796;
pub const ASIC_BEST_CYCLES: u64 = 465;

/// The thesis' accelerator, chapter 5.1.1 (180 nm IBM CMRF7SF).
pub mod asic {
    /// Clock, MHz.
    pub const MHZ: f64 = super::ASIC_MHZ;
    /// Worst case (hit): cycles, µs, intersections/s as printed.
    pub const WORST_CYCLES: u64 = super::ASIC_WORST_CYCLES;
    pub const WORST_US: f64 = 3.18;
    pub const WORST_PER_S: f64 = 314.1e3;
    /// Best case (early miss): cycles (≈, from 1.86 µs at 250 MHz), µs, intersections/s as printed.
    pub const BEST_CYCLES: u64 = super::ASIC_BEST_CYCLES;
    pub const BEST_US: f64 = 1.86;
    pub const BEST_PER_S: f64 = 537.8e3;
    /// Area in gate equivalents, mm², power in mW.
    pub const GATE_EQUIVALENTS: f64 = 44_389.0;
    pub const AREA_MM2: f64 = 0.67;
    pub const POWER_MW: f64 = 129.73;
}

/// One row of the thesis' Table 11 ("Comparação do desempenho médio, em
/// rays/sec, e a Figure-of-Merit dos trabalhos").
#[derive(Clone, Copy, Debug)]
pub struct Table11Row {
    pub item: u32,
    pub work: &'static str,
    /// Rays/s as printed (a mean over the work's scenes for some items).
    pub rays_per_s: f64,
    /// As printed: "10G", "227M", …
    pub printed: &'static str,
    /// The thesis' Figure-of-Merit (formula 4.1), as printed; `None`: "-".
    pub fom: Option<&'static str>,
}

/// Table 11 of the thesis, in its order. Items 6–9 are the thesis' own:
/// its VHDL accelerator (at its best case, one ray counted as one
/// ray–triangle test, the rest of the ray tracer assumed infinitely fast),
/// the i7 and two Xtensa configurations running its software.
pub const TABLE_11: [Table11Row; 9] = [
    Table11Row {
        item: 1,
        work: "NVIDIA RTX (NVIDIA, 2018)",
        rays_per_s: 10e9,
        printed: "10G",
        fom: Some("1,35E-4"),
    },
    Table11Row {
        item: 2,
        work: "Woop & Slusallek 2006, DRPU8 ASIC estimate",
        rays_per_s: 227e6,
        printed: "227M",
        fom: None,
    },
    Table11Row {
        item: 3,
        work: "RT Engine (Yan et al., 2022)",
        rays_per_s: 92.7e6,
        printed: "92,7M",
        fom: None,
    },
    Table11Row {
        item: 4,
        work: "Gao et al., 2014, best case",
        rays_per_s: 43.5e6,
        printed: "43,5M",
        fom: Some("3,96E-4"),
    },
    Table11Row {
        item: 5,
        work: "Park et al., 2008 (FPGA)",
        rays_per_s: 1.36e6,
        printed: "1,36M",
        fom: None,
    },
    Table11Row {
        item: 6,
        work: "the thesis' VHDL implementation (250 MHz, 180 nm)",
        rays_per_s: 538e3,
        printed: "538K",
        fom: Some("1,58E-5"),
    },
    Table11Row {
        item: 7,
        work: "Intel Core i7-9750H (the thesis' software)",
        rays_per_s: 420e3,
        printed: "420K",
        fom: Some("3,93E-17"),
    },
    Table11Row {
        item: 8,
        work: "Xtensa Max-Desempenho (the thesis' software)",
        rays_per_s: 108e3,
        printed: "108K",
        fom: Some("1,04E-12"),
    },
    Table11Row {
        item: 9,
        work: "Xtensa Equilibrado (the thesis' software)",
        rays_per_s: 102e3,
        printed: "102K",
        fom: Some("2,52E-11"),
    },
];
/// One of the thesis' four Xtensa LX7 configurations, as its Table 3
/// ("Tabela comparativa entre as configurações do processador", chapter
/// 4.3.1, source Xtensa Xplorer; 28 nm HPM) printed it, with its FoM of
/// Table 10 (chapter 5.1.2: FoM = 1 / (area · energy · time), formula 4.1,
/// gate equivalents × mJ × ms per scene, normalized to `Controle`).
#[derive(Clone, Copy, Debug)]
pub struct XtensaConfig {
    pub name: &'static str,
    /// Clock, MHz. Table 3's text extraction reads 871 for Controle_FPU;
    /// the text of chapter 4.3.1 (and Table 5's row above) says 874.
    pub mhz: f64,
    pub pipeline_stages: u32,
    /// Memory interface, bits.
    pub memory_bits: u32,
    /// AR (address) registers.
    pub ar_registers: u32,
    pub flix: bool,
    pub prefetch: bool,
    pub fpu: bool,
    /// Area in gates, and in mm².
    pub gates: f64,
    pub area_mm2: f64,
    /// Power estimate of the tool, mW (not measured on the application).
    pub power_mw: f64,
    /// Table 10: FoM normalized to Controle, per scene in [`SCENES`] order.
    pub fom_rel: [f64; 4],
}

/// Tables 3 and 10 of the thesis, its four Xtensa configurations.
pub const XTENSA_CONFIGS: [XtensaConfig; 4] = [
    XtensaConfig {
        name: "Controle",
        mhz: 875.0,
        pipeline_stages: 5,
        memory_bits: 32,
        ar_registers: 32,
        flix: false,
        prefetch: false,
        fpu: false,
        gates: 132_793.0,
        area_mm2: 0.131,
        power_mw: 41.00,
        fom_rel: [1.0, 1.0, 1.0, 1.0],
    },
    XtensaConfig {
        name: "Controle_FPU",
        mhz: 874.0,
        pipeline_stages: 5,
        memory_bits: 32,
        ar_registers: 32,
        flix: false,
        prefetch: false,
        fpu: true,
        gates: 173_502.0,
        area_mm2: 0.176,
        power_mw: 41.58,
        fom_rel: [10.7, 5.4, 2.3, 6.8],
    },
    XtensaConfig {
        name: "Equilibrado",
        mhz: 1091.0,
        pipeline_stages: 5,
        memory_bits: 64,
        ar_registers: 64,
        flix: true,
        prefetch: true,
        fpu: true,
        gates: 179_943.0,
        area_mm2: 0.183,
        power_mw: 57.50,
        fom_rel: [18.4, 12.0, 5.2, 12.1],
    },
    XtensaConfig {
        name: "MaxDesempenho",
        mhz: 1165.0,
        pipeline_stages: 7,
        memory_bits: 64,
        ar_registers: 64,
        flix: true,
        prefetch: true,
        fpu: true,
        gates: 195_080.0,
        area_mm2: 0.2,
        power_mw: 74.25,
        fom_rel: [14.9, 9.8, 4.2, 9.8],
    },
];

/// Table 10's row of the thesis' VHDL accelerator (its best case, 537.8 k
/// intersections/s, applied to each scene's ray–triangle tests), normalized
/// to Controle like the Xtensa rows.
pub const VHDL_FOM_REL: [f64; 4] = [1.89e2, 3.14e2, 2.74e2, 1.91e2];
