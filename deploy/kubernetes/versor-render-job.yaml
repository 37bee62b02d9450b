# A Kubernetes Indexed Job that renders one versor scene in shards: pod K of
# `completions` renders shard K into a volume every pod shares (a
# ReadWriteMany claim: NFS, CephFS, EFS, Filestore...). Each index is retried
# on its own (backoffLimitPerIndex) and --resume keeps what a failed attempt
# finished. When the Job completes:
#   kubectl run verify --rm -i --image=versor:0.1.0 ... -- versor verify /shared/out --scene /scenes/scene.toml
#
# The scene comes from the ConfigMap versor-scene (kubectl create configmap
# versor-scene --from-file=scene.toml). Change completions, parallelism and the
# N of --shard together. tests/kubernetes runs this command for every index.
apiVersion: batch/v1
kind: Job
metadata:
  name: versor-render
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimitPerIndex: 2
  maxFailedIndexes: 4
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: versor
          image: versor:0.1.0
          # The Job controller sets JOB_COMPLETION_INDEX; it is declared here too
          # so that $(JOB_COMPLETION_INDEX) below is expanded on every Kubernetes version.
          env:
            - name: JOB_COMPLETION_INDEX
              valueFrom:
                fieldRef:
                  fieldPath: metadata.annotations['batch.kubernetes.io/job-completion-index']
          command: ["versor", "render", "/scenes/scene.toml", "-o", "/shared/out", "--shard", "$(JOB_COMPLETION_INDEX)/4", "--resume", "-q"]
          resources:
            requests:
              cpu: "2"
              memory: 1Gi
          volumeMounts:
            - name: shared
              mountPath: /shared
            - name: scenes
              mountPath: /scenes
              readOnly: true
      volumes:
        - name: shared
          persistentVolumeClaim:
            claimName: versor-shared
        - name: scenes
          configMap:
            name: versor-scene
