use maip::map::Net;

use super::SumoArgs;

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    sumo: SumoArgs,
}

pub fn run(a: Args) -> anyhow::Result<()> {
    let (sumo, scenario) = a.sumo.load()?;
    sumo.build_net(&scenario.netccfg, &scenario.net)?;
    let net = Net::from_file(&scenario.net)?;
    tracing::info!(
        net = %scenario.net.display(),
        edges = net.edges.len(),
        lanes = net.lanes.len(),
        "network built"
    );
    Ok(())
}
