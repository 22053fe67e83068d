//! Input and output hardening (issue 10): angles beyond ±180°, special files
//! at output paths, interrupted runs, rows with a missing column, oversized
//! or non-regular inputs, huge values in error snippets and out-of-range
//! extension options. Each test runs the real binary in a temporary folder.

use std::fs;
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use tempfile::TempDir;

mod common;
use common::*;

const ATTACHED: &str = "tests/fixtures/attached_polar.csv";

/// A short run of the 30 ft rotor.
const BASE: &str = r#"
preset = "prototype-30ft"

[numerics]
settle_revs = 0
output_every_steps = 5

[initial]
rotor_speed_rpm = 380.0
flap_deg = 3.0

[maneuver]
duration_s = 0.05
airspeed_m_s = 36.48
shaft_angle_deg = 4.0
"#;

/// As [`autorotor`], but killed after `secs` (a binary that reads without
/// bound, as `simulate /dev/zero` once did, must not hang the test).
fn autorotor_within(args: &[&str], secs: u64) -> Output {
    let mut child = Command::new(BIN)
        .args(args)
        .env("NO_COLOR", "1")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the autorotor binary runs");
    let start = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed() > Duration::from_secs(secs) {
            let _ = child.kill();
            break;
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    child.wait_with_output().unwrap()
}

/// Exit code 2, every needle in stderr, no panic.
fn assert_input_error(o: &Output, needles: &[&str]) {
    let err = stderr(o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    for n in needles {
        assert!(err.contains(n), "{n:?} not in:\n{err}");
    }
}

/// The names in `dir`, sorted.
fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

fn no_temporaries(dir: &Path) {
    let left: Vec<String> = names(dir)
        .into_iter()
        .filter(|n| n.contains(".tmp"))
        .collect();
    assert!(
        left.is_empty(),
        "temporaries left in {}: {left:?}",
        dir.display()
    );
}

fn mkfifo(path: &Path) {
    let ok = Command::new("mkfifo").arg(path).status().unwrap().success();
    assert!(ok, "mkfifo {}", path.display());
}

#[cfg(unix)]
fn is_fifo(path: &Path) -> bool {
    use std::os::unix::fs::FileTypeExt;
    fs::symlink_metadata(path)
        .map(|m| m.file_type().is_fifo())
        .unwrap_or(false)
}

// ---- 1: angles beyond ±180° ------------------------------------------------

#[test]
fn angles_beyond_180_deg_are_refused_not_a_panic() {
    let tmp = TempDir::new().unwrap();
    let d = tmp.path();
    // Once a panic (capacity overflow in the plot's ticks).
    let w = write(
        d,
        "w.csv",
        "alpha_deg,cl,cd\n-1e25,0,0.01\n0,0,0.01\n5,0.5,0.01\n",
    );
    let svg = d.join("plot1.svg");
    let o = autorotor(&[
        "airfoil",
        "plot",
        path_str(&w),
        "--re",
        "1e6",
        "--out",
        path_str(&svg),
    ]);
    assert_input_error(&o, &["line 2", "outside −180° … 180°", "alpha_deg"]);
    assert!(!svg.exists());
    // `show` once printed "α range: -1e16° … 5°"; `extend` dropped the row.
    let w = write(
        d,
        "w2.csv",
        "alpha_deg,cl,cd\n-1e16,0,0.01\n0,0,0.01\n5,0.5,0.01\n",
    );
    assert_input_error(
        &autorotor(&["airfoil", "show", path_str(&w), "--re", "1e6"]),
        &["line 2", "outside −180° … 180°"],
    );
    let w = write(
        d,
        "w3.csv",
        "alpha_deg,cl,cd\n0,0,0.01\n5,0.5,0.01\n181,0,0.02\n",
    );
    let out = d.join("ext.csv");
    assert_input_error(
        &autorotor(&[
            "airfoil",
            "extend",
            path_str(&w),
            "--re",
            "1e6",
            "--out",
            path_str(&out),
        ]),
        &["line 4", "α = 181°"],
    );
    // XFOIL.
    let fixture = fs::read_to_string(
        Path::new(ROOT).join("crates/autorotor-core/tests/fixtures/airfoils/naca0012_re1e6.xfoil"),
    )
    .unwrap();
    let bad = fixture.replacen("   1.000   0.1076", "   1e16    0.1076", 1);
    let pol = write(d, "far.pol", &bad);
    assert_input_error(
        &autorotor(&["airfoil", "show", path_str(&pol)]),
        &["far.pol", "line 14", "α = 1e16° is outside"],
    );
}

// ---- 2: special files at output paths --------------------------------------

#[cfg(unix)]
#[test]
fn special_files_at_output_paths_are_never_replaced() {
    let tmp = TempDir::new().unwrap();
    let d = tmp.path();
    let target = write(d, "target.csv", "keep me\n");
    let link = d.join("link.csv");
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let fifo = d.join("fifo.csv");
    mkfifo(&fifo);
    let fifo_svg = d.join("fifo.svg");
    mkfifo(&fifo_svg);
    let fifo_png = d.join("fifo.png");
    let link_svg = d.join("link.svg");
    std::os::unix::fs::symlink(&target, &link_svg).unwrap();
    let cases: Vec<(Vec<&str>, &Path, &str)> = vec![
        (
            vec![
                "airfoil",
                "convert",
                "naca0012",
                "--to",
                "csv",
                "--out",
                path_str(&link),
            ],
            &link,
            "is a symbolic link",
        ),
        (
            vec![
                "airfoil",
                "convert",
                "naca0012",
                "--to",
                "csv",
                "--out",
                path_str(&fifo),
            ],
            &fifo,
            "is not a regular file",
        ),
        (
            vec![
                "airfoil",
                "extend",
                ATTACHED,
                "--re",
                "5e5",
                "--out",
                path_str(&fifo),
            ],
            &fifo,
            "is not a regular file",
        ),
        (
            vec![
                "airfoil",
                "extend",
                ATTACHED,
                "--re",
                "5e5",
                "--out",
                path_str(&link),
            ],
            &link,
            "is a symbolic link",
        ),
        (
            vec!["airfoil", "plot", "naca0012", "--out", path_str(&fifo_svg)],
            &fifo_svg,
            "is not a regular file",
        ),
        (
            vec!["airfoil", "plot", "naca0012", "--out", path_str(&link_svg)],
            &link_svg,
            "is a symbolic link",
        ),
        // The CSV beside the plot is a FIFO.
        (
            vec!["airfoil", "plot", "naca0012", "--out", path_str(&fifo_png)],
            &fifo,
            "is not a regular file",
        ),
    ];
    for (args, path, needle) in cases {
        let o = autorotor(&args);
        assert_input_error(&o, &[needle, path_str(path)]);
        assert!(
            fs::symlink_metadata(path).unwrap().file_type().is_symlink() || is_fifo(path),
            "{args:?} replaced {}",
            path.display()
        );
    }
    assert_eq!(fs::read_to_string(&target).unwrap(), "keep me\n");
    assert!(!fifo_png.exists());
    no_temporaries(d);

    // Inside `simulate --out DIR`: a FIFO as history.csv, a link as the
    // resolved config; the outputs of `trim`-like commands go the same way.
    let config = write(d, "base.toml", BASE);
    for (name, make) in [
        ("history.csv", 0),
        ("config.resolved.toml", 1),
        ("summary.json", 0),
    ] {
        let out = d.join(format!("out-{name}"));
        fs::create_dir(&out).unwrap();
        let special = out.join(name);
        if make == 0 {
            mkfifo(&special);
        } else {
            std::os::unix::fs::symlink(&target, &special).unwrap();
        }
        let o = autorotor(&["simulate", path_str(&config), "--out", path_str(&out)]);
        assert_input_error(&o, &[name]);
        assert!(
            is_fifo(&special)
                || fs::symlink_metadata(&special)
                    .unwrap()
                    .file_type()
                    .is_symlink(),
            "{name} replaced"
        );
        no_temporaries(&out);
    }
    // The steady commands refuse before computing.
    let out = d.join("out-trim");
    fs::create_dir(&out).unwrap();
    mkfifo(&out.join("trim.json"));
    let o = autorotor(&["trim", path_str(&config), "--out", path_str(&out)]);
    assert_input_error(&o, &["trim.json", "is not a regular file"]);
    assert!(is_fifo(&out.join("trim.json")));
    assert_eq!(fs::read_to_string(&target).unwrap(), "keep me\n");
}

/// A file-size limit (`ulimit -f`) once killed `simulate` mid-write and left a
/// truncated config.resolved.toml that no longer parsed: now the write fails
/// with an I/O error (exit 2) and leaves no partial file.
#[cfg(unix)]
#[test]
fn a_file_size_limit_leaves_no_truncated_output() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "base.toml", BASE);
    let out = tmp.path().join("out");
    let o = Command::new("sh")
        .arg("-c")
        .arg("ulimit -f 1 && exec \"$0\" simulate \"$1\" --out \"$2\"")
        .arg(BIN)
        .arg(&config)
        .arg(&out)
        .env("NO_COLOR", "1")
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("cannot write"), "{}", stderr(&o));
    // Whatever is there parses (config.resolved.toml is smaller than the limit
    // on some shells); nothing is half-written.
    if let Ok(text) = fs::read_to_string(out.join("config.resolved.toml")) {
        assert!(text.parse::<toml::Table>().is_ok(), "truncated:\n{text}");
    }
    for f in ["history.csv", "azimuth.csv", "summary.json"] {
        assert!(!out.join(f).exists(), "{f}");
    }
    no_temporaries(&out);
}

