# Stateless replicas: each loads the shipped model and map at start-up and caches the map's
# static features; readiness turns true only after that, and false first on SIGTERM.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: maip
  labels:
    app.kubernetes.io/name: maip
spec:
  replicas: 2
  selector:
    matchLabels:
      app.kubernetes.io/name: maip
  template:
    metadata:
      labels:
        app.kubernetes.io/name: maip
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "8080"
        prometheus.io/path: /metrics
    spec:
      # preStop (5 s, so the endpoints controller stops routing here) + the drain
      # (MAIP_GRACE_PERIOD_S = 10 s) stay below this.
      terminationGracePeriodSeconds: 30
      # The "restricted" pod security standard: non-root, no privilege escalation, every
      # capability dropped, the runtime's seccomp profile; the root file system read-only
      # with the map store its one writable volume. The server needs no API access.
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      volumes:
        # Maps registered at run time (with MAIP_ADMIN_TOKEN set), per pod. Replicas that
        # should share registrations mount one ReadWriteMany volume here instead (they
        # rescan it every MAIP_MAP_STORE_RESCAN_S).
        - name: map-store
          emptyDir:
            sizeLimit: 256Mi
      containers:
        - name: maip
          image: maip:0.1.0
          imagePullPolicy: IfNotPresent
          ports:
            - name: http
              containerPort: 8080
            - name: grpc
              containerPort: 50051
          env:
            - name: MAIP_GRACE_PERIOD_S
              value: "10"
            - name: MAIP_MAX_CONCURRENT_REQUESTS
              value: "64"
          startupProbe:
            httpGet:
              path: /v2/health/ready
              port: http
            periodSeconds: 2
            failureThreshold: 60
          readinessProbe:
            httpGet:
              path: /v2/health/ready
              port: http
            periodSeconds: 5
            failureThreshold: 2
          livenessProbe:
            httpGet:
              path: /v2/health/live
              port: http
            periodSeconds: 10
            failureThreshold: 3
          lifecycle:
            preStop:
              exec:
                command: ["sleep", "5"]
          resources:
            # The engine runs its model worker on one thread and rasterises on the others:
            # two cores is what the README's figures were measured on.
            requests:
              cpu: "2"
              memory: 512Mi
            limits:
              cpu: "2"
              memory: 1Gi
          volumeMounts:
            - name: map-store
              mountPath: /var/lib/maip/maps
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            runAsNonRoot: true
            capabilities:
              drop: ["ALL"]
            seccompProfile:
              type: RuntimeDefault
