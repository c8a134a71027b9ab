name: action_switching_toy_to_can
kind: action_switching
description: >
  While putting the toy in the basket the user switches to the can; retraction first, then
  the can is picked up.
scene: {seed: 41, objects: [can, toy, basket]}
max_seconds: 45
timeline:
  - {at: 0.5, say: "Put the toy in the basket.", label: first}
  - {when: acting, delay: 1.5, say: "Forget that, pick up the can instead.", label: switch}
expect:
  - {type: switched, after: switch, task: "pick up the can", within_s: 10}
  - {type: task_completed, after: switch, task: "pick up the can", end_spoken: true, within_s: 30}
