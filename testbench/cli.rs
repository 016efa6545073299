//! The command line of SPEC §5, end to end: `raytri verilog --out DIR`,
//! `raytri sim --vectors FILE` on every simulator (the gate-level netlist
//! included) against `raytri golden`,
//! malformed input, and `raytri sim` on its built-in case.
mod common;

use common::present;
use rand::{rngs::StdRng, SeedableRng};
use raytri_sim::dut::Backend;
use raytri_sim::rti_cases;
use std::path::PathBuf;

use common::raytri;

fn tmp(name: &str) -> PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli").join(name);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn verilog_writes_both_self_contained_files() {
    let dir = tmp("verilog");
    let o = raytri().args(["verilog", "--out"]).arg(&dir).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for (file, top) in [("ray_triangle_intersection.v", "ray_triangle_intersection"), ("fpu.v", "fpu")] {
        let text = std::fs::read_to_string(dir.join(file)).unwrap();
        assert!(text.starts_with(&format!("// {top} - ")), "{file} starts with its header comment");
        assert!(text.contains(&format!("\nmodule {top}(")), "{file} defines module {top}");
        assert!(!text.contains("top$"), "{file} has no top$ module names");
    }
}

/// A vector file with comments, blank lines, CRLF and upper-case hex.
fn vector_file(cases: &[raytri_spec::Request]) -> String {
    let mut s = String::from("# raytri cli test\n\n");
    for (i, c) in cases.iter().enumerate() {
        let words: Vec<String> = c.iter().map(|w| format!("{w:08X}")).collect();
        let eol = if i % 3 == 0 { "\r\n" } else { "\n" };
        s.push_str(&format!("{}  # case {i}{eol}", words.join(" ")));
        if i % 7 == 0 {
            s.push_str("   \n# a comment line\n");
        }
    }
    s
}

#[test]
fn sim_prints_what_golden_prints_on_every_simulator() {
    let mut rng = StdRng::seed_from_u64(21);
    let cases = rti_cases::random_mix(&mut rng, 60);
    let dir = tmp("sim");
    let file = dir.join("cases.txt");
    std::fs::write(&file, vector_file(&cases)).unwrap();
    let golden = raytri().args(["golden", "--vectors"]).arg(&file).output().unwrap();
    assert!(golden.status.success(), "{}", String::from_utf8_lossy(&golden.stderr));
    let want = String::from_utf8(golden.stdout).unwrap();
    assert_eq!(want.lines().count(), cases.len());
    for line in want.lines() {
        let f: Vec<&str> = line.split(' ').collect();
        assert!(
            f.len() == 3 && (f[0] == "0" || f[0] == "1") && f[1].len() == 8 && f[2].parse::<u32>().is_ok(),
            "SPEC §5 output line: {line:?}"
        );
    }
    // The gate-level netlist runs a few cases of its own (a gate-level
    // simulation is slow): `sim_on_the_netlist_prints_what_golden_prints`.
    for b in Backend::SIMULATORS.into_iter().filter(|&b| b != Backend::Netlist) {
        let name = b.name();
        if !present(b) {
            continue;
        }
        let o = raytri().args(["sim", "--simulator", name, "--vectors"]).arg(&file).output().unwrap();
        assert!(o.status.success(), "sim --simulator {name}: {}", String::from_utf8_lossy(&o.stderr));
        assert_eq!(String::from_utf8(o.stdout).unwrap(), want, "raytri sim --simulator {name} vs raytri golden");
        println!("cli: raytri sim --simulator {name}: {} cases, output identical to raytri golden", cases.len());
    }
}

