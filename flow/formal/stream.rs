//! The stream top's proofs (SPEC §3a, `raytri formal --port stream`): the
//! design `ray_triangle_stream` with every lane's compute core cut and an
//! abstract core in its place, a harness top `formal_stream` that plays a
//! host with a reference counter of requests, and the properties, covers
//! and planted bugs of the port.
//!
//! **The cut** ([`cut`], file `rts_cut.v`): the emitted Verilog less each
//! lane's core module `ray_triangle_stream__lanes__N__core` (and its
//! submodules: the FPU, the sequencer), and in its place a module of the
//! same name and ports: an abstract core of SPEC §3's protocol. It takes 15
//! words with `data_av_i` while loading, starts on the next `data_av_i` (the
//! strobe), ignores `data_av_i` while computing and in its `done_o` cycle,
//! raises `done_o` for one cycle exactly an exit latency of the
//! configuration's schedule after the strobe (the exit chosen by 3 free bits
//! of the request's first word; `collision_o` = 1 only for the hit), holds
//! `collision_o`/`data_o` until its next result, and `rst` clears it all
//! (outputs 0 from the next cycle) — what the serial core's own proofs
//! (`p_done_after_load`, `p_exit_latency`, `p_result_hold`,
//! `p_reset_outputs`, `p_done_pulse`) establish of it. Its `data_o` is made
//! of the request: bit 0 `ok` (its 15 words came in order, word i carrying
//! index i, all with the first word's tag and epoch), bit 1 the hit, then
//! the tag and the epoch.
//!
//! **The host** (`formal_stream`): `s_axis_tvalid`, `m_axis_tready` and the
//! data bits above the stamped fields are free in every cycle; each word
//! of a beat carries its index in the request (bits 3:0), the request's
//! sequence number mod 2^TB (the tag: the harness counts requests whose
//! last beat moved, `acc`) and the count of resets mod 4 (the epoch). The
//! harness counts results that moved (`dlv`), keeps the tags of the last
//! `lanes` of them, and the cycles the oldest request waits for its result
//! to be offered (`age`).
use super::catalogue::{Design, Group, Harness, Prop, StreamShape};
use super::harness::{fill, fill_some};
use super::mutants::{edit_module, Mutant};
use anyhow::{anyhow, bail, Result};

/// The cut stream top's file (`rtl/rts_cut.v`): the design with every
/// lane's core abstracted; its module names are the emitted ones.
pub const CUT: &str = "rts_cut";

/// Bits of the request tag: requests in flight (one per lane, and one
/// arriving) must have distinct tags.
fn tag_bits(sh: StreamShape) -> u32 {
    u32::BITS - (sh.lanes + 1).leading_zeros()
}

/// The bound of `s_none_lost`: the cycles a request waits for its result
/// to be offered, from the edge that takes its last beat (or moves the
/// result before it), not counting those in which a core computes: W words
/// to the core, the strobe, the core's `done_o` cycle (the lane holds the
/// result at that edge): W + 2, SPEC §3a's latency L + W + 2 less the core's
/// L.
fn lost_bound(sh: StreamShape) -> u32 {
    sh.words + 2
}

/// Bits enough for `n`.
fn bits_for(n: u32) -> u32 {
    (u32::BITS - n.leading_zeros()).max(1)
}

/// The BMC depth that reaches every cover: the forced reset and a request
/// more than there are lanes (the abstract core finishes as soon as it
/// may), with a margin; at least 60.
pub(super) fn cover_depth(sh: StreamShape) -> u32 {
    let one = 15 + sh.words + 4;
    (1 + (sh.lanes + 1) * one + 10).max(60)
}