// ---- 3: interrupted and stopped runs --------------------------------------

/// Start a long `simulate`, wait until it is writing, send `signal` with
/// `kill`, and return its exit status and output folder.
#[cfg(unix)]
fn interrupted_simulate(signal: &str) -> (Option<i32>, TempDir) {
    let tmp = TempDir::new().unwrap();
    let config = write(
        tmp.path(),
        "long.toml",
        &BASE.replace("duration_s = 0.05", "duration_s = 1000.0"),
    );
    let out = tmp.path().join("out");
    let mut child = Command::new(BIN)
        .args(["simulate", path_str(&config), "--out", path_str(&out)])
        .env("NO_COLOR", "1")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    // Writing has begun once the temporary history exists.
    let start = Instant::now();
    let writing = |out: &Path| {
        out.is_dir()
            && names(out)
                .iter()
                .any(|n| n.starts_with(".history.csv.") && n.contains(".tmp"))
    };
    while !writing(&out) && start.elapsed() < Duration::from_secs(20) {
        std::thread::sleep(Duration::from_millis(20));
    }
    std::thread::sleep(Duration::from_millis(300));
    let sent = Command::new("kill")
        .arg(format!("-{signal}"))
        .arg(child.id().to_string())
        .status()
        .unwrap();
    assert!(sent.success());
    let status = child.wait().unwrap();
    (status.code(), tmp)
}

