name: task_completion_toy
kind: task_completion
description: Put the toy in the basket from the home pose; [END] is spoken once it is done.
scene: {seed: 300, objects: [toy, basket, can, plate]}
max_seconds: 30
timeline:
  - {at: 0.5, say: "Put the toy in the basket, please.", label: act}
expect:
  - {type: task_completed, after: act, task: "put the toy in the basket", end_spoken: true, within_s: 25}
