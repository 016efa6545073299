//! The configurations' own tests: the presets, the latency rules, the
//! file format and the validation.
use super::*;

#[test]
fn default_matches_the_fpu_table() {
    // SPEC §4's table: add/sub/mul 3, div 16 with an interval of 14, compare 1.
    let f = DEFAULT.fpu;
    assert_eq!([0, 1, 2, 3, 4, 5].map(|op| f.latency(op)), [3, 3, 3, 16, 1, 1]);
    assert_eq!(f.div_interval(), 14);
}

#[test]
fn latencies_follow_depth_and_divider() {
    // Depth 4 with a 4-bit divider (no preset; `fast` is depth 5 with the
    // input stage and a 2-bit divider): 7 divider cycles + 3.
    let f = FpuConfig { depth: 4, div_bits: 4, input_stage: false, mul_bits: MUL_FULL, prep_in_s2: false, div_blocking: false };
    assert_eq!(f.latencies(), [4, 4, 4, 10, 1, 1, 1, 1]);
    assert_eq!(f.div_interval(), 7);
    // Depth 3 with a 1-bit divider and the one-cycle product (`small`'s
    // divider width, without its iterative product, exponent words in S2
    // and blocking divider): 28 divider cycles + 2.
    let s = FpuConfig { depth: 3, div_bits: 1, input_stage: false, mul_bits: MUL_FULL, prep_in_s2: false, div_blocking: false };
    assert_eq!(s.latencies(), [3, 3, 3, 30, 1, 1, 1, 1]);
    assert_eq!(s.div_interval(), 28);
    assert_eq!(FpuConfig::default(), DEFAULT.fpu);
    // The input stage adds a cycle to every operation, not to the interval
    // (`fast`'s FPU: input stage, depth 5, 2-bit divider).
    let i = FpuConfig { depth: 5, div_bits: 2, input_stage: true, mul_bits: MUL_FULL, prep_in_s2: false, div_blocking: false };
    assert_eq!(i.latencies(), [6, 6, 6, 19, 2, 2, 2, 2]);
    assert_eq!(i.div_interval(), 14);
    // The pipelined product: no busy cycles.
    assert!(PRESETS.iter().all(|c| c.fpu.mul_busy() == 0 || c.fpu.mul_iterative()));
    assert_eq!(DEFAULT.fpu.mul_busy(), 0);
    // The iterative product, 4 bits a cycle: 6 cycles in S1 + S2 + the
    // output register; nothing starts in the 5 cycles after a mul.
    let m = FpuConfig { mul_bits: 4, ..s };
    assert_eq!(m.latencies(), [3, 3, 8, 30, 1, 1, 1, 1]);
    assert_eq!((m.mul_cycles(), m.mul_busy(), m.tag().as_str()), (6, 5, "d3-b1-m4"));
    let m2 = FpuConfig { mul_bits: 2, ..s };
    assert_eq!(m2.latencies(), [3, 3, 14, 30, 1, 1, 1, 1]);
    assert_eq!((m2.mul_cycles(), m2.mul_busy(), m2.tag().as_str()), (12, 11, "d3-b1-m2"));
    // The blocking divider: nothing in the 27 cycles after a div, the
    // same latency.
    let d = FpuConfig { div_blocking: true, ..m2 };
    assert_eq!(d.latencies(), m2.latencies());
    assert_eq!([0, 1, 2, 3, 4].map(|op| d.busy(op)), [0, 0, 11, 27, 0]);
    assert_eq!([0, 1, 2, 3, 4].map(|op| m2.busy(op)), [0, 0, 11, 0, 0]);
}

#[test]
fn presets_are_found_by_name_and_unknown_names_are_refused() {
    for c in PRESETS {
        assert_eq!(preset(&c.name).unwrap(), c);
    }
    let err = preset("huge").unwrap_err().to_string();
    assert!(err.contains("default, small, fast, thesis, lanes"), "{err}");
}

#[test]
fn every_preset_is_valid_and_round_trips_through_its_file() {
    for c in PRESETS {
        c.validate().unwrap();
        let text = c.to_toml();
        let back = Config::from_toml(&text, "ignored").unwrap();
        assert_eq!(back, c, "{text}");
        assert_eq!((back.name.as_ref(), back.summary.as_ref()), (c.name.as_ref(), c.summary.as_ref()));
    }
}

