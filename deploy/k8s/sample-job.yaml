# Optional: writes lx's own sample data set (lxsample.esm, lxsample_patch.esp,
# lxsample.bsa, openmw.cfg) once into the shared volume, at /lx/data, to try
# the map Jobs without game data. With real data, copy the Data Files and an
# openmw.cfg whose data= lines name their paths inside the pod (/lx/data/...)
# onto the volume instead.
#   kubectl apply -f sample-job.yaml
#   kubectl wait --for=condition=complete --timeout=5m job/lx-sample
apiVersion: batch/v1
kind: Job
metadata:
  name: lx-sample
  labels:
    app.kubernetes.io/name: lxengine
spec:
  backoffLimit: 2
  ttlSecondsAfterFinished: 86400
  template:
    metadata:
      labels:
        app.kubernetes.io/name: lxengine
    spec:
      restartPolicy: Never
      containers:
        - name: lx
          image: lxengine:latest     # the image built as README.md says; a registry path on a real cluster
          command: ["lx", "sample", "/lx/data"]
          resources:
            requests: {cpu: "100m", memory: 256Mi}
            limits: {memory: 512Mi}
          volumeMounts:
            - {name: shared, mountPath: /lx}
      volumes:
        - name: shared
          persistentVolumeClaim:
            claimName: lx-shared
