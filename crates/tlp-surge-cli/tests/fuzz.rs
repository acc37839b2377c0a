//! A random-input harness over the command line (issue 8): random flags and values for every
//! command, and mutated case files. For every run it asserts: no panic, an exit status in
//! {0, 1, 2}, a non-empty message on every refusal, no NaN / inf in printed results and no
//! `null` in any JSON document, and no run that goes silent (each run is killed after
//! [`TIMEOUT`]).
//!
//! `cargo test -p tlp-surge-cli --release --test fuzz` runs [`QUICK`] cases of each harness
//! (seconds); the bigger run is ignored:
//! `cargo test -p tlp-surge-cli --release --test fuzz -- --ignored` ([`BIG`] cases each, or
//! `FUZZ_CASES` from the environment).
//! Seeds are fixed (proptest's deterministic RNG), so a failure reproduces.
#![allow(missing_docs)]

use assert_cmd::Command;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Duration;

/// Cases per harness in `cargo test`.
const QUICK: u32 = 300;
/// Cases per harness in the ignored big run.
const BIG: u32 = 3000;
/// A run taking longer than this counts as silent.
const TIMEOUT: Duration = Duration::from_secs(120);

const PLATFORM: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../cases/mit-nrel-5mw-tlp.toml"
);
const PAPER: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../cases/paper.toml");
const PLANAR: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../cases/mit-nrel-5mw-tlp-planar.toml"
);

static RUNS: AtomicUsize = AtomicUsize::new(0);
/// Runs that took longer than [`SLOW`] (each is printed with its arguments).
static SLOW_RUNS: AtomicUsize = AtomicUsize::new(0);
/// A run longer than this is counted and printed (the issue's "30 s without progress").
const SLOW: Duration = Duration::from_secs(30);
/// Runs by exit status 0, 1, 2.
static CODES: [AtomicUsize; 3] = [
    AtomicUsize::new(0),
    AtomicUsize::new(0),
    AtomicUsize::new(0),
];

fn tally() -> String {
    format!(
        "{} runs (exit 0: {}, exit 1: {}, exit 2: {}; longer than {SLOW:?}: {})",
        RUNS.load(Ordering::Relaxed),
        CODES[0].load(Ordering::Relaxed),
        CODES[1].load(Ordering::Relaxed),
        CODES[2].load(Ordering::Relaxed),
        SLOW_RUNS.load(Ordering::Relaxed)
    )
}

/// Mostly a plausible value in [lo, hi] (so that runs get past validation and compute), else
/// any number as typed.
fn value(lo: f64, hi: f64) -> BoxedStrategy<String> {
    prop_oneof![
        3 => (lo..=hi).prop_map(|v| format!("{v}")),
        1 => number(),
    ]
    .boxed()
}

/// Numbers as a user could type them: ordinary, extreme, signed exponents, non-finite, junk.
fn number() -> impl Strategy<Value = String> {
    prop_oneof![
        4 => prop::sample::select(vec![
            "0", "-0", "1", "-1", "2", "0.5", "0.01", "0.1", "10", "100", "1000", "1e-6",
            "-1e-6", "-1.5e-3", "-1e+6", "1e6", "1e102", "1e155", "1e150", "1e308", "-1e308",
            "1e-300", "5e-324", "inf", "-inf", "nan", "NaN", "abc", "", "1,5", "0x10", "1e",
            "--json", "-", "2.5e-1", "0.999999", "1e-9", "25",
        ])
        .prop_map(str::to_string),
        1 => any::<f64>().prop_map(|v| format!("{v:e}")),
        1 => (-3.0f64..3.0).prop_map(|v| format!("{v}")),
    ]
}

/// A short list of numbers (for --at, --offsets).
fn numbers() -> impl Strategy<Value = String> {
    prop::collection::vec(number(), 1..4).prop_map(|v| v.join(","))
}

