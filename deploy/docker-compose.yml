# The service and a Prometheus scraping its /metrics. From the repository root:
#
#     docker compose -f deploy/docker-compose.yml up --build
#
# Then: http://localhost:8080/v1/model, gRPC on localhost:50051, Prometheus on :9090.
services:
  maip:
    build:
      context: ..
      dockerfile: deploy/Dockerfile
    image: maip:latest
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
