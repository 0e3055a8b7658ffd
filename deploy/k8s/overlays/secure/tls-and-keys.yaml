apiVersion: apps/v1
kind: Deployment
metadata:
  name: maip
spec:
  template:
    metadata:
      annotations:
        prometheus.io/scheme: https
    spec:
      volumes:
        # Shared by every replica (map-store.yaml), not the base's emptyDir.
        - name: map-store
          emptyDir: null
          persistentVolumeClaim:
            claimName: maip-maps
        - name: tls
          secret:
            secretName: maip-tls
            defaultMode: 0440
      containers:
        - name: maip
          env:
            - name: MAIP_MAP_STORE_RESCAN_S
              value: "10"
            - name: MAIP_TLS_CERT
              value: /etc/maip/tls/tls.crt
            - name: MAIP_TLS_KEY
              value: /etc/maip/tls/tls.key
            - name: MAIP_API_KEY
              valueFrom:
                secretKeyRef:
                  name: maip-keys
                  key: api-keys
            - name: MAIP_ADMIN_TOKEN
              valueFrom:
                secretKeyRef:
                  name: maip-keys
                  key: admin-token
          volumeMounts:
            - name: tls
              mountPath: /etc/maip/tls
              readOnly: true
          startupProbe:
            httpGet:
              scheme: HTTPS
              path: /v2/health/ready
              port: http
          readinessProbe:
            httpGet:
              scheme: HTTPS
              path: /v2/health/ready
              port: http
          livenessProbe:
            httpGet:
              scheme: HTTPS
              path: /v2/health/live
              port: http
