//! What is proved: the design of a configuration as the properties see it
//! ([`Design`]'s constructors and BMC depth; the types are `design.rs`'s),
//! and the catalogue of properties and covers ([`properties`]) with their
//! statements for the report.
use raytri_golden::model::Exit;
use super::design::{Design, ExitSpec, Group, Harness, Prop, StreamShape};

impl Design {
    /// The default design.
    pub fn default_design() -> Design {
        Design::for_config(&raytri_spec::config::DEFAULT)
    }

    /// The design of configuration `cfg` (which must pass
    /// `Config::validate()`): its Verilog, the schedule it runs, its FPU's
    /// latencies and rules.
    pub fn for_config(cfg: &raytri_spec::config::Config) -> Design {
        use raytri_rtl::accel::schedule::Operand;
        let (s, m) = raytri_rtl::accel::schedule_of(cfg);
        let coded = m.coded();
        let idle = raytri_rtl::accel::schedule::Step::default();
        let entries: Vec<_> = s.steps.iter().filter(|st| !coded || **st != idle).collect();
        let entry_steps =
            (0..s.steps.len()).filter(|&i| !coded || s.steps[i] != idle).map(|i| i as u32).collect();
        let consumes = entries
            .iter()
            .map(|st| {
                st.write.is_some()
                    || st.check.is_some()
                    || st.issue.as_ref().is_some_and(|i| i.a == Operand::Forward || i.b == Operand::Forward)
            })
            .collect();
        let lat = raytri_rtl::accel::latency_table(cfg);
        let exits = [
            (Exit::Parallel, "parallel", "a in (-eps, eps)"),
            (Exit::U, "u", "u < 0 or u > 1"),
            (Exit::V, "v", "v < 0 or u + v > 1"),
            (Exit::T, "t", "t > eps false"),
            (Exit::Hit, "hit", "hit"),
        ]
        .into_iter()
        .map(|(e, name, what)| ExitSpec { name, what, latency: lat.of(e), hit: e == Exit::Hit })
        .collect();
        let mut fpu_busy = [0; 8];
        for (op, b) in fpu_busy.iter_mut().enumerate() {
            *b = cfg.fpu.busy(op as u8);
        }
        Design {
            name: cfg.label(),
            verilog: raytri_rtl::emit::accelerator_verilog_for(cfg),
            top: "ray_triangle_intersection".into(),
            exits,
            steps: entries.len(),
            consumes,
            coded,
            entry_steps,
            fpu_latency: cfg.fpu.latencies(),
            div_interval: cfg.fpu.div_interval(),
            fpu_busy,
            overlap: cfg.overlap_load,
            words: raytri_spec::latency::LOAD_CYCLES - 1,
            stream: None,
        }
    }

    /// The stream top `ray_triangle_stream` of configuration `cfg` (SPEC
    /// §3a): its emitted Verilog, and the serial core's exits, which its
    /// lanes' abstract cores take.
    pub fn stream_for_config(cfg: &raytri_spec::config::Config) -> Design {
        Design {
            verilog: raytri_rtl::emit::stream_verilog_for(cfg),
            top: "ray_triangle_stream".into(),
            stream: Some(StreamShape { words: cfg.stream.words, lanes: cfg.stream.lanes }),
            ..Design::for_config(cfg)
        }
    }

    /// One cover per exit the ports can tell apart: exits of one latency
    /// and outcome (the V and T checks of `fast` fall on one step) share
    /// one, named after them all (`c_exit_v_t`). Each: its name, what it
    /// covers, the first such exit.
    pub fn exit_covers(&self) -> Vec<(String, String, ExitSpec)> {
        let mut v: Vec<(String, String, ExitSpec)> = vec![];
        for e in &self.exits {
            match v.iter_mut().find(|(_, _, f)| f.latency == e.latency && f.hit == e.hit) {
                Some((name, what, _)) => {
                    name.push_str(&format!("_{}", e.name));
                    *what = format!("{what} or the {} exit ({})", e.name, e.what);
                }
                None => v.push((format!("c_exit_{}", e.name), format!("{} exit ({})", e.name, e.what), e.clone())),
            }
        }
        v
    }

    /// The BMC depth that reaches every cover: the forced reset, a load
    /// and the longest exit, and with the overlapped load a second
    /// transaction after it; with a margin, and at least 100 cycles.
    pub fn cover_depth(&self) -> u32 {
        if let Some(sh) = self.stream {
            return super::stream_props::cover_depth(sh);
        }
        let max_exit = self.exits.iter().map(|e| e.latency).max().unwrap_or(0);
        let one = 1 + self.words + 1 + max_exit;
        let all = if self.overlap { one + 1 + max_exit } else { one };
        (all + 10).max(100)
    }