#[test]
fn the_file_lists_every_field_with_a_comment() {
    let table = toml::Table::try_from(&SMALL).unwrap();
    let mut keys: Vec<String> = Vec::new();
    for (k, v) in &table {
        match v.as_table() {
            Some(t) => keys.extend(t.keys().map(|f| format!("{k}.{f}"))),
            None => keys.push(k.clone()),
        }
    }
    let mut documented: Vec<String> = FIELDS.iter().map(|(k, _)| k.to_string()).collect();
    keys.sort();
    documented.sort();
    assert_eq!(keys, documented, "FIELDS must document every field of Config and FpuConfig");
    let text = SMALL.to_toml();
    for (k, doc) in FIELDS {
        let field = k.rsplit('.').next().unwrap();
        assert!(text.contains(&format!("# {doc}\n{field} = ")), "{k} missing from\n{text}");
    }
}

#[test]
fn every_field_is_optional_over_default() {
    let c = Config::from_toml("forwarding = false\n[fpu]\ndiv_bits = 1\n", "two").unwrap();
    assert_eq!(c.name, "two");
    let want = Config { forwarding: false, fpu: FpuConfig { div_bits: 1, ..DEFAULT.fpu }, ..DEFAULT };
    assert!(c.same_design(&want), "{c:?}");
    assert!(!c.same_design(&DEFAULT));
    assert!(Config::from_toml("", "empty").unwrap().same_design(&DEFAULT));
}

#[test]
fn unknown_fields_and_wrong_types_are_errors_naming_the_field() {
    for (text, field) in [
        ("fpu_depth = 3\n", "fpu_depth"),
        ("[fpu]\ndept = 3\n", "dept"),
        ("comparator = true\n", "comparator"),
        ("forwarding = 3\n", "forwarding"),
        ("scheduling = \"greedy\"\n", "greedy"),
        ("[fpu]\ndepth = \"five\"\n", "depth"),
    ] {
        let err = format!("{:#}", Config::from_toml(text, "x").unwrap_err());
        assert!(err.contains(field), "{text:?}: {err}");
    }
}

#[test]
fn validate_lists_every_problem() {
    let bad = Config {
        name: "bad name".into(),
        fpu: FpuConfig { depth: 5, div_bits: 3, mul_bits: 2, prep_in_s2: true, div_blocking: true, input_stage: true },
        ..DEFAULT
    };
    let p = bad.problems();
    assert_eq!(p.len(), 5, "{p:#?}");
    let err = format!("{:#}", bad.validate().unwrap_err());
    for word in ["name `bad name`", "fpu.div_bits = 3", "fpu.mul_bits = 2", "fpu.prep_in_s2", "fpu.div_blocking"] {
        assert!(err.contains(word), "{word}: {err}");
    }
    let deep = Config { fpu: FpuConfig { depth: 6, mul_bits: 7, ..DEFAULT.fpu }, ..DEFAULT };
    assert_eq!(deep.problems().len(), 2, "{:#?}", deep.problems());
}

#[test]
fn a_file_is_read_named_and_hashed_and_refused_when_bad() {
    let dir = std::env::temp_dir().join(format!("raytri-config-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let good = dir.join("mine.toml");
    let text = "[fpu]\ndepth = 4\ndiv_bits = 4\n";
    std::fs::write(&good, text).unwrap();
    let c = resolve(good.to_str().unwrap()).unwrap();
    assert_eq!(c.name, "mine");
    match &c.origin {
        Origin::File { path, fnv1a64 } => {
            assert_eq!(path, &good.display().to_string());
            assert_eq!(*fnv1a64, crate::fnv1a64(text.as_bytes()));
        }
        o => panic!("{o:?}"),
    }
    assert!(c.label().contains("mine.toml") && c.label().contains(&format!("{:016x}", crate::fnv1a64(text.as_bytes()))));
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "[fpu]\ndepth = 5\nmul_bits = 4\n").unwrap();
    let err = format!("{:#}", resolve(bad.to_str().unwrap()).unwrap_err());
    assert!(err.contains("bad.toml") && err.contains("fpu.mul_bits = 4"), "{err}");
    assert!(load(bad.to_str().unwrap()).is_ok(), "load does not validate");
    let unknown = dir.join("unknown.toml");
    std::fs::write(&unknown, "forwardng = true\n").unwrap();
    let err = format!("{:#}", resolve(unknown.to_str().unwrap()).unwrap_err());
    assert!(err.contains("unknown.toml") && err.contains("forwardng"), "{err}");
    let err = format!("{:#}", resolve("missing.toml").unwrap_err());
    assert!(err.contains("missing.toml") && err.contains("not found"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}
