# The service and a Prometheus scraping its /metrics. From the repository root:
#
#     MAIP_COMMIT="$(git rev-parse --short=12 HEAD)" docker compose -f deploy/docker-compose.yml up --build
#
# The container runs as the image's non-root user on a read-only root file system, with every
# capability dropped and no privilege escalation; registered maps go to the `maip-maps`
# volume, the one place it writes.
#
# Then: http://localhost:8080/v1/model, gRPC on localhost:50051, Prometheus on :9090.
services:
  maip:
    build:
      context: ..
      dockerfile: deploy/Dockerfile
      args:
        MAIP_COMMIT: ${MAIP_COMMIT:-}
    image: maip:0.1.0
    read_only: true
    cap_drop: [ALL]
    security_opt:
      - no-new-privileges:true
    volumes:
      - maip-maps:/var/lib/maip/maps
    ports:
      - "8080:8080"
      - "50051:50051"
    environment:
      MAIP_MAX_CONCURRENT_REQUESTS: "64"
      MAIP_QUEUE_CAPACITY: "64"
    # Above MAIP_GRACE_PERIOD_S (10): SIGTERM, drain, exit before the SIGKILL.
    stop_grace_period: 15s
    restart: unless-stopped
  prometheus:
    image: prom/prometheus:v3.1.0
    volumes:
      - ./prometheus.yml:/etc/prometheus/prometheus.yml:ro
    ports:
      - "9090:9090"
    depends_on:
      maip:
        condition: service_healthy
volumes:
  maip-maps:
