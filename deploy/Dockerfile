# syntax=docker/dockerfile:1
# The MAIP prediction service: a cargo build stage and a slim Debian runtime with the shipped
# model and maps. From the repository root (BuildKit, the default builder since Docker 23):
#
#     docker build -f deploy/Dockerfile -t maip:0.1.0 --build-arg MAIP_COMMIT="$(git rev-parse --short=12 HEAD)" .
#     docker run --rm -p 8080:8080 -p 50051:50051 maip:0.1.0
#
# Tag images with the crate's version (Cargo.toml), not `latest`: the Kubernetes base and the
# compose file name that tag. MAIP_COMMIT (the build has no .git) goes into
# `maip_build_info{commit}` and the image's OCI labels.
#
# The wgpu variant (`--backend wgpu`; the runtime then carries Mesa's Vulkan drivers, which
# also serve as a software fallback without a GPU):
#
#     docker build -f deploy/Dockerfile --build-arg FEATURES=wgpu -t maip:wgpu .
#     docker run --rm --device /dev/dri -e MAIP_BACKEND=wgpu -p 8080:8080 -p 50051:50051 maip:wgpu
#
# FEATURES is a comma-separated list of maip's features: `--build-arg FEATURES=wgpu,flex`
# builds both GPU and flex backends in.
#
# Rebuilds: the crates.io registry and cargo's target directory are BuildKit cache mounts, so
# a change in src/ recompiles the workspace's own crates only, never the ~500 dependencies.
# Base images are pinned by digest (the index's, so every platform): the Rust toolchain this
# repository is built and tested with, 1.95.0, on Debian 12, and Debian 12's slim image of
# 2026-11-23. The digests are as docker-library's repo-info records them (deploy/README.md);
# to move on, `docker buildx imagetools inspect <tag>` prints a tag's digest now, e.g.
#     --build-arg RUNTIME_IMAGE=debian:bookworm-slim@sha256:<digest>

ARG RUST_IMAGE=rust:1.95.0-slim-bookworm@sha256:b8ecdb97c5b9c1ae058249f72710dbe33d4da19f7b8d911bd3c72e5f048af251
ARG RUNTIME_IMAGE=debian:bookworm-20261123-slim@sha256:e67eeead736ff7bbe258ef088bff683635c561b1fcfefad0806c1df4ab49ce0e

FROM ${RUST_IMAGE} AS build
ARG FEATURES=""
# Read by build.rs (maip_build_info{commit}).
ARG MAIP_COMMIT=""
WORKDIR /src
COPY . .
# protoc comes from protoc-bin-vendored: nothing to install. The `dist` profile strips the
# binaries (Cargo.toml); they are copied out of the cache mount in the same step.
RUN --mount=type=cache,target=/usr/local/cargo/registry,sharing=locked \
    --mount=type=cache,target=/src/target,sharing=locked \
    features="" \
    && for f in $(echo "${FEATURES}" | tr ',' ' '); do features="${features:+${features},}maip/${f}"; done \
    && cargo build --profile dist --locked -p maip -p maip-client --bin maip --bin maip-client \
        ${features:+--features "${features}"} \
    && cp target/dist/maip target/dist/maip-client /usr/local/bin/

FROM ${RUNTIME_IMAGE} AS runtime
ARG FEATURES=""
ARG MAIP_COMMIT=""
ARG VERSION=0.1.0
LABEL org.opencontainers.image.title="maip" \
      org.opencontainers.image.description="Multi-agent interactive trajectory prediction at urban intersections, as a gRPC and HTTP/JSON service" \
      org.opencontainers.image.version="${VERSION}" \
      org.opencontainers.image.revision="${MAIP_COMMIT}" \
      org.opencontainers.image.licenses="Apache-2.0" \
      org.opencontainers.image.source="https://github.com/maip/maip"
RUN case ",$(echo "${FEATURES}" | tr -d ' ')," in *,wgpu,*) \
        apt-get update \
        && apt-get install -y --no-install-recommends mesa-vulkan-drivers libvulkan1 \
        && rm -rf /var/lib/apt/lists/*;; \
    esac \
    && groupadd --system --gid 10001 maip \
    && useradd --system --uid 10001 --gid 10001 --no-create-home --home-dir /opt/maip maip \
    && mkdir -p /var/lib/maip/maps && chown 10001:10001 /var/lib/maip/maps
COPY --from=build /usr/local/bin/maip /usr/local/bin/maip-client /usr/local/bin/
WORKDIR /opt/maip
# What the server reads: the model it serves by default (192 KB) and the shipped maps (944 KB,
# their SUMO sources included).
COPY models/maip-family models/maip-family
COPY scenarios scenarios
USER 10001:10001
ENV MAIP_HOST=0.0.0.0 \
    MAIP_HTTP_PORT=8080 \
    MAIP_GRPC_PORT=50051 \
    MAIP_MODEL=/opt/maip/models/maip-family \
    MAIP_MAPS=/opt/maip/scenarios \
    MAIP_MAP_STORE=/var/lib/maip/maps \
    MAIP_GRACE_PERIOD_S=10 \
    MAIP_LOG_JSON=true
# Maps registered at run time (with MAIP_ADMIN_TOKEN set): mount a volume to keep them. The
# rest of the file system can be read-only.
VOLUME /var/lib/maip/maps
EXPOSE 8080 50051
# gRPC health (SERVING once the model is loaded and every map cached); no curl needed. It
# follows the server's MAIP_GRPC_PORT, and speaks TLS where MAIP_TLS_CERT is set.
HEALTHCHECK --interval=10s --timeout=3s --start-period=30s --retries=3 \
    CMD ["maip", "health"]
ENTRYPOINT ["maip", "serve"]
