# lx map, one shard per pod: an Indexed Job of N completions; the pod of index
# I (JOB_COMPLETION_INDEX, set by Kubernetes in every pod of an Indexed Job)
# renders --shard I/N, writing its tiles under /lx/out/map/tiles and its
# bookkeeping under /lx/out/map/state on the shared volume (pvc.yaml).
# Then, once the Job is complete, merge-job.yaml (README.md):
#   kubectl apply -f map-job.yaml
#   kubectl wait --for=condition=complete --timeout=24h job/lx-map
#   kubectl apply -f merge-job.yaml
# Change the shard count in two places: completions and LX_SHARDS (a pod
# cannot read its Job's completions). A pod that is evicted or fails is
# started again (backoffLimit) and skips the tiles already finished.
apiVersion: batch/v1
kind: Job
metadata:
  name: lx-map
  labels:
    app.kubernetes.io/name: lxengine
    app.kubernetes.io/component: map
spec:
  completionMode: Indexed
  completions: 8          # N shards: keep equal to LX_SHARDS below
  parallelism: 4          # pods running at once
  backoffLimit: 8         # restarts over all indexes before the Job fails
  ttlSecondsAfterFinished: 604800
  template:
    metadata:
      labels:
        app.kubernetes.io/name: lxengine
        app.kubernetes.io/component: map
    spec:
      restartPolicy: Never   # a failed pod is replaced by a new one (same index)
      containers:
        - name: lx
          image: lxengine:latest     # placeholder: the image built as README.md says, pushed where the cluster pulls
          imagePullPolicy: IfNotPresent
          env:
            - name: LX_SHARDS
              value: "8"              # = completions
            - name: LX_OUT
              value: /lx/out/map
            - name: LX_DATA_ARGS      # data options, split at spaces
              value: "--openmw-cfg /lx/data/openmw.cfg"
            - name: LX_MAP_ARGS       # render options
              value: "--px-per-cell 256 --renderer raster"
            - name: LX_CPUS           # = the cpu request: --threads of the ray tracer, llvmpipe's threads
              valueFrom:
                resourceFieldRef: {resource: requests.cpu, divisor: "1"}
          command: ["/bin/sh", "-c"]
          args:
            - |
              set -eu
              : "${LP_NUM_THREADS:=$LX_CPUS}"; export LP_NUM_THREADS
              echo "lx map shard $JOB_COMPLETION_INDEX/$LX_SHARDS on $(hostname), $LX_CPUS cpus"
              exec lx map $LX_DATA_ARGS $LX_MAP_ARGS --threads "$LX_CPUS" \
                --out "$LX_OUT" --shard "$JOB_COMPLETION_INDEX/$LX_SHARDS" --quiet
          resources:
            requests: {cpu: "2", memory: 2Gi}
            limits: {memory: 3Gi}
          volumeMounts:
            - {name: shared, mountPath: /lx}
      volumes:
        - name: shared
          persistentVolumeClaim:
            claimName: lx-shared
