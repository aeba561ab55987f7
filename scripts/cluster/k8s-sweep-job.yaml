# A Kubernetes Indexed Job: pod i (JOB_COMPLETION_INDEX, from 0) plans shard i+1 of 4 onto a
# shared volume; merge when the Job completes (docs/scale.md):
#   kubectl apply -f scripts/cluster/k8s-sweep-job.yaml
#   kubectl wait --for=condition=complete job/mhs-sweep --timeout=24h
#   then, in any pod on the volume: mhs bench merge /data/out/sweep /data/out/shard-*
# The image needs the mhs tool; the volume holds the cases (here /data/cases) and the output.
apiVersion: batch/v1
kind: Job
metadata:
  name: mhs-sweep
spec:
  completions: 4
  parallelism: 4
  completionMode: Indexed
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: sweep
          image: mhs:latest
          resources:
            requests: {cpu: "2"}
          command:
            - sh
            - -c
            - >-
              k=$((JOB_COMPLETION_INDEX + 1));
              mhs bench sweep /data/cases --jobs 2 --shard "$k/4" --out "/data/out/shard-$k"
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: mhs-data}
