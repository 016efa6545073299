//! The generator's configurations: what may change between two builds of the
//! accelerator, and the named presets (in the style of cvfpu's
//! `FPU_CFG`/`FPU_IMPL` pairs: one typed struct, a few named values).
//!
//! Every configuration keeps the arithmetic of SPEC §2 bit for bit and the
//! ports and protocol of SPEC §3 (the one protocol extension, the
//! overlapped load, is named, off unless a configuration asks for it, and
//! documented in the README beside the protocol); only latency, area and
//! Fmax move. The
//! scheduler, the FPU, the cycle model and the testbench take their
//! latencies and rules from a [`Config`], never from constants of their own.
use anyhow::{bail, Context, Result};
use serde::{Deserialize, Serialize};
use std::borrow::Cow;
use std::path::Path;

/// Quotient bits the divider produces: 24 significand bits, guard, round,
/// and two more for the sticky bit and normalisation.
pub const QUOTIENT_BITS: u32 = 28;

/// How the microcode issues the program's FPU operations.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Scheduling {
    /// A static list schedule: the vector units' operations overlap on the
    /// pipelined FPU, as many in flight as its rules allow.
    List,
    /// The thesis' schedule: one FPU operation in flight at a time, each
    /// vector unit's operations in program order, as the thesis' FSMs did.
    Sequential,
}

/// The shared FPU's parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FpuConfig {
    /// Cycles from `start_i` to `ready_o` for add, sub and mul: 3 (S0 unpack,
    /// S1 add core / significand product, S2 round), 4 (the significand
    /// product split over two stages, S1 and S1b) or 5 (the rounding split
    /// too, S2 and S2b).
    pub depth: u32,
    /// Quotient bits the divider retires per cycle: 1, 2 or 4.
    pub div_bits: u32,
    /// An input stage: `start_i`, `op_i`, `a_i` and `b_i` are registered at
    /// the FPU's ports before S0 (unpack, special cases, compare), so no
    /// path runs from the host's operand selection into the FPU's logic.
    /// Every operation, compare included, takes one cycle more; the division
    /// interval is the same.
    pub input_stage: bool,
    /// Multiplier bits the significand product retires per cycle:
    /// [`MUL_FULL`] (24, the whole 24 × 24-bit product in one cycle, in S1
    /// or split over S1 and S1b, pipelined), 4 or 2 (an iterative radix-16
    /// or radix-4 shift-add multiplier in S1, 6 or 12 cycles a product,
    /// depth 3 only). While
    /// an iterative product runs, the FPU's S1 registers hold its operands,
    /// so no operation at all may start ([`Self::mul_busy`]).
    pub mul_bits: u32,
    /// The rounder's exponent words (`rtl/fpu/round_prep.rs`: facts about
    /// the exponents e+1, e, e−1 of the value entering the rounder) are
    /// computed in S2 from the S2 exponent register instead of in S1 and
    /// registered: 48 flip-flops fewer, a longer S2 path, the same
    /// latencies. Depth 3 only.
    pub prep_in_s2: bool,
    /// The divider reads its divisor and the division's sign, exponent and
    /// special case from the FPU's S1 registers instead of copies of its
    /// own, so no operation at all may start in the `div_cycles − 1` cycles
    /// after a div ([`Self::busy`]). Depth 3 only.
    pub div_blocking: bool,
}

/// [`FpuConfig::mul_bits`] of the one-cycle (pipelined) product.
pub const MUL_FULL: u32 = 24;

/// Significand bits of a product's operands.
pub const SIG_BITS: u32 = 24;

impl FpuConfig {
    /// Cycles the divider iterates for one quotient.
    pub const fn div_cycles(&self) -> u32 {
        QUOTIENT_BITS / self.div_bits
    }

    /// Cycles the significand product of one mul takes in S1: 1 for the
    /// one-cycle product, 24 / `mul_bits` for the iterative one.
    pub const fn mul_cycles(&self) -> u32 {
        SIG_BITS / self.mul_bits
    }

    /// The product is iterative ([`Self::mul_bits`] < [`MUL_FULL`]).
    pub const fn mul_iterative(&self) -> bool {
        self.mul_bits < MUL_FULL
    }

