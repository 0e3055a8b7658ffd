# TLS on both ports, API keys for prediction and an admin token for map registration, from
# Secrets made beforehand:
#
#     kubectl create secret tls maip-tls --cert=server.pem --key=server.key
#     kubectl create secret generic maip-keys \
#         --from-literal=api-keys=key-one,key-two --from-literal=admin-token="$(openssl rand -hex 32)"
#     kubectl apply -k deploy/k8s/overlays/secure
#
# The probes then speak HTTPS (the kubelet does not verify the certificate); health and
# metrics need no key. With registration on, the replicas share one map store
# (map-store.yaml: a ReadWriteMany claim in place of the base's per-pod emptyDir).
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - ../../base
  - map-store.yaml
patches:
  - path: tls-and-keys.yaml