/// The stream top's properties and covers (harness `formal_stream`).
pub(super) fn properties(_d: &Design, sh: StreamShape) -> Vec<Prop> {
    let mut v = vec![];
    let mut add = |name: &str, group, cover, statement: String| {
        v.push(Prop { name: name.into(), group, harness: Harness::Stream, cover, statement })
    };
    use Group::*;
    add("s_no_spurious", Port, false, "`m_axis_tvalid` only while a request whose last beat moved has not had its result moved: no result without a request".into());
    add(
        "s_none_lost",
        Port,
        false,
        format!(
            "none lost: the oldest request's result is offered within {} cycles in which no core computes, from the edge its last beat \
             moved or the result before it moved (SPEC §3a's latency L + W + 2 less the core's L; W = {})",
            lost_bound(sh),
            sh.words
        ),
    );
    add(
        "s_none_twice",
        Port,
        false,
        format!("none twice: a result that moves carries none of the tags of the {} result(s) moved before it since the reset", sh.lanes),
    );
    add(
        "s_order",
        Port,
        false,
        "request order: the k-th result that moves since the reset carries the k-th request's tag (and its `collision_o` is that request's exit)".into(),
    );
    add("s_hold", Port, false, "`m_axis_tvalid` and `m_axis_tdata` hold while `m_axis_tready` is low (AXI4-Stream), until a cycle with `rst` (which drops the result)".into());
    add(
        "s_no_drop",
        Port,
        false,
        format!(
            "no beat without room: none moves while all {} lane(s) hold a request, and each result's core got its request's 15 words in order (none dropped or doubled)",
            sh.lanes
        ),
    );
    add(
        "s_reset",
        Port,
        false,
        "reset clears all: in a cycle with `rst` no handshake is offered (`s_axis_tready` = `m_axis_tvalid` = 0), from the edge that samples it \
         `m_axis_tvalid` = 0, and no result offered after a reset is of a request from before it"
            .into(),
    );
    add("c_stream_hit", Cover, true, "a hit's result moves".into());
    add("c_stream_stall", Cover, true, "a result moves after a cycle stalled by `m_axis_tready` low".into());
    add("c_stream_second", Cover, true, "two results move since the reset, in order".into());
    add("c_stream_full", Cover, true, format!("every lane holds a request ({})", sh.lanes));
    add("c_stream_reset_in_flight", Cover, true, "`rst` while a request is in flight".into());
    v
}

/// Module blocks of the emitted Verilog: (name, text from `module` to the
/// line after its `endmodule // name`).
fn modules(v: &str) -> Result<Vec<(&str, &str)>> {
    let mut out = vec![];
    let mut at = 0;
    while let Some(i) = v[at..].find("\nmodule ").map(|i| at + i + 1) {
        let name_end = i + v[i..].find('(').ok_or_else(|| anyhow!("a module without ports"))?;
        let name = &v[i + 7..name_end];
        let tag = format!("endmodule // {name}\n");
        let end = i + v[i..].find(&tag).ok_or_else(|| anyhow!("module {name} not closed"))? + tag.len();
        out.push((name, &v[i..end]));
        at = end - 1;
    }
    Ok(out)
}

/// The design of `d` with each lane's core replaced by the abstract core
/// (see the module's header); the other modules are the emitted text.
pub(super) fn cut(d: &Design, sh: StreamShape) -> Result<String> {
    // Each lane's core gets a free `free_i` (it finishes in a cycle where
    // it is high) and shows `run_o` (it computes): ports threaded through
    // the lanes and the top as `core_free_i[N-1:0]`, `core_run_o[N-1:0]`.
    let mut t = d.clone();
    let top = d.top.clone();
    let n = sh.lanes;
    edit_module(
        &mut t,
        &top,
        "m_axis_tdata);\n",
        &format!("m_axis_tdata,core_free_i,core_run_o);\n    input wire [{m}:0] core_free_i;\n    output wire [{m}:0] core_run_o;\n", m = n - 1),
    )?;
    for l in 0..n {
        edit_module(
            &mut t,
            &top,
            &format!("    {top}__lanes__{l} lanes${l}(\n"),
            &format!("    {top}__lanes__{l} lanes${l}(\n        .core_free_i(core_free_i[{l}]), .core_run_o(core_run_o[{l}]),\n"),
        )?;
        let lane = format!("{top}__lanes__{l}");
        edit_module(&mut t, &lane, "retire_i);\n", "retire_i,core_free_i,core_run_o);\n    input wire core_free_i;\n    output wire core_run_o;\n")?;
        edit_module(
            &mut t,
            &lane,
            &format!("    {lane}__core core(\n"),
            &format!("    {lane}__core core(\n        .free_i(core_free_i), .run_o(core_run_o),\n"),
        )?;
    }
    let mods = modules(&t.verilog)?;
    let mut out = format!(
        "// {CUT}: {} with each lane's core `{}__lanes__N__core` replaced by an abstract core\n\
         // of SPEC section 3's protocol (generated by raytri formal; the other modules are the emitted text).\n",
        d.top, d.top
    );
    let mut cut = 0;
    for (name, text) in &mods {
        let core = name.strip_prefix(&format!("{}__lanes__", d.top)).and_then(|r| r.split_once("__core")).is_some();
        if !core {
            out.push_str(text);
            out.push('\n');
        } else if name.ends_with("__core") {
            if !text.starts_with(&format!("module {name}(clk,rst,data_av_i,data_i,done_o,collision_o,data_o);")) {
                bail!("module {name}: its ports are not SPEC §3's");
            }
            cut += 1;
        }
    }
    if cut != sh.lanes {
        bail!("{} lane cores in the Verilog, the configuration has {} lanes", cut, sh.lanes);
    }
    for l in 0..sh.lanes {
        out.push_str(&abstract_core(d, sh, &format!("{}__lanes__{l}__core", d.top)));
    }
    Ok(out)
}

