# The same enumeration as a Kubernetes Indexed Job: pod k runs shard k/N
# (JOB_COMPLETION_INDEX is set by Kubernetes in Indexed completion mode).
# Replace the image (any image with the `ics` binary), the part and the
# volume (a ReadWriteMany claim shared by the pods and the merge step).
# kubectl apply -f fixture-indexed-job.yaml; kubectl wait --for=condition=complete job/ics-fixture
# then merge: ics fixture merge /shards/shard-*.jsonl --jsonl fixtures.jsonl
apiVersion: batch/v1
kind: Job
metadata:
  name: ics-fixture
spec:
  completionMode: Indexed
  completions: 100        # N: the number of shards
  parallelism: 100        # pods running at the same time
  backoffLimit: 6         # a shard is deterministic: a retried pod rewrites the same file
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: registry.example.com/ics:latest
          resources:
            requests: {cpu: "1", memory: 512Mi}
            limits: {cpu: "1", memory: 2Gi}
          env:
            - name: N
              value: "100"   # keep equal to completions
            - name: RAYON_NUM_THREADS
              value: "1"
          command: ["sh", "-c"]
          args:
            - >-
              exec ics fixture /parts/block.stl --grid 8 --pitch 25 --heights 6
              --height-step 10 --locator-radius 6 --quiet
              --shard "$JOB_COMPLETION_INDEX/$N" --jsonl "/shards/shard-$JOB_COMPLETION_INDEX.jsonl"
          volumeMounts:
            - {name: shards, mountPath: /shards}
            - {name: parts, mountPath: /parts, readOnly: true}
      volumes:
        - name: shards
          persistentVolumeClaim: {claimName: ics-shards}
        - name: parts
          configMap: {name: ics-parts}   # kubectl create configmap ics-parts --from-file=block.stl
