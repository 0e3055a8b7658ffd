# The base: `kubectl apply -k deploy/k8s/base` (or `kustomize build deploy/k8s/base`). The
# overlays in ../overlays change what a deployment needs without copying these files.
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - deployment.yaml
  - service.yaml
  - hpa.yaml
  - pdb.yaml
# The image of this version (Cargo.toml's; deploy/Dockerfile says how to tag it): a fixed tag,
# so IfNotPresent never keeps a stale `latest`.
images:
  - name: maip
    newTag: 0.1.0
