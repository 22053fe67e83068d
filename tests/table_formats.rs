//! `[airfoil] kind = "table"` reads every format the `airfoil` commands
//! read, through the same registry (`autorotor_core::airfoil::io`): the
//! shipped NACA 0012 converted to CSV, AeroDyn and C81 gives the same trim.

use std::fs;
use std::path::Path;
use std::process::{Command, Output};

use tempfile::TempDir;

const BIN: &str = env!("CARGO_BIN_EXE_autorotor");

fn autorotor(args: &[&str]) -> Output {
    let o = Command::new(BIN)
        .args(args)
        .output()
        .expect("run autorotor");
    assert_eq!(
        o.status.code(),
        Some(0),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

/// Thrust and aerodynamic torque of a fixed-rpm trim of the 3 ft model with
/// the table file `file` (its Reynolds number `re` when it has none).
fn trim_with(dir: &Path, file: &str, re: Option<f64>) -> (f64, f64) {
    let entry = match re {
        Some(re) => format!("{{ path = \"{file}\", re = {re:e} }}"),
        None => format!("{{ path = \"{file}\" }}"),
    };
    let config = dir.join(format!("{file}.toml"));
    fs::write(
        &config,
        format!(
            "preset = \"model-3ft\"\n[airfoil]\nkind = \"table\"\nfiles = [{entry}]\n\
             [numerics]\nstep_deg = 4.0\nlift_points = 10\ntip_points = 3\n\
             [initial]\nrotor_speed_rpm = 1500.0\n\
             [maneuver]\nairspeed_m_s = 18.288\nshaft_angle_deg = 10.0\n"
        ),
    )
    .unwrap();
    let out = dir.join(format!("{file}.out"));
    autorotor(&[
        "trim",
        config.to_str().unwrap(),
        "--rpm",
        "1500",
        "--out",
        out.to_str().unwrap(),
    ]);
    let json: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("trim.json")).unwrap()).unwrap();
    let t = &json["trim"];
    (
        t["thrust_n"].as_f64().unwrap(),
        t["aero_torque_nm"].as_f64().unwrap(),
    )
}

#[test]
fn table_sections_read_csv_aerodyn_and_c81_alike() {
    let tmp = TempDir::new().unwrap();
    let dir = tmp.path();
    let convert = |extra: &[&str], to: &str, name: &str| {
        let out = dir.join(name);
        let mut args = vec!["airfoil", "convert", "naca0012"];
        args.extend_from_slice(extra);
        args.extend_from_slice(&["--to", to, "--out", out.to_str().unwrap()]);
        autorotor(&args);
    };
    // Every Reynolds number: CSV (with a `re` column) and AeroDyn (one table per Re).
    convert(&[], "csv", "all.csv");
    convert(&[], "aerodyn", "all.dat");
    let csv = trim_with(dir, "all.csv", None);
    let aerodyn = trim_with(dir, "all.dat", None);
    // Both keep every digit of the shipped table: the same numbers.
    assert!(
        (aerodyn.0 / csv.0 - 1.0).abs() < 1e-9,
        "{aerodyn:?} vs {csv:?}"
    );
    assert!(
        (aerodyn.1 / csv.1 - 1.0).abs() < 1e-9,
        "{aerodyn:?} vs {csv:?}"
    );

    // One Reynolds number: CSV without a `re` column and C81, labelled in the config.
    convert(&["--re", "1e6"], "csv", "one.csv");
    convert(&["--re", "1e6"], "c81", "one.c81");
    let csv = trim_with(dir, "one.csv", None);
    let c81 = trim_with(dir, "one.c81", Some(1e6));
    // C81's 7-character fields keep 4 decimals of each coefficient: agreement
    // to 0.1 % (measured: 0.03 % in torque).
    assert!((c81.0 / csv.0 - 1.0).abs() < 1e-3, "{c81:?} vs {csv:?}");
    assert!((c81.1 / csv.1 - 1.0).abs() < 1e-3, "{c81:?} vs {csv:?}");
}

#[test]
fn a_table_file_of_unknown_format_names_the_formats() {
    let tmp = TempDir::new().unwrap();
    let dir = tmp.path();
    fs::write(dir.join("polar.txt"), "just some text\n").unwrap();
    let config = dir.join("c.toml");
    fs::write(
        &config,
        "preset = \"model-3ft\"\n[airfoil]\nkind = \"table\"\nfiles = [{ path = \"polar.txt\", re = 1e6 }]\n\
         [initial]\nrotor_speed_rpm = 1500.0\n[maneuver]\nairspeed_m_s = 18.288\nshaft_angle_deg = 10.0\n",
    )
    .unwrap();
    let o = Command::new(BIN)
        .args(["trim", config.to_str().unwrap(), "--rpm", "1500"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("airfoil.files[0].path"), "{err}");
    assert!(err.contains("cannot tell the airfoil format"), "{err}");
    assert!(err.contains("aerodyn"), "{err}");
}