    /// Whether the FPU has a busy rule (some op blocks the next start).
    pub fn has_busy_rule(&self) -> bool {
        self.fpu_busy.iter().any(|&b| b > 0)
    }
}


/// Every property and cover of `d`, in report order.
pub fn properties(d: &Design) -> Vec<Prop> {
    if let Some(sh) = d.stream {
        return super::stream_props::properties(d, sh);
    }
    let lat: Vec<String> = d.exits.iter().map(|e| format!("{} {}", e.name, e.latency)).collect();
    let mut v = vec![];
    let mut add = |name: &str, group, harness, cover, statement: String| {
        v.push(Prop { name: name.into(), group, harness, cover, statement })
    };
    use Group::*;
    add("p_done_pulse", Port, Harness::Port, false, "`done_o` is never high two cycles in a row".into());
    add("p_reset_outputs", Port, Harness::Port, false, "the cycle after `rst`, `done_o`, `collision_o` and `data_o` are 0".into());
    add(
        "p_done_after_load",
        Port,
        Harness::Port,
        false,
        if d.overlap {
            format!(
                "`done_o` rises only for a transaction loaded since the last reset: {} words and a start strobe while idle, \
                 or while the previous one computed (the overlapped load: it then starts in the cycle after that one's \
                 `done_o`); none runs twice, and a reset clears a pending one",
                d.words
            )
        } else {
            format!("`done_o` rises only after {} words and a start strobe since the last reset or `done_o`", d.words)
        },
    );
    add(
        "p_noise_ignored",
        Port,
        Harness::Noise,
        false,
        if d.overlap {
            "`data_av_i`/`data_i` where the overlapped load ignores them (after a pending strobe, in the cycle a pending \
             transaction starts; `data_i` in gaps and with the strobe) change nothing: two copies with different noise \
             give the same outputs"
                .into()
        } else {
            "`data_av_i`/`data_i` where SPEC §3 ignores them change nothing: two copies with different noise give the same outputs".into()
        },
    );
    if d.overlap {
        add(
            "p_overlap_isolated",
            Port,
            Harness::Overlap,
            false,
            "words and strobes presented while a transaction computes (the next one's) never disturb its result: two \
             copies fed the same transaction and different words while it computes give the same outputs up to its `done_o`"
                .into(),
        );
    }
    add(
        "p_exit_latency",
        Port,
        Harness::Port,
        false,
        format!(
            "`done_o` comes exactly at an exit latency after the start strobe ({}), a hit only at the hit's, never later",
            lat.join(", ")
        ),
    );
    add("p_result_hold", Port, Harness::Port, false, "`collision_o` and `data_o` change only with `done_o` or after `rst`".into());
    add("p_miss_inf", Port, Harness::Port, false, "on a miss (`done_o`, `collision_o` = 0), `data_o` is `0x7F800000`".into());
    add(
        "i_start_in_run",
        Inside,
        Harness::Port,
        false,
        "the sequencer starts the FPU only in `Run` or on the start strobe (`WaitStart` and `data_av_i`)".into(),
    );
    add("i_one_result_per_cycle", Inside, Harness::Port, false, "no two FPU results are due in the same cycle".into());
    add(
        "i_div_interval",
        Inside,
        Harness::Port,
        false,
        format!("divisions start at least {} cycles apart", d.div_interval),
    );
    if d.has_busy_rule() {
        add(
            "i_busy_rules",
            Inside,
            Harness::Port,
            false,
            format!(
                "no FPU operation starts in the busy cycles after one that blocks the FPU (busy cycles per op 0‥7: {:?})",
                d.fpu_busy
            ),
        );
    }
    add(
        "i_ready_on_consume",
        Inside,
        Harness::Port,
        false,
        "every step that consumes an FPU result (writes, tests or forwards it) finds `ready_o` high".into(),
    );
    add(
        "i_pc_word_range",
        Inside,
        Harness::Port,
        false,
        format!(
            "word counter in 0‥{} and 0 outside `Load`{}; `pc` in 1‥{} in `Run` and 0 elsewhere",
            d.words - 1,
            if d.overlap { ", `Run` and `Done` (where it counts the next transaction's words)" } else { "" },
            d.steps - 1
        ),
    );
    add(
        "u_fpu_latency",
        Fpu,
        Harness::Fpu,
        false,
        format!(
            "the real FPU's `ready_o` comes exactly L cycles after `start_i`, for every op (L = {:?} for op 0‥7), from any power-up state after `rst`, `rst` at any time",
            d.fpu_latency
        ),
    );
    add("u_fpu_reset", Fpu, Harness::Fpu, false, "the cycle after `rst`, the FPU's `ready_o`, `result_o`, `flags_o` are 0".into());
    add(
        "u_fpu_hold",
        Fpu,
        Harness::Fpu,
        false,
        "the real FPU's `result_o`/`flags_o` change only with `ready_o` or after `rst` (as the abstract model's)".into(),
    );
    for (name, what, e) in d.exit_covers() {
        add(
            &name,
            Cover,
            Harness::Port,
            true,
            format!("the {what}: `done_o` {} cycles after the strobe, `collision_o` = {}", e.latency, e.hit as u8),
        );
    }
    for s in ["Load", "WaitStart", "Run", "Done"] {
        add(&format!("c_reset_in_{}", s.to_lowercase()), Cover, Harness::Port, true, format!("`rst` while the sequencer is in `{s}`"));
    }
    add("c_power_up_run", Cover, Harness::Port, true, "power-up in `Run` (the design's registers start from any value)".into());
    if d.overlap {
        add(
            "c_overlap_pending_done",
            Cover,
            Harness::Port,
            true,
            "a transaction whose words and strobe came while the previous one computed finishes".into(),
        );
        add(
            "c_overlap_straddle",
            Cover,
            Harness::Port,
            true,
            "a transaction whose words straddle the previous one's `done_o` finishes".into(),
        );
        add("c_overlap_reset_pending", Cover, Harness::Port, true, "`rst` while a strobe is pending".into());
        add(
            "c_overlap_isolated_done",
            Cover,
            Harness::Overlap,
            true,
            "the two copies get different words while computing and finish the transaction".into(),
        );
    }
    add("c_noise_done", Cover, Harness::Noise, true, "the two copies get different noise while computing and finish a transaction".into());
    add("c_fpu_div_ready", Cover, Harness::Fpu, true, "a division's result comes out of the real FPU".into());
    add("c_fpu_back_to_back", Cover, Harness::Fpu, true, "the real FPU gives results in two consecutive cycles".into());
    add("c_fpu_reset_in_div", Cover, Harness::Fpu, true, "`rst` while a division is in flight".into());
    v
}