#[cfg(unix)]
#[test]
fn an_interrupted_simulate_leaves_nothing_that_looks_complete() {
    for (signal, code) in [("TERM", 143), ("INT", 130)] {
        let (got, tmp) = interrupted_simulate(signal);
        assert_eq!(got, Some(code), "SIG{signal}");
        let out = tmp.path().join("out");
        for f in ["history.csv", "azimuth.csv", "summary.json"] {
            assert!(!out.join(f).exists(), "SIG{signal}: {f} left behind");
        }
        no_temporaries(&out);
    }
    // The exit codes are documented.
    let help = String::from_utf8_lossy(&autorotor(&["simulate", "--help"]).stdout).into_owned();
    assert!(help.contains("130") && help.contains("143"), "{help}");
}

/// A run stopped by a numerical failure keeps its files, marked: its
/// summary says `"complete": false` and why; a whole run says `true`.
#[test]
fn a_stopped_run_is_marked_incomplete() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "runaway.toml", RUNAWAY_3FT);
    let out = tmp.path().join("out");
    let o = autorotor(&["simulate", path_str(&config), "--out", path_str(&out)]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let summary: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["complete"], false);
    assert!(
        summary["stopped"].as_str().unwrap().contains("tip speed"),
        "{summary}"
    );
    assert!(out.join("history.csv").is_file());
    // The safety verdict of a stopped run says it stopped.
    assert_eq!(summary["safety"]["verdict"], "unsafe", "{summary}");
    assert_eq!(
        summary["safety"]["findings"][0]["rule"], "stopped",
        "{summary}"
    );
    no_temporaries(&out);

    let config = write(tmp.path(), "base.toml", BASE);
    let out = tmp.path().join("ok");
    let o = autorotor(&["simulate", path_str(&config), "--out", path_str(&out)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let summary: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["complete"], true);
    assert_eq!(
        names(&out),
        [
            "azimuth.csv",
            "config.resolved.toml",
            "history.csv",
            "revolutions.csv",
            "summary.json"
        ]
    );
}