    /// Cycles after a mul's start in which no operation (of any kind) may
    /// start: with a mul started in cycle c, the next start comes in cycle
    /// c + 1 + `mul_busy` or later. 0 for the pipelined product; for the
    /// iterative one the cycles its operands must stay in the S1 registers
    /// after they were loaded: `mul_cycles − 1`.
    pub const fn mul_busy(&self) -> u32 {
        self.mul_cycles() - 1
    }

    /// Cycles after the start of operation `op` in which no operation (of
    /// any kind) may start: [`Self::mul_busy`] for a mul, `div_cycles − 1`
    /// for a div with [`Self::div_blocking`], 0 otherwise. With `op`
    /// started in cycle c, the next start comes in cycle c + 1 + busy or
    /// later.
    pub const fn busy(&self, op: u8) -> u32 {
        match op {
            2 => self.mul_busy(),
            3 if self.div_blocking => self.div_cycles() - 1,
            _ => 0,
        }
    }

    /// Latency in cycles of FPU operation `op` (SPEC §4 codes: 0 add, 1 sub,
    /// 2 mul, 3 div, 4 compare, 5‥7 reserved): `start_i` in cycle c,
    /// `ready_o` in cycle c + latency.
    pub const fn latency(&self, op: u8) -> u32 {
        let core = match op {
            0 | 1 => self.depth,
            // S0, the product's cycles in S1, the stages after S1, the
            // output register (the one-cycle product: `depth`).
            2 => self.mul_cycles() + self.depth - 1,
            // S0, the divider's cycles (its last stands in for S1), the
            // stages after S1, the output register.
            3 => self.div_cycles() + self.depth - 1,
            _ => 1,
        };
        core + self.input_stage as u32
    }

    /// [`Self::latency`] of every operation code 0‥7.
    pub const fn latencies(&self) -> [u32; 8] {
        let mut l = [0; 8];
        let mut op = 0;
        while op < 8 {
            l[op] = self.latency(op as u8);
            op += 1;
        }
        l
    }

    /// A short name for file and test names: `d5-b2`, `-in` appended with
    /// the input stage, `-m4` with an iterative product of 4 bits a cycle,
    /// `-p2` with the rounder's exponent words in S2, `-db` with the
    /// blocking divider.
    pub fn tag(&self) -> String {
        let mul = if self.mul_iterative() { format!("-m{}", self.mul_bits) } else { String::new() };
        let prep = if self.prep_in_s2 { "-p2" } else { "" };
        let div = if self.div_blocking { "-db" } else { "" };
        format!("d{}-b{}{}{mul}{prep}{div}", self.depth, self.div_bits, if self.input_stage { "-in" } else { "" })
    }

    /// Minimum distance between the starts of two divisions: the divider
    /// takes a new one in the cycle after its last.
    pub const fn div_interval(&self) -> u32 {
        self.div_cycles()
    }
}

/// The stream top's parameters (SPEC §3a).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StreamConfig {
    /// W, the request words per beat of `s_axis_tdata` (32·W bits): 1, 3, 5
    /// or 15; a request is 15 / W beats.
    pub words: u32,
    /// Copies of the compute core behind the port, 1 ‥ [`MAX_LANES`]:
    /// requests go to the lanes in turn, results come back in request order.
    pub lanes: u32,
}

/// [`StreamConfig::lanes`] at most.
pub const MAX_LANES: u32 = 8;

impl StreamConfig {
    /// One word a beat, one lane.
    pub const ONE: StreamConfig = StreamConfig { words: 1, lanes: 1 };

    /// Beats a request takes: 15 / W.
    pub const fn beats(&self) -> u32 {
        15 / self.words
    }
}

impl Default for StreamConfig {
    fn default() -> StreamConfig {
        DEFAULT.stream
    }
}

