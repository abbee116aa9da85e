# A flypath render as a Kubernetes indexed Job: `completions` shards, `parallelism` at once,
# each pod renders shard JOB_COMPLETION_INDEX + 1 of FLYPATH_SHARD_COUNT (--shard auto) into
# a shared volume. FLYPATH_SHARD_COUNT must equal `completions`.
#   kubectl apply -f tools/renderfarm/kubernetes/flypath-job.yaml
#   kubectl get job flypath-render -w
# The image needs flypath and its runtime libraries (a Debian 12 image with the packages of
# tools/setup.sh); the scene, path and meshes are on the shared volume under /data.
apiVersion: batch/v1
kind: Job
metadata:
  name: flypath-render
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 4
  backoffLimitPerIndex: 2   # Kubernetes >= 1.28; a failed shard is retried and resumes
  template:
    spec:
      restartPolicy: Never
      terminationGracePeriodSeconds: 60   # SIGTERM first: finished frames are kept
      containers:
        - name: flypath
          image: registry.example.com/flypath:0.1.0
          command: ["flypath", "render", "/data/scenes/demo.yaml", "/data/paths/flythrough.yaml",
                    "-o", "/data/out/frames/frame_####.exr",
                    "--shard", "auto", "--resume", "--threads", "4"]
          env:
            - name: FLYPATH_SHARD_COUNT
              value: "8"
          resources:
            requests: {cpu: "4", memory: "4Gi"}
            limits: {memory: "8Gi"}
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: flypath-data   # ReadWriteMany (NFS, CephFS, ...): all pods write here
