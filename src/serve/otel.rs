//! Traces over OTLP: with `--otlp-endpoint`, tracing's spans go through the OpenTelemetry SDK
//! (batched, on the SDK's own thread) to a collector over gRPC. A request is one trace:
//! its transport span (`http` / `grpc`, the client's `traceparent` its parent when it sends
//! one) and under it `validate`, `features` (rasterising and the host convolutions), `queue`,
//! `forward` (the batched pass that served it) and `answer`.
//!
//! Without an endpoint nothing here runs; [`adopt_remote_parent`] is then a no-op.

use axum::http::HeaderMap;
use opentelemetry::propagation::Extractor;
use opentelemetry::trace::TracerProvider as _;
use opentelemetry_otlp::WithExportConfig;
use tracing_opentelemetry::OpenTelemetrySpanExt;

#[derive(Debug, thiserror::Error)]
pub enum OtelError {
    #[error("the OTLP exporter for {endpoint}: {message}")]
    Exporter { endpoint: String, message: String },
    #[error("the exporter's runtime: {0}")]
    Runtime(std::io::Error),
}

/// The exporting pipeline; dropping it flushes what is buffered (at most the exporter's
/// timeout), then stops it.
pub struct Otel {
    provider: opentelemetry_sdk::trace::SdkTracerProvider,
    // Drives the tonic channel the exporter sends on; kept apart from the server's runtime
    // so exporting never competes with requests for its threads. Dropped last.
    _runtime: tokio::runtime::Runtime,
}

impl Drop for Otel {
    fn drop(&mut self) {
        if let Err(e) = self.provider.shutdown() {
            tracing::warn!(error = %e, "flushing the traces at exit");
        }
    }
}

/// Whether the environment names the service: `OTEL_SERVICE_NAME`, or `service.name=` among
/// `OTEL_RESOURCE_ATTRIBUTES`' comma-separated pairs (either non-empty).
fn names_service(service_name: Option<&str>, attributes: Option<&str>) -> bool {
    service_name.is_some_and(|s| !s.trim().is_empty())
        || attributes.is_some_and(|a| {
            a.split(',').any(|kv| {
                kv.split_once('=')
                    .is_some_and(|(k, v)| k.trim() == "service.name" && !v.trim().is_empty())
            })
        })
}

/// Starts exporting to `endpoint` (`http://collector:4317`) as service `maip`, or as
/// `OTEL_SERVICE_NAME` (or `service.name` in `OTEL_RESOURCE_ATTRIBUTES`) says (both add to the
/// resource); the tracer goes to a `tracing_opentelemetry` layer. W3C trace context is the
/// propagator.
pub fn start(endpoint: &str) -> Result<(Otel, opentelemetry_sdk::trace::Tracer), OtelError> {
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(1)
        .thread_name("maip-otlp")
        .enable_all()
        .build()
        .map_err(OtelError::Runtime)?;
    let exporter = {
        let _in = runtime.enter();
        opentelemetry_otlp::SpanExporter::builder()
            .with_tonic()
            .with_endpoint(endpoint)
            .build()
            .map_err(|e| OtelError::Exporter {
                endpoint: endpoint.to_owned(),
                message: e.to_string(),
            })?
    };
    let provider = opentelemetry_sdk::trace::SdkTracerProvider::builder()
        .with_batch_exporter(exporter)
        .with_resource({
            // The builder reads both variables; a name of ours would override theirs.
            let resource = opentelemetry_sdk::Resource::builder();
            let named = names_service(
                std::env::var("OTEL_SERVICE_NAME").ok().as_deref(),
                std::env::var("OTEL_RESOURCE_ATTRIBUTES").ok().as_deref(),
            );
            match named {
                true => resource.build(),
                false => resource.with_service_name("maip").build(),
            }
        })
        .build();
    let tracer = provider.tracer("maip");
    opentelemetry::global::set_text_map_propagator(
        opentelemetry_sdk::propagation::TraceContextPropagator::new(),
    );
    Ok((
        Otel {
            provider,
            _runtime: runtime,
        },
        tracer,
    ))
}

struct Headers<'a>(&'a HeaderMap);

impl Extractor for Headers<'_> {
    fn get(&self, key: &str) -> Option<&str> {
        self.0.get(key).and_then(|v| v.to_str().ok())
    }

    fn keys(&self) -> Vec<&str> {
        self.0.keys().map(|k| k.as_str()).collect()
    }
}

/// Makes the client's trace (`traceparent`, `tracestate`) the parent of `span`, where the
/// request carries one and traces are exported.
pub fn adopt_remote_parent(headers: &HeaderMap, span: &tracing::Span) {
    if !headers.contains_key("traceparent") {
        return;
    }
    let cx = opentelemetry::global::get_text_map_propagator(|p| p.extract(&Headers(headers)));
    // Fails only where no OpenTelemetry layer is installed (no endpoint): nothing to do.
    let _ = span.set_parent(cx);
}

#[cfg(test)]
mod tests {
    use super::names_service;

    /// An operator's service name wins over ours, from either variable.
    #[test]
    fn the_environment_names_the_service_when_it_says_so() {
        assert!(!names_service(None, None));
        assert!(names_service(Some("maip-eu-1"), None));
        assert!(!names_service(
            Some(" "),
            Some("deployment.environment=prod")
        ));
        assert!(names_service(None, Some("team=ml, service.name=predictor")));
        assert!(!names_service(
            None,
            Some("service.namespace=x,service.name=")
        ));
    }
}