/// `raytri sim --simulator netlist --config fast`: the synthesized netlist
/// of `fast` (Yosys `asic.ys` on synth/cells.lib, under Icarus) prints what
/// `raytri golden --config fast` prints (the golden model, `fast`'s cycle
/// model), on a few cases.
#[test]
fn sim_on_the_netlist_prints_what_golden_prints() {
    if !present(Backend::Netlist) {
        return;
    }
    let cases = rti_cases::random_mix(&mut StdRng::seed_from_u64(26), 6);
    let file = tmp("netlist").join("cases.txt");
    std::fs::write(&file, vector_file(&cases)).unwrap();
    let run = |args: &[&str]| {
        let o = raytri().args(args).args(["--config", "fast", "--vectors"]).arg(&file).output().unwrap();
        assert!(o.status.success(), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
        (String::from_utf8(o.stdout).unwrap(), String::from_utf8(o.stderr).unwrap())
    };
    let want = run(&["golden"]).0;
    assert_eq!(want.lines().count(), cases.len());
    let (got, said) = run(&["sim", "--simulator", "netlist"]);
    assert_eq!(got, want, "raytri sim --simulator netlist --config fast vs raytri golden --config fast");
    // `fast` has the overlapped load: the netlist ran that protocol.
    assert!(said.contains("has the overlapped load"), "{said}");
    println!("cli: raytri sim --simulator netlist --config fast: {} cases, output identical to raytri golden", cases.len());
}

#[test]
fn sim_rejects_a_malformed_line_and_prints_nothing() {
    let mut rng = StdRng::seed_from_u64(22);
    let cases = rti_cases::random_mix(&mut rng, 3);
    let mut text = vector_file(&cases);
    let bad_line = text.lines().count() + 1;
    text.push_str("3f800000 3f800000 xyz\n");
    let file = tmp("bad").join("bad.txt");
    std::fs::write(&file, text).unwrap();
    for cmd in ["sim", "golden"] {
        let o = raytri().args([cmd, "--vectors"]).arg(&file).output().unwrap();
        assert!(!o.status.success(), "{cmd} accepted a malformed file");
        assert!(o.stdout.is_empty(), "{cmd} printed lines before failing");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(&format!("line {bad_line}")), "{cmd}: {err}");
    }
}

#[test]
fn sim_without_vectors_runs_the_built_in_case() {
    let dir = tmp("default");
    let vcd = dir.join("default.vcd");
    let o = raytri().args(["sim", "--vcd"]).arg(&vcd).output().unwrap();
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{out}{}", String::from_utf8_lossy(&o.stderr));
    let hit = raytri_rtl::accel::latency(&raytri_spec::config::DEFAULT, raytri_golden::model::Exit::Hit);
    assert!(
        out.contains("collision_o = 1") && out.contains(&format!("latency {hit} cycles")) && out.contains("agree"),
        "{out}"
    );
    for f in ["default.vcd", "default.svg", "default-load.svg", "default-done.svg"] {
        assert!(std::fs::metadata(dir.join(f)).map_or(false, |m| m.len() > 1000), "{f} written");
    }
}

/// `raytri sim` writes a GTKWave save file beside every VCD, on every
/// simulator, with and without vectors: the dump file named relative to
/// it, and every signal it lists — the ports, the FSM state, the word
/// counter and `pc`, the FPU's handshake — a variable of that VCD.
#[test]
fn sim_writes_a_gtkwave_save_file_beside_every_vcd() {
    let dir = tmp("gtkw");
    let vectors = dir.join("one.txt");
    let case: Vec<String> = rti_cases::random_mix(&mut StdRng::seed_from_u64(4), 1)[0].iter().map(|w| format!("{w:08x}")).collect();
    std::fs::write(&vectors, case.join(" ") + "\n").unwrap();
    let mut checked = 0;
    for b in [Backend::Native, Backend::Icarus, Backend::Verilator] {
        if !present(b) {
            continue;
        }
        let name = b.name();
        for with_vectors in [false, true] {
            let vcd = dir.join(format!("{name}-{with_vectors}.vcd"));
            let mut cmd = raytri();
            cmd.args(["sim", "--simulator", name, "--vcd"]).arg(&vcd);
            if with_vectors {
                cmd.arg("--vectors").arg(&vectors);
            }
            let o = cmd.output().unwrap();
            assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
            let save = std::fs::read_to_string(vcd.with_extension("gtkw")).expect("a .gtkw beside the VCD");
            let vcd_text = std::fs::read_to_string(&vcd).unwrap();
            let header = &vcd_text[..vcd_text.find("$enddefinitions").expect("VCD header")];
            let file = vcd.file_name().unwrap().to_str().unwrap();
            assert!(save.contains(&format!("[dumpfile] \"{file}\"\n")), "{name}: relative dumpfile:\n{save}");
            assert!(!save.contains('/'), "{name}: no path in the save file:\n{save}");
            let signals: Vec<&str> = save.lines().filter(|l| !l.starts_with(['@', '[', '-'])).collect();
            for s in &signals {
                let leaf = s.rsplit('.').next().unwrap();
                let leaf = leaf.split('[').next().unwrap();
                assert!(header.contains(&format!(" {leaf} ")), "{name}: {s} is not a variable of {}", vcd.display());
            }
            for heading in ["-Ports", "-FSM", "-FPU handshake"] {
                assert!(save.contains(heading), "{name}: {heading}");
            }
            for want in ["data_av_i", "data_i", "done_o", "collision_o", "data_o", "state", "pc_o", "start_i", "op_i", "ready_o", "result_o"] {
                assert!(
                    signals.iter().any(|s| s.split('[').next().unwrap().rsplit(['.', '$']).any(|p| p == want)),
                    "{name}: no {want} in the save file"
                );
            }
            checked += 1;
        }
    }
    println!("{checked} GTKWave save files checked");
    assert!(checked >= 2, "the native simulator at least");
}