/// Flags of free/forced with their values; durations are kept short when valid so that the
/// harness stays fast (extreme ones are still drawn).
fn run_flags(forced: bool) -> impl Strategy<Value = Vec<String>> {
    let mut pool: Vec<(&'static str, BoxedStrategy<String>)> = vec![
        ("--wn", value(0.1, 20.0)),
        ("--eps", value(-0.3, 5.0)),
        ("--zeta", value(0.0, 0.3)),
        ("--dt", value(1e-3, 0.2)),
        ("--rtol", value(1e-12, 1e-3)),
        ("--atol", value(0.0, 1e-6)),
        ("--output-dt", value(0.005, 0.2)),
        (
            "--peaks",
            prop_oneof![3 => (1u32..6).prop_map(|v| v.to_string()), 1 => number()].boxed(),
        ),
        (
            "--at",
            prop_oneof![3 => value(0.0, 2.0), 1 => numbers()].boxed(),
        ),
        (
            "--max-steps",
            prop_oneof![3 => Just("1e7".to_string()), 1 => number()].boxed(),
        ),
        (
            "--method",
            prop::sample::select(vec![
                "exact",
                "hpm",
                "linear",
                "heun",
                "rk4",
                "dop853",
                "symplectic",
                "yoshida4",
                "exact,rk4",
                "linear,dop853",
                "bogus",
                "",
            ])
            .prop_map(str::to_string)
            .boxed(),
        ),
        (
            "--reference",
            prop::sample::select(vec!["exact", "rk4", "dop853", "bogus"])
                .prop_map(str::to_string)
                .boxed(),
        ),
        (
            "--spectrum",
            prop::sample::select(vec!["accurate", "paper", "bogus"])
                .prop_map(str::to_string)
                .boxed(),
        ),
    ];
    if forced {
        pool.extend([
            ("--force", value(-3.0, 3.0)),
            ("--omega", value(0.1, 10.0)),
            ("--x0", value(-2.0, 2.0)),
            ("--v0", value(-2.0, 2.0)),
            ("--alpha-min", value(0.1, 1.0)),
            ("--alpha-max", value(1.0, 5.0)),
        ]);
    } else {
        pool.push(("--initial-amplitude", value(-3.0, 3.0)));
    }
    let picks: Vec<BoxedStrategy<Option<(String, String)>>> = pool
        .into_iter()
        .map(|(flag, values)| {
            prop::option::weighted(0.25, values.prop_map(move |v| (flag.to_string(), v))).boxed()
        })
        .collect();
    let duration = prop_oneof![
        6 => prop::sample::select(vec!["2", "5", "10", "20"]).prop_map(str::to_string),
        1 => number(),
    ];
    (picks, duration, any::<bool>(), any::<bool>()).prop_map(|(picks, duration, json, eq)| {
        let mut args = Vec::new();
        for (flag, value) in picks.into_iter().flatten() {
            if eq {
                args.push(format!("{flag}={value}"));
            } else {
                args.push(flag);
                args.push(value);
            }
        }
        args.push("--duration".into());
        args.push(duration);
        if !args.iter().any(|a| a.starts_with("--method")) {
            args.push("--method".into());
            args.push("exact,hpm,linear,rk4,dop853".into());
        }
        if json {
            args.push("--json".into());
        }
        args
    })
}

