//! Finding the SUMO installation and running its programs.

use std::path::{Path, PathBuf};
use std::process::Command;

use super::SimError;

/// How a newcomer gets SUMO; every "not found" error says it.
pub const INSTALL_HINT: &str = "install the pinned SUMO (PyPI eclipse-sumo==1.28.0) into the project's \
virtual environment with `scripts/install-sumo.sh`, then `export SUMO_HOME=\"$(scripts/install-sumo.sh)\"` \
(the script is idempotent and prints the SUMO_HOME to use), or pass --sumo-home";

/// The SUMO version the data sets are made with: other versions give other traffic.
pub const PINNED_VERSION: &str = "1.28.0";

/// A SUMO installation (the directory SUMO_HOME names).
#[derive(Debug, Clone)]
pub struct Sumo {
    home: PathBuf,
    /// Read from `sumo --version` once, when located.
    version: String,
}

impl Sumo {
    /// `flag` (a --sumo-home value) wins over the SUMO_HOME environment variable.
    pub fn locate(flag: Option<&Path>) -> Result<Self, SimError> {
        let home = match flag {
            Some(p) => p.to_path_buf(),
            None => match std::env::var_os("SUMO_HOME") {
                Some(v) if !v.is_empty() => PathBuf::from(v),
                _ => {
                    return Err(SimError::SumoNotFound(format!(
                        "SUMO_HOME is not set; {INSTALL_HINT}"
                    )));
                }
            },
        };
        let mut this = Self {
            home,
            version: String::new(),
        };
        for bin in ["sumo", "netconvert"] {
            let p = this.bin(bin);
            if !p.is_file() {
                return Err(SimError::SumoNotFound(format!(
                    "{} does not exist (SUMO home {}); {INSTALL_HINT}",
                    p.display(),
                    this.home.display()
                )));
            }
        }
        // Another SUMO gives other traffic for the same seed (Debian's 1.15, say): refuse it
        // rather than record a data set nobody can reproduce.
        this.version = this.read_version()?;
        if this.version != PINNED_VERSION {
            return Err(SimError::SumoNotFound(format!(
                "{} is SUMO {}, but maip's data are made with SUMO {PINNED_VERSION}; {INSTALL_HINT}",
                this.home.display(),
                this.version
            )));
        }
        Ok(this)
    }

    /// The SUMO version, e.g. "1.28.0".
    pub fn version(&self) -> &str {
        &self.version
    }

    pub fn bin(&self, name: &str) -> PathBuf {
        self.home.join("bin").join(name)
    }

    /// The last word of `sumo --version`'s first line ("Eclipse SUMO sumo 1.28.0").
    fn read_version(&self) -> Result<String, SimError> {
        let out = self
            .command("sumo")
            .arg("--version")
            .output()
            .map_err(|e| SimError::Run {
                program: "sumo".into(),
                detail: e.to_string(),
            })?;
        let text = String::from_utf8_lossy(&out.stdout);
        let line = text.lines().next().unwrap_or_default().trim().to_owned();
        Ok(line.rsplit(' ').next().unwrap_or_default().to_owned())
    }

    pub fn command(&self, program: &str) -> Command {
        let mut c = Command::new(self.bin(program));
        c.env("SUMO_HOME", &self.home);
        c
    }

    /// Runs a prepared command; a non-zero exit becomes an error carrying SUMO's last words.
    pub fn run(&self, program: &str, cmd: &mut Command) -> Result<(), SimError> {
        tracing::debug!(?cmd, "running SUMO");
        let out = cmd.output().map_err(|e| SimError::Run {
            program: program.into(),
            detail: e.to_string(),
        })?;
        if !out.status.success() {
            let err = String::from_utf8_lossy(&out.stderr);
            let tail: Vec<&str> = err.lines().rev().take(8).collect();
            return Err(SimError::Run {
                program: program.into(),
                detail: format!(
                    "{} exited with {}: {}",
                    program,
                    out.status,
                    tail.into_iter().rev().collect::<Vec<_>>().join("\n")
                ),
            });
        }
        Ok(())
    }

    /// Builds a scenario's net from its plain-XML sources: `netconvert -c <netccfg> -o <out>`.
    pub fn build_net(&self, netccfg: &Path, out: &Path) -> Result<(), SimError> {
        let mut cmd = self.command("netconvert");
        cmd.arg("-c").arg(netccfg).arg("-o").arg(out);
        if let Some(dir) = netccfg.parent() {
            cmd.current_dir(dir);
        }
        self.run("netconvert", &mut cmd)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_installation_says_how_to_install() {
        let dir = tempfile::tempdir().unwrap();
        let err = Sumo::locate(Some(dir.path())).unwrap_err().to_string();
        assert!(err.contains("scripts/install-sumo.sh"), "{err}");
        assert!(err.contains("bin/sumo"), "{err}");
    }

    #[test]
    fn another_sumo_version_is_refused() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let bin = dir.path().join("bin");
        std::fs::create_dir(&bin).unwrap();
        for name in ["sumo", "netconvert"] {
            let p = bin.join(name);
            std::fs::write(&p, "#!/bin/sh\necho 'Eclipse SUMO sumo Version 1.15.0'\n").unwrap();
            std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o755)).unwrap();
        }
        let err = Sumo::locate(Some(dir.path())).unwrap_err().to_string();
        assert!(
            err.contains("is SUMO 1.15.0") && err.contains("1.28.0"),
            "{err}"
        );
    }
}
