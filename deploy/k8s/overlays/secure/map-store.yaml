# The map store every replica shares: a registration through the Service reaches one pod,
# which writes it here; the others find it on their next rescan (MAIP_MAP_STORE_RESCAN_S), so
# no replica answers 404 for a map another one registered. ReadWriteMany: a file system
# several nodes mount at once (NFS, CephFS, EFS, Azure Files, Filestore); name its storage
# class if the cluster's default is not one.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: maip-maps
  labels:
    app.kubernetes.io/name: maip
spec:
  accessModes: ["ReadWriteMany"]
  resources:
    requests:
      storage: 1Gi