/// One configuration of the generator: data, built from a preset
/// ([`preset`]), from parameters, or read from a file ([`Config::from_file`]).
/// The presets' strings are borrowed from the program, a file's are owned.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Config {
    /// Its name (`--config NAME` for a preset; a file's `name`, else the
    /// file's stem): a file and directory name in the reports, so letters,
    /// digits, `-` and `_` only.
    pub name: Cow<'static, str>,
    /// What it is for, in a few words.
    pub summary: Cow<'static, str>,
    /// The shared FPU.
    pub fpu: FpuConfig,
    /// The `result_o` → operand bypass: an operation may take a result in
    /// the cycle it appears, instead of one cycle later from the register file.
    pub forwarding: bool,
    /// How the microcode issues the program's operations.
    pub scheduling: Scheduling,
    /// The overlapped load, a protocol extension (SPEC §3 as it is when
    /// off): the next transaction's 15 words and its start strobe may be
    /// presented while the current one computes, from the cycle after its
    /// start strobe on; they wait in a shadow buffer of the register file,
    /// and the next computation starts in the cycle after `done_o`. A
    /// back-to-back stream then takes latency + 1 cycles a transaction
    /// instead of 16 + latency. A host that keeps `data_av_i` low from the
    /// cycle after a start strobe through `done_o` sees the unit of SPEC §3.
    /// When the strobe was pending, the cycle after `done_o` counts as the
    /// start strobe: `data_av_i` there is ignored, and the following
    /// transaction's words may come from the cycle after it.
    pub overlap_load: bool,
    /// The list schedule's search (`rtl/accel/schedule.rs`) takes the
    /// schedule that needs the fewest registers, then the shortest, instead
    /// of the shortest: fewer registers in the register file, for area.
    pub fewest_registers: bool,
    /// The stream top (SPEC §3a, `ray_triangle_stream`): its words per beat
    /// and its compute lanes. The serial top (SPEC §3) does not use it.
    pub stream: StreamConfig,
    /// Where it came from (not part of the design: two configurations with
    /// the same parameters are equal whatever their origin).
    #[serde(skip)]
    pub origin: Origin,
}

/// Where a [`Config`] came from: what a report names beside its figures.
#[derive(Clone, Debug, Default)]
pub enum Origin {
    /// A preset, or built in code.
    #[default]
    Preset,
    /// Read from a file: its path as given and the FNV-1a (64-bit) hash of
    /// its contents.
    File { path: String, fnv1a64: u64 },
}

impl PartialEq for Origin {
    /// Always equal: the origin is not part of the design.
    fn eq(&self, _: &Origin) -> bool {
        true
    }
}

impl Eq for Origin {}

impl std::hash::Hash for Origin {
    /// Hashes nothing: the origin is not part of the design.
    fn hash<H: std::hash::Hasher>(&self, _: &mut H) {}
}

impl Origin {
    /// `preset`, or `file PATH (fnv1a64 HEX)`.
    pub fn describe(&self) -> String {
        match self {
            Origin::Preset => "preset".into(),
            Origin::File { path, fnv1a64 } => format!("file {path} (fnv1a64 {fnv1a64:016x})"),
        }
    }
}

/// Today's design: a 3-stage FPU, a 2-bits-a-cycle divider, forwarding on.
pub const DEFAULT: Config = Config {
    name: Cow::Borrowed("default"),
    summary: Cow::Borrowed("3-stage FPU, 2-bit divider, forwarding, list schedule"),
    fpu: FpuConfig { depth: 3, div_bits: 2, input_stage: false, mul_bits: MUL_FULL, prep_in_s2: false, div_blocking: false },
    forwarding: true,
    scheduling: Scheduling::List,
    origin: Origin::Preset,
    overlap_load: false,
    fewest_registers: false,
    stream: StreamConfig::ONE,
};

/// Least area. The 1-bit divider, blocking (it keeps no copies of its
/// divisor and fields; the FPU takes nothing else in its 28 cycles); the
/// iterative product at 2 bits a cycle (12 cycles, likewise blocking) in
/// place of the 24 × 24-bit multiplier; the rounder's exponent words
/// computed in S2; no forwarding; and the list schedule that needs the
/// fewest registers (16).
pub const SMALL: Config = Config {
    name: Cow::Borrowed("small"),
    summary: Cow::Borrowed("least area: 1-bit blocking divider, 2-bit iterative multiplier, exponent words in S2, no forwarding, fewest registers"),
    fpu: FpuConfig { depth: 3, div_bits: 1, input_stage: false, mul_bits: 2, prep_in_s2: true, div_blocking: true },
    forwarding: false,
    scheduling: Scheduling::List,
    origin: Origin::Preset,
    overlap_load: false,
    fewest_registers: true,
    stream: StreamConfig::ONE,
};

