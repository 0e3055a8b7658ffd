# Inference is CPU-bound: scale on CPU, slowly down so streams are not churned.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: maip
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: maip
  minReplicas: 2
  maxReplicas: 10
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
  behavior:
    scaleDown:
      stabilizationWindowSeconds: 300
