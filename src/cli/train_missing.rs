//! `maip train` in a build without the `train` feature: the subcommand is listed, takes any
//! arguments, and says how to get a build that trains (burn's autodiff and optimisers are left
//! out of serving builds).

#[derive(Debug, clap::Args)]
pub struct Args {
    /// What `maip train` takes; see `maip train --help` in a build with `--features train`.
    #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
    args: Vec<String>,
}

pub fn run(_: Args) -> anyhow::Result<()> {
    anyhow::bail!(
        "this maip was built without training (the `train` feature: burn's autodiff and \
         optimisers, which serving never uses); build one that trains with \
         `cargo run --release --features train -- train …`"
    )
}