/// Highest throughput. The 5-stage FPU (product, add and rounding split)
/// behind an input stage, with the 2-bit divider. The input stage takes the
/// path from the microcode ROM through the register file's read
/// multiplexer and the operand selection off the FPU's unpack logic (the
/// accelerator's critical path without it); the divider's sticky bit is
/// found beside its second step (`rtl/fpu/divide.rs`), so two steps a cycle
/// fit the same clock as the rest of this FPU. Every operation takes one
/// cycle more than at depth 5 alone; the clock gains more than that costs.
/// With the overlapped load, a stream of transactions takes latency + 1
/// cycles each instead of 16 + latency.
pub const FAST: Config = Config {
    name: Cow::Borrowed("fast"),
    summary: Cow::Borrowed("highest throughput: input stage + 5-stage FPU (split product, add and rounding), 2-bit divider, forwarding, overlapped load"),
    fpu: FpuConfig { depth: 5, div_bits: 2, input_stage: true, mul_bits: MUL_FULL, prep_in_s2: false, div_blocking: false },
    forwarding: true,
    scheduling: Scheduling::List,
    origin: Origin::Preset,
    overlap_load: true,
    fewest_registers: false,
    stream: StreamConfig::ONE,
};

/// The thesis' sequential schedule on today's FPU: the baseline that shows
/// what the scheduler buys.
pub const THESIS: Config = Config {
    name: Cow::Borrowed("thesis"),
    summary: Cow::Borrowed("the thesis' schedule: one FPU operation at a time, program order"),
    fpu: FpuConfig { depth: 3, div_bits: 2, input_stage: false, mul_bits: MUL_FULL, prep_in_s2: false, div_blocking: false },
    forwarding: false,
    scheduling: Scheduling::Sequential,
    origin: Origin::Preset,
    overlap_load: false,
    fewest_registers: false,
    stream: StreamConfig::ONE,
};

/// The stream port's bound (SPEC §3a): six of the default's cores behind a
/// one-word port. A lane is busy 15 / W + latency cycles a request (15 +
/// the hit's 68), so six lanes keep up with the port's 15 cycles a request
/// (`raytri_spec::latency::StreamFigures`); five would take 16.6. Its
/// serial top is the default's. It does not fit the iCE40 HX8K (one lane's
/// stream top takes 5,878 of its 7,680 logic cells): its figures are the
/// ECP5's (`raytri synth --target ecp5-85f --config lanes`).
pub const LANES: Config = Config {
    name: Cow::Borrowed("lanes"),
    summary: Cow::Borrowed("the stream port's bound: six default cores behind a one-word AXI4-Stream port, a request every 15 cycles (ECP5; does not fit the HX8K)"),
    stream: StreamConfig { words: 1, lanes: 6 },
    ..DEFAULT
};

/// Every preset, `default` first.
pub const PRESETS: [Config; 5] = [DEFAULT, SMALL, FAST, THESIS, LANES];

/// The preset called `name` (case-insensitive).
pub fn preset(name: &str) -> Result<Config> {
    match PRESETS.iter().find(|c| c.name.eq_ignore_ascii_case(name.trim())) {
        Some(c) => Ok(c.clone()),
        None => bail!("unknown configuration `{name}`; the presets are: {}", preset_names()),
    }
}

/// The presets' names, comma-separated.
pub fn preset_names() -> String {
    PRESETS.iter().map(|c| c.name.as_ref()).collect::<Vec<_>>().join(", ")
}

/// What `--config` takes: a preset's name, or the path of a configuration
/// file ([`Config::from_file`]); validated ([`Config::validate`]).
pub fn resolve(arg: &str) -> Result<Config> {
    let c = load(arg)?;
    c.validate()?;
    Ok(c)
}

/// [`resolve`] without the validation: a preset, or a configuration file
/// read and parsed (an unknown field or a wrong type is still an error).
pub fn load(arg: &str) -> Result<Config> {
    let arg = arg.trim();
    let path = Path::new(arg);
    let looks_like_file = arg.ends_with(".toml") || arg.contains(std::path::MAIN_SEPARATOR) || arg.contains('/');
    if !looks_like_file {
        if let Ok(c) = preset(arg) {
            return Ok(c);
        }
    }
    if path.is_file() {
        return Config::read(path);
    }
    if looks_like_file {
        bail!("configuration file {arg} not found");
    }
    bail!("unknown configuration `{arg}`; the presets are: {} (or give a configuration file, FILE.toml)", preset_names())
}

