//! The verify binary fails closed: without the FMUs (`--no-fmu`) the requirements whose
//! acceptance text needs them are "not evaluated" and the run exits non-zero, unless
//! `--allow-partial`; the report names the missing FMU evidence.

use std::process::Command;

fn verify(extra: &[&str], out: &str) -> (std::process::ExitStatus, String, serde_json::Value) {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(out);
    let o = Command::new(env!("CARGO_BIN_EXE_verify"))
        .args(["--test-config", "--no-fmu", "--out"])
        .arg(&dir)
        .args(extra)
        .output()
        .expect("verify runs");
    let json = std::fs::read_to_string(dir.join("report.json")).expect("report written");
    (
        o.status,
        String::from_utf8_lossy(&o.stderr).into_owned(),
        serde_json::from_str(&json).expect("report parses"),
    )
}

#[test]
fn no_fmu_exits_non_zero_unless_partial_is_allowed() {
    let (status, stderr, report) = verify(&[], "verify-no-fmu");
    assert!(!status.success(), "{stderr}");
    assert!(
        stderr.contains("R-BW not evaluated") && stderr.contains("R-TREMOR not evaluated"),
        "{stderr}"
    );
    for q in report["requirements"].as_array().unwrap() {
        let id = q["id"].as_str().unwrap();
        let blocked = q["missing"].as_array().is_some_and(|m| {
            m.iter()
                .any(|m| m["blocks_verdict"] == true && m["reason"].as_str().unwrap().contains("--no-fmu"))
        });
        // The register's `fmu = "required"` entries.
        let required = ["R-BW", "R-TREMOR", "R-DRIFT-REST", "R-TREMOR-DB", "R-RES-E2E-DB"];
        assert_eq!(blocked, required.contains(&id), "{id}: {q}");
        assert_eq!(q["verdict"] == "not_evaluated", blocked, "{id}");
    }
    let (status, stderr, _) = verify(&["--allow-partial"], "verify-no-fmu-partial");
    assert!(status.success(), "{stderr}");
}
