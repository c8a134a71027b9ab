name: task_completion_can
kind: task_completion
description: Pick up the can; the Active model says [END] once its image shows the task done.
scene: {seed: 200, objects: [can, toy, basket]}
max_seconds: 30
timeline:
  - {at: 0.5, say: "Please pick up the can.", label: act}
expect:
  - {type: task_completed, after: act, task: "pick up the can", end_spoken: true, within_s: 25}