/// The fields of a configuration file and what each means, in the order
/// [`Config::to_toml`] writes them: the top-level keys, then those of the
/// `[fpu]` table. A test checks that every field of [`Config`] and
/// [`FpuConfig`] is here.
pub const FIELDS: [(&str, &str); 14] = [
    ("name", "letters, digits, - and _ (names the reports' files and folders)"),
    ("summary", "what it is for, in a few words"),
    ("forwarding", "true: an operation may take a result (result_o) in the cycle it appears"),
    ("scheduling", "\"list\" (operations overlap on the FPU) or \"sequential\" (the thesis': one at a time)"),
    ("overlap_load", "true: the protocol extension (the next 15 words and strobe may come while computing)"),
    ("fewest_registers", "true: the list schedule that needs the fewest registers, then the shortest"),
    ("fpu.depth", "3, 4 or 5 stages for add, sub and mul"),
    ("fpu.div_bits", "quotient bits the divider retires a cycle: 1, 2 or 4"),
    ("fpu.input_stage", "true: start_i, op_i, a_i, b_i registered before S0 (every operation one cycle more)"),
    ("fpu.mul_bits", "24: the whole product in one cycle; 4 or 2: iterative (depth 3, no input stage)"),
    ("fpu.prep_in_s2", "true: the rounder's exponent words computed in S2 (depth 3)"),
    ("fpu.div_blocking", "true: the divider keeps no copies; nothing starts while it runs (depth 3, no input stage)"),
    ("stream.words", "the stream top's words per beat (s_axis_tdata is 32 x words bits): 1, 3, 5 or 15"),
    ("stream.lanes", "compute cores behind the stream top, 1 to 8: requests in turn, results in request order"),
];

impl Config {
    /// The design of its serial top (SPEC §3): the configuration without
    /// what does not shape that top (its name, summary and origin, and the
    /// stream top's `stream`). Two configurations whose serial designs are
    /// equal have the same serial top (the `lanes` preset's is `default`'s).
    pub fn serial_design(&self) -> Config {
        Config {
            name: Cow::Borrowed(""),
            summary: Cow::Borrowed(""),
            origin: Origin::Preset,
            stream: StreamConfig::ONE,
            ..self.clone()
        }
    }