/// A command line of any command.
fn command_line() -> impl Strategy<Value = Vec<String>> {
    let frequency = (
        prop::option::of(value(0.1, 10.0)),
        prop::option::of(value(-0.5, 5.0)),
        prop::option::of(value(-3.0, 3.0)),
        any::<bool>(),
    )
        .prop_map(|(wn, eps, a, json)| {
            let mut v = vec!["frequency".to_string()];
            for (f, x) in [("--wn", wn), ("--eps", eps), ("--initial-amplitude", a)] {
                if let Some(x) = x {
                    v.push(f.into());
                    v.push(x);
                }
            }
            if json {
                v.push("--json".into());
            }
            v
        });
    let platform = (
        prop::sample::select(vec![PLATFORM, PAPER]),
        prop::option::of(numbers()),
        prop::option::of(number()),
        prop::option::of(prop::sample::select(vec![
            "paper",
            "geometric",
            "setdown",
            "x",
        ])),
        any::<bool>(),
    )
        .prop_map(|(case, offsets, a, tendon, json)| {
            let mut v = vec!["platform".to_string(), case.to_string()];
            if let Some(o) = offsets {
                v.push("--offsets".into());
                v.push(o);
            }
            if let Some(a) = a {
                v.push("--surge-amplitude".into());
                v.push(a);
            }
            if let Some(t) = tendon {
                v.push("--tendon".into());
                v.push(t.into());
            }
            if json {
                v.push("--json".into());
            }
            v
        });
    let free = run_flags(false).prop_map(|f| {
        let mut v = vec!["free".to_string()];
        v.extend(f);
        v
    });
    let forced = run_flags(true).prop_map(|f| {
        let mut v = vec!["forced".to_string()];
        v.extend(f);
        v
    });
    // `fatigue` with counts from the issue's hostile list (issue 17 items 4-6): every count
    // over its limit is refused before work starts.
    let fatigue = (
        prop::sample::select(vec![
            "1",
            "2",
            "0",
            "1000000000",
            "9223372036854775808",
            "18446744073709551615",
            "-1",
        ]),
        prop::option::of(prop::sample::select(vec![
            "0/2",
            "1/2",
            "0/1000000",
            "0/1000001",
            "0/18446744073709551615",
            "2/2",
            "x",
        ])),
        prop::sample::select(vec!["60", "1e-300", "1e300", "-5", "nan"]),
        any::<bool>(),
    )
        .prop_map(|(seeds, shard, duration, json)| {
            let mut v: Vec<String> = ["fatigue", "--case", PLATFORM, "--seeds", seeds]
                .map(String::from)
                .to_vec();
            v.extend(["--duration".to_string(), duration.to_string()]);
            if let Some(sh) = shard {
                // Never written: --out names a file, so a valid shard is refused (exit 2).
                v.extend(["--shard".into(), sh.into(), "--out".into(), PAPER.into()]);
            }
            if json {
                v.push("--json".into());
            }
            v
        });
    prop_oneof![1 => frequency, 1 => platform, 2 => free, 2 => forced, 1 => fatigue]
}

/// A message that ends by saying again what came just before it (`X: Y` where X ends with Y):
/// an error's cause printed after an error whose text already holds it.
fn repeats_its_reason(body: &str) -> bool {
    body.match_indices(": ").any(|(i, _)| {
        let tail = &body[i + 2..];
        tail.len() >= 20 && body[..i].ends_with(tail)
    })
}

/// Runs one command line and checks the invariants of the module documentation.
fn check(args: &[String]) -> Result<(), TestCaseError> {
    if (RUNS.fetch_add(1, Ordering::Relaxed) + 1) % 500 == 0 {
        eprintln!("fuzz: {}", tally());
    }
    let start = std::time::Instant::now();
    let out = Command::cargo_bin("tlp-surge")
        .unwrap()
        .args(args)
        .timeout(TIMEOUT)
        .output()
        .unwrap();
    let took = start.elapsed();
    if took > SLOW {
        SLOW_RUNS.fetch_add(1, Ordering::Relaxed);
        eprintln!("fuzz: slow run ({took:.1?}): {args:?}");
    }
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    let code = out.status.code();
    if let Some(c @ 0..=2) = code {
        CODES[c as usize].fetch_add(1, Ordering::Relaxed);
    }
    if code == Some(1) && std::env::var_os("FUZZ_SHOW_FAILURES").is_some() {
        eprintln!("exit 1: {args:?}: {}", stderr.trim_end());
    }
    prop_assert!(
        matches!(code, Some(0..=2)),
        "{args:?}: exit {code:?} (killed after {TIMEOUT:?}?)\n{stderr}"
    );
    prop_assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    if code != Some(0) {
        let line = stderr
            .lines()
            .find(|l| l.starts_with("error:"))
            .unwrap_or_default();
        let body = line.trim_start_matches("error:").trim();
        prop_assert!(!body.is_empty(), "{args:?}: empty message {stderr:?}");
        prop_assert!(
            !body.ends_with(':'),
            "{args:?}: message ends in ':' {stderr:?}"
        );
        prop_assert!(
            !repeats_its_reason(body),
            "{args:?}: message says its reason twice {stderr:?}"
        );
    } else {
        for token in stdout.split(|c: char| !(c.is_alphanumeric() || c == '-')) {
            let t = token.trim_start_matches('-').to_ascii_lowercase();
            prop_assert!(
                t != "nan" && t != "inf" && t != "infinity" && t != "null",
                "{args:?}: {token:?} in output\n{stdout}"
            );
        }
        if args.iter().any(|a| a == "--json") {
            let v: serde_json::Value = serde_json::from_str(&stdout)
                .map_err(|e| TestCaseError::fail(format!("{args:?}: {e}")))?;
            prop_assert!(!v.to_string().contains("null"), "{args:?}");
        }
    }
    Ok(())
}

