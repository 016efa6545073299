//! `raytri formal`: proofs of the accelerator's protocol (SPEC §3), its
//! sequencer, and the FPU's handshake (SPEC §4), for every input sequence.
//!
//! The flow, per harness top of `harness.rs` (`formal_port`, `formal_noise`,
//! `formal_fpu`):
//!
//! 1. Yosys 0.23 reads the emitted Verilog, the cut accelerator and the
//!    harness with `read_verilog -formal -sv` (immediate assertions become
//!    `$assert` cells named by their labels), removes the design's `initial`
//!    values (`setattr -unset init`: any power-up state), flattens, maps to an
//!    AIG and writes one AIGER model per property (`chformal -remove` keeps
//!    only that property; `write_aiger -zinit`);
//! 2. ABC (`yosys-abc`, shipped with Debian's yosys) proves each assertion
//!    with `pdr` (IC3: an unbounded proof, no solver to install). If PDR
//!    gives up within the time limit, `bmc3` checks it to `--depth` cycles
//!    and the report says "bounded"; the stream top's assertions go to
//!    ABC's `dprove -j` instead (`stream_props::prover`: it shrinks the
//!    model, then BDD reachability or PDR; PDR alone does not finish on two
//!    lanes), with the same fallback. Each cover (written as the assertion of
//!    its negation) is searched with `bmc3` to `--depth` cycles;
//! 3. every counterexample (failed assertion) and every cover witness is
//!    replayed by Yosys' `sim` into a VCD, with a GTKWave save file opening
//!    it on the design's ports.
//!
//! Why PDR: it needs nothing beyond what `test.sh` already installs (Debian's
//! yosys package carries `yosys-abc`), it proves properties unbounded and
//! finds most of the strengthening itself (k-induction with `yosys-smtbmc`
//! would need all of it written out). Where it did not within minutes — the
//! monitor's cycle counter in step with the sequencer on the long schedules,
//! the two copies of the two-copy harnesses — the harness states that fact
//! as a helper assertion (`h_lockstep`, `h_copies`: `catalogue::helpers`),
//! and the property's model holds it as one more output, proved with it; a
//! failed trace's replay says which of them it fails.
//!
//! Files: `catalogue.rs` (the design as the properties see it, the
//! properties and covers), `harness.rs` (the harness tops and the cut
//! accelerator), `run.rs` (Yosys and ABC on every property), `replay.rs`
//! (traces into VCD and GTKWave files), `report.rs` (the results, Markdown
//! and JSON), `exec.rs` (running the tools), `mutants.rs` (a planted bug for
//! every property), `stream.rs` (the stream top's cut, harness, properties
//! and planted bugs: `raytri formal --port stream`).
mod catalogue;
mod design;
mod exec;
pub mod harness;
pub mod mutants;
mod replay;
mod report;
mod run;
mod stream;
mod stream_props;

pub use catalogue::{helpers, properties, Helper, COPIES, LOCKSTEP};
pub use design::{Design, ExitSpec, Group, Harness, Prop, StreamShape};
pub use exec::require_tools;
pub use report::{markdown, to_json, HarnessRun, Outcome, PropResult, Report};
pub use run::{run, Options};