/// A helper assertion: a fact about the design's own state that the
/// harness states beside a property and that is proved together with it (in
/// the same model, one more bad-state output), so that PDR need not find it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Helper {
    /// The label in `formal_harness.sv`.
    pub name: &'static str,
    pub statement: &'static str,
}

/// `h_lockstep`: in `Run`, the monitor's cycles since the start strobe are
/// the schedule's step of `pc` (less the hold counter of a coded ROM).
pub const LOCKSTEP: Helper = Helper {
    name: "h_lockstep",
    statement: "in `Run` a transaction is under way (the monitor's `m_busy`), `done_o` is low and the cycles since \
                its start strobe are the schedule's step of the entry `pc` holds, less the ROM's hold counter; in `Done` \
                `done_o` is high and the transaction under way; elsewhere `done_o` is low (and without the overlapped \
                load no transaction is under way and the monitor counts the design's words)",
};

/// `h_copies`: the two copies of a two-copy harness run in step.
pub const COPIES: Helper = Helper {
    name: "h_copies",
    statement: "the two copies' sequencer state and `pc` and their FPU models' outputs are equal (in `formal_noise` \
                their word counters too; in `formal_overlap` until the compared transaction ends)",
};

/// The properties whose models hold [`LOCKSTEP`] too: the ones whose proof
/// needs the monitor's cycle counter and the sequencer in step (PDR alone
/// took minutes on the long schedules of `small` and `thesis`).
const LOCKSTEP_USERS: [&str; 1] = ["p_exit_latency"];

/// The helpers proved together with property `p` of design `d`.
pub fn helpers(d: &Design, p: &Prop) -> Vec<Helper> {
    if d.stream.is_some() || p.cover {
        return vec![];
    }
    match p.harness {
        Harness::Port if LOCKSTEP_USERS.contains(&p.name.as_str()) => vec![LOCKSTEP],
        Harness::Noise | Harness::Overlap => vec![COPIES],
        _ => vec![],
    }
}
