# The merge after every shard of map-job.yaml finished: lx map --merge builds
# the coarser zoom levels, map.json and index.html in /lx/out/map. Kubernetes
# has no "after that Job" dependency; wait for the map Job first:
#   kubectl wait --for=condition=complete --timeout=24h job/lx-map && kubectl apply -f merge-job.yaml
# The merge fails (and says which shard is missing) if a shard did not finish.
apiVersion: batch/v1
kind: Job
metadata:
  name: lx-map-merge
  labels:
    app.kubernetes.io/name: lxengine
    app.kubernetes.io/component: merge
spec:
  backoffLimit: 2
  ttlSecondsAfterFinished: 604800
  template:
    metadata:
      labels:
        app.kubernetes.io/name: lxengine
        app.kubernetes.io/component: merge
    spec:
      restartPolicy: Never
      containers:
        - name: lx
          image: lxengine:latest     # the same image as map-job.yaml
          imagePullPolicy: IfNotPresent
          command: ["lx", "map", "--merge", "/lx/out/map"]
          resources:
            requests: {cpu: "1", memory: 1Gi}
            limits: {memory: 2Gi}
          volumeMounts:
            - {name: shared, mountPath: /lx}
      volumes:
        - name: shared
          persistentVolumeClaim:
            claimName: lx-shared