// ---- 4: rows with a missing column -----------------------------------------

#[test]
fn rows_with_a_missing_value_are_refused_not_shifted() {
    let tmp = TempDir::new().unwrap();
    let d = tmp.path();
    let fixtures = Path::new(ROOT).join("crates/autorotor-core/tests/fixtures/airfoils");
    // AeroDyn: `10.0 0.0135 0.0 -2.0` (Cl missing) was read as Cl = 0.0135.
    let aerodyn = fs::read_to_string(fixtures.join("two_tables.aerodyn.dat")).unwrap();
    let row = "    10.0   0.95    0.0135  0.0    -2.0";
    assert!(aerodyn.contains(row));
    let bad = aerodyn.replacen(row, "    10.0   0.0135  0.0    -2.0", 1);
    let line = 1 + bad
        .lines()
        .position(|l| l.trim() == "10.0   0.0135  0.0    -2.0")
        .unwrap();
    let f = write(d, "shifted.dat", &bad);
    assert_input_error(
        &autorotor(&["airfoil", "show", path_str(&f)]),
        &[
            "shifted.dat",
            &format!("line {line}"),
            "expected 5 values (alpha, Cl, Cd[, Cm, …])",
        ],
    );
    // XFOIL: a row without CL was read with cl = CD.
    let xfoil = fs::read_to_string(fixtures.join("naca0012_re1e6.xfoil")).unwrap();
    let row = "   2.000   0.2147   0.00584   0.00204   0.0028   0.4722   0.8661";
    assert!(xfoil.contains(row));
    let bad = xfoil.replacen(
        row,
        "   2.000   0.00584   0.00204   0.0028   0.4722   0.8661",
        1,
    );
    let f = write(d, "shifted.pol", &bad);
    assert_input_error(
        &autorotor(&["airfoil", "show", path_str(&f)]),
        &[
            "shifted.pol",
            "line 15",
            "expected 7 numbers, one per column of the header on line 11",
            "alpha cl cd cdp cm top_xtr bot_xtr",
        ],
    );
}

// ---- 8 and 12: oversized and non-regular inputs, long snippets -------------

