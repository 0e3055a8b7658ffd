use maip::map::Net;

use super::SumoArgs;

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    sumo: SumoArgs,
}

pub fn run(a: Args) -> anyhow::Result<()> {
    let (sumo, scenario) = a.sumo.load()?;
    let Some(netccfg) = &scenario.netccfg else {
        anyhow::bail!(
            "scenario {} has no netccfg in its scenario.toml: its net ({}) came as it is, not \
             from plain-XML sources here, so there is nothing to rebuild it from",
            scenario.id,
            scenario.net.display()
        );
    };
    sumo.build_net(netccfg, &scenario.net)?;
    let net = Net::from_file(&scenario.net)?;
    tracing::info!(
        net = %scenario.net.display(),
        edges = net.edges.len(),
        lanes = net.lanes.len(),
        "network built"
    );
    Ok(())
}