/// A mutation of a case file's text.
fn mutate(text: &str) -> impl Strategy<Value = String> {
    let lines: Vec<String> = text.lines().map(str::to_string).collect();
    let n = lines.len();
    let value_lines: Vec<usize> = (0..n).filter(|&i| lines[i].contains(" = ")).collect();
    let edits = prop::collection::vec(
        prop_oneof![
            // Replace a value by a number as typed.
            (prop::sample::select(value_lines.clone()), number()).prop_map(|(i, v)| (0u8, i, v)),
            // Delete a line.
            (0..n).prop_map(|i| (1u8, i, String::new())),
            // Insert a byte sequence at a line.
            (
                0..n,
                prop::sample::select(vec![
                    "\u{1}",
                    "\u{7f}",
                    "\"",
                    "[",
                    "]",
                    "=",
                    "#",
                    "\t",
                    "\r",
                    "'",
                    "\u{0}",
                    "é",
                    "[wave]",
                    "[analysis]",
                    "foo = 1",
                    "tendons = 2",
                ])
            )
                .prop_map(|(i, s)| (2u8, i, s.to_string())),
            // Duplicate a line.
            (0..n).prop_map(|i| (3u8, i, String::new())),
        ],
        1..4,
    );
    edits.prop_map(move |edits| {
        let mut l = lines.clone();
        for (kind, i, v) in edits {
            let i = i.min(l.len().saturating_sub(1));
            if l.is_empty() {
                break;
            }
            match kind {
                0 => {
                    if let Some((key, _)) = l[i].split_once(" = ") {
                        l[i] = format!("{key} = {v}");
                    }
                }
                1 => {
                    l.remove(i);
                }
                2 => {
                    let at = l[i].len() / 2;
                    let at = (0..=at)
                        .rev()
                        .find(|&k| l[i].is_char_boundary(k))
                        .unwrap_or(0);
                    l[i].insert_str(at, &v);
                }
                _ => {
                    let dup = l[i].clone();
                    l.insert(i, dup);
                }
            }
        }
        l.join("\n") + "\n"
    })
}

fn case_commands() -> impl Strategy<Value = (String, usize)> {
    let texts = [
        std::fs::read_to_string(PLATFORM).unwrap(),
        std::fs::read_to_string(PAPER).unwrap(),
    ];
    prop_oneof![mutate(&texts[0]), mutate(&texts[1])].prop_flat_map(|t| (Just(t), 0usize..5))
}

fn runner(cases: u32, seed: u8) -> TestRunner {
    let config = Config {
        cases,
        failure_persistence: None,
        max_shrink_iters: 50,
        ..Config::default()
    };
    TestRunner::new_with_rng(
        config,
        TestRng::from_seed(RngAlgorithm::ChaCha, &[seed; 32]),
    )
}

fn command_lines(cases: u32) {
    let mut r = runner(cases, 7);
    let result = r.run(&command_line(), |args| check(&args));
    eprintln!("fuzz (command lines): {}", tally());
    result.unwrap();
}