#[test]
fn config_flag_selects_a_preset_on_every_command() {
    use raytri_spec::config::PRESETS;
    use raytri_golden::model::Exit;
    // An unknown name is a clear error listing the presets, on every command.
    let dir = tmp("config");
    let file = dir.join("cases.txt");
    let mut rng = StdRng::seed_from_u64(23);
    let cases = rti_cases::random_mix(&mut rng, 20);
    std::fs::write(&file, vector_file(&cases)).unwrap();
    let d = dir.to_str().unwrap();
    let f = file.to_str().unwrap();
    for cmd in [
        vec!["verilog", "--out", d],
        vec!["sim"],
        vec!["soak"],
        vec!["synth", "--out", d],
        vec!["info"],
        vec!["throughput", "--fmax-mhz", "10"],
        vec!["render", "--engine", "native"],
        vec!["golden", "--vectors", f],
    ] {
        let o = raytri().args(&cmd).args(["--config", "huge"]).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "raytri {cmd:?} --config huge succeeded");
        assert!(err.contains("unknown configuration `huge`; the presets are: default, small, fast, thesis, lanes"), "{cmd:?}: {err}");
    }
    // `raytri info --config NAME` prints the preset's parameters and its
    // latency per exit (the schedule's).
    for cfg in PRESETS {
        let o = raytri().args(["info", "--config", &cfg.name]).output().unwrap();
        let out = String::from_utf8_lossy(&o.stdout);
        assert!(o.status.success(), "info --config {}: {}", cfg.name, String::from_utf8_lossy(&o.stderr));
        assert!(out.contains(&format!("configuration `{}`", cfg.name)), "{out}");
        assert!(out.contains(&format!("FPU pipeline depth       {}", cfg.fpu.depth)), "{out}");
        let hit = out.lines().find(|l| l.trim_start().starts_with("hit ")).unwrap_or_else(|| panic!("{out}"));
        assert!(hit.contains(&format!(" {} cycles", raytri_rtl::accel::latency(&cfg, Exit::Hit))), "{}: {hit}", cfg.name);
        // A sequential schedule's latencies are also counted by the golden
        // cycle model, and info says that the two agree.
        let sequential = cfg.scheduling == raytri_spec::config::Scheduling::Sequential;
        assert_eq!(hit.ends_with("(the cycle model's count agrees)"), sequential, "{}: {hit}", cfg.name);
    }
    // The thesis' preset: its own Verilog, and `sim` answers what `golden`
    // answers with the thesis' cycle model (other latencies than default's).
    let o = raytri().args(["verilog", "--config", "thesis", "--out", d]).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v = std::fs::read_to_string(dir.join("ray_triangle_intersection.v")).unwrap();
    assert!(v.contains("// Configuration `thesis`"), "the header names the configuration");
    assert_ne!(v, raytri_rtl::emit::accelerator_verilog(), "the thesis' design is not the default one");
    let golden = |config: &str| {
        let o = raytri().args(["golden", "--config", config, "--vectors", f]).output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8(o.stdout).unwrap()
    };
    let want = golden("thesis");
    assert_ne!(want, golden("default"), "the two presets' latencies differ");
    let o = raytri().args(["sim", "--config", "thesis", "--vectors", f]).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(String::from_utf8(o.stdout).unwrap(), want, "raytri sim --config thesis vs raytri golden --config thesis");
}

