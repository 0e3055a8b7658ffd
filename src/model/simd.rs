//! The instruction set the host loops (the sparse convolutions) are compiled for, chosen once
//! at start-up from what this CPU has.
//!
//! A release build without `-C target-cpu` compiles for baseline x86-64 (SSE2: four floats a
//! vector); the hot loops are also compiled, in the same binary, for AVX2 with FMA (eight)
//! and AVX-512 (sixteen: one vector for a 16-channel layer's accumulator), and the best one
//! the CPU has runs. The FMA paths fuse each multiply-add (one rounding instead of two), so
//! their sums differ from the portable path's by float rounding only (tested within 1e-5).
//! `MAIP_SIMD=portable|avx2|avx512` forces a path (never one the CPU lacks), to compare them.

use std::sync::OnceLock;

/// A compiled path of the host loops.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Simd {
    /// Baseline for the target (x86-64: SSE2), no fused multiply-add.
    Portable,
    /// AVX2 and FMA.
    Avx2,
    /// AVX-512 F and VL, with FMA.
    Avx512,
}

impl Simd {
    pub fn name(self) -> &'static str {
        match self {
            Self::Portable => "portable",
            Self::Avx2 => "avx2+fma",
            Self::Avx512 => "avx512",
        }
    }

    /// Whether this CPU can run the path.
    pub fn available(self) -> bool {
        match self {
            Self::Portable => true,
            #[cfg(target_arch = "x86_64")]
            Self::Avx2 => is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma"),
            #[cfg(target_arch = "x86_64")]
            Self::Avx512 => {
                Self::Avx2.available()
                    && is_x86_feature_detected!("avx512f")
                    && is_x86_feature_detected!("avx512vl")
            }
            #[cfg(not(target_arch = "x86_64"))]
            _ => false,
        }
    }

    /// Every path this CPU can run, the portable one first.
    pub fn all_available() -> Vec<Self> {
        [Self::Portable, Self::Avx2, Self::Avx512]
            .into_iter()
            .filter(|s| s.available())
            .collect()
    }

    /// The path the host loops take: `MAIP_SIMD` where it names one this CPU has, else the
    /// widest it has. Decided once.
    pub fn selected() -> Self {
        static SELECTED: OnceLock<Simd> = OnceLock::new();
        *SELECTED.get_or_init(|| {
            let best = *Self::all_available()
                .last()
                .expect("portable is always there");
            match std::env::var("MAIP_SIMD").ok().as_deref() {
                None | Some("") => best,
                Some(name) => match Self::all_available()
                    .into_iter()
                    .find(|s| s.name() == name || (name == "avx2" && *s == Self::Avx2))
                {
                    Some(s) => s,
                    None => {
                        tracing::warn!(
                            wanted = name,
                            running = best.name(),
                            "MAIP_SIMD names no path this CPU runs (portable, avx2, avx512)"
                        );
                        best
                    }
                },
            }
        })
    }
}