fn case_files(cases: u32) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("case.toml");
    let p = path.to_str().unwrap().to_string();
    let mut r = runner(cases, 11);
    let result = r.run(&case_commands(), |(text, which)| {
        std::fs::write(&path, &text).unwrap();
        let args: Vec<String> = match which {
            0 => vec!["platform".into(), p.clone()],
            1 => vec!["platform".into(), p.clone(), "--json".into()],
            2 => [
                "free",
                "--case",
                &p,
                "--duration",
                "200",
                "--output-dt",
                "0.5",
                "--json",
            ]
            .map(String::from)
            .to_vec(),
            3 => [
                "fatigue",
                "--case",
                &p,
                "--seeds",
                "1",
                "--duration",
                "60",
                "--json",
            ]
            .map(String::from)
            .to_vec(),
            _ => [
                "forced",
                "--case",
                &p,
                "--duration",
                "200",
                "--output-dt",
                "0.5",
            ]
            .map(String::from)
            .to_vec(),
        };
        check(&args)
    });
    eprintln!("fuzz (case files): {}", tally());
    result.unwrap();
}

/// Issue 17 items 4-6: the hostile inputs of the issue, each through [`check`].
#[test]
fn issue17_study_inputs_never_panic_or_run_away() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(PLATFORM).unwrap();
    let scatter = dir.path().join("s.csv");
    std::fs::write(&scatter, "3,8,0.5\n6,10,0.5\n").unwrap();
    let sc = scatter.to_str().unwrap().to_string();
    let mut lines: Vec<Vec<String>> = Vec::new();
    for ea in ["1e300", "1e200", "1e30"] {
        let p = dir.path().join(format!("ea{ea}.toml"));
        std::fs::write(&p, text.replace("ea_n = 1.5e9", &format!("ea_n = {ea}"))).unwrap();
        let p = p.to_str().unwrap().to_string();
        lines.push(
            ["fatigue", "--case", &p, "--seeds", "1", "--duration", "60"]
                .map(String::from)
                .to_vec(),
        );
        lines.push(
            ["sea", "--case", &p, "--duration", "60"]
                .map(String::from)
                .to_vec(),
        );
    }
    let many = dir.path().join("columns.toml");
    let column =
        "[[hydro.columns]]\ndiameter_m = 1.0\ndraft_m = 20.0\nca = 1.0\ncd = 1.0\nx_m = 0.0\n";
    let head = text.split("[[hydro.columns]]").next().unwrap().to_string();
    let tail: String = text
        .split("[[hydro.columns]]")
        .last()
        .unwrap()
        .split_once("\n[")
        .map(|(_, rest)| format!("\n[{rest}"))
        .unwrap_or_default();
    std::fs::write(&many, format!("{head}{}{tail}", column.repeat(2000))).unwrap();
    let many = many.to_str().unwrap().to_string();
    lines.push(
        [
            "sea",
            "--case",
            &many,
            "--duration",
            "10800",
            "--no-response",
        ]
        .map(String::from)
        .to_vec(),
    );
    for seeds in ["1000000000", "18446744073709551615", "9223372036854775808"] {
        lines.push(
            [
                "fatigue",
                "--case",
                PLATFORM,
                "--scatter",
                &sc,
                "--seeds",
                seeds,
                "--duration",
                "60",
            ]
            .map(String::from)
            .to_vec(),
        );
    }
    for line in &lines {
        check(line).unwrap();
    }
}

