# One Service for HTTP/JSON and gRPC. gRPC multiplexes every call of a client on one HTTP/2
# connection, which a connection-level (L4) balancer pins to one pod: use an HTTP/2-aware
# proxy (Envoy, Linkerd, an ingress with h2c backends; `appProtocol` tells them) or
# client-side balancing over the headless Service below.
apiVersion: v1
kind: Service
metadata:
  name: maip
  labels:
    app.kubernetes.io/name: maip
spec:
  selector:
    app.kubernetes.io/name: maip
  ports:
    - name: http
      port: 8080
      targetPort: http
      appProtocol: http
    - name: grpc
      port: 50051
      targetPort: grpc
      appProtocol: kubernetes.io/h2c
---
# Every ready pod's address in DNS, for gRPC clients balancing themselves
# (`dns:///maip-headless:50051` with round_robin).
apiVersion: v1
kind: Service
metadata:
  name: maip-headless
  labels:
    app.kubernetes.io/name: maip
spec:
  clusterIP: None
  selector:
    app.kubernetes.io/name: maip
  ports:
    - name: grpc
      port: 50051
      targetPort: grpc
      appProtocol: kubernetes.io/h2c