/// Fields a word of a request carries (bits from 0): its index (4), the tag
/// (TB), the epoch (2); bit SEL of the first word (free) makes it a hit.
fn field_vars(d: &Design, sh: StreamShape) -> Vec<(&'static str, String)> {
    let tb = tag_bits(sh);
    vec![
        ("TB", tb.to_string()),
        ("EP", (4 + tb).to_string()),
        ("SEL", (6 + tb).to_string()),
        ("FB", (6 + tb).to_string()),
        ("LANES", sh.lanes.to_string()),
        ("LM", (sh.lanes - 1).to_string()),
        ("W", sh.words.to_string()),
        ("TD", (32 * sh.words).to_string()),
        ("LAST_AT", (15 - sh.words).to_string()),
        ("BOUND", lost_bound(sh).to_string()),
        ("AB", bits_for(lost_bound(sh) + 1).to_string()),
        ("TOP", d.top.clone()),
        ("DESIGN", d.name.clone()),
    ]
}

fn abstract_core(d: &Design, sh: StreamShape, name: &str) -> String {
    let mut vars = field_vars(d, sh);
    vars.push(("NAME", name.to_string()));
    fill(CORE, &vars)
}

const CORE: &str = r#"
// ${NAME}: the abstract core (raytri formal). SPEC section 3's protocol: 15 words
// with data_av_i, then the start strobe; done_o for one cycle, any number of cycles
// after the strobe (it finishes at the edge after a cycle with free_i high: every
// exit's latency, and every order of the lanes' finishing, is one of them);
// collision_o = word 0's bit ${SEL}; data_av_i ignored while computing and in the
// done_o cycle; results held until the next; rst clears it all. data_o = {epoch,
// tag, hit, ok}: ok = word i carried index i, and every word word 0's tag and epoch.
module ${NAME}(clk,rst,data_av_i,data_i,done_o,collision_o,data_o,free_i,run_o);
    input wire clk;
    input wire rst;
    input wire data_av_i;
    input wire [31:0] data_i;
    output reg done_o;
    output reg collision_o;
    output reg [31:0] data_o;
    input wire free_i;    // the harness's free choice: finish now
    output wire run_o;    // computing (the harness's none_lost counts the other cycles)
    reg [3:0] cnt;        // words loaded (15: waiting for the strobe)
    reg run;
    reg hit;              // from word 0
    reg [${TB}-1:0] tag;
    reg [1:0] ep;
    reg ok;
    assign run_o = run;
    always @(posedge clk) begin
        done_o <= 1'b0;
        if (rst) begin
            cnt <= 4'd0;
            run <= 1'b0;
            collision_o <= 1'b0;
            data_o <= 32'h0;
        end else if (run) begin
            if (free_i) begin
                run <= 1'b0;
                done_o <= 1'b1;
                collision_o <= hit;
                data_o <= {{(32-4-${TB}){1'b0}}, ep, tag, hit, ok};
            end
        end else if (done_o) begin
            // data_av_i is ignored in the done_o cycle
        end else if (data_av_i) begin
            if (cnt == 4'd15) begin
                run <= 1'b1;
                cnt <= 4'd0;
            end else begin
                if (cnt == 4'd0) begin
                    tag <= data_i[4 +: ${TB}];
                    ep <= data_i[${EP} +: 2];
                    hit <= data_i[${SEL}];
                    ok <= (data_i[3:0] == 4'd0);
                end else
                    ok <= ok && (data_i[3:0] == cnt) && (data_i[4 +: ${TB}] == tag) && (data_i[${EP} +: 2] == ep);
                cnt <= cnt + 4'd1;
            end
        end
    end
endmodule // ${NAME}
"#;

/// The harness file of the stream top: `formal_stream`.
pub(super) fn harness_sv(d: &Design, sh: StreamShape) -> Result<String> {
    let tb = tag_bits(sh);
    let stamp: String = (0..sh.words)
        .map(|j| {
            format!(
                "    assign s_data[{lo} +: 32] = {{s_free[{lo} + ${{FB}} +: 32 - ${{FB}}], epoch, acc, 4'd{j} + wsent}};\n",
                lo = 32 * j
            )
        })
        .collect();
    let seen: String = (0..sh.lanes)
        .map(|i| format!("(h_valid[{i}] && (h_tag[{} +: {tb}] == r_tag))", i * tb))
        .collect::<Vec<_>>()
        .join(" || ");
    let mut vars = field_vars(d, sh);
    vars.push(("COVER_MACRO", super::harness::COVER_MACRO.to_string()));
    vars.push(("STAMP", stamp));
    vars.push(("SEEN", seen));
    let once = fill_some(HARNESS, &vars);
    Ok(fill(&once, &vars))
}

const HARNESS: &str = r#"// Formal harness of ray_triangle_stream, design `${DESIGN}` (generated by
// `raytri formal --port stream`): ${LANES} lane(s), ${W} word(s) a beat; each lane's
// core is the abstract core of rts_cut.v. Properties s_* (SPEC section 3a), covers
// c_*; with RAYTRI_COVER_AS_BAD a cover is the assertion of its negation.
${COVER_MACRO}
// The host: s_tvalid, m_tready and the data bits above the stamped fields are
// free; word j of a beat carries {free, epoch, tag = acc, index = wsent + j}.
module formal_stream(
    input wire clk,
    input wire rst,
    input wire s_tvalid,
    input wire [${TD}-1:0] s_free,
    input wire m_tready,
    input wire [${LM}:0] core_free     // lane l's core finishes after a cycle with core_free[l] high
);
    reg init = 1'b1;             // the first cycle: rst is forced
    wire rst_eff = rst || init;
    always @(posedge clk) init <= 1'b0;

    reg [3:0] wsent = 4'd0;        // words of the current request that moved
    reg [${TB}-1:0] acc = 0;       // requests whose last beat moved, mod 2^${TB}
    reg [${TB}-1:0] dlv = 0;       // results that moved, mod 2^${TB}
    reg [1:0] epoch = 2'd0;        // resets, mod 4
    reg [${AB}-1:0] age = 0;       // cycles the oldest request waits for its result to be offered, no core computing
    reg [${LANES}-1:0] h_valid = 0;          // the tags of the last ${LANES} results moved
    reg [${LANES}*${TB}-1:0] h_tag = 0;
    reg past_rst = 1'b1, past_stall = 1'b0;
    reg [63:0] past_tdata = 64'h0;

    wire [${TD}-1:0] s_data;
${STAMP}    wire [31:0] first_word = s_data[31:0];
    wire s_tready, m_tvalid;
    wire [63:0] m_tdata;
    wire [${LM}:0] core_run;
    ${TOP} dut(
        .clk(clk), .rst(rst_eff),
        .s_axis_tvalid(s_tvalid), .s_axis_tready(s_tready), .s_axis_tdata(s_data),
        .m_axis_tvalid(m_tvalid), .m_axis_tready(m_tready), .m_axis_tdata(m_tdata),
        .core_free_i(core_free), .core_run_o(core_run)
    );
    wire take = s_tvalid && s_tready;
    wire retire = m_tvalid && m_tready;
    wire last_beat = take && (wsent == 4'd${LAST_AT});
    wire [${TB}-1:0] outstanding = acc - dlv;
    wire r_ok = m_tdata[0];
    wire r_hit = m_tdata[1];
    wire [${TB}-1:0] r_tag = m_tdata[2 +: ${TB}];
    wire [1:0] r_epoch = m_tdata[2 + ${TB} +: 2];
    wire seen_before = ${SEEN};

    always @(posedge clk) begin
        past_rst <= rst_eff;
        past_stall <= m_tvalid && !m_tready;
        past_tdata <= m_tdata;
        if (take)
            wsent <= last_beat ? 4'd0 : wsent + 4'd${W};
        if (last_beat)
            acc <= acc + 1'b1;
        if (retire) begin
            dlv <= dlv + 1'b1;
            h_valid <= {h_valid, 1'b1};
            h_tag <= {h_tag, r_tag};
        end
        if (retire || (outstanding == 0))
            age <= 0;
        else if (!m_tvalid && !(|core_run) && (age != {${AB}{1'b1}}))
            age <= age + 1'b1;
        if (rst_eff) begin
            wsent <= 4'd0;
            acc <= 0;
            dlv <= 0;
            h_valid <= 0;
            age <= 0;
            epoch <= epoch + 2'd1;
        end
    end

    always @* begin
        if (!init) begin
            // no result without a request
            s_no_spurious: assert (!m_tvalid || (outstanding != 0));
            // none lost: the oldest request's result offered within ${BOUND} cycles in which no core computes
            s_none_lost: assert (age <= ${AB}'d${BOUND});
            // none twice: a result that moves is none of the last ${LANES} moved
            s_none_twice: assert (!retire || !seen_before);
            // request order: the k-th result carries the k-th request's tag
            s_order: assert (!retire || ((r_tag == dlv) && (m_tdata[32] == r_hit)));
            // AXI4-Stream: tvalid and tdata hold while tready is low (rst drops a result: SPEC section 3a)
            s_hold: assert (!(past_stall && !past_rst && !rst) || (m_tvalid && (m_tdata == past_tdata)));
            // no beat moves without room, and every beat reaches its core in order
            s_no_drop: assert (!(take && (outstanding >= ${LANES})) && (!m_tvalid || r_ok));
            // reset clears all
            s_reset: assert ((!rst || (!s_tready && !m_tvalid)) && (!past_rst || !m_tvalid) && (!m_tvalid || (r_epoch == epoch)));
        end
        `RAYTRI_COVER(c_stream_hit, !init && retire && m_tdata[32])
        `RAYTRI_COVER(c_stream_stall, !init && retire && past_stall && !past_rst)
        `RAYTRI_COVER(c_stream_second, !init && retire && (dlv == 1))
        `RAYTRI_COVER(c_stream_full, !init && !rst && (outstanding == ${LANES}))
        `RAYTRI_COVER(c_stream_reset_in_flight, !init && rst && (outstanding != 0))
    end
endmodule
"#;

/// Replaces the one `from` in lane 0's module.
fn lane0(d: &mut Design, from: &str, to: &str) -> Result<()> {
    let m = format!("{}__lanes__0", d.top);
    edit_module(d, &m, from, to)
}

fn stream_top(d: &mut Design, from: &str, to: &str) -> Result<()> {
    let m = d.top.clone();
    edit_module(d, &m, from, to)
}

/// The stream top's planted bugs, one or more per property, each an edit of
/// the emitted Verilog (lane 0 or the top). `testbench/formal_stream.rs`
/// plants them in the default with two lanes (the order bug needs two).
pub(super) fn mutants() -> Vec<Mutant> {
    vec![
        Mutant {
            prop: "s_no_spurious",
            what: "the port offers lane 0's result while the lane waits for a request's last beat",
            edit: |d| stream_top(d, "m_axis_tvalid = lanes$0$have_o;", "m_axis_tvalid = lanes$0$have_o | lanes$0$last_o;"),
        },
        Mutant {
            prop: "s_none_lost",
            what: "lane 0 drops a hit's result: its core's done_o frees the lane without holding it",
            edit: |d| lane0(d, "busy$d = 1'b0;\n            have$d = 1'b1;", "busy$d = 1'b0;\n            have$d = ~core$collision_o;"),
        },
        Mutant {
            prop: "s_none_twice",
            what: "lane 0 keeps its result after it moved (retire_i does not clear it)",
            edit: |d| lane0(d, "        if (retire_i) begin\n            have$d = 1'b0;\n        end\n", ""),
        },
        Mutant {
            prop: "s_order",
            what: "rst sets the result pointer to the last lane, not lane 0: lane 1's result leaves before lane 0's",
            edit: |d| stream_top(d, "fill$d = 32'h0;\n            next$d = 32'h0;", "fill$d = 32'h0;\n            next$d = last_lane;"),
        },
        Mutant {
            prop: "s_hold",
            what: "m_axis_tdata's bit 0 follows s_axis_tvalid while the result waits",
            edit: |d| stream_top(d, "m_axis_tdata = ((data)", "m_axis_tdata = {63'h0, s_axis_tvalid} ^ ((data)"),
        },
        Mutant {
            prop: "s_no_drop",
            what: "lane 0 takes beats while it holds a result that has not moved",
            edit: |d| lane0(d, "ready_o = ~busy$q & ~have$q & ", "ready_o = ~busy$q & "),
        },
        Mutant {
            prop: "s_no_drop",
            what: "lane 0 drops the beat it takes after 3 words (its buffer keeps the word before)",
            edit: |d| lane0(d, "wbuf$0$d = beat_i[", "wbuf$0$d = (got$q == 32'h3) ? wbuf$0$q : beat_i["),
        },
        Mutant {
            prop: "s_reset",
            what: "rst does not clear lane 0's held result",
            edit: |d| lane0(d, "busy$d = 1'b0;\n            have$d = 1'b0;", "busy$d = 1'b0;"),
        },
    ]
}