/// `sn`, `loads`, `rainflow` and `damage` (issue 17): random curves and stresses, wave
/// parameters, and series / PSD files of random numbers (`{file}` in the arguments is replaced
/// by a file holding the drawn text).
fn later_command() -> impl Strategy<Value = (Vec<String>, String)> {
    let curve = prop_oneof![
        prop::sample::select(vec![
            "DNV-RP-C203:2016:D:air".to_string(),
            "DNV-RP-C203:2016:B1:seawater-cp".to_string(),
            "DNV-RP-C203:2016:W3:free-corrosion".to_string(),
            "DNV-RP-C203:2016:F:air:continuous-knee".to_string(),
        ]),
        (number(), number()).prop_map(|(m, a)| format!("m={m},log_a={a}")),
    ];
    let sn = (curve.clone(), numbers(), any::<bool>()).prop_map(|(c, st, json)| {
        let mut v = ["sn", "--curve", &c, "--stress", &st]
            .map(String::from)
            .to_vec();
        if json {
            v.push("--json".into());
        }
        (v, String::new())
    });
    let loads = (value(0.05, 5.0), value(0.1, 10.0), any::<bool>()).prop_map(|(w, a, json)| {
        let mut v = [
            "loads",
            "--case",
            PLATFORM,
            "--omega",
            &w,
            "--wave-amplitude",
            &a,
        ]
        .map(String::from)
        .to_vec();
        if json {
            v.push("--json".into());
        }
        (v, String::new())
    });
    let rainflow = (
        prop::collection::vec(number(), 1..8),
        prop::option::of(curve.clone()),
        any::<bool>(),
    )
        .prop_map(|(xs, c, json)| {
            let mut v = vec!["rainflow".to_string(), "{file}".to_string()];
            if let Some(c) = c {
                v.push("--sn".into());
                v.push(c);
            }
            if json {
                v.push("--json".into());
            }
            (v, xs.join("\n") + "\n")
        });
    let damage = (
        prop::collection::vec((value(0.1, 3.0), number()), 1..6),
        curve,
        any::<bool>(),
    )
        .prop_map(|(rows, c, json)| {
            let mut v = [
                "damage",
                "--psd",
                "{file}",
                "--sn",
                &c,
                "--duration",
                "3600",
            ]
            .map(String::from)
            .to_vec();
            if json {
                v.push("--json".into());
            }
            let mut w = 0.0;
            let text: Vec<String> = rows
                .iter()
                .map(|(dw, s)| {
                    w += dw.parse::<f64>().unwrap_or(0.5).abs();
                    format!("{w},{s}")
                })
                .collect();
            (v, text.join("\n") + "\n")
        });
    prop_oneof![1 => sn, 1 => loads, 2 => rainflow, 2 => damage]
}

fn later_commands(cases: u32) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("input.csv");
    let p = path.to_str().unwrap().to_string();
    let mut r = runner(cases, 13);
    let result = r.run(&later_command(), |(args, text)| {
        std::fs::write(&path, &text).unwrap();
        let args: Vec<String> = args
            .into_iter()
            .map(|a| if a == "{file}" { p.clone() } else { a })
            .collect();
        check(&args)
    });
    eprintln!("fuzz (later commands): {}", tally());
    result.unwrap();
}