#[cfg(unix)]
#[test]
fn inputs_must_be_regular_files_within_the_size_caps() {
    let tmp = TempDir::new().unwrap();
    let d = tmp.path();
    let out = d.join("out");
    let start = Instant::now();
    // /dev/zero once grew without bound.
    assert_input_error(
        &autorotor_within(&["simulate", "/dev/zero", "--out", path_str(&out)], 10),
        &["/dev/zero", "is not a regular file"],
    );
    assert_input_error(
        &autorotor(&["simulate", path_str(d), "--out", path_str(&out)]),
        &["is a directory"],
    );
    let big = write(
        d,
        "big.toml",
        &format!("{BASE}\n{}", "# padding\n".repeat(440_000)),
    );
    assert_input_error(
        &autorotor(&["simulate", path_str(&big), "--out", path_str(&out)]),
        &["big.toml", "is larger than the limit of 4 MiB"],
    );
    assert!(!out.exists());
    // Airfoil files: `show` and a config's table.
    for (path, needle) in [
        ("/dev/null", "is not a regular file"),
        (path_str(d), "is a directory"),
    ] {
        assert_input_error(&autorotor(&["airfoil", "show", path]), &[path, needle]);
        let config = write(
            d,
            "table.toml",
            &BASE.replace(
                "[numerics]",
                &format!(
                    "[airfoil]\nkind = \"table\"\nfiles = [{{ path = \"{path}\", re = 1e6 }}]\n\n[numerics]"
                ),
            ),
        );
        let o = autorotor(&["simulate", path_str(&config), "--out", path_str(&out)]);
        assert_input_error(&o, &["airfoil.files[0].path", needle]);
        assert!(!stderr(&o).contains("not found"), "{}", stderr(&o));
    }
    let huge = d.join("huge.csv");
    {
        let mut text = String::from("alpha_deg,cl,cd\n");
        let row = "0,0,0.01\n";
        text.push_str(&"# filler comment line of the oversized airfoil file\n".repeat(400_000));
        text.push_str(row);
        fs::write(&huge, text).unwrap();
    }
    assert!(fs::metadata(&huge).unwrap().len() > 16 << 20);
    assert_input_error(
        &autorotor(&["airfoil", "show", path_str(&huge), "--re", "1e6"]),
        &["huge.csv", "is larger than the limit of 16 MiB"],
    );
    assert!(start.elapsed() < Duration::from_secs(10));
}

/// A 3 MB value once took minutes and printed the whole line in the snippet.
#[test]
fn huge_values_are_cut_in_error_snippets() {
    let tmp = TempDir::new().unwrap();
    let long = "x".repeat(3_000_000);
    let config = write(
        tmp.path(),
        "long.toml",
        &BASE.replace(
            "airspeed_m_s = 36.48",
            &format!("airspeed_m_s = \"{long}\""),
        ),
    );
    let start = Instant::now();
    let o = autorotor(&[
        "simulate",
        path_str(&config),
        "--out",
        path_str(&tmp.path().join("out")),
    ]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{}", &err[..err.len().min(2000)]);
    assert!(err.len() < 5_000, "{} bytes of stderr", err.len());
    assert!(err.contains("maneuver.airspeed_m_s"), "{err}");
    assert!(err.contains('…'), "{err}");
    assert!(start.elapsed() < Duration::from_secs(10));
}

// ---- 12: extension options -------------------------------------------------

#[test]
fn extension_options_are_range_checked_with_their_units() {
    let tmp = TempDir::new().unwrap();
    let out = tmp.path().join("ext.csv");
    let cases: [(&str, &str, &[&str]); 5] = [
        (
            "--cd-max",
            "5000",
            &["--cd-max", "dimensionless", "0.5 to 3"],
        ),
        (
            "--blend-deg",
            "1e308",
            &["--blend-deg", "degrees", "0 to 30"],
        ),
        (
            "--flat-plate-deg",
            "400",
            &["--flat-plate-deg", "degrees", "> 0 and ≤ 90"],
        ),
        (
            "--step-deg",
            "1e-9",
            &["--step-deg", "degrees", "0.06 to 10"],
        ),
        (
            "--stall-deg",
            "10:20",
            &["--stall-deg", "-90 ≤ NEG < 0 < POS ≤ 90"],
        ),
    ];
    for (flag, value, needles) in cases {
        let o = autorotor(&[
            "airfoil",
            "extend",
            ATTACHED,
            "--re",
            "5e5",
            flag,
            value,
            "--out",
            path_str(&out),
        ]);
        assert_input_error(&o, needles);
        let o = autorotor(&[
            "airfoil",
            "convert",
            ATTACHED,
            "--re",
            "5e5",
            "--extend",
            "--to",
            "csv",
            flag,
            value,
            "--out",
            path_str(&out),
        ]);
        assert_input_error(&o, needles);
    }
    assert!(!out.exists());
}
