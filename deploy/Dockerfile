# The MAIP prediction service: a cargo build stage and a slim Debian runtime with the shipped
# model and map. From the repository root:
#
#     docker build -f deploy/Dockerfile -t maip .
#     docker run --rm -p 8080:8080 -p 50051:50051 maip
#
# The wgpu variant (`--backend wgpu`; the runtime then carries Mesa's Vulkan drivers, which
# also serve as a software fallback without a GPU):
#
#     docker build -f deploy/Dockerfile --build-arg FEATURES=wgpu -t maip:wgpu .
#     docker run --rm --device /dev/dri -e MAIP_BACKEND=wgpu -p 8080:8080 -p 50051:50051 maip:wgpu

ARG RUST_VERSION=1.90
ARG DEBIAN=bookworm

FROM rust:${RUST_VERSION}-slim-${DEBIAN} AS build
ARG FEATURES=""
WORKDIR /src
COPY . .
# protoc comes from protoc-bin-vendored: nothing to install.
RUN cargo build --release --locked -p maip -p maip-client --bins \
        ${FEATURES:+--features maip/${FEATURES}} \
    && cp target/release/maip target/release/maip-client /usr/local/bin/

FROM debian:${DEBIAN}-slim AS runtime
ARG FEATURES=""
RUN if [ "${FEATURES}" = "wgpu" ]; then \
        apt-get update \
        && apt-get install -y --no-install-recommends mesa-vulkan-drivers libvulkan1 \
        && rm -rf /var/lib/apt/lists/*; \
    fi \
    && useradd --system --uid 10001 --no-create-home --home-dir /opt/maip maip \
    && mkdir -p /var/lib/maip/maps && chown 10001 /var/lib/maip/maps
COPY --from=build /usr/local/bin/maip /usr/local/bin/maip-client /usr/local/bin/
WORKDIR /opt/maip
COPY models/maip-family models/maip-family
COPY scenarios scenarios
USER 10001
ENV MAIP_HOST=0.0.0.0 \
    MAIP_HTTP_PORT=8080 \
    MAIP_GRPC_PORT=50051 \
    MAIP_MODEL=/opt/maip/models/maip-family \
    MAIP_MAPS=/opt/maip/scenarios \
    MAIP_MAP_STORE=/var/lib/maip/maps \
    MAIP_GRACE_PERIOD_S=10 \
    MAIP_LOG_JSON=true
# Maps registered at run time (with MAIP_ADMIN_TOKEN set): mount a volume to keep them.
VOLUME /var/lib/maip/maps
EXPOSE 8080 50051
# gRPC health (SERVING once the model is loaded and every map cached); no curl needed.
HEALTHCHECK --interval=10s --timeout=3s --start-period=30s --retries=3 \
    CMD ["maip", "health", "--addr", "127.0.0.1:50051"]
ENTRYPOINT ["maip", "serve"]