/// The planar, extremes and assessment commands (issues 20, 21): random sea states, grids,
/// seeds, quantiles and contour settings on the shipped cases.
fn planar_command() -> impl Strategy<Value = Vec<String>> {
    let to = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<String>>();
    let modes = Just(to(&["modes", "--case", PLANAR, "--json"]));
    let rao = (
        value(0.01, 5.0),
        value(0.01, 5.0),
        1usize..40,
        prop::option::of((value(0.5, 15.0), value(2.0, 20.0))),
    )
        .prop_map(move |(a, b, n, sea)| {
            let n = n.to_string();
            let mut v = to(&[
                "rao",
                "--case",
                PLANAR,
                "--omega-from",
                &a,
                "--omega-to",
                &b,
                "--points",
                &n,
                "--json",
            ]);
            match sea {
                Some((hs, tp)) => v.extend(to(&["--hs", &hs, "--tp", &tp])),
                None => v.extend(to(&["--linear-damping", "0.02"])),
            }
            v
        });
    let sea = (value(0.1, 20.0), value(2.0, 25.0)).prop_map(move |(hs, tp)| {
        to(&[
            "sea",
            "--case",
            PLANAR,
            "--model",
            "planar",
            "--hs",
            &hs,
            "--tp",
            &tp,
            "--duration",
            "300",
            "--dt",
            "0.5",
            "--json",
        ])
    });
    let fatigue = (value(0.1, 20.0), value(2.0, 25.0)).prop_map(move |(hs, tp)| {
        to(&[
            "fatigue",
            "--case",
            PLANAR,
            "--model",
            "planar",
            "--hs",
            &hs,
            "--tp",
            &tp,
            "--seeds",
            "1",
            "--duration",
            "300",
            "--json",
        ])
    });
    let extremes = (
        value(0.1, 20.0),
        value(2.0, 25.0),
        0usize..4,
        number(),
        any::<bool>(),
    )
        .prop_map(move |(hs, tp, seeds, q, planar)| {
            let seeds = seeds.to_string();
            let (case, model) = if planar {
                (PLANAR, "planar")
            } else {
                (PLATFORM, "surge")
            };
            to(&[
                "extremes",
                "--case",
                case,
                "--model",
                model,
                "--hs",
                &hs,
                "--tp",
                &tp,
                "--seeds",
                &seeds,
                "--duration",
                "600",
                "--quantile",
                &q,
                "--json",
            ])
        });
    let contour =
        (number(), number(), 1usize..40, any::<bool>()).prop_map(move |(rp, h, n, isorm)| {
            let n = n.to_string();
            let m = if isorm { "isorm" } else { "iform" };
            to(&[
                "contour",
                "--return-period",
                &rp,
                "--state-hours",
                &h,
                "--points",
                &n,
                "--method",
                m,
                "--json",
            ])
        });
    let assess = (number(), 1usize..12, 0usize..3).prop_map(move |(rp, n, seeds)| {
        let (n, seeds) = (n.to_string(), seeds.to_string());
        to(&[
            "assess",
            "--case",
            PLATFORM,
            "--return-period",
            &rp,
            "--points",
            &n,
            "--seeds",
            &seeds,
            "--fatigue-seeds",
            "1",
            "--fatigue-duration",
            "600",
            "--json",
        ])
    });
    prop_oneof![1 => modes, 2 => rao, 2 => sea, 1 => fatigue, 2 => extremes, 2 => contour, 1 => assess]
}

fn planar_commands(cases: u32) {
    let mut r = runner(cases, 17);
    let result = r.run(&planar_command(), |args| check(&args));
    eprintln!("fuzz (planar, extremes, assess): {}", tally());
    result.unwrap();
}

/// Mutated planar case files through `modes` and `rao` (the planar keys' validation).
fn planar_case_files(cases: u32) {
    let text = std::fs::read_to_string(PLANAR).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("planar.toml");
    let p = path.to_str().unwrap().to_string();
    let mut r = runner(cases, 19);
    let result = r.run(&(mutate(&text), any::<bool>()), |(t, rao)| {
        std::fs::write(&path, &t).unwrap();
        let args: Vec<String> = if rao {
            [
                "rao",
                "--case",
                &p,
                "--points",
                "4",
                "--linear-damping",
                "0.02",
                "--json",
            ]
        } else {
            ["modes", "--case", &p, "--json", "", "", "", ""]
        }
        .iter()
        .filter(|a| !a.is_empty())
        .map(|a| a.to_string())
        .collect();
        check(&args)
    });
    eprintln!("fuzz (planar case files): {}", tally());
    result.unwrap();
}

#[test]
fn random_planar_extremes_and_assess_commands_never_panic_print_nan_or_fail_silently() {
    planar_commands(60);
    planar_case_files(60);
    eprintln!("fuzz: {}", tally());
}

