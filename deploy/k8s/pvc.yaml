# The shared volume of the lx map and lx batch Jobs: the data (an openmw.cfg
# and the Data Files it names, or lx's sample) and the output, seen by every
# shard's pod at once. ReadWriteMany: pods of one Job run on many nodes, so
# the storage class must offer it (NFS, CephFS, EFS, Azure Files, Filestore;
# on a one-node cluster ReadWriteOnce works too).
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: lx-shared
  labels:
    app.kubernetes.io/name: lxengine
spec:
  accessModes: ["ReadWriteMany"]
  # storageClassName: nfs-client      # a class of your cluster that offers ReadWriteMany
  resources:
    requests:
      storage: 20Gi
