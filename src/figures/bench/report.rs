//! The benchmark's two forms: the Markdown table with its method
//! ([`Bench::to_markdown`]) and `bench.json` ([`Bench::to_json`], schema
//! [`super::json`]).
use super::*;
use crate::figures::thousands;

impl Bench {
    pub fn to_markdown(&self) -> String {
        let mut o = String::new();
        let rates = self.rates();
        let slowest = rates.iter().copied().fold(f64::INFINITY, f64::min);
        let fastest = rates.iter().copied().fold(0.0, f64::max);
        crate::figures::table_head(
            &mut o,
            &format!("## Simulation speed: {} requests, median of {} run(s)", self.vectors, self.runs),
            "engine | what runs | build (apart) | run time, median (min – max) | intersections/s | simulated cycles/s | CPU time, median | intersections per CPU second (one core) | speed ÷ slowest | fastest ÷ speed | one request alone (start-up) | intersections/s less start-up | answers vs golden",
            "---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---",
        );
        for r in &self.results {
            match &r.outcome {
                Outcome::Ran {
                    build,
                    runs,
                    cpu,
                    cycles,
                    startup,
                    agreement,
                } => {
                    let m = median(runs).expect("runs");
                    let c = median(cpu).expect("runs");
                    let (one, steady) = match startup {
                        Some(s1) if m > *s1 => (secs(*s1), format!("{}/s", si((self.vectors - 1) as f64 / (m - s1)))),
                        Some(s1) => (secs(*s1), "–".into()),
                        None => ("–".into(), "–".into()),
                    };
                    let lo = runs.iter().copied().fold(f64::INFINITY, f64::min);
                    let hi = runs.iter().copied().fold(0.0, f64::max);
                    let rate = self.vectors as f64 / m;
                    let b = match build {
                        Build::None => "–".to_string(),
                        Build::Cold(d) => format!("{} (cold)", secs(d.as_secs_f64())),
                        Build::Cached(d) => format!("cached ({})", secs(d.as_secs_f64())),
                    };
                    let verdict = if r.name == "golden" {
                        "reference".to_string()
                    } else {
                        agreement.summary(r.simulates)
                    };
                    let _ = writeln!(
                        o,
                        "| {} | {} | {b} | {} ({} – {}) | {}/s | {} | {} | {} | {} | {} | {one} | {steady} | {verdict} |",
                        r.name,
                        r.what,
                        secs(m),
                        secs(lo),
                        secs(hi),
                        si(rate),
                        cycles.map_or("–".into(), |c| format!("{}/s", si(c as f64 / m))),
                        secs(c),
                        if c > 0.0 { format!("{}/s", si(self.vectors as f64 / c)) } else { "–".into() },
                        ratio(rate / slowest),
                        ratio(fastest / rate),
                    );
                }
                Outcome::Unavailable(why) | Outcome::Failed(why) => {
                    let label = if matches!(r.outcome, Outcome::Failed(_)) { "FAILED" } else { "not run" };
                    let _ = writeln!(
                        o,
                        "| {} | {} | – | **{label}: {}** | – | – | – | – | – | – | – | – | – |",
                        r.name,
                        r.what,
                        one_line(why)
                    );
                }
            }
        }
        let _ = writeln!(o);
        let exits: Vec<String> = model::Exit::ALL
            .iter()
            .zip(self.exits)
            .map(|(e, n)| format!("{} {n}", e.name()))
            .collect();
        let _ = writeln!(
            o,
            "Method: the same {} requests for every engine: `raytri_sim::rti_cases::random_mix` with seed {} \
             (every stimulus category of the accelerator's testbench; by exit: {}). The simulators get them through the \
             serial protocol, back to back (15 words, the start strobe, the next request in the cycle after `done_o`): \
             the Rust driver `rti_requests::drive` for the Rust-HDL model and for the Verilated model (in process, \
             through `sim/verilated/`), the request testbench `sim/tb/rti_req_tb.v` for Icarus (request and response \
             files). A run is one pass over all requests, wall time, including the simulator's start-up (and, for \
             Icarus, its files); the table gives the median of {} run(s). *CPU time*: the run's CPU time on this \
             thread and its child processes (one core; what the engine costs, whatever else the machine runs). *One request alone*: the median of as many runs \
             of the first request by itself — the engine's fixed cost per run (process start, model construction, \
             files); *less start-up* = (requests − 1) / (median run − that), the rate a longer run approaches. Build time (Icarus: `iverilog`; Verilator: \
             `verilator --cc -O3` and the `g++ -O3` compile of the model's shared library) is measured apart, {}. Simulated cycles = 1 reset cycle + \
             Σ (16 load + measured latency). Every run of every engine is compared with the golden model bit for bit \
             (`collision_o` and the 32 bits of `data_o`), and each simulator's measured latencies with the cycle \
             model: {}.",
            self.vectors,
            self.seed,
            exits.join(", "),
            self.runs,
            if self.results.iter().any(|r| matches!(r.outcome, Outcome::Ran { build: Build::Cached(_), .. })) {
                "except where marked cached (taken from target/sim-cache)"
            } else {
                "from a cold cache entry"
            },
            if self.all_agree() && self.failed().is_empty() {
                let ran = self.results.iter().filter(|r| matches!(r.outcome, Outcome::Ran { .. })).count();
                format!("**the {ran} engines that ran agree on every answer**")
            } else {
                "**DISAGREEMENT or FAILURE, see the table**".to_string()
            }
        );
        o
    }

