use anyhow::Context;
use maip::serve::{Settings, server};

pub fn run(settings: Settings) -> anyhow::Result<()> {
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .thread_name("maip-io")
        .build()
        .context("starting the async runtime")?;
    runtime.block_on(async {
        let running = server::start(&settings).await?;
        running.serve_until(server::signal()).await;
        Ok(())
    })
}
