//! The per-step traffic-light states written by `<timedEvent type="SaveTLSStates">`.

use std::io::BufRead;

use super::SimError;
use super::xml::{Attrs, Node, walk};
use crate::scene::DT;

/// State strings of one traffic light, indexed by simulation step.
#[derive(Debug, Clone, Default)]
pub struct TlsStates {
    by_step: Vec<Option<String>>,
}

impl TlsStates {
    pub fn read<R: BufRead>(source: &str, input: R, tl: &str) -> Result<Self, SimError> {
        let mut by_step: Vec<Option<String>> = Vec::new();
        walk(source, input, |node| {
            if let Node::Open(e) = node
                && e.name().as_ref() == "tlsState"
            {
                let a = Attrs::new(source, e)?;
                if a.str("id")? == tl {
                    let step = step_of(a.f64("time")?);
                    if by_step.len() <= step {
                        by_step.resize(step + 1, None);
                    }
                    by_step[step] = Some(a.str("state")?.to_owned());
                }
            }
            Ok(())
        })?;
        Ok(Self { by_step })
    }

    /// The state at simulation step `step`, if it was written.
    pub fn at(&self, step: usize) -> Option<&str> {
        self.by_step.get(step).and_then(|s| s.as_deref())
    }
}

/// Simulation time (s) → step index at 5 Hz.
pub fn step_of(time: f64) -> usize {
    (time / DT).round() as usize
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn states_by_step_for_one_light() {
        let xml = r#"<tlsStates>
            <tlsState time="0.00" id="C" programID="0" phase="0" state="GGr"/>
            <tlsState time="0.20" id="C" programID="0" phase="0" state="GGr"/>
            <tlsState time="0.20" id="D" programID="0" phase="0" state="rrr"/>
            <tlsState time="0.40" id="C" programID="0" phase="1" state="yyr"/>
        </tlsStates>"#;
        let s = TlsStates::read("fixture", xml.as_bytes(), "C").unwrap();
        assert_eq!(s.at(0), Some("GGr"));
        assert_eq!(s.at(1), Some("GGr"));
        assert_eq!(s.at(2), Some("yyr"));
        assert_eq!(s.at(3), None);
        assert_eq!(step_of(3599.8), 17999);
    }
}