/// The bad inputs of issue 17 items 7, 8 and 13, each with the exit status it must have:
/// refused (2) with the quantity or flag named, or computed (0) without a null.
#[test]
fn issue_17_bad_inputs_are_refused_or_finite() {
    let dir = tempfile::tempdir().unwrap();
    let file = |name: &str, text: &str| {
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        p.to_str().unwrap().to_string()
    };
    let overflow = file("overflow.csv", "0\n1.7e308\n-1.7e308\n0\n");
    let one_bin = file("one_bin.csv", "omega,S\n0.5,0\n1,1\n1.5,0\n");
    let huge = file(
        "huge.csv",
        "omega,S\n0.5,1e300\n1,2e300\n1.5,1e300\n2,3e300\n",
    );
    let typo = file("typo.csv", "6,10,O.0\n7,10,0.5\n");
    let case_text = std::fs::read_to_string(PLATFORM).unwrap();
    let current = file(
        "current.toml",
        &format!("{case_text}\n[current]\nspeed_m_s = 1e200\n"),
    );
    let s = |v: &[&str]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>();
    let cases: Vec<(Vec<String>, i32, &str)> = vec![
        (
            s(&[
                "sn",
                "--curve",
                "m=3,log_a=12.164",
                "--stress",
                "1e-300",
                "--json",
            ]),
            2,
            "cycles to failure",
        ),
        (
            s(&["sn", "--curve", "m=3,log_a=1e9", "--stress", "10"]),
            2,
            "log_a",
        ),
        (s(&["rainflow", &overflow]), 2, "sample 1"),
        (
            s(&[
                "rainflow",
                &overflow,
                "--json",
                "--sn",
                "DNV-RP-C203:2016:D:air",
            ]),
            2,
            "sample 1",
        ),
        (
            s(&[
                "loads",
                "--case",
                PLATFORM,
                "--omega",
                "4.49",
                "--wave-amplitude",
                "1e300",
                "--json",
            ]),
            2,
            "amplitude",
        ),
        (
            s(&[
                "loads",
                "--case",
                PLATFORM,
                "--omega",
                "1e4",
                "--wave-amplitude",
                "3",
            ]),
            2,
            "omega",
        ),
        (
            s(&[
                "loads",
                "--case",
                &current,
                "--omega",
                "0.5",
                "--wave-amplitude",
                "1",
            ]),
            2,
            "speed_m_s",
        ),
        (
            s(&[
                "damage",
                "--psd",
                &one_bin,
                "--sn",
                "DNV-RP-C203:2016:D:air",
                "--duration",
                "3600",
                "--json",
            ]),
            0,
            "",
        ),
        (
            s(&[
                "damage",
                "--psd",
                &huge,
                "--sn",
                "DNV-RP-C203:2016:D:air",
                "--duration",
                "3600",
            ]),
            2,
            "",
        ),
        (
            s(&[
                "fatigue",
                "--case",
                PLATFORM,
                "--scatter",
                &typo,
                "--seeds",
                "1",
                "--duration",
                "60",
            ]),
            2,
            "line 1",
        ),
    ];
    for (args, want, says) in cases {
        check(&args).unwrap();
        let out = Command::cargo_bin("tlp-surge")
            .unwrap()
            .args(&args)
            .timeout(TIMEOUT)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(want), "{args:?}: {stderr}");
        assert!(stderr.contains(says), "{args:?}: {stderr}");
    }
}

#[test]
fn random_later_commands_never_panic_print_nan_or_fail_silently() {
    later_commands(QUICK);
    eprintln!("fuzz: {}", tally());
}

#[test]
fn random_command_lines_never_panic_print_nan_or_fail_silently() {
    command_lines(QUICK);
    eprintln!("fuzz: {}", tally());
}

#[test]
fn mutated_case_files_never_panic_print_nan_or_fail_silently() {
    case_files(QUICK);
    eprintln!("fuzz: {}", tally());
}

/// The bigger run: `cargo test -p tlp-surge-cli --release --test fuzz -- --ignored --nocapture`.
#[test]
#[ignore]
fn big_random_run() {
    let cases = std::env::var("FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(BIG);
    command_lines(cases);
    later_commands(cases);
    case_files(cases);
    planar_commands(cases);
    planar_case_files(cases);
    eprintln!("fuzz: {} in total", tally());
}
