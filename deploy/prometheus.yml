# Scrapes the service's Prometheus endpoint (series prefixed maip_).
global:
  scrape_interval: 5s
scrape_configs:
  - job_name: maip
    metrics_path: /metrics
    static_configs:
      - targets: ["maip:8080"]