/// `raytri config --config P` writes a file that `--config FILE` reads back
/// to the same design: the Verilog of every preset is byte-identical.
#[test]
fn config_files_round_trip_to_the_same_verilog() {
    use raytri_spec::config::PRESETS;
    let dir = tmp("config-round-trip");
    for cfg in PRESETS {
        let o = raytri().args(["config", "--config", &cfg.name]).output().unwrap();
        assert!(o.status.success(), "config --config {}: {}", cfg.name, String::from_utf8_lossy(&o.stderr));
        let file = dir.join(format!("{}.toml", cfg.name));
        std::fs::write(&file, &o.stdout).unwrap();
        let (p, f) = (dir.join(format!("preset-{}", cfg.name)), dir.join(format!("file-{}", cfg.name)));
        for (out, arg) in [(&p, std::ffi::OsString::from(cfg.name.as_ref())), (&f, file.clone().into_os_string())] {
            let o = raytri().args(["verilog", "--out"]).arg(out).arg("--config").arg(&arg).output().unwrap();
            assert!(o.status.success(), "verilog --config {arg:?}: {}", String::from_utf8_lossy(&o.stderr));
        }
        let mut files: Vec<_> = std::fs::read_dir(&p).unwrap().map(|e| e.unwrap().file_name()).collect();
        files.sort();
        assert!(files.len() >= 3, "{files:?}");
        for name in files {
            let (a, b) = (std::fs::read(p.join(&name)).unwrap(), std::fs::read(f.join(&name)).unwrap());
            assert!(a == b, "{}: {name:?} differs between --config {} and its file", cfg.name, cfg.name);
        }
    }
}

/// A file with two fields changed is described by `raytri info` (named,
/// with its path and hash); an unknown field or a bad combination is a
/// clear error naming the field, never a panic.
#[test]
fn config_files_are_described_and_bad_ones_refused() {
    let dir = tmp("config-files");
    let mine = dir.join("mine.toml");
    let text = "forwarding = false\n[fpu]\ndiv_bits = 1\n";
    std::fs::write(&mine, text).unwrap();
    let o = raytri().args(["info", "--config"]).arg(&mine).output().unwrap();
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let hash = format!("{:016x}", raytri_spec::fnv1a64(text.as_bytes()));
    assert!(out.contains("configuration `mine` (file ") && out.contains(&hash), "{out}");
    assert!(out.contains("divider                  1 quotient bits") && out.contains("forwarding               off"), "{out}");
    let hit = out.lines().find(|l| l.trim_start().starts_with("hit ")).unwrap_or_else(|| panic!("{out}"));
    assert!(hit.contains("75 cycles") && !hit.contains("DISAGREES"), "{hit}");
    for (name, body, words) in [
        ("unknown.toml", "forwarding = true\nfpu_depth = 4\n", vec!["unknown.toml", "fpu_depth", "line 2"]),
        ("nested.toml", "[fpu]\ndepht = 4\n", vec!["nested.toml", "depht"]),
        ("bad.toml", "[fpu]\ndepth = 5\nmul_bits = 4\ndiv_bits = 3\n", vec!["bad.toml", "fpu.mul_bits = 4", "fpu.div_bits = 3"]),
    ] {
        let f = dir.join(name);
        std::fs::write(&f, body).unwrap();
        for cmd in ["info", "verilog", "config"] {
            let mut c = raytri();
            c.arg(cmd).arg("--config").arg(&f);
            if cmd == "verilog" {
                c.arg("--out").arg(dir.join("never"));
            }
            let o = c.output().unwrap();
            let err = String::from_utf8_lossy(&o.stderr);
            assert_eq!(o.status.code(), Some(2), "{cmd} --config {name}: a usage error, not a panic: {err}");
            assert!(!err.contains("panicked"), "{err}");
            for w in &words {
                assert!(err.contains(w), "{cmd} --config {name}: `{w}` missing from: {err}");
            }
        }
    }
}

