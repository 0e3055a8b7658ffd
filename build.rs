//! Embeds the commit the server was built from (`maip_build_info{commit}`, the start-up log):
//! `MAIP_COMMIT` where the build sets it (a container build has no `.git`), else `git
//! rev-parse`, else "unknown".

use std::process::Command;

fn main() {
    println!("cargo:rerun-if-env-changed=MAIP_COMMIT");
    println!("cargo:rerun-if-changed=.git/HEAD");
    // The branch's ref: its own file, or `packed-refs` where a fresh clone packed it (a
    // path that does not exist would rerun this on every build).
    if let Ok(head) = std::fs::read_to_string(".git/HEAD")
        && let Some(r) = head.trim().strip_prefix("ref: ")
    {
        let loose = format!(".git/{r}");
        match std::path::Path::new(&loose).exists() {
            true => println!("cargo:rerun-if-changed={loose}"),
            false => println!("cargo:rerun-if-changed=.git/packed-refs"),
        }
    }
    let commit = std::env::var("MAIP_COMMIT")
        .ok()
        .filter(|c| !c.is_empty())
        .or_else(|| {
            let out = Command::new("git")
                .args(["rev-parse", "--short=12", "HEAD"])
                .output()
                .ok()?;
            out.status
                .success()
                .then(|| String::from_utf8_lossy(&out.stdout).trim().to_owned())
        })
        .unwrap_or_else(|| "unknown".to_owned());
    println!("cargo:rustc-env=MAIP_COMMIT={commit}");
}