    /// Every problem of this combination of parameters, one sentence each;
    /// empty when the generator can build it. Nothing below the command
    /// line panics for a configuration that passes.
    pub fn problems(&self) -> Vec<String> {
        let f = &self.fpu;
        let mut p = Vec::new();
        if self.name.is_empty() || !self.name.chars().all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_') {
            p.push(format!("name `{}`: use letters, digits, - and _ only (it names files and folders)", self.name));
        }
        if !matches!(f.depth, 3..=5) {
            p.push(format!("fpu.depth = {}: the FPU pipeline is 3, 4 or 5 stages deep", f.depth));
        }
        if !matches!(f.div_bits, 1 | 2 | 4) {
            p.push(format!("fpu.div_bits = {}: the divider retires 1, 2 or 4 quotient bits a cycle", f.div_bits));
        }
        if !matches!(f.mul_bits, 2 | 4 | MUL_FULL) {
            p.push(format!("fpu.mul_bits = {}: the product retires 2, 4 or {MUL_FULL} multiplier bits a cycle", f.mul_bits));
        } else if f.mul_iterative() && (f.depth != 3 || f.input_stage) {
            p.push(format!(
                "fpu.mul_bits = {}: the iterative product is built for the 3-stage FPU without the input stage \
                 (here depth {}{})",
                f.mul_bits,
                f.depth,
                if f.input_stage { " with the input stage" } else { "" }
            ));
        }
        if f.prep_in_s2 && f.depth != 3 {
            p.push(format!("fpu.prep_in_s2: the rounder's exponent words move into S2 at depth 3 only (here {})", f.depth));
        }
        if f.div_blocking && (f.depth != 3 || f.input_stage) {
            p.push("fpu.div_blocking: the blocking divider is built for the 3-stage FPU without the input stage".into());
        }
        if !matches!(self.stream.words, 1 | 3 | 5 | 15) {
            p.push(format!("stream.words = {}: a beat holds 1, 3, 5 or 15 of a request's 15 words", self.stream.words));
        }
        if !(1..=MAX_LANES).contains(&self.stream.lanes) {
            p.push(format!("stream.lanes = {}: the stream top has 1 to {MAX_LANES} lanes", self.stream.lanes));
        }
        p
    }

    /// `Ok` when the generator can build this configuration, else an error
    /// that lists every problem ([`Self::problems`]).
    pub fn validate(&self) -> Result<()> {
        let p = self.problems();
        if p.is_empty() {
            return Ok(());
        }
        bail!("configuration `{}` ({}) cannot be built:\n  {}", self.name, self.origin.describe(), p.join("\n  "))
    }

    /// Reads a configuration file (TOML, [`FIELDS`]; every field optional
    /// over [`DEFAULT`], the name the file's stem where it gives none),
    /// validated. An unknown field, a value of the wrong type and a bad
    /// combination are errors naming the file and the field.
    pub fn from_file(path: &Path) -> Result<Config> {
        let c = Config::read(path)?;
        c.validate()?;
        Ok(c)
    }

    /// [`Self::from_file`] without the validation.
    pub fn read(path: &Path) -> Result<Config> {
        let text = std::fs::read_to_string(path).with_context(|| format!("cannot read configuration file {}", path.display()))?;
        let stem = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        let mut c = Config::from_toml(&text, &stem).with_context(|| format!("configuration file {}", path.display()))?;
        c.origin = Origin::File { path: path.display().to_string(), fnv1a64: crate::fnv1a64(text.as_bytes()) };
        Ok(c)
    }

    /// Parses a configuration file's text ([`Self::from_file`]), not
    /// validated; `name` is the name where the text gives none.
    pub fn from_toml(text: &str, name: &str) -> Result<Config> {
        let mut c: Config = toml::from_str(text).map_err(|e| anyhow::anyhow!("{}", e.to_string().trim_end()))?;
        let table: toml::Table = toml::from_str(text)?;
        if !table.contains_key("name") {
            c.name = Cow::Owned(name.to_string());
        }
        if !table.contains_key("summary") {
            c.summary = Cow::Owned(format!("read from {name}.toml"));
        }
        c.origin = Origin::Preset;
        Ok(c)
    }

    /// The configuration as a complete file that [`Self::from_file`] reads
    /// back to the same configuration: every field, each with a comment
    /// ([`FIELDS`]).
    pub fn to_toml(&self) -> String {
        let table = toml::Table::try_from(self).expect("a configuration serialises");
        let mut out = format!(
            "# raytri configuration `{}` ({}); every field is optional over `default`.\n\
             # Use it with --config FILE.toml; `raytri info --config FILE.toml` describes it.\n",
            self.name,
            self.origin.describe()
        );
        let mut section = "";
        for (key, doc) in FIELDS {
            let (sect, field) = key.split_once('.').unwrap_or(("", key));
            if sect != section {
                out.push_str(&format!("\n[{sect}]\n"));
                section = sect;
            }
            let t = if sect.is_empty() { &table } else { table[sect].as_table().expect("a table") };
            out.push_str(&format!("# {doc}\n{field} = {}\n", t[field]));
        }
        out
    }

    /// Whether `other` builds the same hardware: the same parameters, whatever
    /// the names, summaries and origins.
    pub fn same_design(&self, other: &Config) -> bool {
        let renamed = Config { name: other.name.clone(), summary: other.summary.clone(), ..self.clone() };
        renamed == *other
    }

    /// Who it is in a report: the name, and for a file its path and hash.
    pub fn label(&self) -> String {
        match &self.origin {
            Origin::Preset => self.name.to_string(),
            o => format!("{} ({})", self.name, o.describe()),
        }
    }
}

impl Default for FpuConfig {
    /// The default configuration's FPU.
    fn default() -> FpuConfig {
        DEFAULT.fpu
    }
}

impl Default for Config {
    fn default() -> Config {
        DEFAULT
    }
}

#[cfg(test)]
mod tests;