    /// The table as `bench.json` holds it ([`json::Bench`]).
    pub fn to_json(&self) -> json::Bench {
        json::Bench {
            vectors: self.vectors,
            seed: self.seed,
            generator: "raytri_sim::rti_cases::random_mix".into(),
            runs: self.runs,
            exits: model::Exit::ALL.iter().zip(self.exits).map(|(e, n)| (e.name().to_string(), n as u64)).collect(),
            all_agree: self.all_agree(),
            engines: self
                .results
                .iter()
                .map(|r| {
                    let mut v = json::Engine { name: r.name.clone(), what: r.what.clone(), status: String::new(), ..Default::default() };
                    match &r.outcome {
                        Outcome::Ran { build, runs, cpu, cycles, startup, agreement } => {
                            let m = median(runs).expect("runs");
                            v.status = "ran".into();
                            v.cpu_seconds = Some(cpu.clone());
                            v.intersections_per_cpu_s = median(cpu).filter(|c| *c > 0.0).map(|c| self.vectors as f64 / c);
                            v.one_request_seconds = *startup;
                            v.build_seconds = match build {
                                Build::None => None,
                                Build::Cold(d) | Build::Cached(d) => Some(d.as_secs_f64()),
                            };
                            v.build = Some(
                                match build {
                                    Build::None => "none",
                                    Build::Cold(_) => "cold",
                                    Build::Cached(_) => "cached",
                                }
                                .into(),
                            );
                            v.run_seconds = Some(runs.clone());
                            v.median_seconds = Some(m);
                            v.intersections_per_s = Some(self.vectors as f64 / m);
                            v.cycles_per_run = *cycles;
                            v.cycles_per_s = cycles.map(|c| c as f64 / m);
                            v.answers_differ = Some(agreement.answers.len());
                            v.latencies_differ = Some(agreement.latencies.len());
                            v.answer_count_wrong = agreement.count;
                            v.agrees = Some(agreement.ok());
                            v.first_mismatch = agreement.answers.first().or(agreement.latencies.first()).map(|m| m.to_string());
                        }
                        Outcome::Unavailable(why) => {
                            v.status = "unavailable".into();
                            v.reason = Some(why.clone());
                        }
                        Outcome::Failed(e) => {
                            v.status = "failed".into();
                            v.error = Some(e.clone());
                        }
                    }
                    v
                })
                .collect(),
        }
    }
}

/// A ratio: "1.00", "12.3", "4,567".
fn ratio(x: f64) -> String {
    if x >= 100.0 {
        thousands(x)
    } else if x >= 10.0 {
        format!("{x:.1}")
    } else {
        format!("{x:.2}")
    }
}

fn one_line(s: &str) -> String {
    s.lines().next().unwrap_or("").replace('|', "\\|")
}