/// A list-scheduled configuration that no committed table names (depth 4,
/// 1-bit divider, no forwarding, fewest registers) has its latencies from
/// its schedule: `raytri info` prints them and `raytri soak` checks the
/// native simulation of its emitted design against them and the golden
/// model, with no mismatch.
#[test]
fn a_configuration_no_table_names_has_its_latencies_and_soaks_clean() {
    let dir = tmp("novel-config");
    let novel = dir.join("novel.toml");
    std::fs::write(&novel, "forwarding = false\nfewest_registers = true\n[fpu]\ndepth = 4\ndiv_bits = 1\n").unwrap();
    let cfg = raytri_spec::config::Config::from_file(&novel).unwrap();
    let tag = cfg.fpu.tag();
    let committed = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/rtl/generated/latencies.tsv")).unwrap();
    assert!(
        !committed.lines().any(|l| l.split('\t').nth(1) == Some(tag.as_str())),
        "{tag} is in latencies.tsv: pick a configuration no table names"
    );
    let o = raytri().args(["info", "--config"]).arg(&novel).output().unwrap();
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let lat = raytri_rtl::accel::latency_table(&cfg);
    let hit = out.lines().find(|l| l.trim_start().starts_with("hit ")).unwrap_or_else(|| panic!("{out}"));
    assert!(hit.ends_with(&format!(" {} cycles", lat.hit)), "{hit}");
    let o = raytri()
        .args(["soak", "--transactions", "200", "--simulator", "native", "--threads", "1", "--config"])
        .arg(&novel)
        .output()
        .unwrap();
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{out}{}", String::from_utf8_lossy(&o.stderr));
    assert!(out.contains("200 transactions") && out.lines().any(|l| l == "mismatches: 0"), "{out}");
}

/// The old spellings of the renamed options still work: `--backend` and
/// `--sim` for `--simulator`, `--jobs` for `--threads`, `--sample-seed` for
/// `--seed`.
#[test]
fn renamed_options_keep_their_old_spellings() {
    for (cmd, new, old) in [
        (["soak", "--transactions", "3", "--threads", "1"], "--simulator", "--backend"),
    ] {
        for flag in [new, old] {
            let o = raytri().args(cmd).args([flag, "native"]).output().unwrap();
            assert!(o.status.success(), "{cmd:?} {flag}: {}", String::from_utf8_lossy(&o.stderr));
            let out = String::from_utf8_lossy(&o.stdout);
            assert!(out.contains("3 transactions") && out.contains("native"), "{out}");
        }
    }
    for (cmd, flags) in [
        ("fpu-soak", ["--simulator", "--sim"]),
        ("explore", ["--seed", "--sample-seed"]),
        ("explore", ["--threads", "--jobs"]),
        ("synth", ["--threads", "--jobs"]),
        ("explore", ["--configs", "--config"]),
    ] {
        let help = String::from_utf8_lossy(&raytri().args([cmd, "--help"]).output().unwrap().stdout).to_string();
        assert!(help.contains(flags[0]) && help.contains(&format!("alias: {}", flags[1])), "{cmd} --help:\n{help}");
    }
}

/// `raytri explore` takes configuration files: one the generator cannot
/// build is a failed row of the table (stage `configuration`, every problem
/// named), not a panic, and the command exits 1 after writing the table;
/// two configurations of one name are refused before anything runs.
#[test]
fn explore_makes_a_bad_configuration_file_a_failed_row() {
    let tools = ["yosys", "nextpnr-ice40", "iverilog"].iter().all(|t| common::tool_present(t, raytri_tools::require(t).map(|_| ())));
    if !tools {
        return;
    }
    let dir = tmp("explore-bad-config");
    let bad = dir.join("wide.toml");
    std::fs::write(&bad, "[fpu]\ndepth = 5\nmul_bits = 2\n").unwrap();
    let out = dir.join("out");
    let o = raytri()
        .args(["explore", "--seeds", "1", "--width", "16", "--height", "12", "--configs"])
        .arg(&bad)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "a failed row fails the command, without a panic: {err}");
    assert!(!err.contains("panicked"), "{err}");
    let md = std::fs::read_to_string(out.join("explore.md")).unwrap();
    assert!(md.contains("| **wide** |") && md.contains("failed (configuration)"), "{md}");
    assert!(md.contains("fpu.mul_bits = 2") && md.contains("wide.toml"), "{md}");
    let json = std::fs::read_to_string(out.join("explore.json")).unwrap();
    assert!(json.contains("\"origin\": \"file ") && json.contains(&format!("{:016x}", raytri_spec::fnv1a64(b"[fpu]\ndepth = 5\nmul_bits = 2\n"))), "{json}");
    let twice = dir.join("default.toml");
    std::fs::write(&twice, "").unwrap();
    let o = raytri().args(["explore", "--configs"]).arg(format!("default,{}", twice.display())).arg("--out").arg(&out).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && err.contains("two configurations are named `default`"), "{err}");
}
