name: noise_during_action
kind: noise
description: Talk not addressed to the robot is ignored; nothing is preempted and the task completes.
scene: {seed: 81, objects: [can, toy, basket]}
max_seconds: 30
timeline:
  - {at: 0.5, say: "Please pick up the can.", label: act}
  - {when: acting, delay: 1.0, say: "Honey, did you remember to call the plumber?", label: noise}
expect:
  - {type: ignored, after: noise}
  - {type: task_completed, after: act, task: "pick up the can", end_spoken: true, within_s: 25}
